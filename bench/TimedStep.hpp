#pragma once
// One step of a scene run engine by engine, as Scene::step() does, with each
// engine's wall time added to perEngine (one slot per engine, in list order):
// the per-engine tables of the benchmarks.
#include "scene/Scene.hpp"

#include <chrono>
#include <vector>

namespace dsem::bench {

inline void timedStep(Scene& scene, std::vector<double>& perEngine) {
  using Clock = std::chrono::steady_clock;
  for (std::size_t k = 0; k < scene.engines.size(); ++k) {
    const auto start = Clock::now();
    if (scene.clock.step % scene.engines[k]->period == 0) scene.engines[k]->run(scene);
    perEngine[k] += std::chrono::duration<double>(Clock::now() - start).count();
  }
  ++scene.clock.step;
  scene.clock.time += scene.clock.dt;
}

}  // namespace dsem::bench
