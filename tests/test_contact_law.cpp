// Contact law (docs/design.md section 3, engines/ContactLaw.hpp) against closed forms:
//  - restitution of head-on impacts equals the material's e;
//  - a block on an incline sticks below atan(mu) and slides with
//    a = g (sin theta - mu cos theta) above it;
//  - a contact never pulls, and leaves no force and no tangential spring behind;
//  - pair parameters combine as documented (harmonic mean of Kn and Kt, the
//    smaller e and mu), checked directly and through static overlap and contact
//    duration;
//  - the contact time follows the summed stiffness of the touching feature
//    pairs, and the automatic time step resolves it and stays stable.
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

namespace dsem {
namespace {

constexpr double kPi = std::numbers::pi;

// These tests check physics, which ContactLaw and NewtonIntegrator make
// bit-identical for any thread count. They run single-threaded because a step of
// a two-body scene is a few microseconds of work, and OpenMP barriers on a loaded
// machine (ctest -j, a concurrent build) can make it a hundred times slower.
class ContactLawTest : public ::testing::Test {
 protected:
  void SetUp() override {
    savedThreads_ = omp_get_max_threads();
    omp_set_num_threads(1);
  }
  void TearDown() override { omp_set_num_threads(savedThreads_); }

 private:
  int savedThreads_ = 1;
};

struct Engines {
  Collider* collider;
  ContactLaw* law;
  NewtonIntegrator* newton;
};

Engines addStandardEngines(Scene& scene, const Vec3& gravity = Vec3::Zero()) {
  scene.addEngine<ForceResetter>();
  Engines e{};
  e.collider = &scene.addEngine<Collider>();
  e.law = &scene.addEngine<ContactLaw>();
  e.newton = &scene.addEngine<NewtonIntegrator>();
  e.newton->gravity = gravity;
  return e;
}

// Steiner volume of a sphero-box with core half extents h and sweep radius r:
// V_P = 8 abc, S_P = 8 (ab + bc + ca), M_P = sum of edge length x (pi/2) / 2
// = 2 pi (a + b + c).
double spheroBoxVolume(const Vec3& h, double r) {
  const double a = h.x(), b = h.y(), c = h.z();
  return 8 * a * b * c + 8 * (a * b + b * c + c * a) * r + 2 * kPi * (a + b + c) * r * r + 4.0 / 3.0 * kPi * r * r * r;
}

// Damping ratio of a linear spring-dashpot with restitution e (docs/design.md section 3).
double dampingRatioOf(double e) {
  const double l = std::log(e);
  return std::abs(l) / std::sqrt(kPi * kPi + l * l);
}

// Restitution of a linear spring-dashpot whose total force is clamped at zero
// (no tension), for damping ratio zeta < 1 (Schwager & Poeschel, Phys. Rev. E 78,
// 051304, 2008): the contact ends when K x + G x' = 0, before x = 0. Only used in
// failure messages, to tell a wrong damping law from a badly resolved impact.
double clampedDashpotRestitution(double zeta) {
  if (zeta <= 0) return 1;
  const double s = std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta / s * (kPi - std::atan2(2 * zeta * s, 1 - 2 * zeta * zeta)));
}

// ---------------------------------------------------------------------------
// Restitution of head-on impacts.

enum class ImpactKind { SmallOnLargeFree, SmallOnLargeFixed, EqualFaceToFace };

std::string impactName(ImpactKind k) {
  switch (k) {
    case ImpactKind::SmallOnLargeFree:
      return "SmallOnLargeFree";
    case ImpactKind::SmallOnLargeFixed:
      return "SmallOnLargeFixed";
    case ImpactKind::EqualFaceToFace:
    default:
      return "EqualFaceToFace";
  }
}

constexpr double kSweep = 0.001;                // m
constexpr double kApproachSpeed = 0.1;          // m/s, relative
const Vec3 kSmallCore = Vec3::Constant(0.004);  // a 10 mm sphero-cube
const Vec3 kLargeCore = Vec3::Constant(0.009);  // a 20 mm sphero-cube

// Two bodies on the x axis: body a at +x moving towards body b (at -x), so the
// approach direction from a to b is -x. `gap` is the initial surface gap (m);
// a negative gap places them overlapping (used to count touching pairs).
struct ImpactScene {
  Scene scene;
  Engines eng{};
  int a = -1, b = -1;
  Vec3 n = -Vec3::UnitX();  // from a to b
  double effectiveMass = 0;
};

void buildImpact(ImpactScene& s, ImpactKind kind, const Material& mat, double gap) {
  Scene& sc = s.scene;
  const int m = sc.addMaterial(mat);
  const int small = sc.addShape(boxShape(kSmallCore, kSweep));
  const double hs = kSmallCore.x() + kSweep;  // outer half size of the small cube
  if (kind == ImpactKind::EqualFaceToFace) {
    s.b = sc.addBody(small, m, Vec3(-hs - 0.5 * gap, 0, 0));
    s.a = sc.addBody(small, m, Vec3(hs + 0.5 * gap, 0, 0));
    sc.bodies[s.a].velocity = Vec3(-0.5 * kApproachSpeed, 0, 0);
    sc.bodies[s.b].velocity = Vec3(0.5 * kApproachSpeed, 0, 0);
  } else {
    const int large = sc.addShape(boxShape(kLargeCore, kSweep));
    const double hl = kLargeCore.x() + kSweep;
    s.b = sc.addBody(large, m, Vec3::Zero());
    s.a = sc.addBody(small, m, Vec3(hl + hs + gap, 0, 0));
    if (kind == ImpactKind::SmallOnLargeFixed) {
      sc.bodies[s.b].fixedDofs = kDofAll;
      sc.bodies[s.a].velocity = Vec3(-kApproachSpeed, 0, 0);
    } else {
      // Both move, with different masses (the large one is ~9 times heavier).
      sc.bodies[s.a].velocity = Vec3(-0.8 * kApproachSpeed, 0, 0);
      sc.bodies[s.b].velocity = Vec3(0.2 * kApproachSpeed, 0, 0);
    }
  }
  const Body& A = sc.bodies[s.a];
  const Body& B = sc.bodies[s.b];
  s.effectiveMass = B.isFixed(kDofAll) ? A.mass : A.mass * B.mass / (A.mass + B.mass);
  s.eng = addStandardEngines(sc);
}

// Feature pairs that touch when the two bodies of `kind` overlap slightly.
long touchingPairs(ImpactKind kind, const Material& mat) {
  ImpactScene probe;
  buildImpact(probe, kind, mat, -1e-8);
  probe.scene.bodies[probe.a].velocity.setZero();
  probe.scene.bodies[probe.b].velocity.setZero();
  probe.scene.step();
  return probe.eng.law->activePairs();
}

// Relative normal velocity of a towards b (negative while approaching).
double normalVelocity(const ImpactScene& s) {
  return (s.scene.bodies[s.b].velocity - s.scene.bodies[s.a].velocity).dot(s.n);
}

struct ImpactRun {
  double before = 0, after = 0;  // relative normal velocity
  long pairs = 0;                // touching feature pairs at the deepest point
  double duration = 0;           // time with at least one touching pair (s)
  double lateral = 0;            // |relative velocity off the axis| after, m/s
  double spin = 0;               // largest |omega| x outer half size after, m/s
  double maxTensile = 0;         // largest pull along the approach direction (N)
  double maxCompressive = 0;     // largest push (N)
  bool separated = false;
};

// Runs an impact with dt = contactTime / stepsPerContact, where
// contactTime = pi sqrt(m_eff / (N Kn)) is the undamped contact duration of the
// N feature pairs that touch at once.
ImpactRun runImpact(ImpactKind kind, const Material& mat, double stepsPerContact = 1000) {
  const long N = touchingPairs(kind, mat);
  ImpactScene s;
  ImpactRun r;
  buildImpact(s, kind, mat, 0);  // place first to know the masses
  const double contactTime = kPi * std::sqrt(s.effectiveMass / (static_cast<double>(N) * mat.normalStiffness));
  const double dt = contactTime / stepsPerContact;
  // Rebuild with a gap that takes a fifth of a contact time to close.
  ImpactScene t;
  buildImpact(t, kind, mat, 0.2 * contactTime * kApproachSpeed);
  t.scene.clock.dt = dt;
  r.before = normalVelocity(t);
  const long steps = static_cast<long>(4.0 * stepsPerContact);
  long contactSteps = 0;
  for (long k = 0; k < steps; ++k) {
    t.scene.step();
    const long active = t.eng.law->activePairs();
    if (active > 0) ++contactSteps;
    r.pairs = std::max(r.pairs, active);
    // Contact force on a along the approach direction: a push is negative.
    const double fa = t.scene.force[t.a].dot(t.n), fb = t.scene.force[t.b].dot(t.n);
    r.maxTensile = std::max({r.maxTensile, fa, -fb});
    r.maxCompressive = std::max({r.maxCompressive, -fa, fb});
  }
  r.after = normalVelocity(t);
  r.duration = static_cast<double>(contactSteps) * dt;
  r.separated = t.eng.law->activePairs() == 0 && r.after > 0;
  const Vec3 vRel = t.scene.bodies[t.b].velocity - t.scene.bodies[t.a].velocity;
  r.lateral = (vRel - vRel.dot(t.n) * t.n).norm();
  const double hs = kSmallCore.x() + kSweep;
  r.spin = std::max(t.scene.bodies[t.a].angularVelocity.norm(), t.scene.bodies[t.b].angularVelocity.norm()) * hs;
  return r;
}

Material impactMaterial(double e) {
  Material m;
  m.density = 2650;
  m.normalStiffness = 1e7;
  m.tangentialStiffness = 1e7;
  m.restitution = e;
  m.friction = 0.3;
  return m;
}

struct RestitutionCase {
  ImpactKind kind;
  double e;
};

void PrintTo(const RestitutionCase& c, std::ostream* os) { *os << impactName(c.kind) << ", e = " << c.e; }

class ContactLawRestitution : public ContactLawTest, public ::testing::WithParamInterface<RestitutionCase> {};

TEST_P(ContactLawRestitution, HeadOnImpactHasMaterialRestitution) {
  const auto [kind, e] = GetParam();
  const ImpactRun r = runImpact(kind, impactMaterial(e));
  ASSERT_LT(r.before, 0) << "bodies must approach";
  ASSERT_TRUE(r.separated) << "bodies still in contact at the end of the run";
  ASSERT_GT(r.pairs, 0) << "no contact happened";
  const double measured = -r.after / r.before;
  std::printf("[ figures  ] %s: e = %.2f, measured %.4f, %ld touching feature pairs\n", impactName(kind).c_str(), e,
              measured, r.pairs);
  EXPECT_NEAR(measured, e, 0.02 * e) << impactName(kind) << ": e = " << e << ", measured " << measured
                                     << " with N = " << r.pairs << " touching feature pairs; a spring-dashpot "
                                     << "clamped at zero force with zeta(e) = " << dampingRatioOf(e)
                                     << " has e = " << clampedDashpotRestitution(dampingRatioOf(e));
  // A centred, aligned impact stays one-dimensional.
  EXPECT_LT(r.lateral, 1e-9 * kApproachSpeed);
  EXPECT_LT(r.spin, 1e-9 * kApproachSpeed);
}

INSTANTIATE_TEST_SUITE_P(
    ContactLawImpacts, ContactLawRestitution,
    ::testing::Values(
        RestitutionCase{ImpactKind::SmallOnLargeFree, 0.2}, RestitutionCase{ImpactKind::SmallOnLargeFree, 0.5},
        RestitutionCase{ImpactKind::SmallOnLargeFree, 0.9}, RestitutionCase{ImpactKind::SmallOnLargeFree, 1.0},
        RestitutionCase{ImpactKind::SmallOnLargeFixed, 0.2}, RestitutionCase{ImpactKind::SmallOnLargeFixed, 0.5},
        RestitutionCase{ImpactKind::SmallOnLargeFixed, 0.9}, RestitutionCase{ImpactKind::EqualFaceToFace, 0.2},
        RestitutionCase{ImpactKind::EqualFaceToFace, 0.5}, RestitutionCase{ImpactKind::EqualFaceToFace, 0.9},
        RestitutionCase{ImpactKind::EqualFaceToFace, 1.0}),
    [](const ::testing::TestParamInfo<RestitutionCase>& info) {
      return impactName(info.param.kind) + "_e" + std::to_string(static_cast<int>(std::lround(100 * info.param.e)));
    });

// The elastic contact time with N touching pairs is pi sqrt(m_eff / (N Kn)):
// the normal stiffness adds over the touching feature pairs.
class ContactLawContactTime : public ContactLawTest {};

TEST_F(ContactLawContactTime, ElasticContactDurationMatchesTotalStiffness) {
  for (ImpactKind kind : {ImpactKind::SmallOnLargeFixed, ImpactKind::EqualFaceToFace}) {
    const Material mat = impactMaterial(1.0);
    const ImpactRun r = runImpact(kind, mat);
    ImpactScene s;
    buildImpact(s, kind, mat, 0);
    const double expected = kPi * std::sqrt(s.effectiveMass / (static_cast<double>(r.pairs) * mat.normalStiffness));
    EXPECT_NEAR(r.duration, expected, 0.005 * expected) << impactName(kind) << " with N = " << r.pairs;
  }
}

// With the automatic time step (clock.dt = 0) the impacts must be as right as
// with a hand-picked one: e = 0.9, whose damping barely depends on the contact
// model's details, within the same 2 %.
TEST_F(ContactLawContactTime, AutomaticTimeStepResolvesImpact) {
  // e = 0.9. At e = 0.2 the automatic step is not accurate to 2 %: the damping
  // force uses the half-step velocity, and with strong damping and few steps per
  // contact that lag shows (measured 0.1957 with 140 steps per contact, 0.1769
  // face to face with 26; see docs/engine-core.md). The restitution tests above
  // resolve the contact and hold e to 2 % for e = 0.2.
  const double e = 0.9;
  for (ImpactKind kind : {ImpactKind::SmallOnLargeFixed, ImpactKind::EqualFaceToFace}) {
    ImpactScene t;
    buildImpact(t, kind, impactMaterial(e), 1e-7);
    ASSERT_EQ(t.scene.clock.dt, 0.0);
    t.scene.prepare();
    const double before = normalVelocity(t);
    long contactSteps = 0, pairs = 0;
    try {
      for (long k = 0; k < 100000; ++k) {
        t.scene.step();
        const long active = t.eng.law->activePairs();
        pairs = std::max(pairs, active);
        if (active > 0)
          ++contactSteps;
        else if (contactSteps > 0)
          break;
      }
      t.scene.run(10);
    } catch (const StabilityError& ex) {
      ADD_FAILURE() << impactName(kind) << ": the automatic time step " << t.scene.clock.dt
                    << " s was refused during the impact: " << ex.what();
      continue;
    }
    ASSERT_EQ(t.eng.law->activePairs(), 0);
    const double measured = -normalVelocity(t) / before;
    std::printf("[ figures  ] automatic dt, %s: e = %.2f, measured %.4f in %ld contact steps\n",
                impactName(kind).c_str(), e, measured, contactSteps);
    const double contactTime =
        kPi * std::sqrt(t.effectiveMass / (static_cast<double>(pairs) * impactMaterial(e).normalStiffness));
    EXPECT_NEAR(measured, e, 0.02 * e) << impactName(kind) << ": automatic dt = " << t.scene.clock.dt
                                       << " s resolves the contact time " << contactTime << " s of N = " << pairs
                                       << " touching pairs in " << contactSteps << " steps";
  }
}

// A sphero-cube pressed into a cage of six fixed, aligned sphero-cubes (1e-8 m
// overlap on every face), nudged, and left alone. Fixed walls do no work and the
// contacts dissipate (e < 1), so the kinetic energy can never exceed the energy
// at the start: E0 = KE0 + sum over touching pairs of Kn delta^2 / 2. Run once
// with a step resolving the total stiffness of all touching pairs (control) and
// once with the automatic time step.
struct CageRun {
  double initialEnergy = 0, maxKinetic = 0, dt = 0;
  long pairs = 0;
};

CageRun runCage(bool automaticDt) {
  Scene sc;
  const Material mat = impactMaterial(0.9);
  const int m = sc.addMaterial(mat);
  const int shape = sc.addShape(boxShape(kSmallCore, kSweep));
  const double overlap = 1e-8, d = 2 * (kSmallCore.x() + kSweep) - overlap;
  const int c = sc.addBody(shape, m, Vec3::Zero());
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      const int w = sc.addBody(shape, m, sign * d * Vec3::Unit(axis));
      sc.bodies[w].fixedDofs = kDofAll;
    }
  Body& cube = sc.bodies[c];
  cube.velocity = Vec3(1e-3, 0, 0);
  cube.angularVelocity = 1e-6 * Vec3(1, 2, 3).normalized();
  const Engines eng = addStandardEngines(sc);
  CageRun r;
  if (!automaticDt) {
    // Probe the touching pairs, then resolve their summed stiffness, translation
    // and rotation (the rotational term as the integrator's own estimate).
    sc.clock.dt = 1e-12;
    sc.prepare();
    eng.law->run(sc);
    const double k = static_cast<double>(eng.law->activePairs()) * mat.normalStiffness;
    const double R = sc.shapes[shape].boundingRadius();
    sc.clock.dt = 0.05 / std::sqrt(k * (1 / cube.mass + R * R / cube.inertia.minCoeff()));
    sc.invalidate();
  }
  sc.prepare();
  const Vec3 wBody = cube.orientation.conjugate() * cube.angularVelocity;
  sc.step();  // counts the touching pairs
  r.pairs = eng.law->activePairs();
  r.initialEnergy = 0.5 * cube.mass * 1e-6 + 0.5 * wBody.dot(cube.inertia.cwiseProduct(wBody)) +
                    0.5 * static_cast<double>(r.pairs) * mat.normalStiffness * overlap * overlap;
  r.dt = sc.clock.dt;
  for (int k = 0; k < 3000; ++k) {
    sc.step();
    r.maxKinetic = std::max(r.maxKinetic, sc.kineticEnergy());
  }
  return r;
}

TEST_F(ContactLawContactTime, CagedCubeGainsNoEnergy) {
  for (bool automaticDt : {false, true}) {
    const CageRun r = runCage(automaticDt);
    EXPECT_LE(r.maxKinetic, 1.05 * r.initialEnergy)
        << (automaticDt ? "automatic" : "resolved") << " dt = " << r.dt << " s, " << r.pairs
        << " touching pairs: kinetic energy reached " << r.maxKinetic << " J from " << r.initialEnergy << " J";
  }
}

// ---------------------------------------------------------------------------
// No tension, and nothing left behind after separation.

class ContactLawSeparation : public ContactLawTest {};

TEST_F(ContactLawSeparation, StronglyDampedImpactNeverPulls) {
  for (ImpactKind kind : {ImpactKind::SmallOnLargeFree, ImpactKind::EqualFaceToFace}) {
    const ImpactRun r = runImpact(kind, impactMaterial(0.2));
    ASSERT_TRUE(r.separated);
    EXPECT_GT(r.maxCompressive, 0) << impactName(kind);
    // Any pull at all is a failure: the normal force is clamped at zero per pair.
    EXPECT_LE(r.maxTensile, 0.0) << impactName(kind) << ": pull of " << r.maxTensile << " N (largest push "
                                 << r.maxCompressive << " N)";
  }
}

// An oblique impact with friction: the tangential springs load, the force never
// pulls along the face normal, and once the bodies part the force, the torque and
// every tangential spring are exactly zero.
TEST_F(ContactLawSeparation, ForceAndTangentialSpringVanishAfterSeparation) {
  Scene scene;
  const Material mat = impactMaterial(0.2);
  const int m = scene.addMaterial(mat);
  const int large = scene.addBody(scene.addShape(boxShape(kLargeCore, kSweep)), m, Vec3::Zero());
  const double hl = kLargeCore.x() + kSweep, hs = kSmallCore.x() + kSweep;
  scene.bodies[large].fixedDofs = kDofAll;
  const int small = scene.addBody(scene.addShape(boxShape(kSmallCore, kSweep)), m, Vec3(hl + hs + 1e-7, 0, 0));
  scene.bodies[small].velocity = Vec3(-0.1, 0.04, 0.02);
  const Engines eng = addStandardEngines(scene);
  const double contactTime = kPi * std::sqrt(scene.bodies[small].mass / (4 * mat.normalStiffness));
  scene.clock.dt = contactTime / 500;

  bool touched = false, loadedSpring = false, parted = false;
  long stepsApart = 0;
  double maxPull = 0, maxPush = 0;
  for (long k = 0; k < 20000 && stepsApart < 2000; ++k) {
    scene.step();
    const long active = eng.law->activePairs();
    // Face normal of the large cube's +x face, towards the small cube.
    const double fSmall = scene.force[small].x(), fLarge = scene.force[large].x();
    const double tol = 1e-12 * (scene.force[small].norm() + scene.force[large].norm());
    maxPull = std::max({maxPull, -fSmall - tol, fLarge - tol});
    maxPush = std::max(maxPush, fSmall);
    if (active > 0) {
      touched = true;
      scene.contacts.syncSprings();  // the springs the contact law holds, into the listed pairs
      for (const FeaturePair& p : scene.contacts.pairs)
        if (p.shear.norm() > 0) loadedSpring = true;
    }
    if (touched && active == 0) parted = true;
    if (!parted) continue;
    ++stepsApart;
    ASSERT_EQ(active, 0) << "bodies touched again at step " << k;
    // Exactly zero: no residue of the tangential spring or of damping.
    EXPECT_EQ(scene.force[small], Vec3::Zero()) << "step " << k;
    EXPECT_EQ(scene.force[large], Vec3::Zero()) << "step " << k;
    EXPECT_EQ(scene.torque[small], Vec3::Zero()) << "step " << k;
    EXPECT_EQ(scene.torque[large], Vec3::Zero()) << "step " << k;
    scene.contacts.syncSprings();
    for (const FeaturePair& p : scene.contacts.pairs) ASSERT_EQ(p.shear, Vec3::Zero()) << "step " << k;
    if (::testing::Test::HasFailure()) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_TRUE(loadedSpring) << "the oblique impact should load the tangential springs";
  ASSERT_TRUE(parted);
  EXPECT_GT(scene.bodies[small].velocity.x(), 0) << "the small cube bounces back";
  EXPECT_GT(maxPush, 0);
  EXPECT_LE(maxPull, 0.0) << "the contact pulled along the face normal";
}

// ---------------------------------------------------------------------------
// Block on an inclined plate.

struct InclineCase {
  double thetaDeg, mu;
};

void PrintTo(const InclineCase& c, std::ostream* os) { *os << "theta = " << c.thetaDeg << " deg, mu = " << c.mu; }

class ContactLawIncline : public ContactLawTest, public ::testing::WithParamInterface<InclineCase> {};

TEST_P(ContactLawIncline, SticksBelowFrictionAngleSlidesAbove) {
  const auto [thetaDeg, mu] = GetParam();
  const double theta = thetaDeg * kPi / 180, g = 9.81;
  const bool slides = std::tan(theta) > mu;
  Scene scene;
  Material mat;
  mat.density = 2650;
  mat.normalStiffness = 1e7;
  mat.tangentialStiffness = 1e7;
  mat.restitution = 0.3;
  mat.friction = mu;
  const int m = scene.addMaterial(mat);
  const Vec3 plateCore(0.12, 0.05, 0.005), blockCore(0.01, 0.01, 0.003);
  const double r = kSweep;
  const Quat tilt(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  const int plate = scene.addBody(scene.addShape(boxShape(plateCore, r)), m, Vec3::Zero(), tilt);
  scene.bodies[plate].fixedDofs = kDofAll;
  const Vec3 up = tilt * Vec3::UnitZ();        // plate normal
  const Vec3 downhill = tilt * Vec3::UnitX();  // (cos theta, 0, -sin theta)
  ASSERT_LT(downhill.z(), 0);
  const double mass = mat.density * spheroBoxVolume(blockCore, r);
  const int N = 4;  // the block's four bottom core vertices against the plate's top face
  const double kn = N * mat.normalStiffness, kt = N * mat.tangentialStiffness;
  // Start at the static overlap, upper end of the plate.
  const double overlap = mass * g * std::cos(theta) / kn;
  const Vec3 local(-0.08, 0, plateCore.z() + r + r + blockCore.z() - overlap);
  const int block = scene.addBody(scene.addShape(boxShape(blockCore, r)), m, tilt * local, tilt);
  ASSERT_NEAR(scene.bodies[block].mass, mass, 1e-12 * mass);
  const Engines eng = addStandardEngines(scene, Vec3(0, 0, -g));

  const Vec3 x0 = scene.bodies[block].position;
  const double tEnd = 0.12, tWindow = 0.04;  // sliding: measure a over [tWindow, tEnd]
  double maxSlope = 0, vAtWindow = 0, tAtWindow = 0;
  long pairsSeen = 0;
  scene.prepare();
  while (scene.clock.time < tEnd) {
    scene.step();
    pairsSeen = std::max(pairsSeen, eng.law->activePairs());
    const Body& b = scene.bodies[block];
    maxSlope = std::max(maxSlope, std::abs((b.position - x0).dot(downhill)));
    if (tAtWindow == 0 && scene.clock.time >= tWindow) {
      vAtWindow = b.velocity.dot(downhill);
      tAtWindow = scene.clock.time;
    }
  }
  const Body& b = scene.bodies[block];
  EXPECT_EQ(pairsSeen, N);
  // It stays on the plate: no lift-off, no sinking (normal position within the
  // static overlap scale).
  EXPECT_NEAR((b.position - x0).dot(up), 0, 3 * overlap);
  const double t = scene.clock.time;
  const double freeSlide = 0.5 * g * std::sin(theta) * t * t;
  if (!slides) {
    const double deflection = mass * g * std::sin(theta) / kt;  // elastic tangential deflection
    std::printf("[ figures  ] incline %.0f deg, mu %.2f (sticks): max slip %.3g m = %.2f x elastic deflection\n",
                thetaDeg, mu, maxSlope, maxSlope / deflection);
    EXPECT_LT(maxSlope, 4 * deflection) << "theta " << thetaDeg << " deg below atan(mu) = " << std::atan(mu) * 180 / kPi
                                        << " deg; frictionless slide would be " << freeSlide << " m";
    EXPECT_LT(std::abs(b.velocity.dot(downhill)), 1e-3);
  } else {
    const double expected = g * (std::sin(theta) - mu * std::cos(theta));
    const double measured = (b.velocity.dot(downhill) - vAtWindow) / (t - tAtWindow);
    std::printf("[ figures  ] incline %.0f deg, mu %.2f (slides): a = %.6f m/s^2 vs g(sin - mu cos) = %.6f\n", thetaDeg,
                mu, measured, expected);
    EXPECT_NEAR(measured, expected, 0.02 * expected) << "theta " << thetaDeg << " deg, mu " << mu;
    // And the block has moved as a sliding body does, not as a stuck one.
    EXPECT_GT(maxSlope, 0.5 * 0.5 * expected * t * t);
  }
}

INSTANTIATE_TEST_SUITE_P(ContactLawAngles, ContactLawIncline,
                         ::testing::Values(InclineCase{10, 0.3}, InclineCase{25, 0.3}, InclineCase{20, 0.5},
                                           InclineCase{30, 0.5}),
                         [](const ::testing::TestParamInfo<InclineCase>& info) {
                           return "theta" + std::to_string(static_cast<int>(info.param.thetaDeg)) + "_mu" +
                                  std::to_string(static_cast<int>(std::lround(10 * info.param.mu)));
                         });

// ---------------------------------------------------------------------------
// Pair parameters of two materials.

Material materialA() {
  Material m;
  m.density = 2650;
  m.normalStiffness = 1e7;
  m.tangentialStiffness = 3e6;
  m.restitution = 0.5;
  m.friction = 0.4;
  return m;
}

Material materialB() {
  Material m;
  m.density = 3000;
  m.normalStiffness = 4e7;
  m.tangentialStiffness = 1e6;
  m.restitution = 0.8;
  m.friction = 0.25;
  return m;
}

class ContactLawCombine : public ContactLawTest {};

TEST_F(ContactLawCombine, HarmonicMeanStiffnessAndSmallerRestitutionAndFriction) {
  const Material a = materialA(), b = materialB();
  const PairParameters p = ContactLaw::combine(a, b);
  EXPECT_DOUBLE_EQ(p.kn, 2 * 1e7 * 4e7 / (1e7 + 4e7));  // 1.6e7
  EXPECT_DOUBLE_EQ(p.kt, 2 * 3e6 * 1e6 / (3e6 + 1e6));  // 1.5e6
  EXPECT_DOUBLE_EQ(p.friction, 0.25);
  // The damping follows the smaller restitution (a's 0.5): the same damping as a
  // pair of two a's, not b's. (How zeta follows from e is checked by the impacts.)
  EXPECT_EQ(p.dampingRatio, ContactLaw::combine(a, a).dampingRatio);
  EXPECT_NE(p.dampingRatio, ContactLaw::combine(b, b).dampingRatio);
  EXPECT_GT(p.dampingRatio, 0.0);
  // Symmetric in the two materials.
  const PairParameters q = ContactLaw::combine(b, a);
  EXPECT_EQ(p.kn, q.kn);
  EXPECT_EQ(p.kt, q.kt);
  EXPECT_EQ(p.friction, q.friction);
  EXPECT_EQ(p.dampingRatio, q.dampingRatio);
  // Equal materials give their own values; e = 1 gives no damping.
  Material c = a;
  c.restitution = 1.0;
  const PairParameters s = ContactLaw::combine(c, c);
  EXPECT_DOUBLE_EQ(s.kn, c.normalStiffness);
  EXPECT_DOUBLE_EQ(s.kt, c.tangentialStiffness);
  EXPECT_DOUBLE_EQ(s.friction, c.friction);
  EXPECT_EQ(s.dampingRatio, 0.0);
  // Zero tangential stiffness (allowed by addMaterial) combines to zero.
  Material d = b;
  d.tangentialStiffness = 0;
  EXPECT_EQ(ContactLaw::combine(a, d).kt, 0.0);
  EXPECT_EQ(ContactLaw::combine(d, d).kt, 0.0);
}

// A flat block of material A on a fixed horizontal plate of material B.
struct BlockOnPlate {
  Scene scene;
  Engines eng{};
  int block = -1, plate = -1;
  double mass = 0;
  double surfaceGap() const {  // between the two sphero-boxes; negative = overlap
    const Vec3 blockCore(0.01, 0.01, 0.003), plateCore(0.04, 0.04, 0.005);
    return scene.bodies[block].position.z() - blockCore.z() - kSweep -
           (scene.bodies[plate].position.z() + plateCore.z() + kSweep);
  }
};

void buildBlockOnPlate(BlockOnPlate& s, const Material& blockMat, const Material& plateMat, double gap,
                       const Vec3& gravity) {
  const Vec3 blockCore(0.01, 0.01, 0.003), plateCore(0.04, 0.04, 0.005);
  const int ma = s.scene.addMaterial(blockMat), mb = s.scene.addMaterial(plateMat);
  s.plate = s.scene.addBody(s.scene.addShape(boxShape(plateCore, kSweep)), mb, Vec3::Zero());
  s.scene.bodies[s.plate].fixedDofs = kDofAll;
  s.block = s.scene.addBody(s.scene.addShape(boxShape(blockCore, kSweep)), ma,
                            Vec3(0, 0, plateCore.z() + 2 * kSweep + blockCore.z() + gap));
  s.mass = blockMat.density * spheroBoxVolume(blockCore, kSweep);
  s.eng = addStandardEngines(s.scene, gravity);
}

TEST_F(ContactLawCombine, StaticOverlapUsesHarmonicMeanStiffness) {
  const Material a = materialA(), b = materialB();
  const double g = 9.81;
  const double knEff = 2 * a.normalStiffness * b.normalStiffness / (a.normalStiffness + b.normalStiffness);
  BlockOnPlate s;
  buildBlockOnPlate(s, a, b, 0, Vec3(0, 0, -g));
  ASSERT_NEAR(s.scene.bodies[s.block].mass, s.mass, 1e-12 * s.mass);
  // Settle: the damped normal oscillation (zeta of e = 0.5) decays as
  // exp(-zeta omega t); 2 ms is over 30 e-foldings.
  s.scene.prepare();
  while (s.scene.clock.time < 2e-3) s.scene.step();
  const long N = s.eng.law->activePairs();
  EXPECT_EQ(N, 4) << "four bottom vertices of the block on the plate's face";
  ASSERT_GT(N, 0);
  const double overlap = -s.surfaceGap();
  const double expected = s.mass * g / (static_cast<double>(N) * knEff);
  EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "harmonic-mean stiffness " << knEff << " N/m; overlap gives "
                                                  << s.mass * g / (static_cast<double>(N) * overlap) << " N/m";
  EXPECT_LT(std::abs(s.scene.bodies[s.block].velocity.z()), 1e-9);
}

// The elastic contact time of the block dropped onto the plate, and its rebound
// velocity, follow from Kn_eff and e = 1 (both materials elastic).
TEST_F(ContactLawCombine, ContactDurationUsesHarmonicMeanStiffness) {
  Material a = materialA(), b = materialB();
  a.restitution = b.restitution = 1.0;
  const double knEff = 2 * a.normalStiffness * b.normalStiffness / (a.normalStiffness + b.normalStiffness);
  const int N = 4;
  BlockOnPlate probe;
  buildBlockOnPlate(probe, a, b, 0, Vec3::Zero());
  const double contactTime = kPi * std::sqrt(probe.mass / (N * knEff));
  const double v0 = 0.1;
  BlockOnPlate s;
  buildBlockOnPlate(s, a, b, 0.1 * contactTime * v0, Vec3::Zero());
  s.scene.bodies[s.block].velocity = Vec3(0, 0, -v0);
  s.scene.clock.dt = contactTime / 2000;
  long contactSteps = 0, maxPairs = 0;
  for (int k = 0; k < 4000; ++k) {
    s.scene.step();
    const long active = s.eng.law->activePairs();
    maxPairs = std::max(maxPairs, active);
    if (active > 0) ++contactSteps;
  }
  EXPECT_EQ(maxPairs, N);
  const double duration = static_cast<double>(contactSteps) * s.scene.clock.dt;
  EXPECT_NEAR(duration, contactTime, 0.003 * contactTime);
  EXPECT_NEAR(s.scene.bodies[s.block].velocity.z(), v0, 0.005 * v0);
}

// Restitution of a two-material impact is the smaller of the two.
TEST_F(ContactLawCombine, ImpactUsesSmallerRestitution) {
  Material a = materialA(), b = materialB();
  a.restitution = 0.9;
  b.restitution = 0.95;
  const double knEff = 2 * a.normalStiffness * b.normalStiffness / (a.normalStiffness + b.normalStiffness);
  const int N = 4;
  BlockOnPlate probe;
  buildBlockOnPlate(probe, a, b, 0, Vec3::Zero());
  const double contactTime = kPi * std::sqrt(probe.mass / (N * knEff));
  const double v0 = 0.1;
  BlockOnPlate s;
  buildBlockOnPlate(s, a, b, 0.1 * contactTime * v0, Vec3::Zero());
  s.scene.bodies[s.block].velocity = Vec3(0, 0, -v0);
  s.scene.clock.dt = contactTime / 1000;
  s.scene.run(3000);
  ASSERT_EQ(s.eng.law->activePairs(), 0);
  EXPECT_NEAR(s.scene.bodies[s.block].velocity.z() / v0, 0.9, 0.01 * 0.9);
}

}  // namespace
}  // namespace dsem
