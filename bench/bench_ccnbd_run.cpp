// Whole-run benchmark of the full-size CCNBD test (3,164 target cells, the
// paper-law material brisbane-tuff-eq2 that docs/performance.md's figures and
// the side by side with YADE are of, the scene `dsem ccnbd --material
// brisbane-tuff-eq2` builds): loads it from first touch to failure
// and prints the wall time and particle-steps per second, with a split of the
// time per engine. Quicker: `--steps N` times only the first N steps.
//
//   bench_ccnbd_run [--beta DEG] [--threads N] [--steps N] [--particles N]
#include "bench/BenchDisc.hpp"
#include "bench/TimedStep.hpp"
#include "engines/PlatenLoader.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  double beta = 0;
  long maxSteps = 0;
  int cells = 3164;
  if (argc % 2 == 0) {  // flags come in pairs: a lone --help (or a typo) gets the usage, not a run
    std::fprintf(stderr, "usage: bench_ccnbd_run [--beta DEG] [--threads N] [--steps N] [--particles N]\n");
    return 2;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--beta"))
      beta = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      omp_set_num_threads(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--steps"))
      maxSteps = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--particles"))
      cells = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_ccnbd_run [--beta DEG] [--threads N] [--steps N] [--particles N]\n");
      return 2;
    }
  }
  using Clock = std::chrono::steady_clock;
  dsem::Scene scene;
  dsem::CcnbdSceneOptions options = dsem::bench::benchDiscOptions(cells);
  options.specimen.geometry.notchAngleDeg = beta;
  const auto tb = Clock::now();
  const dsem::CcnbdScene test = dsem::buildCcnbdScene(scene, options);
  scene.prepare();
  const double build = std::chrono::duration<double>(Clock::now() - tb).count();
  const long particles = static_cast<long>(test.specimen.particleBodies.size());
  const long cap = maxSteps > 0 ? maxSteps : 20000000;

  std::vector<double> perEngine(scene.engines.size(), 0.0);
  const auto t0 = Clock::now();
  while (!test.loader->finished() && scene.clock.step < cap) dsem::bench::timedStep(scene, perEngine);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double rate = static_cast<double>(particles) * static_cast<double>(scene.clock.step) / wall;
  std::printf("bench_ccnbd_run: beta %g, %ld particles, %d thread(s), dt %.4g s, build %.2f s\n", beta, particles,
              omp_get_max_threads(), scene.clock.dt, build);
  std::printf("  %ld steps (%s), %.4g s simulated, peak load %.1f N\n", scene.clock.step,
              test.loader->finished() ? test.loader->stopReason().c_str() : "step limit", scene.clock.time,
              test.loader->peakLoad());
  std::printf("  wall %.2f s, %.1f steps/s, %.4g particle-steps/s\n", wall, scene.clock.step / wall, rate);
  for (std::size_t k = 0; k < scene.engines.size(); ++k)
    std::printf("    %-18s %6.1f %%  %8.1f us/step\n", scene.engines[k]->name().c_str(), 100 * perEngine[k] / wall,
                1e6 * perEngine[k] / scene.clock.step);
  return 0;
}
