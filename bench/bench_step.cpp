// One time step of a dense packing of 3,000 sphero-polyhedra in contact
// (collider check, contact law, integration), on 1 and 2 threads.
// Reports particle-steps per second as the "particle_steps/s" counter.
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "specimens/DemoScenes.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

void BM_DensePackingStep(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  dsem::Scene scene;
  dsem::buildDensePacking(scene, n);
  scene.prepare();
  scene.run(10);  // warm the buffers
  for (auto _ : state) scene.step();
  const auto* law = scene.findEngine<dsem::ContactLaw>();
  state.counters["particle_steps/s"] =
      benchmark::Counter(static_cast<double>(scene.bodies.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bodies"] = static_cast<double>(scene.bodies.size());
  state.counters["touching_pairs"] = static_cast<double>(law->activePairs());
  state.counters["rebuilds"] = static_cast<double>(scene.findEngine<dsem::Collider>()->rebuildCount());
  state.counters["contacts"] = static_cast<double>(scene.contacts.contacts.size());
}

}  // namespace

// A full collider rebuild (broad phase, narrow phase, spring carry-over) of the
// same packing: the part of a step that the steady steps above do not include.
void BM_DensePackingRebuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  dsem::Scene scene;
  dsem::buildDensePacking(scene, static_cast<int>(state.range(1)));
  scene.prepare();
  auto* collider = scene.findEngine<dsem::Collider>();
  for (auto _ : state) collider->rebuild(scene);
  state.counters["listed_pairs"] = static_cast<double>(scene.contacts.pairs.size());
}

// A fixed iteration count, so 1 and 2 threads time exactly the same 30 steps.
BENCHMARK(BM_DensePackingStep)
    ->Args({1, 3000})
    ->Args({2, 3000})
    ->ArgNames({"threads", "bodies"})
    ->Iterations(30)
    ->UseRealTime();
BENCHMARK(BM_DensePackingRebuild)
    ->Args({1, 3000})
    ->Args({2, 3000})
    ->ArgNames({"threads", "bodies"})
    ->Iterations(10)
    ->UseRealTime();
BENCHMARK_MAIN();
