// Times the steps of any scene file from where it stands (a checkpoint of a loaded
// disc is the representative case; bench_ccnbd_run starts from first touch) and
// prints the feature-pair funnel of the contact law: listed pairs, those the
// per-pair Verlet test lets through, those the cheap bound lets through, and those
// that touch, by kind.
//
//   bench_scene_step FILE [--steps N] [--threads N] [--repeat K] [--planar-kernels 0|1] [--two-per-register 0|1]
//                         [--wide-instructions 0|1]
//
// --planar-kernels overrides the scene's ContactLaw::planar (A/B of the kernels),
// --two-per-register ContactLaw::twoPairsPerRegister (A/B of the paired loads),
// --wide-instructions ContactLaw::wideInstructions (A/B of the contact law's
// AVX2 code; the bond updater keeps its own).
#include "bench/TimedStep.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "io/SceneArchive.hpp"
#include "scene/FeatureDistance.hpp"
#include "scene/HugePages.hpp"
#include "scene/PlanarFeatures.hpp"
#include "scene/Scene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

// Calls f(listed pair index, r1 + r2, the contact's slack) for every listed pair,
// contact after contact (slack infinite when the Collider gives none).
template <class F>
void forEachListedPair(const dsem::Scene& scene, const F& f) {
  const dsem::ContactList& list = scene.contacts;
  const bool haveSlack = list.slack.size() == list.contacts.size();
  for (std::size_t c = 0; c < list.contacts.size(); ++c) {
    const dsem::Contact& ct = list.contacts[c];
    const double reach =
        scene.shapes[scene.bodies[ct.body1].shape].sweepRadius + scene.shapes[scene.bodies[ct.body2].shape].sweepRadius;
    const double slack = haveSlack ? list.slack[c] : INFINITY;
    for (int k = ct.firstPair; k < ct.firstPair + ct.pairCount; ++k) f(k, reach, slack);
  }
}

void printFunnel(const dsem::Scene& scene) {
  const dsem::ContactList& list = scene.contacts;
  const dsem::WorldGeometry& g = scene.geometry;
  long counts[3][4] = {};
  forEachListedPair(scene, [&](int k, double reach, double slack) {
    const dsem::FeaturePair& fp = list.pairs[k];
    long* row = counts[static_cast<int>(fp.kind)];
    ++row[0];
    if (!(static_cast<double>(fp.gap) <= slack)) return;
    ++row[1];
    if (!dsem::featuresMayTouch(g, fp.kind, fp.first, fp.second, reach)) return;
    ++row[2];
    const double d = dsem::featureClosestPoints(g, fp.kind, fp.first, fp.second).distance;
    if (d < reach && d > 0) ++row[3];
  });
  const char* names[3] = {"vertex-face", "face-vertex", "edge-edge"};
  std::printf("  %zu contacts; feature pairs: listed, past the Verlet test, past the cheap bound, touching\n",
              list.contacts.size());
  for (int k = 0; k < 3; ++k)
    std::printf("    %-12s %8ld %8ld %8ld %8ld\n", names[k], counts[k][0], counts[k][1], counts[k][2], counts[k][3]);
}

// The same funnel for the planar reduction (ContactLaw::planar), by the kind of
// problem in the plane, twins left out (they are never measured), with the cost
// of each kind's distance kernel alone: its pairs past the Verlet test measured
// again and again, the rest of the law (spring, force, bookkeeping) left out,
// their data in the caches by then (a lower bound). "Past the Verlet test"
// does not apply the law's quiet-pair test, which leaves a few more out.
void printPlanarFunnel(dsem::Scene& scene, bool mergeTwins) {
  dsem::PlanarFeatures features;
  features.classify(scene);
  std::vector<dsem::PlanarPair> reduced;
  long reducedCount = 0, twinCount = 0;
  dsem::reduceContactList(features, scene.geometry, scene.contacts, reduced, mergeTwins, reducedCount, twinCount);
  const dsem::ContactList& list = scene.contacts;
  constexpr int kinds = static_cast<int>(dsem::PlanarKind::Twin) + 1;
  long counts[kinds][3] = {};
  std::vector<int> measured[kinds];
  forEachListedPair(scene, [&](int k, double reach, double slack) {
    const int kind = static_cast<int>(reduced[k].kind);
    ++counts[kind][0];
    if (reduced[k].kind == dsem::PlanarKind::Twin || !(static_cast<double>(list.pairs[k].gap) <= slack)) return;
    ++counts[kind][1];
    if (reduced[k].kind == dsem::PlanarKind::General) return;
    measured[kind].push_back(k);
    const double d2 = dsem::planarClosestPoints(scene.geometry, reduced[k]).squaredDistance;
    if (d2 < reach * reach && d2 > 0) ++counts[kind][2];
  });
  const char* names[kinds] = {"general (3D)",    "point-segment", "segment-point", "point-point",
                              "segment-segment", "point-cap",     "cap-point",     "twin"};
  std::printf(
      "  planar reduction: %ld of %zu listed pairs reduced, %ld twins; by kind: listed, past the Verlet test, "
      "touching, distance kernel alone\n",
      reducedCount, list.pairs.size(), twinCount);
  using Clock = std::chrono::steady_clock;
  for (int kind = 0; kind < kinds; ++kind) {
    if (counts[kind][0] == 0) continue;
    double nsPerPair = 0;
    if (!measured[kind].empty()) {
      double sink = 0;
      const int rounds = std::max(1, static_cast<int>(2000000 / measured[kind].size()));
      const auto t0 = Clock::now();
      for (int r = 0; r < rounds; ++r)
        for (int k : measured[kind]) sink += dsem::planarClosestPoints(scene.geometry, reduced[k]).squaredDistance;
      nsPerPair = 1e9 * std::chrono::duration<double>(Clock::now() - t0).count() /
                  (static_cast<double>(rounds) * measured[kind].size());
      if (sink == -1) std::printf("!");  // keeps the loop
    }
    std::printf("    %-16s %8ld %8ld %8ld", names[kind], counts[kind][0], counts[kind][1], counts[kind][2]);
    if (nsPerPair > 0) std::printf("   %6.1f ns/pair", nsPerPair);
    std::printf("\n");
  }
}

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  if (argc < 2 || argc % 2 != 0 || argv[1][0] == '-') {
    std::fprintf(stderr,
                 "usage: bench_scene_step FILE [--steps N] [--threads N] [--repeat K] [--planar-kernels 0|1] "
                 "[--two-per-register 0|1] [--wide-instructions 0|1]\n");
    return 2;
  }
  long steps = 2000;
  int repeat = 1;
  int planarKernels = -1, twoPerRegister = -1, wideInstructions = -1;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--steps"))
      steps = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      omp_set_num_threads(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--planar-kernels"))
      planarKernels = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--two-per-register"))
      twoPerRegister = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--wide-instructions"))
      wideInstructions = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_scene_step: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  using Clock = std::chrono::steady_clock;
  for (int r = 0; r < repeat; ++r) {
    std::unique_ptr<dsem::Scene> scene;
    try {
      scene = dsem::loadScene(argv[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_scene_step: %s\n", e.what());
      return 1;
    }
    if (auto* law = scene->findEngine<dsem::ContactLaw>(); law && planarKernels >= 0) law->planar = planarKernels != 0;
    if (auto* law = scene->findEngine<dsem::ContactLaw>(); law && twoPerRegister >= 0)
      law->twoPairsPerRegister = twoPerRegister != 0;
    if (auto* law = scene->findEngine<dsem::ContactLaw>(); law && wideInstructions >= 0)
      law->wideInstructions = wideInstructions != 0;
    scene->prepare();
    long moving = 0;
    for (const auto& b : scene->bodies) moving += b.isFixed(dsem::kDofAll) ? 0 : 1;
    double fastest = 0, fastestSpin = 0;
    for (const auto& b : scene->bodies) {
      fastest = std::max(fastest, b.velocity.norm());
      fastestSpin = std::max(fastestSpin, b.angularVelocity.norm() * scene->shapes[b.shape].coreRadius);
    }
    const auto* collider = scene->findEngine<dsem::Collider>();
    const long rebuildsBefore = collider ? collider->rebuildCount() : 0;
    std::vector<double> perEngine(scene->engines.size(), 0.0);
    const long start = scene->clock.step;
    const auto t0 = Clock::now();
    for (long s = 0; s < steps; ++s) dsem::bench::timedStep(*scene, perEngine);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf(
        "bench_scene_step: %s from step %ld, %ld moving bodies, %d thread(s): %ld steps in %.2f s, "
        "%.1f steps/s, %.4g particle-steps/s\n",
        argv[1], start, moving, omp_get_max_threads(), steps, wall, steps / wall, moving * steps / wall);
    if (collider)
      std::printf(
          "  collider: %ld rebuilds in the timed steps, skin %.3g m; at the start the fastest body moved at %.3g m/s"
          " (%.3g m per step), the fastest spin %.3g m/s at its core radius; %zu candidate body pairs at the last "
          "rebuild\n",
          collider->rebuildCount() - rebuildsBefore, collider->skin(), fastest, fastest * scene->clock.dt, fastestSpin,
          collider->candidates().size());
    for (std::size_t k = 0; k < scene->engines.size(); ++k)
      std::printf("    %-18s %6.1f %%  %8.1f us/step\n", scene->engines[k]->name().c_str(), 100 * perEngine[k] / wall,
                  1e6 * perEngine[k] / steps);
    if (const auto* law = scene->findEngine<dsem::ContactLaw>())
      std::printf(
          "  contact law at the last step: %ld feature pairs touching, %ld past the Verlet test left out as quiet "
          "(measured apart, their bodies not moved enough since)\n",
          law->activePairs(), law->quietPairs());
    // The 3D kernels read every normal: a planar law leaves most of them as of
    // the last rebuild (WorldGeometry::normalsEachStep).
    if (r == 0) scene->geometry.refreshNormals();
    if (r == 0) printFunnel(*scene);
    if (const auto* law = scene->findEngine<dsem::ContactLaw>(); r == 0 && law && law->planar)
      printPlanarFunnel(*scene, law->mergeTwins);
    if (const auto* law = scene->findEngine<dsem::ContactLaw>(); law && law->planar)
      std::printf("  planar kernels: %ld of %zu listed pairs measured in the plane, %s code\n", law->planarPairs(),
                  scene->contacts.pairs.size(), law->wideInstructionsUsed() ? "AVX2" : "baseline (SSE2)");
    if (const auto* law = scene->findEngine<dsem::ContactLaw>(); law && law->pairedLoads() > 0)
      std::printf("  loads two or four per register at the last step: %ld, of which %ld slid (Coulomb)\n",
                  law->pairedLoads(), law->pairedSliding());
  }
  return 0;
}
