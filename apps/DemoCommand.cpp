// `dsem demo`: random sphero-polyhedra dropped into a fixed bin.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/Units.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/ProgressReporter.hpp"
#include "scene/Format.hpp"
#include "specimens/DemoScenes.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace dsem::cli {

int demoCommand(const Args& args) {
  DropSceneOptions opt;
  double duration = 0.4;
  bool quiet = false;
  const auto app =
      commandApp("demo", "usage: dsem demo [flags]", "Drops a few hundred sphero-polyhedra into a fixed bin.");
  integerFlag(*app, "--bodies", "N", "number of falling bodies (default " + std::to_string(opt.bodies) + ")",
              [&](long n) {
                if (n < 1 || n > 1000000) throw UsageError("--bodies must be in [1, 1000000]");
                opt.bodies = static_cast<int>(n);
              });
  quantityFlag(*app, "--time", Quantity::Time,
               "simulated time (default " + formatNumber(duration) + "; accepts ms, us)", [&](double t) {
                 if (!(t > 0) || t > 1e3) throw UsageError("--time must be in (0, 1000] s");
                 duration = t;
               });
  integerFlag(*app, "--seed", "N", "random seed for shapes and placement (default " + std::to_string(opt.seed) + ")",
              [&](long n) { opt.seed = static_cast<std::uint64_t>(n); });
  threadsFlag(*app, [](int n) { omp_set_num_threads(n); });
  switchFlag(*app, "--quiet", "no progress lines", [&] { quiet = true; });
  if (parseFlags(*app, args, "dsem demo --help")) return 0;

  Scene scene;
  scene.log = &std::cout;
  const int plate = buildDropScene(scene, opt);
  std::printf("demo: %d sphero-polyhedra dropped into a fixed bin, %d thread(s)\n", opt.bodies, omp_get_max_threads());
  ProgressReporter* progress = quiet ? nullptr : &scene.addEngine<ProgressReporter>();
  scene.prepare();
  const double stepCount = std::ceil(duration / scene.clock.dt);
  if (stepCount > 1e10) throw UsageError("--time " + std::to_string(duration) + " s needs more than 1e10 steps");
  const long steps = static_cast<long>(stepCount);
  if (progress) {
    progress->targetStep = steps;
    progress->period = std::max(1L, steps / 20);
  }
  const auto t0 = std::chrono::steady_clock::now();
  scene.run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Summary: where the bodies came to rest.
  double lowest = INFINITY, highest = -INFINITY, maxSpeed = 0;
  const double plateTop = scene.bodies[plate].position.z() + 0.005 + opt.sweepRadius;  // the plate's surface
  int below = 0;
  for (int i = 0; i < plate; ++i) {
    const Body& b = scene.bodies[i];
    lowest = std::min(lowest, b.position.z());
    highest = std::max(highest, b.position.z());
    maxSpeed = std::max(maxSpeed, b.velocity.norm());
    if (b.position.z() < plateTop) ++below;
  }
  const auto* collider = scene.findEngine<Collider>();
  const auto* law = scene.findEngine<ContactLaw>();
  std::printf("summary:\n");
  std::printf("  bodies            %d falling, plate and 4 walls fixed\n", plate);
  std::printf("  steps             %ld, dt = %.4e s, simulated %.4f s\n", scene.clock.step, scene.clock.dt,
              scene.clock.time);
  std::printf("  kinetic energy    %.4e J, max speed %.4e m/s\n", scene.kineticEnergy(), maxSpeed);
  std::printf("  body centres z    %.4f .. %.4f m (plate top at %.4f m), %d below the plate top\n", lowest, highest,
              plateTop, below);
  std::printf("  contacts          %zu body pairs and %zu feature pairs listed, %ld touching, %ld collider rebuilds\n",
              scene.contacts.contacts.size(), scene.contacts.pairs.size(), law ? law->activePairs() : 0L,
              collider ? collider->rebuildCount() : 0L);
  std::printf("  wall time         %.2f s, %.3e particle-steps/s\n", wall,
              static_cast<double>(plate) * static_cast<double>(steps) / wall);
  return below == 0 ? 0 : 1;
}

}  // namespace dsem::cli
