// One time step of the default 3,164-particle CCNBD test, the scene `dsem ccnbd`
// builds (buildCcnbdScene: specimen, platens, engine list, planar mirror listing),
// on 1 and 2 threads. bench_ccnbd_run times whole runs.
#include "engines/ContactLaw.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

namespace {

void BM_CcnbdSpecimenStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  dsem::Scene scene;
  dsem::CcnbdSceneOptions options;  // the command's defaults: D 75 mm, B 30 mm, 3,164 cells
  const dsem::Specimen specimen = dsem::buildCcnbdScene(scene, options).specimen;
  // A small random in-plane velocity field, so bonds and contacts carry load.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1e-4);
  for (int b : specimen.particleBodies) scene.bodies[b].velocity = dsem::Vec3(g(rng), g(rng), 0);
  scene.prepare();
  scene.run(20);
  for (auto _ : state) scene.step();
  const auto* law = scene.findEngine<dsem::ContactLaw>();
  state.counters["particle_steps/s"] = benchmark::Counter(static_cast<double>(specimen.particleBodies.size()),
                                                          benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles"] = static_cast<double>(specimen.particleBodies.size());
  state.counters["bonds"] = static_cast<double>(specimen.bondCount);
  state.counters["listed_pairs"] = static_cast<double>(scene.contacts.pairs.size());
  state.counters["touching_pairs"] = static_cast<double>(law->activePairs());
  state.counters["dt_s"] = scene.clock.dt;
}

}  // namespace

BENCHMARK(BM_CcnbdSpecimenStep)->Arg(1)->Arg(2)->ArgName("threads")->Iterations(200)->UseRealTime();
BENCHMARK_MAIN();
