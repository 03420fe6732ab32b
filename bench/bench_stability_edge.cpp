// Where the explicit method actually fails, against where its guard stops it
// (docs/methods.md, issue 12 point 3). The guard refuses any dt above
// dt_crit = min over bodies of sqrt(2 / (K w)), a Gershgorin bound; this runs
// the same disc to a target load with the guard off at multiples of dt_crit
// and reports, per multiple, the CMOD at the marks, its drift from the run at
// the smallest multiple, and whether the run blew up (a body moving more than
// a quarter of its size in one step, a non-finite state, or an interpenetration
// stop). Also the strain-rate, damping and density-scaling series at the
// default dt, each against the same reference.
//
//   bench_stability_edge [--particles N] [--load N] [--threads N]
#include "bench/BenchDisc.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Outcome {
  bool blewUp = false;
  std::string why;
  double cmod[4] = {NAN, NAN, NAN, NAN};
  double dt = 0, critical = 0, wall = 0;
  long steps = 0;
};

struct Knobs {
  double dtFactor = 0;  // x dt_crit, guard off; 0: the default automatic dt (guarded)
  double strainRate = 1, damping = 0, densityScale = 1;
};

double criticalStep(int cells) {
  dsem::Scene scene;
  dsem::CcnbdSceneOptions o = dsem::bench::benchDiscOptions(cells);
  const dsem::CcnbdScene t = dsem::buildCcnbdScene(scene, o);
  scene.prepare();
  return t.integrator->critical().dt;
}

Outcome run(int cells, double load, const Knobs& k, double critical) {
  dsem::Scene scene;
  dsem::CcnbdSceneOptions o = dsem::bench::benchDiscOptions(cells);
  o.targetLoad = load;
  o.strainRate = k.strainRate;
  o.numericalDamping = k.damping;
  o.specimen.material.density *= k.densityScale;
  if (k.dtFactor > 0) o.timeStep = k.dtFactor * critical;  // the same mesh, so the same dt_crit
  const dsem::CcnbdScene t = dsem::buildCcnbdScene(scene, o);
  Outcome out;
  if (k.dtFactor > 0) t.integrator->stabilityGuard = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    scene.prepare();
    out.critical = t.integrator->critical().dt;
    out.dt = scene.clock.dt;
    const double cap = 0.003 * o.specimen.geometry.diameter / (t.loader->closingSpeed() * scene.clock.dt);
    while (!t.loader->finished() && scene.clock.step < cap) scene.step();
    if (!t.loader->finished())
      out.blewUp = true, out.why = "never reached the load";
    else if (t.loader->stopReason() != "target load reached")
      out.blewUp = true, out.why = "stopped by the loader before the load: " + t.loader->stopReason() + " at step " +
                                   std::to_string(scene.clock.step);
  } catch (const dsem::StabilityError& e) {
    out.blewUp = true;
    out.why = e.what();
  }
  for (const auto& b : scene.bodies)
    if (!b.position.allFinite()) out.blewUp = true, out.why = "non-finite state";
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = scene.clock.step;
  for (int m = 0; m < 4; ++m) out.cmod[m] = t.history->cmodAtMark(m);
  return out;
}

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  int cells = 300;
  double load = 1500;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--particles"))
      cells = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--load"))
      load = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      omp_set_num_threads(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: bench_stability_edge [--particles N] [--load N] [--threads N]\n");
      return 2;
    }
  }
  std::printf("disc of %d cells to %.0f N, the calibrated material; CMOD at the last mark reached below %.0f N\n",
              cells, load, load);
  int last = 0;
  for (int m = 0; m < 4; ++m)
    if (dsem::HistoryRecorder::markLoads[m] < load) last = m;
  struct Row {
    std::string series, value;
    Knobs knobs;
  };
  std::vector<Row> rows;
  for (double f : {0.3, 0.5, 0.7, 0.9, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0})
    rows.push_back({"dt / dt_crit (guard off)", std::to_string(f), Knobs{f, 1, 0, 1}});
  for (double r : {4.0, 2.0, 1.0, 0.5}) rows.push_back({"strain rate (1/s)", std::to_string(r), Knobs{0, r, 0, 1}});
  for (double d : {0.2, 0.5}) rows.push_back({"Cundall damping", std::to_string(d), Knobs{0, 1, d, 1}});
  for (double s : {10.0, 100.0}) rows.push_back({"density x", std::to_string(s), Knobs{0, 1, 0, s}});
  const double critical = criticalStep(cells);
  double reference = NAN;
  std::printf("%-26s %-10s %-12s %-12s %-14s %-9s %-8s %s\n", "series", "value", "dt (s)", "dt/dt_crit", "CMOD (um)",
              "drift", "wall s", "outcome");
  for (const Row& r : rows) {
    const Outcome o = run(cells, load, r.knobs, critical);
    const double c = o.cmod[last];
    if (std::isnan(reference) && !o.blewUp) reference = c;  // the first row: dt = 0.3 dt_crit
    std::printf("%-26s %-10.4g %-12.4g %-12.3g %+-14.6g %+-8.3f%% %-8.1f %s\n", r.series.c_str(),
                std::atof(r.value.c_str()), o.dt, o.dt / o.critical, c * 1e6, 100 * (c / reference - 1), o.wall,
                o.blewUp ? ("blew up: " + o.why.substr(0, 90)).c_str() : "ok");
    std::fflush(stdout);
  }
  std::printf("reference: the first row (dt = 0.3 dt_crit, strain rate 1/s, no damping, density x1)\n");
}
