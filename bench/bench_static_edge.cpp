// Where the quasi-static method stops being right or stops altogether
// (docs/methods.md, issue 12 point 3): the static counterpart of
// bench_stability_edge.
//
// - Increment size: the same disc to a target load at platen closures per
//   increment from 1e-5 D to 1e-2 D. Equilibrium is solved at every increment,
//   so a larger increment can only cost Newton iterations, cuts and the rate
//   predictor's quality; the CMOD drift against the finest increment shows
//   whether the path (friction, contact onsets between the increments) moves.
// - Solver tolerance: the out-of-balance force allowed, as a fraction of the
//   largest reaction.
// - To failure: the static method without a target load, to where it stops
//   (equilibrium lost after a break, or a burst past the per-position limit),
//   at the default and at smaller limits, against an explicit run's peak on
//   the same mesh.
//
//   bench_static_edge [--particles N] [--load N] [--threads N]
#include "bench/BenchDisc.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/QuasiStaticSolver.hpp"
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

struct Knobs {
  bool dynamic = false;
  double increment = 4e-5;  // x D
  double tolerance = 1e-3;
  int burstLimit = 0;  // 0: the solver's default
  double load = 0;     // 0: to failure
};

struct Outcome {
  std::string outcome;
  double cmod[4] = {NAN, NAN, NAN, NAN};
  double peak = NAN, closureAtPeak = NAN, wall = 0;
  long steps = 0, iterations = 0, cuts = 0, continuations = 0, events = 0, broken = 0;
};

Outcome run(int cells, const Knobs& k) {
  dsem::Scene scene;
  dsem::CcnbdSceneOptions o = dsem::bench::benchDiscOptions(cells);
  o.targetLoad = k.load;
  o.method = k.dynamic ? dsem::SolutionMethod::Dynamic : dsem::SolutionMethod::Static;
  o.staticIncrementStrain = k.increment;
  Outcome out;
  dsem::CcnbdScene t;
  try {
    t = dsem::buildCcnbdScene(scene, o);
  } catch (const std::exception& e) {
    out.outcome = std::string("refused: ") + e.what();
    return out;
  }
  if (t.solver) {
    t.solver->relativeTolerance = k.tolerance;
    if (k.burstLimit > 0) t.solver->maxEventsPerIncrement = k.burstLimit;
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    scene.prepare();
    const double perStep = t.loader->closingSpeed() * (t.solver ? t.solver->incrementTime : scene.clock.dt);
    const double cap = 0.003 * o.specimen.geometry.diameter / perStep;
    while (!t.loader->finished() && !(t.solver && t.solver->stopped()) && scene.clock.step < cap) scene.step();
    if (t.solver && t.solver->stopped())
      out.outcome = "stopped: " + t.solver->stopReason();
    else if (!t.loader->finished())
      out.outcome = "never reached the load";
    else
      out.outcome = t.loader->stopReason();
  } catch (const std::exception& e) {
    out.outcome = std::string("error: ") + e.what();
  }
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = scene.clock.step;
  out.peak = t.loader->peakLoad();
  out.closureAtPeak = t.history->closureAtPeak();
  for (int m = 0; m < 4; ++m) out.cmod[m] = t.history->cmodAtMark(m);
  if (t.solver) {
    out.iterations = t.solver->iterations();
    out.cuts = t.solver->cuts();
    out.continuations = t.solver->continuations();
    out.events = t.solver->events();
  }
  out.broken = static_cast<long>(scene.bonds.breaks.size());
  return out;
}

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  int cells = 300;
  double load = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--particles"))
      cells = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--load"))
      load = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      omp_set_num_threads(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: bench_static_edge [--particles N] [--load N] [--threads N]\n");
      return 2;
    }
  }
  int last = 0;
  for (int m = 0; m < 4; ++m)
    if (dsem::HistoryRecorder::markLoads[m] <= load) last = m;
  std::printf("disc of %d cells, the calibrated material, static method; CMOD at %.0f N\n", cells,
              dsem::HistoryRecorder::markLoads[last]);
  std::printf("%-22s %-8s %-10s %-8s %-6s %-6s %-6s %-7s %-8s %s\n", "series", "value", "CMOD (um)", "drift", "incr",
              "iters", "cuts", "contin", "wall s", "outcome");
  double reference = NAN;
  auto row = [&](const char* series, double value, const Knobs& k) {
    const Outcome o = run(cells, k);
    const double c = o.cmod[last];
    if (std::isnan(reference)) reference = c;
    std::printf("%-22s %-8.3g %+-10.6g %+-7.3f%% %-6ld %-6ld %-6ld %-7ld %-8.2f %s\n", series, value, c * 1e6,
                100 * (c / reference - 1), o.steps, o.iterations, o.cuts, o.continuations, o.wall,
                o.outcome.substr(0, 110).c_str());
    std::fflush(stdout);
  };
  for (double inc : {1e-5, 2e-5, 4e-5, 1e-4, 2e-4, 5e-4, 1e-3})
    row("increment (x D)", inc, Knobs{false, inc, 1e-3, 0, load});
  for (double tol : {1e-1, 1e-2, 1e-4, 1e-5, 1e-6})
    row("tolerance (of reaction)", tol, Knobs{false, 4e-5, tol, 0, load});
  std::printf("drift: against the first row (increment 1e-5 D, tolerance 1e-3)\n\n");

  std::printf("to failure (no target load)\n");
  std::printf("%-24s %-8s %-10s %-12s %-7s %-7s %-8s %s\n", "run", "value", "peak (N)", "closure um", "breaks", "incr",
              "wall s", "outcome");
  auto failureRow = [&](const char* what, double value, const Knobs& k) {
    const Outcome o = run(cells, k);
    std::printf("%-24s %-8.3g %-10.1f %-12.2f %-7ld %-7ld %-8.2f %s\n", what, value, o.peak, o.closureAtPeak * 1e6,
                o.broken, o.steps, o.wall, o.outcome.substr(0, 130).c_str());
    std::fflush(stdout);
  };
  failureRow("explicit, 1 /s", 0, Knobs{true, 4e-5, 1e-3, 0, 0});
  for (int limit : {200, 20, 5}) failureRow("static, burst limit", limit, Knobs{false, 4e-5, 1e-3, limit, 0});
  for (double inc : {1e-5, 1e-4, 1e-3}) failureRow("static, increment (x D)", inc, Knobs{false, inc, 1e-3, 0, 0});
}
