// The quasi-static method (engines/QuasiStaticSolver): closed-form chains of
// bonded prisms in tension and in compression, a small CCNBD against a slow
// explicit run of the same disc, bonds breaking one event at a time, the
// hybrid handover, restart from a saved scene, and the bad inputs it refuses.
#include "TestSupport.hpp"
#include "TestThreads.hpp"
#include "engines/BondStrainUpdater.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/QuasiStaticSolver.hpp"
#include "engines/RockBondLaw.hpp"
#include "io/SceneArchive.hpp"
#include "scene/BondFactory.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace dsem;

template <class F>
std::string thrownMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}
#define EXPECT_THROW_MESSAGE(statement, type, text) \
  EXPECT_NE(thrownMessage([&] { statement; }).find(text), std::string::npos) << thrownMessage([&] { statement; })

// A chain of `n` extruded boxes along x, bonded face to face (bond length
// 2 r), in planar motion: body 0 is held, body n-1 moves at `speed` along x
// (displacement control), the rest are free.
struct Chain {
  int n = 0;
  double pitch = 0, area = 0, length = 0;
  QuasiStaticSolver* solver = nullptr;
};

Chain buildChain(Scene& scene, int n, double speed, double increment) {
  Chain c;
  c.n = n;
  const double a = 1e-3, h = 2e-3, t = 5e-3, r = 5e-5;  // half extents and sweep radius
  Material m;
  m.normalStiffness = m.tangentialStiffness = 1e7;
  const int mat = scene.addMaterial(m);
  const int shape = scene.addShape(boxShape(Vec3(a, h, t), r));
  c.pitch = 2 * a + 2 * r;
  for (int i = 0; i < n; ++i) scene.addBody(shape, mat, Vec3(i * c.pitch, 0, 0));
  for (int i = 0; i + 1 < n; ++i) bondSharedFaces(scene, i, i + 1);
  for (int end : {0, n - 1}) scene.bodies[end].fixedDofs = kDofAll;
  scene.bodies[n - 1].prescribedVelocity = Vec3(speed, 0, 0);
  scene.addEngine<ForceResetter>();
  scene.addEngine<Collider>().planarMirror = true;
  scene.addEngine<ContactLaw>().planar = true;
  scene.addEngine<BondStrainUpdater>();
  auto& solver = scene.addEngine<QuasiStaticSolver>();
  solver.incrementTime = increment;
  c.solver = &solver;
  c.area = scene.bonds.bonds[0].area;
  c.length = scene.bonds.bonds[0].length;
  return c;
}

// The explicit engines' forces at the present state (ForceResetter, Collider,
// ContactLaw, BondStrainUpdater: the first four of the chain's list).
void evaluateForces(Scene& scene) {
  for (int k = 0; k < 4; ++k) scene.engines[k]->run(scene);
}

TEST(QuasiStatic, ChainInTensionStretchesEveryBondAlikeAsSpringsInSeries) {
  // Pulled by D at one end: every bond carries F = Bn A D / ((n - 1) L0), and
  // body i has moved i D / (n - 1) (rigid bodies, springs in series); no
  // contact is touching. Closed form, no geometry beyond translation along x.
  Scene scene;
  const int n = 6;
  const double speed = 0.01, increment = 1e-6;  // 10 nm per increment
  const Chain c = buildChain(scene, n, speed, increment);
  const int steps = 20;
  scene.run(steps);
  ASSERT_FALSE(c.solver->stopped()) << c.solver->stopReason();
  const double pull = scene.bodies[n - 1].position.x() - (n - 1) * c.pitch;
  EXPECT_NEAR(pull, speed * increment * steps, 1e-15);
  const double bn = scene.findEngine<BondStrainUpdater>()->normalModulus;
  const double expectedForce = bn * c.area * pull / ((n - 1) * c.length);
  double worst = 0;
  for (int i = 1; i < n - 1; ++i) {
    const double moved = scene.bodies[i].position.x() - i * c.pitch;
    worst = std::max(worst, std::abs(moved - i * pull / (n - 1)) / (pull / (n - 1)));
    EXPECT_NEAR(scene.bodies[i].position.y(), 0, 1e-15);
  }
  EXPECT_LT(worst, 1e-5);
  evaluateForces(scene);
  for (const Bond& b : scene.bonds.bonds)
    EXPECT_NEAR(b.strainNormal * bn * c.area, expectedForce, 1e-5 * expectedForce);
  EXPECT_NEAR(-scene.force[n - 1].x(), expectedForce, 1e-5 * expectedForce);
  for (int i = 1; i < n - 1; ++i) EXPECT_LT(scene.force[i].norm(), 1e-5 * expectedForce);
  EXPECT_EQ(scene.findEngine<ContactLaw>()->activePairs(), 0);
  std::printf(
      "[ figures  ] chain of %d in tension, pull %.4g m: bond force %.10g N (closed form %.10g), worst "
      "position error %.2g of a bond's stretch, %ld Newton iterations\n",
      n, pull, -scene.force[n - 1].x(), expectedForce, worst, c.solver->iterations());
}

TEST(QuasiStatic, ChainInCompressionSharesTheShorteningAndTheForceAlongItsContacts) {
  // Pushed: bonds carry no compression, the contacts between the bonded
  // faces do. All interfaces are alike, so each overlaps by D / (n - 1) and
  // carries the same force, equal to the push on the end, whatever the number
  // of feature pairs each interface has.
  Scene scene;
  const int n = 5;
  const Chain c = buildChain(scene, n, -0.01, 1e-6);
  scene.run(15);
  ASSERT_FALSE(c.solver->stopped()) << c.solver->stopReason();
  const double push = (n - 1) * c.pitch - scene.bodies[n - 1].position.x();
  double worst = 0;
  for (int i = 1; i < n - 1; ++i) {
    const double moved = i * c.pitch - scene.bodies[i].position.x();
    worst = std::max(worst, std::abs(moved - i * push / (n - 1)) / (push / (n - 1)));
  }
  // To the solver's tolerance: out-of-balance forces up to relativeTolerance
  // (1e-3) of the reaction, against the interfaces' contact stiffness.
  EXPECT_LT(worst, 2e-3);
  evaluateForces(scene);
  for (const Bond& b : scene.bonds.bonds) {
    EXPECT_LT(b.strainNormal, 0);
    EXPECT_NEAR(b.strainNormal, -push / ((n - 1) * c.length), 2e-3 * push / ((n - 1) * c.length));
  }
  const double endForce = scene.force[n - 1].x();
  EXPECT_GT(endForce, 0);
  EXPECT_NEAR(scene.force[0].x(), -endForce, 2e-3 * endForce);
  double unbalanced = 0;
  for (int i = 1; i < n - 1; ++i) unbalanced = std::max(unbalanced, scene.force[i].norm() / endForce);
  EXPECT_LT(unbalanced, 1e-3);
  std::printf(
      "[ figures  ] chain of %d in compression, push %.4g m: end force %.6g N, worst position error %.2g of "
      "an interface's overlap, largest out-of-balance force on a free body %.2g of it\n",
      n, push, endForce, worst, unbalanced);
}

CcnbdSceneOptions smallDisc(SolutionMethod method, int cells) {
  CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = cells;
  // The tuff calibrated under the paper's law (materials/brisbane-tuff-eq2.material).
  o.specimen.material.normalStiffness = o.specimen.material.tangentialStiffness = 2.831e7;
  o.bondTangentialModulus = 10e9;
  o.strainThreshold = 1.5e-3;
  o.compressionCountsTowardFailure = false;
  o.method = method;
  return o;
}

// Runs until the loader stops (or the solver does); returns the history recorder.
const HistoryRecorder& runToStop(Scene& scene, const CcnbdScene& t, long cap) {
  for (long k = 0; k < cap && !t.loader->finished() && !(t.solver && t.solver->stopped()); ++k) {
    scene.step();
    if (t.solver && t.solver->handoverDue()) {
      handOverToDynamics(scene);
      scene.prepare();
    }
  }
  return *scene.findEngine<HistoryRecorder>();
}

TEST(QuasiStatic, SmallDiscAgreesWithASlowExplicitRun) {
  // The same 150-cell disc to 1.5 kN: static, explicit at half the default
  // strain rate with the static method's force point for level-edge pairs
  // (ContactLaw::segmentMeanForcePoint: the same law), and explicit with the
  // calibrated law, whose end-point choice for nearly parallel edges is the
  // difference (docs/methods.md has the full-size figures).
  double cmod[3][3];
  for (int m = 0; m < 3; ++m) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc(m == 0 ? SolutionMethod::Static : SolutionMethod::Dynamic, 150);
    o.targetLoad = 1500;
    if (m > 0) o.strainRate = 0.5;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.findEngine<ContactLaw>()->segmentMeanForcePoint = m == 1;
    const HistoryRecorder& h = runToStop(scene, t, m == 0 ? 1000 : 5000000);
    ASSERT_TRUE(t.loader->finished()) << (t.solver ? t.solver->stopReason() : "");
    for (int k = 0; k < 3; ++k) cmod[m][k] = h.cmodAtMark(k);
  }
  for (int k = 0; k < 3; ++k) {
    // The first 500 N still carry the explicit run's start-up transient.
    EXPECT_NEAR(cmod[0][k], cmod[1][k], (k == 0 ? 0.03 : 0.01) * std::abs(cmod[1][k]))
        << "at " << HistoryRecorder::markLoads[k] << " N";
    EXPECT_NEAR(cmod[0][k], cmod[2][k], 0.08 * std::abs(cmod[2][k])) << "at " << HistoryRecorder::markLoads[k] << " N";
    std::printf(
        "[ figures  ] 150 cells, CMOD at %g N: static %+.5g um, explicit at 0.5/s with the same force point "
        "%+.5g um (%+.2f %%), with the calibrated law %+.5g um (%+.2f %%)\n",
        HistoryRecorder::markLoads[k], cmod[0][k] * 1e6, cmod[1][k] * 1e6, 100 * (cmod[0][k] / cmod[1][k] - 1),
        cmod[2][k] * 1e6, 100 * (cmod[0][k] / cmod[2][k] - 1));
  }
}

TEST(QuasiStatic, OneLargeIncrementFromRestReachesTheSameStateAsManySmallOnes) {
  // Equilibrium does not depend on the path while nothing slips or breaks, so
  // one increment of 5e-4 D from rest must carry the load that 50 increments
  // of 1e-5 D carry at the same closure. Without the Newton step limit the
  // large increment converged to a state with the disc clear of both platens
  // (0 N): core vertices had passed through the platen faces.
  double load[2], cmod[2];
  for (int m = 0; m < 2; ++m) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
    o.staticIncrementStrain = m == 0 ? 5e-4 : 1e-5;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.prepare();
    const long increments = m == 0 ? 1 : 50;
    for (long k = 0; k < increments; ++k) scene.step();
    ASSERT_FALSE(t.solver->stopped()) << t.solver->stopReason();
    ASSERT_TRUE(scene.bonds.breaks.empty());
    // The recorders ran before this step's solve: measure the state it left.
    ASSERT_EQ(scene.engines[3]->name(), "BondStrainUpdater");
    evaluateForces(scene);
    load[m] = std::abs(scene.force[t.topPlaten].y());
    t.cmod->run(scene);
    cmod[m] = t.cmod->cmod();
  }
  EXPECT_GT(load[1], 1000.0);
  EXPECT_NEAR(load[0], load[1], 0.01 * load[1]);
  EXPECT_NEAR(cmod[0], cmod[1], 0.01 * std::abs(cmod[1]));
}

TEST(QuasiStatic, BondsBreakOneEventAtATimeAtTheirCriterion) {
  // A disc taken to failure statically: every break is recorded at a state
  // the solver has balanced, within the event window of its criterion, and
  // after each the disc re-equilibrates before the next is judged.
  Scene scene;
  CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
  const CcnbdScene t = buildCcnbdScene(scene, o);
  runToStop(scene, t, 2000);
  ASSERT_FALSE(scene.bonds.breaks.empty());
  const FailureChecker& f = *scene.findEngine<FailureChecker>();
  const double window = t.solver->eventTolerance;
  long inWindow = 0;
  for (const BondBreak& b : scene.bonds.breaks) {
    const double r = f.ratio(b.strainNormal, b.strainTangential);
    EXPECT_GT(r, 1.0);
    inWindow += r <= 1.0 + window ? 1 : 0;
  }
  // The first break of an increment is located; breaks of a burst that
  // follow at the same platen position may be further past.
  EXPECT_LE(f.ratio(scene.bonds.breaks.front().strainNormal, scene.bonds.breaks.front().strainTangential),
            1.0 + window);
  EXPECT_EQ(t.solver->events(), static_cast<long>(scene.bonds.breaks.size()));
  EXPECT_TRUE(t.loader->finished() || t.solver->stopped());
  std::printf(
      "[ figures  ] 150 cells to failure statically: %zu breaks (%ld within %.0e of the criterion), peak %.1f "
      "N, stop: %s\n",
      scene.bonds.breaks.size(), inWindow, window, t.loader->peakLoad(),
      t.loader->finished() ? t.loader->stopReason().c_str() : t.solver->stopReason().c_str());
}

TEST(QuasiStatic, HybridHandsOverJustBeforeTheFirstBreakWithTheQuasiStaticVelocities) {
  Scene scene;
  CcnbdSceneOptions o = smallDisc(SolutionMethod::Hybrid, 150);
  o.handoverRatio = 1;
  const CcnbdScene t = buildCcnbdScene(scene, o);
  long handover = -1;
  double kinetic = 0;
  for (long k = 0; k < 1000 && handover < 0; ++k) {
    scene.step();
    if (t.solver->handoverDue()) {
      EXPECT_TRUE(scene.bonds.breaks.empty());
      const double worst = scene.findEngine<FailureChecker>()->worstRatio(scene);
      EXPECT_LT(worst, 1.0);
      EXPECT_GE(worst, 1.0 - t.solver->eventTolerance - 1e-12);
      handover = scene.clock.step;
      handOverToDynamics(scene);
      kinetic = scene.kineticEnergyOfFreeBodies();
    }
  }
  ASSERT_GE(handover, 0);
  EXPECT_EQ(scene.findEngine<QuasiStaticSolver>(), nullptr);
  ASSERT_NE(scene.findEngine<NewtonIntegrator>(), nullptr);
  EXPECT_GT(kinetic, 0);  // the quasi-static velocity field
  scene.prepare();
  const double load0 = [&] {
    scene.step();
    return t.loader->load();
  }();
  for (int k = 0; k < 200; ++k) scene.step();
  EXPECT_GT(t.loader->load(), 0.5 * load0);
  EXPECT_TRUE(std::isfinite(scene.kineticEnergy()));
  std::printf("[ figures  ] hybrid handover after step %ld at %.1f N, kinetic energy %.3g J\n", handover, load0,
              kinetic);
}

// The contact law walks only the pairs that could have touched since the list
// was built (ContactLaw.hpp); the quasi-static solver writes the springs of
// every pair it commits, pairs just apart included, and the law then walks
// them all again. Exact: a hybrid run with the Collider's skipping of distant
// pairs on (the walk bounded) and off (every pair walked), through the handover
// and 300 dynamic steps, ends with the same bits.
TEST(QuasiStatic, SkippingDistantPairsIsBitIdenticalThroughTheHandover) {
  std::vector<double> state[2];
  long handover[2] = {-1, -1};
  for (int skip : {1, 0}) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Hybrid, 150);
    o.handoverRatio = 1;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.findEngine<Collider>()->skipDistantPairs = skip == 1;
    scene.prepare();
    for (long k = 0; k < 1000 && handover[skip] < 0; ++k) {
      scene.step();
      if (t.solver->handoverDue()) {
        handover[skip] = scene.clock.step;
        handOverToDynamics(scene);
      }
    }
    ASSERT_GE(handover[skip], 0);
    scene.prepare();
    for (int k = 0; k < 300; ++k) scene.step();
    for (const Body& b : scene.bodies)
      for (int k = 0; k < 3; ++k) state[skip].push_back(b.position[k]), state[skip].push_back(b.velocity[k]);
    scene.contacts.syncSprings();  // the springs the contact law holds, into the listed pairs
    for (const FeaturePair& fp : scene.contacts.pairs)
      for (int k = 0; k < 3; ++k) state[skip].push_back(fp.shear[k]);
  }
  EXPECT_EQ(handover[0], handover[1]);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
  std::printf("[ figures  ] hybrid, skipping on and off: handover after step %ld, %zu numbers compared\n", handover[1],
              state[1].size());
}

TEST(QuasiStatic, ASavedStaticRunResumesExactly) {
  Scene a;
  CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
  o.targetLoad = 800;
  buildCcnbdScene(a, o);
  a.run(6);
  const std::string bytes = sceneToBytes(a, SceneFormat::Binary);
  a.run(6);
  std::unique_ptr<Scene> b = sceneFromBytes(bytes, SceneFormat::Binary, "saved");
  b->run(6);
  ASSERT_EQ(a.bodies.size(), b->bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].position, b->bodies[i].position) << "body " << i;
    EXPECT_EQ(a.bodies[i].orientation.coeffs(), b->bodies[i].orientation.coeffs()) << "body " << i;
  }
  EXPECT_EQ(a.clock.time, b->clock.time);
}

TEST(QuasiStatic, OneAndTwoThreadsGiveTheSameBits) {
  // The forces and tangents are computed per interaction in parallel and summed
  // in a fixed order; the factorization is serial.
  std::vector<double> state[2];
  for (int threads = 1; threads <= 2; ++threads) {
    dsem::testing::ScopedThreads scoped(threads);
    dsem::testing::ScopedForceParallel forced;
    Scene scene;
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
    buildCcnbdScene(scene, o);
    scene.run(8);
    for (const Body& b : scene.bodies)
      for (int k = 0; k < 3; ++k) state[threads - 1].push_back(b.position[k]);
    scene.contacts.syncSprings();
    for (const auto& p : scene.contacts.pairs)
      for (int k = 0; k < 3; ++k) state[threads - 1].push_back(p.shear[k]);
  }
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(0, std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)));
}

// The chain of buildChain under the rock law: bonds carry compression, the
// Collider skips bonded pairs, and the solver hands over before any softening.
Chain buildRockChain(Scene& scene, int n, double speed, double increment, RockBondLaw*& law) {
  Chain c = buildChain(scene, n, speed, increment);
  scene.engines.clear();
  scene.addEngine<ForceResetter>();
  auto& collider = scene.addEngine<Collider>();
  collider.planarMirror = true;
  collider.skipBondedPairs = true;
  scene.addEngine<ContactLaw>().planar = true;
  law = &scene.addEngine<RockBondLaw>();
  law->tensileStrength = 50e6;  // far above what the test reaches
  law->cohesion = 100e6;
  law->fractureEnergyOpening = law->fractureEnergySliding = 1e4;  // crack-band limits above the pitch
  auto& solver = scene.addEngine<QuasiStaticSolver>();
  solver.incrementTime = increment;
  solver.handoverRatio = 1;
  c.solver = &solver;
  return c;
}

TEST(QuasiStatic, RockLawChainCarriesCompressionAcrossItsBondsAsSpringsInSeries) {
  // Pushed by D at one end: the rock law's bonds carry the compression (no
  // contact touches across a bonded face), each with Bn A / h (h the band,
  // the pitch of the chain), so body i has moved i D / (n - 1) and every bond
  // carries Bn A D / ((n - 1) h). The explicit law, at the static solution,
  // leaves every free body in balance.
  for (double speed : {-0.01, 0.01}) {
    Scene scene;
    const int n = 5;
    RockBondLaw* law = nullptr;
    const Chain c = buildRockChain(scene, n, speed, 1e-6, law);
    scene.run(10);
    ASSERT_FALSE(c.solver->stopped()) << c.solver->stopReason();
    ASSERT_FALSE(c.solver->handoverDue());
    const double pull = scene.bodies[n - 1].position.x() - (n - 1) * c.pitch;
    EXPECT_NEAR(pull, speed * 1e-6 * 10, 1e-15);
    const double h = scene.bonds.rock[0].band;
    EXPECT_NEAR(h, c.pitch, 1e-12 * c.pitch);
    const double expected = law->normalModulus * c.area * pull / ((n - 1) * h);
    double worst = 0;
    for (int i = 1; i < n - 1; ++i) {
      const double moved = scene.bodies[i].position.x() - i * c.pitch;
      worst = std::max(worst, std::abs(moved - i * pull / (n - 1)) / std::abs(pull / (n - 1)));
    }
    EXPECT_LT(worst, 1e-5);
    for (int k = 0; k < 3; ++k) scene.engines[k]->run(scene);
    law->run(scene);
    EXPECT_EQ(scene.findEngine<ContactLaw>()->activePairs(), 0);
    EXPECT_NEAR(-scene.force[n - 1].x(), expected, 1e-5 * std::abs(expected));
    double unbalanced = 0;
    for (int i = 1; i < n - 1; ++i) unbalanced = std::max(unbalanced, scene.force[i].norm() / std::abs(expected));
    EXPECT_LT(unbalanced, 1e-5);
    for (const RockBondState& st : scene.bonds.rock) EXPECT_EQ(st.meanDamage(), 0.0);
    std::printf("[ figures  ] rock-law chain of %d, end moved %.3g m: end force %.8g N (closed form %.8g), "
                "largest out-of-balance force on a free body %.2g of it\n",
                n, pull, -scene.force[n - 1].x(), expected, unbalanced);
  }
}

// A small disc under the rock law at the hand-set Brisbane tuff values
// (docs/data/brisbane-tuff-start.material), with stiffer contacts.
CcnbdSceneOptions smallRockDisc(SolutionMethod method, int cells) {
  CcnbdSceneOptions o = smallDisc(method, cells);
  o.bondLaw = BondLaw::Rock;
  o.specimen.material.normalStiffness = o.specimen.material.tangentialStiffness = 2e8;
  o.specimen.material.friction = 0.6;
  o.bondNormalModulus = 35e9;
  o.bondTangentialModulus = 15.5e9;
  o.rock.tensileStrength = 9e6;
  o.rock.cohesion = 60e6;
  o.rock.frictionAngleDeg = 35;
  o.rock.fractureEnergyOpening = 12;
  o.rock.fractureEnergySliding = 1000;
  return o;
}

TEST(QuasiStatic, RockLawHybridHandsOverBeforeTheFirstPointSoftensFromABalancedDisc) {
  Scene scene;
  const CcnbdScene t = buildCcnbdScene(scene, smallRockDisc(SolutionMethod::Hybrid, 150));
  const RockBondLaw& law = *scene.findEngine<RockBondLaw>();
  long handover = -1;
  for (long k = 0; k < 1000 && handover < 0; ++k) {
    scene.step();
    if (t.solver->handoverDue()) handover = scene.clock.step;
  }
  ASSERT_GE(handover, 0) << t.solver->stopReason();
  const double worst = law.worstRatio(scene);
  EXPECT_LT(worst, 1.0);
  EXPECT_GE(worst, 1.0 - t.solver->eventTolerance - 1e-12);
  for (const RockBondState& st : scene.bonds.rock) EXPECT_EQ(st.meanDamage(), 0.0);
  // The explicit engines' forces at the handover state: every free body in
  // balance to the solver's tolerance, measured against the platen load.
  for (const auto& e : scene.engines)
    if (e->name() == "ForceResetter" || e->name() == "Collider" || e->name() == "ContactLaw" ||
        e->name() == "RockBondLaw")
      e->run(scene);
  const double load = std::abs(scene.force[t.topPlaten].y());
  ASSERT_GT(load, 100);
  double unbalanced = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (!scene.bodies[i].isFixed(kDofAll)) unbalanced = std::max(unbalanced, scene.force[i].head<2>().norm());
  EXPECT_LT(unbalanced, 2e-3 * load);
  handOverToDynamics(scene);
  scene.prepare();
  for (int k = 0; k < 200; ++k) scene.step();
  EXPECT_TRUE(std::isfinite(scene.kineticEnergy()));
  EXPECT_GT(t.loader->load(), 0.5 * load);
  std::printf("[ figures  ] rock-law hybrid, 150 cells: handover after step %ld at %.1f N, worst point at %.4f of "
              "its envelope, largest out-of-balance force on a free body %.3g N\n",
              handover, load, worst, unbalanced);
}

// The least-squares slope d CMOD / d load (m/N) of a history's rows with the
// load between `from` and `to`.
double cmodPerLoad(const std::vector<HistoryRow>& rows, double from, double to) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const HistoryRow& r : rows) {
    if (r.load_N < from || r.load_N > to) continue;
    n += 1, sx += r.load_N, sy += r.cmod_m, sxx += r.load_N * r.load_N, sxy += r.load_N * r.cmod_m;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(QuasiStatic, RockLawHybridAgreesWithASlowExplicitRunBeforeTheFirstSoftening) {
  // The same 150-cell disc to 1.5 kN, the hybrid still static there, against
  // explicit runs at strain rates 0.25 and 0.125 1/s. An explicit run's CMOD
  // rings about the static curve with its start-up transient, so the curves
  // are compared by their slopes over 300-1,500 N, and the slower run, which
  // rings less, must be the nearer.
  double slope[3];
  const double rates[3] = {1, 0.25, 0.125};
  for (int m = 0; m < 3; ++m) {
    Scene scene;
    CcnbdSceneOptions o = smallRockDisc(m == 0 ? SolutionMethod::Hybrid : SolutionMethod::Dynamic, 150);
    o.targetLoad = 1500;
    o.strainRate = rates[m];
    const CcnbdScene t = buildCcnbdScene(scene, o);
    if (m == 0) {
      t.solver->incrementTime *= 0.25;  // rows enough to fit
      scene.findEngine<HistoryRecorder>()->rowEvery = 1;
    }
    const HistoryRecorder& h = runToStop(scene, t, m == 0 ? 1000 : 5000000);
    ASSERT_TRUE(t.loader->finished()) << (t.solver ? t.solver->stopReason() : "");
    if (m == 0) {
      ASSERT_NE(scene.findEngine<QuasiStaticSolver>(), nullptr);  // still static at 1.5 kN
    }
    slope[m] = cmodPerLoad(h.rows(), 300, 1500);
  }
  EXPECT_NEAR(slope[2], slope[0], 0.02 * std::abs(slope[0]));
  EXPECT_LT(std::abs(slope[2] - slope[0]), std::abs(slope[1] - slope[0]) + 2e-3 * std::abs(slope[0]));
  std::printf("[ figures  ] rock law, 150 cells, CMOD per load over 300-1,500 N: hybrid (static) %.5g um/kN, "
              "explicit at 0.25/s %.5g um/kN (%+.2f %%), at 0.125/s %.5g um/kN (%+.2f %%)\n",
              slope[0] * 1e9, slope[1] * 1e9, 100 * (slope[1] / slope[0] - 1), slope[2] * 1e9,
              100 * (slope[2] / slope[0] - 1));
}

TEST(QuasiStatic, RefusesWhatItCannotSolve) {
  {
    Scene scene;
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
    buildCcnbdScene(scene, o);
    scene.findEngine<QuasiStaticSolver>()->incrementTime = -1;
    EXPECT_THROW_MESSAGE(scene.prepare(), std::invalid_argument, "incrementTime");
  }
  {
    Scene scene;
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
    buildCcnbdScene(scene, o);
    scene.addEngine<NewtonIntegrator>().planar = true;
    EXPECT_THROW_MESSAGE(scene.prepare(), std::invalid_argument, "NewtonIntegrator's place");
  }
  {
    CcnbdSceneOptions o = smallDisc(SolutionMethod::Static, 150);
    o.planar = false;
    Scene scene;
    EXPECT_THROW_MESSAGE(buildCcnbdScene(scene, o), std::invalid_argument, "planar");
  }
  {
    Scene scene;
    EXPECT_THROW_MESSAGE(buildCcnbdScene(scene, smallRockDisc(SolutionMethod::Static, 150)), std::invalid_argument,
                         "elastic branch only");
  }
  {
    // A scene file can name any handover ratio: the solver itself refuses
    // the static method under the rock law.
    Scene scene;
    const CcnbdScene t = buildCcnbdScene(scene, smallRockDisc(SolutionMethod::Hybrid, 150));
    t.solver->handoverRatio = 0;
    EXPECT_THROW_MESSAGE(scene.prepare(), std::invalid_argument, "--method static is not available");
  }
}

}  // namespace
