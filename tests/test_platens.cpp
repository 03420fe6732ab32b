// Platen loading and the CMOD gauge (docs/design.md section 6) against hand figures:
//  - a free sphero-cube squeezed between two fixed platens: the platens close at
//    exactly strainRate * H * t; top and bottom loads agree; the load follows the
//    two contact faces in series, load = (N Kn / 2) (closing - 2 gap) with N the
//    touching feature pairs per face (4: the cube face's vertices on the platen);
//  - targetLoad stops at the first step the load reaches it and halts the platens;
//  - on a synthetic load history, failure is flagged at exactly the first step the
//    load is below 50 % of a peak above minimumPeak, never for a small peak;
//  - parameters, bodies and engine order are validated with named messages;
//  - CMOD: opening, closing, sliding and rigid rotation of a gauge pair by hand;
//  - the bearing strip: a disc's rim face pressed flat on a platen by delta
//    carries k_s (face area) delta, in the planar and the 3D kernels.
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

namespace dsem {
namespace {

// Cube: core half extent 1 mm, r = 0.1 mm, centred at the origin, outer faces at
// +-1.1 mm. Platens: core 10 x 1 x 10 mm half extents, r = 0.1 mm, their inner
// faces kGapTop above and kGapBottom below the cube.
// Gaps above and below differ, so the cube is struck from the top first and must
// settle (Cundall damping) before the two reactions balance.
constexpr double kH = 1e-3, kR = 1e-4, kGapTop = 0.3e-6, kGapBottom = 0.7e-6, kGap = (kGapTop + kGapBottom) / 2;
constexpr double kKn = 1e7;
constexpr double kHeight = 2 * (kH + kR);  // specimen height H, 2.2 mm
constexpr int kBlock = 0, kTop = 1, kBottom = 2;

struct Press {
  Scene scene;
  PlatenLoader* loader = nullptr;
  ContactLaw* law = nullptr;
};

void buildPress(Press& p, double strainRate, double targetLoad = 0) {
  Scene& s = p.scene;
  const int cube = s.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int plate = s.addShape(boxShape(Vec3(10 * kH, kH, 10 * kH), kR));
  Material m;
  m.normalStiffness = m.tangentialStiffness = kKn;
  const int mat = s.addMaterial(m);
  s.addBody(cube, mat, Vec3::Zero());
  const double yPlaten = kH + kR + kR + kH;  // cube face + platen r + core half height
  s.addBody(plate, mat, Vec3(0, yPlaten + kGapTop, 0));
  s.addBody(plate, mat, Vec3(0, -yPlaten - kGapBottom, 0));
  s.bodies[kTop].fixedDofs = s.bodies[kBottom].fixedDofs = kDofAll;
  s.addEngine<ForceResetter>();
  s.addEngine<Collider>();
  p.law = &s.addEngine<ContactLaw>();
  p.loader = &s.addEngine<PlatenLoader>();
  p.loader->topPlaten = kTop;
  p.loader->bottomPlaten = kBottom;
  p.loader->strainRate = strainRate;
  p.loader->specimenHeight = kHeight;
  p.loader->targetLoad = targetLoad;
  auto& ni = s.addEngine<NewtonIntegrator>();
  ni.damping = 0.3;  // Cundall, for a quasi-static response
  // The contact law bounds the step for a 56-pair face-to-face landing; the cube
  // carries 8 pairs here, so the step may go close to that limit.
  ni.safetyFactor = 0.9;
  s.prepare();
}

TEST(PlatenLoader, ABearingStripCarriesItsStiffnessPerUnitAreaOfAFlatRimFace) {
  // A disc cell: a triangular prism eroded by r, its face y = 0 (edge L,
  // thickness B) flat under the platen of the disc tests (sweep radius 5 r),
  // pressed by delta. The pair stiffness from bearingStripPairStiffness with
  // the platens' bearingStripMaterial must give k_s L B delta.
  const double r = 5e-5, B = 0.03, L = 1.8e-3, ks = 5e12, delta = 1e-7;
  for (bool planar : {false, true}) {
    Scene scene;
    Material disc;
    disc.normalStiffness = 2e8;
    disc.tangentialStiffness = 1e8;
    const int mat = scene.addMaterial(disc);
    const double pair = bearingStripPairStiffness(ks, L, B);
    const Material strip = bearingStripMaterial(disc, pair);
    EXPECT_NEAR(ContactLaw::combine(disc, strip).kn, pair, 1e-9 * pair);
    EXPECT_NEAR(ContactLaw::combine(disc, strip).kt, 0.5 * pair, 1e-9 * pair);
    const int platenMat = scene.addMaterial(strip);
    std::vector<Vec3> v;
    for (double z : {-B / 2, B / 2})
      for (const Vec3& p : {Vec3(-L / 2, 0, z), Vec3(L / 2, 0, z), Vec3(0.2e-3, -1.5e-3, z)}) v.push_back(p);
    PrincipalFrame f;
    const int cell = scene.addShape(erodedCellShape(v, r, &f));
    const int body = scene.addBody(cell, mat, f.centroid);
    scene.bodies[body].orientation = f.rotation;
    const double rp = 5 * r, halfHeight = 3e-3;
    const int plate = scene.addShape(boxShape(Vec3(0.02, halfHeight, B / 2 - r), rp));
    const int top = scene.addBody(plate, platenMat, Vec3(0, rp + halfHeight - delta, 0));
    scene.bodies[top].fixedDofs = kDofAll;
    scene.addEngine<ForceResetter>();
    scene.addEngine<Collider>().planarMirror = planar;
    scene.addEngine<ContactLaw>().planar = planar;
    scene.addEngine<NewtonIntegrator>().planar = planar;
    scene.clock.dt = 1e-12;
    scene.prepare();
    scene.step();
    const double expected = ks * L * B * delta;
    EXPECT_EQ(scene.findEngine<ContactLaw>()->activePairs(), kFlatFacePlatenPairs);
    EXPECT_NEAR(-scene.force[body].y(), expected, 1e-6 * expected);
    std::printf("[ figures  ] bearing strip %g Pa/m (%s kernels): a flat rim face %g m x %g m pressed by %g m "
                "carries %.8g N (k_s A delta = %.8g N) over %ld feature pairs of %.4g N/m\n",
                ks, planar ? "planar" : "3D", L, B, delta, -scene.force[body].y(), expected,
                static_cast<long>(scene.findEngine<ContactLaw>()->activePairs()), pair);
  }
  Material disc;
  disc.normalStiffness = disc.tangentialStiffness = 1e6;
  EXPECT_THROW(bearingStripMaterial(disc, 2e6), std::invalid_argument);  // no partner stiffness gives it
}

TEST(PlatenLoader, BoxShapeKeepsItsAxes) {
  // The expectations below place the platens by their y half extent: check that
  // the principal frame of a box is its own (no axis permutation).
  const Shape s = boxShape(Vec3(10 * kH, kH, 10 * kH), kR);
  double ymax = 0;
  for (const Vec3& v : s.vertices) ymax = std::max(ymax, v.y());
  EXPECT_NEAR(ymax, kH, 1e-15);
}

// Closing speed 2/s x 2.2 mm = 4.4 mm/s; run to 4 um of closing (about 14,000 steps).
TEST(PlatenLoader, SqueezedBlockFollowsClosedFormDisplacementAndSeriesStiffness) {
  Press p;
  const double rate = 2.0;
  buildPress(p, rate);
  Scene& s = p.scene;
  const double v = rate * kHeight;
  EXPECT_DOUBLE_EQ(s.bodies[kTop].prescribedVelocity.y(), -v / 2);
  EXPECT_DOUBLE_EQ(s.bodies[kBottom].prescribedVelocity.y(), v / 2);
  const long steps = static_cast<long>(4e-6 / (v * s.clock.dt));
  long checked = 0;
  double worstBalance = 0, worstStiffness = 0;
  for (long k = 0; k < steps; ++k) {
    const double t = s.clock.time;  // the loader measures the state at this time
    s.step();
    const PlatenLoader& L = *p.loader;
    // Exact but for the rounding of the positions' running sums (~k ulp(y0)).
    ASSERT_NEAR(L.platenDisplacement(), v * t, 1e-6 * v * t + 1e-18) << "step " << k;
    const double closing = L.platenDisplacement() - 2 * kGap;  // squeeze of the cube
    if (L.platenDisplacement() < 2 * std::min(kGapTop, kGapBottom)) {
      ASSERT_EQ(L.load(), 0) << "step " << k << ": no contact before the first gap closes";
      continue;
    }
    // Settled: beyond 1 um of squeeze (tens of oscillation periods of the cube).
    if (closing < 1e-6) continue;
    const long n = p.law->activePairs();
    ASSERT_EQ(n % 2, 0);
    ASSERT_EQ(n / 2, 4) << "feature pairs per face, step " << k;
    const double kFace = (n / 2) * kKn;
    const double expected = kFace / 2 * closing;
    worstBalance = std::max(worstBalance, std::abs(L.loadTop() - L.loadBottom()) / L.load());
    worstStiffness = std::max(worstStiffness, std::abs(L.load() - expected) / expected);
    ++checked;
  }
  ASSERT_GT(checked, 1000);
  EXPECT_LT(worstBalance, 0.02);
  EXPECT_LT(worstStiffness, 0.03);
  // Final figures, for the record: 4 Kn / 2 x (4 um - 1 um) = 60 N.
  const double closing = p.loader->platenDisplacement() - 2 * kGap;
  RecordProperty("final_load_N", std::to_string(p.loader->load()));
  RecordProperty("expected_load_N", std::to_string(2 * kKn * closing));
  RecordProperty("worst_balance", std::to_string(worstBalance));
  RecordProperty("worst_stiffness_error", std::to_string(worstStiffness));
  std::printf(
      "[ figures  ] dt %.3g s, %ld steps, load %.4f N (series stiffness %.4f N), worst |top-bottom|/load %.2e, "
      "worst stiffness error %.2e\n",
      s.clock.dt, steps, p.loader->load(), 2 * kKn * closing, worstBalance, worstStiffness);
  // Settled midway between the platens, which started 0.3 and 0.7 um away: at
  // (0.3 - 0.7) / 2 = -0.2 um.
  EXPECT_NEAR(s.bodies[kBlock].position.y(), (kGapTop - kGapBottom) / 2, 1e-9);
  EXPECT_NEAR(p.loader->peakLoad(), p.loader->load(), 1e-9 * p.loader->load()) << "monotonic loading";
  EXPECT_FALSE(p.loader->finished()) << p.loader->stopReason();
}

TEST(PlatenLoader, TargetLoadStopsAtTheFirstStepThatReachesItAndHaltsThePlatens) {
  Press p;
  const double target = 50;  // N: at 1 um + 50 / (2 Kn) = 3.5 um of closing
  buildPress(p, 2.0, target);
  Scene& s = p.scene;
  double previous = 0;
  long guard = 0;
  while (!p.loader->finished() && guard++ < 100000) {
    previous = p.loader->load();
    s.step();
  }
  ASSERT_TRUE(p.loader->finished());
  EXPECT_EQ(p.loader->stopReason(), "target load reached");
  EXPECT_EQ(p.loader->finishStep(), s.clock.step - 1);
  EXPECT_GE(p.loader->load(), target);
  EXPECT_LT(previous, target);
  std::printf("[ figures  ] stop at step %ld: load %.4f N (previous %.4f N), closing %.5g m\n", p.loader->finishStep(),
              p.loader->load(), previous, p.loader->platenDisplacement());
  EXPECT_NEAR(p.loader->platenDisplacement(), 2 * kGap + target / (2 * kKn), 0.03 * target / (2 * kKn));
  // Halted: the platens stay where they were at the stop.
  const double atStop = p.loader->platenDisplacement();
  s.run(200);
  EXPECT_NEAR(p.loader->platenDisplacement(), atStop + 0.0, 1e-15);
  EXPECT_EQ(s.bodies[kTop].prescribedVelocity.norm(), 0);
  EXPECT_EQ(p.loader->stopReason(), "target load reached");
}

// Writes a prescribed load history onto the platens, as the contact law would:
// top platen pushed up by L + 2 N, bottom platen pushed down by L - 2 N.
class SyntheticLoad : public Engine {
 public:
  explicit SyntheticLoad(std::function<double(long)> f) : f_(std::move(f)) {}
  std::string name() const override { return "SyntheticLoad"; }
  void run(Scene& s) override {
    const double L = f_(s.clock.step);
    s.force[kTop] = Vec3(0, L + 2, 0);
    s.force[kBottom] = Vec3(0, -(L - 2), 0);
  }

 private:
  std::function<double(long)> f_;
};

void syntheticScene(Scene& s, std::function<double(long)> history, PlatenLoader*& loader) {
  const int cube = s.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = s.addMaterial(Material{});
  s.addBody(cube, mat, Vec3::Zero());
  s.addBody(cube, mat, Vec3(0, 1, 0));
  s.addBody(cube, mat, Vec3(0, -1, 0));
  s.bodies[kTop].fixedDofs = s.bodies[kBottom].fixedDofs = kDofAll;
  s.addEngine<SyntheticLoad>(std::move(history));
  loader = &s.addEngine<PlatenLoader>();
  loader->topPlaten = kTop;
  loader->bottomPlaten = kBottom;
  loader->strainRate = 1;
  loader->specimenHeight = kHeight;
  s.clock.dt = 1e-6;  // no integrator: the platens stay put, only the loads matter
}

TEST(PlatenLoader, FailureIsFlaggedAtTheFirstStepBelowHalfThePeak) {
  // Rises 10 N per step to 1000 N at step 100, then falls 10 N per step: 500 N
  // (exactly half, not below) at step 150, 490 N at step 151.
  Scene s;
  PlatenLoader* L = nullptr;
  syntheticScene(
      s, [](long k) { return k <= 100 ? 10.0 * k : 1000.0 - 10.0 * (k - 100); }, L);
  for (long k = 0; k <= 150; ++k) {
    s.step();
    ASSERT_FALSE(L->finished()) << "step " << k << ": " << L->stopReason();
  }
  EXPECT_DOUBLE_EQ(L->load(), 500);
  EXPECT_DOUBLE_EQ(L->loadTop(), 502);
  EXPECT_DOUBLE_EQ(L->loadBottom(), 498);
  EXPECT_DOUBLE_EQ(L->peakLoad(), 1000);
  s.step();  // step 151
  EXPECT_TRUE(L->finished());
  EXPECT_EQ(L->finishStep(), 151);
  EXPECT_DOUBLE_EQ(L->load(), 490);
  EXPECT_EQ(L->stopReason(), "failure: load fell below 50% of peak 1000 N");
  s.run(10);
  EXPECT_EQ(L->finishStep(), 151);
  EXPECT_DOUBLE_EQ(L->peakLoad(), 1000);
}

TEST(PlatenLoader, SmallPeakIsNotAFailure) {
  // Contact chatter: up to 8 N and back to zero, under minimumPeak = 10 N.
  Scene s;
  PlatenLoader* L = nullptr;
  syntheticScene(
      s, [](long k) { return k <= 8 ? double(k) : std::max(0.0, 16.0 - k); }, L);
  s.run(40);
  EXPECT_FALSE(L->finished()) << L->stopReason();
  EXPECT_DOUBLE_EQ(L->peakLoad(), 8);
}

std::string prepareError(const std::function<void(Scene&, PlatenLoader&)>& spoil) {
  Scene s;
  PlatenLoader* L = nullptr;
  syntheticScene(
      s, [](long) { return 0.0; }, L);
  spoil(s, *L);
  try {
    s.prepare();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(PlatenLoader, RejectsBadParametersBodiesAndOrder) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos
               ? ::testing::AssertionSuccess()
               : ::testing::AssertionFailure() << "\"" << msg << "\" lacks \"" << part << "\"";
  };
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.strainRate = 0; }), "strainRate = 0"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.strainRate = NAN; }), "strainRate = nan"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.specimenHeight = -0.075; }), "specimenHeight = -0.075"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.failureDropFraction = 1; }), "failureDropFraction = 1"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.targetLoad = -5; }), "targetLoad = -5"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.topPlaten = 7; }), "topPlaten = 7"));
  EXPECT_TRUE(has(prepareError([](Scene&, PlatenLoader& L) { L.bottomPlaten = -1; }), "bottomPlaten = -1"));
  EXPECT_TRUE(has(prepareError([](Scene& s, PlatenLoader&) { s.bodies[kTop].fixedDofs = kDofTranslation; }),
                  "topPlaten = 1 must have all its degrees of freedom fixed"));
  EXPECT_TRUE(
      has(prepareError([](Scene&, PlatenLoader& L) { std::swap(L.topPlaten, L.bottomPlaten); }), "must lie above"));
  EXPECT_TRUE(
      has(prepareError([](Scene& s, PlatenLoader&) { s.addEngine<ContactLaw>(); }), "put ContactLaw before it"));
  EXPECT_TRUE(has(prepareError([](Scene& s, PlatenLoader&) {
                    s.engines.insert(s.engines.begin(), std::make_unique<NewtonIntegrator>());
                  }),
                  "before the NewtonIntegrator"));
  EXPECT_EQ(prepareError([](Scene&, PlatenLoader&) {}), "no exception");
}

// ---------------------------------------------------------------- CmodRecorder

// Two free cubes either side of a notch centred at c with normal n in the xy
// plane (not along an axis), each turned so that body frame != world frame.
// Gauge points 0.75 mm either side of c: s0 = 1.5 mm.
struct Gauge {
  Scene scene;
  CmodRecorder* cmod = nullptr;
  Vec3 c = Vec3(0.3e-3, -0.2e-3, 0.1e-3);
  Vec3 n = Vec3(3, 4, 0).normalized();
  Vec3 t = Vec3(-4, 3, 0).normalized();  // tangential, in the notch plane
};

void buildGauge(Gauge& g) {
  Scene& s = g.scene;
  const int cube = s.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = s.addMaterial(Material{});
  s.addBody(cube, mat, g.c - 1e-3 * g.n, Quat(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())));
  s.addBody(cube, mat, g.c + 1e-3 * g.n, Quat(Eigen::AngleAxisd(-1.1, Vec3(0, 1, 1).normalized())));
  g.cmod = &s.addEngine<CmodRecorder>();
  g.cmod->setPoints(s, 0, g.c - 0.75e-3 * g.n, 1, g.c + 0.75e-3 * g.n, 7.0 * g.n);  // n need not be unit
  s.clock.dt = 1e-6;  // no integrator: the bodies move only by hand
}

double measureAfter(Gauge& g, const std::function<void(Scene&)>& move) {
  move(g.scene);
  g.scene.step();
  return g.cmod->cmod();
}

TEST(CmodRecorder, ZeroAtSetUp) {
  Gauge g;
  buildGauge(g);
  EXPECT_NEAR(g.cmod->initialSeparation(), 1.5e-3, 1e-18);
  EXPECT_NEAR(measureAfter(g, [](Scene&) {}), 0, 1e-18);
}

TEST(CmodRecorder, OpeningAndClosingAlongTheNormal) {
  const double d = 3e-6;
  {
    Gauge g;
    buildGauge(g);
    EXPECT_NEAR(measureAfter(g, [&](Scene& s) { s.bodies[1].position += d * g.n; }), d, 1e-18);
    // Moving A away to -n opens as well: the two add.
    EXPECT_NEAR(measureAfter(g, [&](Scene& s) { s.bodies[0].position -= d * g.n; }), 2 * d, 1e-18);
  }
  {
    Gauge g;
    buildGauge(g);
    EXPECT_NEAR(measureAfter(g, [&](Scene& s) { s.bodies[1].position -= d * g.n; }), -d, 1e-18);
  }
}

TEST(CmodRecorder, TangentialSlideReadsZero) {
  Gauge g;
  buildGauge(g);
  EXPECT_NEAR(measureAfter(g,
                           [&](Scene& s) {
                             s.bodies[1].position += 5e-6 * g.t + 2e-6 * Vec3::UnitZ();
                             s.bodies[0].position -= 3e-6 * g.t;
                           }),
              0, 1e-18);
}

TEST(CmodRecorder, RigidRotationOfThePairIsSecondOrder) {
  // Rotate both bodies (positions and orientations) by theta about z through a
  // pivot 10 mm away: the gauge reads s0 (cos theta - 1) = -s0 theta^2 / 2.
  const double theta = 1e-3;
  Gauge g;
  buildGauge(g);
  const Vec3 pivot(10e-3, 4e-3, 0);
  const Quat q(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  const double got = measureAfter(g, [&](Scene& s) {
    for (Body& b : s.bodies) {
      b.position = pivot + q * (b.position - pivot);
      b.orientation = q * b.orientation;
    }
  });
  const double s0 = 1.5e-3;
  EXPECT_NEAR(got, s0 * (std::cos(theta) - 1), 1e-17);  // -7.5e-10 m
  EXPECT_LT(std::abs(got), s0 * theta * theta);         // far below the first-order s0 theta = 1.5e-6 m
}

TEST(CmodRecorder, RejectsPointsOnTheWrongSidesAndBadInput) {
  Gauge g;
  buildGauge(g);
  Scene& s = g.scene;
  const Vec3 a = g.c - 0.75e-3 * g.n, b = g.c + 0.75e-3 * g.n;
  CmodRecorder r;
  EXPECT_THROW(r.setPoints(s, 0, b, 1, a, g.n), std::invalid_argument);               // swapped sides
  EXPECT_THROW(r.setPoints(s, 0, a, 1, b, -g.n), std::invalid_argument);              // normal reversed
  EXPECT_THROW(r.setPoints(s, 0, a, 1, a + 1e-3 * g.t, g.n), std::invalid_argument);  // (pB - pA) . n = 0
  EXPECT_THROW(r.setPoints(s, 0, a, 1, b, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(r.setPoints(s, 0, a, 0, b, g.n), std::invalid_argument);
  EXPECT_THROW(r.setPoints(s, 0, a, 5, b, g.n), std::invalid_argument);
  EXPECT_THROW(r.prepare(s), std::invalid_argument);  // never set
  EXPECT_NO_THROW(r.setPoints(s, 0, a, 1, b, g.n));
  EXPECT_NO_THROW(r.prepare(s));
}

}  // namespace
}  // namespace dsem
