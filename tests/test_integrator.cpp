// NewtonIntegrator against closed forms and conservation laws: torque-free rigid
// rotation, harmonic spring periods, fixity and prescribed motion, planar mode,
// free fall, Cundall damping and the stability limit.
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/FeatureDistance.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/DemoScenes.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace dsem {
namespace {

constexpr double kPi = std::numbers::pi;

// Sets the OpenMP thread count for one scope and restores it.
struct ScopedThreads {
  int saved = omp_get_max_threads();
  explicit ScopedThreads(int n) { omp_set_num_threads(n); }
  ~ScopedThreads() { omp_set_num_threads(saved); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;
};

// The one- and two-body tests run on one thread: a couple of bodies give no
// parallel work, and on a loaded machine the per-step parallel regions would
// dominate their run time. Thread-count independence is test_determinism.cpp's job.
class OneThread : public ::testing::Test {
  ScopedThreads threads_{1};
};
using IntegratorRotation = OneThread;
using IntegratorSpring = OneThread;
using IntegratorFixity = OneThread;
using IntegratorGravity = OneThread;
using IntegratorDamping = OneThread;
using IntegratorStability = OneThread;

// Adds k to a body's per-step stiffness accumulator (Scene::stiffness, read by
// the integrator's per-step stability check).
void addBodyStiffness(Scene& scene, int body, double k) { scene.stiffness[body] += k; }

// Test-only Hooke spring between the centres of two bodies:
// F on b = -k (|xb - xa| - L0) n, n = (xb - xa) / |xb - xa|, and the opposite on a.
class HookeSpring : public Engine {
 public:
  HookeSpring(int a, int b, double k, double restLength) : a_(a), b_(b), k(k), restLength(restLength) {}
  std::string name() const override { return "HookeSpring"; }
  void run(Scene& scene) override {
    const Vec3 d = scene.bodies[b_].position - scene.bodies[a_].position;
    const double len = d.norm();
    const Vec3 f = -k * (len - restLength) * (d / len);
    scene.force[b_] += f;
    scene.force[a_] -= f;
    addBodyStiffness(scene, a_, k);
    addBodyStiffness(scene, b_, k);
  }
  double stiffnessBound(const Scene&) const override { return k; }

  int a_, b_;
  double k, restLength;
};

double elongation(const Scene& s, const HookeSpring& spring) {
  return (s.bodies[spring.b_].position - s.bodies[spring.a_].position).norm() - spring.restLength;
}

Vec3 worldAngularMomentum(const Body& b) {
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  return R * b.inertia.asDiagonal() * R.transpose() * b.angularVelocity;
}

double rotationalEnergy(const Body& b) {
  const Vec3 wb = b.orientation.conjugate() * b.angularVelocity;
  return 0.5 * wb.dot(b.inertia.cwiseProduct(wb));
}

bool allFinite(const Scene& s) {
  for (const auto& b : s.bodies)
    if (!b.position.allFinite() || !b.velocity.allFinite() || !b.angularVelocity.allFinite() ||
        !b.orientation.coeffs().allFinite())
      return false;
  return true;
}

// A scene with one material and a sphero-cube shape (10 mm core + 0.5 mm sweep).
struct CubeScene {
  Scene scene;
  int material, cube;
  CubeScene() {
    material = scene.addMaterial(Material{});
    cube = scene.addShape(boxShape(Vec3::Constant(0.005), 0.0005));
  }
};

// Two cubes joined by a spring along x; body 0 at the origin, body 1 at L0 + e0.
struct SpringPair : CubeScene {
  static constexpr double k = 1e4, L0 = 0.05, e0 = 1e-3;
  HookeSpring* spring;
  NewtonIntegrator* newton;
  explicit SpringPair(bool anchorFirst) {
    scene.addBody(cube, material, Vec3::Zero());
    scene.addBody(cube, material, Vec3(L0 + e0, 0, 0));
    if (anchorFirst) scene.bodies[0].fixedDofs = kDofAll;
    scene.addEngine<ForceResetter>();
    spring = &scene.addEngine<HookeSpring>(0, 1, k, L0);
    newton = &scene.addEngine<NewtonIntegrator>();
  }
  double mass() const { return scene.bodies[1].mass; }
};

// Period from the zero crossings of the elongation (linear interpolation between
// steps) over `steps` steps.
double measuredPeriod(Scene& scene, const HookeSpring& spring, long steps, int* crossingsOut = nullptr) {
  std::vector<double> crossings;
  double prevE = elongation(scene, spring), prevT = scene.clock.time;
  for (long n = 0; n < steps; ++n) {
    scene.step();
    const double e = elongation(scene, spring), t = scene.clock.time;
    if ((prevE > 0) != (e > 0)) crossings.push_back(prevT + (t - prevT) * prevE / (prevE - e));
    prevE = e;
    prevT = t;
  }
  if (crossingsOut) *crossingsOut = static_cast<int>(crossings.size());
  if (crossings.size() < 2) return 0;
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// ---------------------------------------------------------------------------
// 1. Torque-free rotation.

TEST_F(IntegratorRotation, TorqueFreeAsymmetricBodyConservesEnergyAndAngularMomentum) {
  Scene scene;
  const int mat = scene.addMaterial(Material{});
  const int shape = scene.addShape(boxShape(Vec3(0.01, 0.02, 0.03), 0.001));
  const Quat q0 = Quat(0.3, -0.5, 0.7, 0.2).normalized();
  const int id = scene.addBody(shape, mat, Vec3(0.1, 0.2, 0.3), q0);
  Body& b = scene.bodies[id];
  ASSERT_GT(std::abs(b.inertia[0] - b.inertia[1]), 0.05 * b.inertia.maxCoeff());
  ASSERT_GT(std::abs(b.inertia[1] - b.inertia[2]), 0.05 * b.inertia.maxCoeff());
  // Generic body-frame angular velocity: every principal component is sizeable.
  const Vec3 wBody(4.0, -3.0, 5.0);
  b.angularVelocity = q0 * wBody;
  scene.addEngine<ForceResetter>();
  scene.addEngine<NewtonIntegrator>();
  const double period = 2 * kPi / wBody.norm();
  scene.clock.dt = period / 5000;  // |w| dt = 1.3e-3

  const double E0 = rotationalEnergy(b);
  const Vec3 L0 = worldAngularMomentum(scene.bodies[id]);
  double maxE = 0, maxL = 0, maxQ = 0, maxWb0Change = 0;
  for (int n = 0; n < 100000; ++n) {
    scene.step();
    const Body& c = scene.bodies[id];
    maxE = std::max(maxE, std::abs(rotationalEnergy(c) - E0) / E0);
    maxL = std::max(maxL, (worldAngularMomentum(c) - L0).norm() / L0.norm());
    maxQ = std::max(maxQ, std::abs(c.orientation.norm() - 1));
    maxWb0Change = std::max(maxWb0Change, ((c.orientation.conjugate() * c.angularVelocity) - wBody).norm());
  }
  std::printf(
      "[ figures  ] torque-free: %.0f s (%.1f turns), max |dE|/E = %.3g, max |dL|/|L| = %.3g, "
      "max | |q|-1 | = %.3g\n",
      scene.clock.time, scene.clock.time / period, maxE, maxL, maxQ);
  EXPECT_LT(maxE, 1e-6);
  EXPECT_LT(maxL, 1e-6);
  EXPECT_LT(maxQ, 1e-12);
  // The motion is genuinely 3D (body-frame w moves far from its start), not a
  // trivially steady spin.
  EXPECT_GT(maxWb0Change, 0.5 * wBody.norm());
  // No translation without force.
  EXPECT_EQ(scene.bodies[id].position, Vec3(0.1, 0.2, 0.3));
}

// Symmetric top (I1 = I2): in the body frame, w3 is constant and the transverse
// part of w turns about the symmetry axis at Omega = (I3 - I1) / I1 * w3.
TEST_F(IntegratorRotation, SymmetricTopPrecessesAtAnalyticRate) {
  Scene scene;
  const int mat = scene.addMaterial(Material{});
  const int shape = scene.addShape(boxShape(Vec3(0.01, 0.01, 0.03), 0.001));
  const Quat q0(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  const int id = scene.addBody(shape, mat, Vec3::Zero(), q0);
  const Vec3 I = scene.bodies[id].inertia;
  // The symmetry axis s is the one whose moment differs from the other two.
  int s = -1;
  for (int a = 0; a < 3; ++a) {
    const int j = (a + 1) % 3, k = (a + 2) % 3;
    if (std::abs(I[j] - I[k]) < 1e-12 * I.maxCoeff()) s = a;
  }
  ASSERT_GE(s, 0) << "square cross-section box must have two equal moments: " << I.transpose();
  const int j = (s + 1) % 3, k = (s + 2) % 3;
  Vec3 wBody = Vec3::Zero();
  wBody[s] = 10.0;
  wBody[j] = 3.0;
  wBody[k] = 0.0;
  scene.bodies[id].angularVelocity = q0 * wBody;
  scene.addEngine<ForceResetter>();
  scene.addEngine<NewtonIntegrator>();
  scene.clock.dt = 2 * kPi / wBody.norm() / 5000;
  const double Omega = (I[s] - I[j]) / I[j] * wBody[s];
  ASSERT_GT(std::abs(Omega), 1.0);

  double maxPhase = 0, maxW3 = 0, maxAmp = 0;
  const int steps = 20000;
  for (int n = 0; n < steps; ++n) {
    scene.step();
    const Body& c = scene.bodies[id];
    const Vec3 wb = c.orientation.conjugate() * c.angularVelocity;
    const double t = scene.clock.time;
    // Expected: (w_j, w_k) = 3 (cos Omega t, sin Omega t).
    const double phase = std::atan2(wb[k], wb[j]);
    const double expected = std::remainder(Omega * t, 2 * kPi);
    maxPhase = std::max(maxPhase, std::abs(std::remainder(phase - expected, 2 * kPi)));
    maxW3 = std::max(maxW3, std::abs(wb[s] - wBody[s]));
    maxAmp = std::max(maxAmp, std::abs(std::hypot(wb[j], wb[k]) - 3.0));
  }
  const double turns = std::abs(Omega) * scene.clock.time / (2 * kPi);
  std::printf(
      "[ figures  ] symmetric top: Omega = %.6g rad/s, %.2f precession turns, max phase error %.3g rad, "
      "max |dw3| = %.3g, max |d|w_perp|| = %.3g rad/s\n",
      Omega, turns, maxPhase, maxW3, maxAmp);
  ASSERT_GT(turns, 2.0);
  EXPECT_LT(maxPhase, 1e-5);
  // The splitting keeps |L| exactly but w3 and |w_perp| only to O(dt^2).
  EXPECT_LT(maxW3, 1e-6 * wBody.norm());
  EXPECT_LT(maxAmp, 1e-6 * wBody.norm());
}

// ---------------------------------------------------------------------------
// 2. Spring periods (automatic dt from the spring's stiffnessBound()).

TEST_F(IntegratorSpring, TwoBodyPeriodMatchesReducedMass) {
  SpringPair p(false);
  p.scene.prepare();
  const double mEff = 0.5 * p.mass();
  const double omega = std::sqrt(p.k / mEff);
  const double T = 2 * kPi / omega;
  const double dt = p.scene.clock.dt;
  int crossings = 0;
  const double measured = measuredPeriod(p.scene, *p.spring, static_cast<long>(8.3 * T / dt), &crossings);
  ASSERT_GE(crossings, 15);
  // Leapfrog's own closed form: sin(omega_h dt / 2) = omega dt / 2.
  const double leapfrog = kPi * dt / std::asin(0.5 * omega * dt);
  std::printf(
      "[ figures  ] two-body spring: omega dt = %.3f, %d crossings, period error %.4f %% "
      "(leapfrog dispersion predicts %.4f %%, measured vs it %.2g %%)\n",
      omega * dt, crossings, 100 * (measured / T - 1), 100 * (leapfrog / T - 1), 100 * (measured / leapfrog - 1));
  EXPECT_NEAR(measured / T, 1.0, 0.005);
  EXPECT_NEAR(measured / leapfrog, 1.0, 2e-4);
  // Momentum: the spring force is internal, so the centre of mass stays put.
  const Vec3 com = 0.5 * (p.scene.bodies[0].position + p.scene.bodies[1].position);
  EXPECT_NEAR(com.x(), 0.5 * (p.L0 + p.e0), 1e-13);
  EXPECT_NEAR((p.scene.bodies[0].velocity + p.scene.bodies[1].velocity).norm(), 0, 1e-12);
}

TEST_F(IntegratorSpring, AnchoredBodyPeriodMatchesMass) {
  SpringPair p(true);
  p.scene.prepare();
  const double omega = std::sqrt(p.k / p.mass());
  const double T = 2 * kPi / omega;
  const double dt = p.scene.clock.dt;
  int crossings = 0;
  const double measured = measuredPeriod(p.scene, *p.spring, static_cast<long>(8.3 * T / dt), &crossings);
  ASSERT_GE(crossings, 15);
  const double leapfrog = kPi * dt / std::asin(0.5 * omega * dt);
  std::printf(
      "[ figures  ] anchored spring: omega dt = %.3f, %d crossings, period error %.4f %% "
      "(leapfrog predicts %.4f %%)\n",
      omega * dt, crossings, 100 * (measured / T - 1), 100 * (leapfrog / T - 1));
  EXPECT_NEAR(measured / T, 1.0, 0.005);
  EXPECT_NEAR(measured / leapfrog, 1.0, 2e-4);
  // The anchor never moves.
  EXPECT_EQ(p.scene.bodies[0].position, Vec3::Zero());
  EXPECT_EQ(p.scene.bodies[0].velocity, Vec3::Zero());
}

// Global second order: started consistently (stored velocity = v(-dt/2), the
// leapfrog convention), the error against e0 cos(omega t) at a fixed time falls
// 4x when dt halves.
TEST_F(IntegratorSpring, GlobalErrorIsSecondOrder) {
  auto errorAt = [](int stepsPerPeriod) {
    SpringPair p(true);
    const double omega = std::sqrt(p.k / p.mass());
    const double dt = 2 * kPi / omega / stepsPerPeriod;
    p.scene.clock.dt = dt;
    p.scene.bodies[1].velocity.x() = p.e0 * omega * std::sin(0.5 * omega * dt);  // v(-dt/2)
    const long steps = static_cast<long>(std::lround(3.25 * stepsPerPeriod));    // near a zero crossing
    p.scene.run(steps);
    return std::abs(elongation(p.scene, *p.spring) - p.e0 * std::cos(omega * steps * dt)) / p.e0;
  };
  const double e1 = errorAt(100), e2 = errorAt(200), e3 = errorAt(400);
  std::printf("[ figures  ] spring global error at t = 3.25 T: %.3g, %.3g, %.3g (ratios %.3f, %.3f)\n", e1, e2, e3,
              e1 / e2, e2 / e3);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);
  EXPECT_NEAR(e2 / e3, 4.0, 0.2);
}

// ---------------------------------------------------------------------------
// 3. Fixity, prescribed velocity, planar mode.

TEST_F(IntegratorFixity, FullyFixedBodyFollowsPrescribedMotion) {
  SpringPair p(true);
  Body& fixedBody = p.scene.bodies[0];
  const Vec3 v(0.1, -0.2, 0.05), w(1.0, 2.0, -0.5);
  const Quat q0 = fixedBody.orientation;
  fixedBody.prescribedVelocity = v;
  fixedBody.prescribedAngularVelocity = w;
  fixedBody.velocity = Vec3(5, 5, 5);          // ignored: the prescription wins
  fixedBody.angularVelocity = Vec3(-3, 0, 7);  // ignored
  p.newton->gravity = Vec3(1, -2, -9.81);      // forces that must not move it
  p.scene.prepare();
  const long steps = 2000;
  double maxSpringForce = 0;
  for (long n = 0; n < steps; ++n) {
    p.scene.step();
    maxSpringForce = std::max(maxSpringForce, p.scene.force[0].norm());
    const Body& b = p.scene.bodies[0];
    const double t = p.scene.clock.time;
    ASSERT_EQ(b.velocity, v);
    ASSERT_EQ(b.angularVelocity, w);
    ASSERT_LT((b.position - v * t).norm(), 1e-12) << "step " << n;
    const Quat expected = Quat(Eigen::AngleAxisd(w.norm() * t, w.normalized())) * q0;
    ASSERT_LT(b.orientation.angularDistance(expected), 1e-11) << "step " << n;
  }
  EXPECT_GT(maxSpringForce, 1.0);  // it really was pulled
  // The free body is dragged along by the spring (and falls): it moved.
  EXPECT_GT((p.scene.bodies[1].position - Vec3(p.L0 + p.e0, 0, 0)).norm(), 1e-3);
}

TEST_F(IntegratorFixity, FixedInXKeepsXAndFallsInZ) {
  CubeScene c;
  Scene& s = c.scene;
  const Vec3 x0(0.3, -0.1, 2.0);
  const int id = s.addBody(c.cube, c.material, x0);
  s.bodies[id].fixedDofs = kDofX;
  s.bodies[id].velocity = Vec3(1.0, 0.5, 0.0);  // x component is overridden by the fixity
  s.addEngine<ForceResetter>();
  const double g = 9.81;
  s.addEngine<NewtonIntegrator>().gravity = Vec3(3.0, 0, -g);  // x gravity must not act either
  const double dt = 1e-4;
  s.clock.dt = dt;
  double maxZ = 0, maxY = 0;
  for (long n = 1; n <= 5000; ++n) {
    s.step();
    const Body& b = s.bodies[id];
    const double t = s.clock.time;
    ASSERT_EQ(b.position.x(), x0.x());
    ASSERT_EQ(b.velocity.x(), 0.0);
    // Leapfrog's exact discrete solution from rest: z_n = z0 - g dt^2 n (n + 1) / 2,
    // i.e. the parabola z0 - g t^2 / 2 shifted by the half-step velocity offset.
    const double zDiscrete = x0.z() - 0.5 * g * dt * dt * static_cast<double>(n) * static_cast<double>(n + 1);
    maxZ = std::max(maxZ, std::abs(b.position.z() - zDiscrete));
    maxY = std::max(maxY, std::abs(b.position.y() - (x0.y() + 0.5 * t)));
    ASSERT_NEAR(b.position.z() - (x0.z() - 0.5 * g * t * t), -0.5 * g * dt * t, 1e-11);
  }
  std::printf("[ figures  ] fixed-X fall: max |z - z_discrete| = %.3g m, max |y - (y0 + vy t)| = %.3g m\n", maxZ, maxY);
  EXPECT_LT(maxZ, 1e-12);
  EXPECT_LT(maxY, 1e-12);
}

TEST_F(IntegratorFixity, PlanarModeMovesOnlyXYAndRotationAboutZ) {
  Scene s;
  const int mat = s.addMaterial(Material{});
  const int shape = s.addShape(boxShape(Vec3(0.01, 0.02, 0.03), 0.001));
  const Vec3 x0(0.0, 0.0, 0.5);
  const int id = s.addBody(shape, mat, x0);
  s.bodies[id].velocity = Vec3(1.0, 2.0, 3.0);
  s.bodies[id].angularVelocity = Vec3(4.0, 5.0, 6.0);
  s.addEngine<ForceResetter>();
  auto& newton = s.addEngine<NewtonIntegrator>();
  newton.planar = true;
  newton.gravity = Vec3(0, -9.81, -9.81);
  const double dt = 1e-4;
  s.clock.dt = dt;
  for (long n = 1; n <= 5000; ++n) {
    s.step();
    const Body& b = s.bodies[id];
    const double t = s.clock.time;
    ASSERT_EQ(b.position.z(), x0.z());
    ASSERT_EQ(b.velocity.z(), 0.0);
    ASSERT_EQ(b.angularVelocity.x(), 0.0);
    ASSERT_EQ(b.angularVelocity.y(), 0.0);
    ASSERT_EQ(b.angularVelocity.z(), 6.0);  // torque-free: the spin about z is constant
    ASSERT_EQ(b.orientation.x(), 0.0);
    ASSERT_EQ(b.orientation.y(), 0.0);
    ASSERT_LT(b.orientation.angularDistance(Quat(Eigen::AngleAxisd(6.0 * t, Vec3::UnitZ()))), 1e-10) << n;
    ASSERT_NEAR(b.position.x(), x0.x() + 1.0 * t, 1e-12);
    const double yDiscrete = x0.y() + 2.0 * t - 0.5 * 9.81 * dt * dt * static_cast<double>(n) * (n + 1.0);
    ASSERT_NEAR(b.position.y(), yDiscrete, 1e-12);
  }
}

// ---------------------------------------------------------------------------
// 4. Gravity and damping.

// Kick-drift leapfrog stores v at half steps (after a step, v = v(t - dt/2)); with
// the initial velocity read as v(-dt/2) it reproduces a uniform-acceleration
// parabola exactly, which is what a second-order method must do.
TEST_F(IntegratorGravity, FreeFallMatchesParabola) {
  CubeScene c;
  Scene& s = c.scene;
  const Vec3 x0(0.1, 0.2, 3.0), V(0.3, -0.2, 1.0), g(0, 0, -9.81);
  const int id = s.addBody(c.cube, c.material, x0);
  s.bodies[id].velocity = V;
  s.addEngine<ForceResetter>();
  auto& newton = s.addEngine<NewtonIntegrator>();
  EXPECT_EQ(newton.damping, 0.0);  // Cundall damping is off by default
  newton.gravity = g;
  const double dt = 2e-4;
  s.clock.dt = dt;
  double maxX = 0, maxV = 0;
  for (long n = 1; n <= 5000; ++n) {
    s.step();
    const double t = s.clock.time;
    const Vec3 v0 = V + 0.5 * dt * g;  // v(0) of the continuous motion
    const Vec3 x = x0 + v0 * t + 0.5 * g * t * t;
    maxX = std::max(maxX, (s.bodies[id].position - x).norm());
    maxV = std::max(maxV, (s.bodies[id].velocity - (v0 + g * (t - 0.5 * dt))).norm());
  }
  std::printf("[ figures  ] free fall over %.2f s: max |x - x(t)| = %.3g m, max |v - v(t - dt/2)| = %.3g m/s\n",
              s.clock.time, maxX, maxV);
  EXPECT_LT(maxX, 1e-11);
  EXPECT_LT(maxV, 1e-12);
}

// Shadow energy of kick-drift leapfrog on a harmonic oscillator, exactly
// invariant: E = m v_n^2 / 2 + k e_n e_{n-1} / 2 (one free body on an anchored spring).
struct ShadowEnergy {
  double prevE;
  double operator()(const SpringPair& p, double e) const {
    return 0.5 * p.mass() * p.scene.bodies[1].velocity.squaredNorm() + 0.5 * p.k * e * prevE;
  }
};

TEST_F(IntegratorDamping, OffByDefaultConservesOscillatorEnergy) {
  SpringPair p(true);
  p.scene.prepare();
  ASSERT_EQ(p.newton->damping, 0.0);
  const double omega = std::sqrt(p.k / p.mass());
  const long steps = static_cast<long>(20 * 2 * kPi / omega / p.scene.clock.dt);
  double prev = elongation(p.scene, *p.spring);
  p.scene.step();
  double e = elongation(p.scene, *p.spring);
  const double E0 = ShadowEnergy{prev}(p, e);
  double maxDev = 0;
  for (long n = 0; n < steps; ++n) {
    prev = e;
    p.scene.step();
    e = elongation(p.scene, *p.spring);
    maxDev = std::max(maxDev, std::abs(ShadowEnergy{prev}(p, e) - E0) / E0);
  }
  std::printf("[ figures  ] undamped oscillator: 20 periods, max relative shadow-energy change %.3g\n", maxDev);
  EXPECT_LT(maxDev, 1e-9);
  EXPECT_NEAR(E0, 0.5 * p.k * p.e0 * p.e0, 0.01 * 0.5 * p.k * p.e0 * p.e0);
}

// Cundall damping F -= lambda |F| sign(v): the force is (1 - lambda) k e while the
// body speeds up and (1 + lambda) k e while it slows down, so each swing keeps the
// amplitude ratio A_{i+1} / A_i = sqrt((1 - lambda) / (1 + lambda)).
TEST_F(IntegratorDamping, CundallDampingDissipatesAtClosedFormRate) {
  SpringPair p(true);
  const double lambda = 0.05;
  p.newton->damping = lambda;
  const double omega = std::sqrt(p.k / p.mass());
  p.scene.clock.dt = 2 * kPi / omega / 1000;  // fine steps: peak sampling error ~1e-5
  std::vector<double> peaks;
  double e2 = elongation(p.scene, *p.spring), e1 = e2;
  p.scene.step();
  e1 = elongation(p.scene, *p.spring);
  for (long n = 0; n < 12000; ++n) {
    p.scene.step();
    const double e = elongation(p.scene, *p.spring);
    if (std::abs(e1) >= std::abs(e) && std::abs(e1) > std::abs(e2)) peaks.push_back(std::abs(e1));
    e2 = e1;
    e1 = e;
  }
  ASSERT_GE(peaks.size(), 20u);
  const double ratio = std::sqrt((1 - lambda) / (1 + lambda));
  double maxErr = 0;
  for (std::size_t i = 1; i < peaks.size(); ++i)
    maxErr = std::max(maxErr, std::abs(peaks[i] / peaks[i - 1] / ratio - 1));
  const double overall = std::pow(peaks.back() / p.e0, 1.0 / static_cast<double>(peaks.size()));
  std::printf(
      "[ figures  ] Cundall lambda = %.2f: %zu swings, amplitude ratio per swing %.6f vs closed form %.6f, "
      "max per-swing error %.3g\n",
      lambda, peaks.size(), overall, ratio, maxErr);
  EXPECT_LT(maxErr, 5e-3);
  EXPECT_NEAR(overall / ratio, 1.0, 2e-3);
  EXPECT_LT(peaks.back(), 0.5 * p.e0);  // it really dissipates
}

// ---------------------------------------------------------------------------
// 5. Stability.

// The documented estimate (NewtonIntegrator.hpp), computed here from the body's
// fields: dt_crit = sqrt(2 / (K w)), w = 1/m + R^2 / I_min.
double expectedCritical(const Scene& s, int body, double k) {
  const Body& b = s.bodies[body];
  const double R = s.shapes[b.shape].boundingRadius();
  return std::sqrt(2.0 / (k * (1.0 / b.mass + R * R / b.inertia.minCoeff())));
}

// Exact leapfrog limit of the two-body spring: omega dt < 2 with
// omega^2 = k (1/m1 + 1/m2). A sound estimate must not exceed it.
double exactTwoBodyLimit(const Scene& s, double k) {
  return 2.0 / std::sqrt(k * (1.0 / s.bodies[0].mass + 1.0 / s.bodies[1].mass));
}

TEST_F(IntegratorStability, DtPastCriticalIsRefused) {
  SpringPair p(false);
  const CriticalTimeStep crit = criticalTimeStep(p.scene);
  EXPECT_EQ(crit.stiffness, p.k);
  EXPECT_NEAR(crit.dt / expectedCritical(p.scene, 1, p.k), 1.0, 1e-14);
  EXPECT_LE(crit.dt, exactTwoBodyLimit(p.scene, p.k));
  p.scene.clock.dt = 1.01 * crit.dt;
  const Scene& cs = p.scene;
  const std::vector<Body> before = cs.bodies;
  try {
    p.scene.prepare();
    ADD_FAILURE() << "dt past the limit was accepted";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(p.scene.step(), StabilityError);
  EXPECT_EQ(p.scene.clock.step, 0);
  EXPECT_EQ(p.scene.bodies[1].position, before[1].position);
  // Just below the limit is accepted, and the user's dt is kept.
  p.scene.clock.dt = 0.99 * crit.dt;
  EXPECT_NO_THROW(p.scene.prepare());
  EXPECT_EQ(p.scene.clock.dt, 0.99 * crit.dt);
  EXPECT_NO_THROW(p.scene.run(10));
}

TEST_F(IntegratorStability, StiffnessJumpThrowsBeforeAnyNonFiniteState) {
  SpringPair p(false);
  p.scene.run(300);  // stable at the automatic dt
  ASSERT_TRUE(allFinite(p.scene));
  ASSERT_GT(std::abs(elongation(p.scene, *p.spring)), 1e-5);
  p.spring->k *= 1e4;  // omega dt jumps 100x, far past 2: leapfrog diverges
  long thrownAt = -1;
  std::string message;
  try {
    for (int n = 0; n < 2000; ++n) {
      p.scene.step();
      ASSERT_TRUE(allFinite(p.scene)) << "non-finite state at step " << p.scene.clock.step;
    }
  } catch (const StabilityError& e) {
    thrownAt = p.scene.clock.step;
    message = e.what();
  }
  ASSERT_GE(thrownAt, 0) << "no StabilityError after the stiffness jump";
  std::printf("[ figures  ] stiffness jump x1e4 at step 300: StabilityError at step %ld: %s\n", thrownAt,
              message.c_str());
  EXPECT_LE(thrownAt, 310);
  EXPECT_NE(message.find("stability limit"), std::string::npos) << message;
  EXPECT_TRUE(allFinite(p.scene));
  for (const auto& b : p.scene.bodies) EXPECT_LT(b.position.norm(), 1.0);
}

TEST_F(IntegratorStability, AutomaticDtIsSafetyFactorTimesCritical) {
  SpringPair p(false);
  ASSERT_EQ(p.scene.clock.dt, 0.0);
  p.scene.prepare();
  const double crit = expectedCritical(p.scene, 1, p.k);
  EXPECT_NEAR(p.newton->critical().dt / crit, 1.0, 1e-14);
  EXPECT_EQ(p.newton->critical().stiffness, p.k);
  EXPECT_EQ(p.newton->critical().dt, criticalTimeStep(p.scene).dt);
  EXPECT_EQ(p.scene.clock.dt, p.newton->safetyFactor * p.newton->critical().dt);
  EXPECT_NEAR(p.scene.clock.dt / (0.3 * crit), 1.0, 1e-14);  // documented default safety 0.3
  EXPECT_LE(p.newton->critical().dt, exactTwoBodyLimit(p.scene, p.k));
  // Stable at the estimate itself (safety 1): the oscillation keeps its amplitude.
  {
    SpringPair r(false);
    r.newton->safetyFactor = 1.0;
    double maxE = 0;
    for (int n = 0; n < 2000; ++n) {
      r.scene.step();
      maxE = std::max(maxE, std::abs(elongation(r.scene, *r.spring)));
    }
    EXPECT_LE(maxE, 1.5 * r.e0);
  }
  // Another safety factor.
  SpringPair q(false);
  q.newton->safetyFactor = 0.5;
  q.scene.prepare();
  EXPECT_NEAR(q.scene.clock.dt / (0.5 * crit), 1.0, 1e-14);
  // An automatic dt follows the stiffness when the scene is prepared again.
  p.spring->k *= 100;
  p.scene.invalidate();
  p.scene.prepare();
  EXPECT_NEAR(p.scene.clock.dt / (0.3 * crit / 10), 1.0, 1e-14);
  // No stiffness anywhere and no dt: refused with a clear error.
  CubeScene c;
  c.scene.addBody(c.cube, c.material, Vec3::Zero());
  c.scene.addEngine<ForceResetter>();
  c.scene.addEngine<NewtonIntegrator>();
  EXPECT_THROW(c.scene.prepare(), std::invalid_argument);
}

// The automatic step must be stable for a real contact network, not only for one
// spring. The demo dense packing (4 x 4 x 4 sphero-cubes in face contact with
// their neighbours) with its outer shell fixed cages the 8 inner cubes. Without
// gravity, with the fixed bodies doing no work and contact damping and friction
// only dissipating, the kinetic energy can never exceed the elastic energy
// E0 = sum Kn delta^2 / 2 stored at the start in the feature pairs that touch a
// free body (delta measured here from the closest points of each listed pair).
// A run must stay under that bound (25 % slack for leapfrog's half-step
// velocities) or stop with StabilityError.
TEST(IntegratorStabilityNetwork, AutomaticDtKeepsCagedDensePackingEnergyBounded) {
  Scene s;
  buildDensePacking(s, 64, 7);
  for (int k = 0; k < 64; ++k) {
    const int i[3] = {k % 4, (k / 4) % 4, k / 16};
    bool shell = false;
    for (int a : i) shell = shell || a == 0 || a == 3;
    if (shell) s.bodies[k].fixedDofs = kDofAll;
  }
  s.prepare();
  ASSERT_EQ(s.clock.dt, s.findEngine<NewtonIntegrator>()->safetyFactor * criticalTimeStep(s).dt);  // automatic
  const double kn = ContactLaw::combine(s.materials[0], s.materials[0]).kn;
  double E0 = 0;
  long touching = 0;
  for (const auto& c : s.contacts.contacts) {
    if (s.bodies[c.body1].isFixed(kDofAll) && s.bodies[c.body2].isFixed(kDofAll)) continue;
    const double reach = s.shapes[s.bodies[c.body1].shape].sweepRadius + s.shapes[s.bodies[c.body2].shape].sweepRadius;
    for (int k = c.firstPair; k < c.firstPair + c.pairCount; ++k) {
      const FeaturePair& fp = s.contacts.pairs[k];
      const double d = featureClosestPoints(s.geometry, fp.kind, fp.first, fp.second).distance;
      if (d > 0 && d < reach) E0 += 0.5 * kn * (reach - d) * (reach - d), ++touching;
    }
  }
  ASSERT_GT(touching, 8 * 6);  // every free cube touches its six neighbours
  ASSERT_GT(E0, 0);
  double maxKE = 0;
  long maxStep = -1;
  bool reported = false;
  try {
    for (int n = 0; n < 60; ++n) {
      s.step();
      if (s.kineticEnergy() > maxKE) maxKE = s.kineticEnergy(), maxStep = n;
    }
  } catch (const StabilityError&) {
    reported = true;
  }
  std::printf(
      "[ figures  ] caged dense packing at automatic dt %.3g s (k_max %.3g N/m, %ld touching pairs): "
      "max KE %.4g J at step %ld, stored elastic energy E0 %.4g J (ratio %.3g), StabilityError: %s\n",
      s.clock.dt, criticalTimeStep(s).stiffness, touching, maxKE, maxStep, E0, maxKE / E0, reported ? "yes" : "no");
  EXPECT_TRUE(reported || maxKE <= 1.25 * E0) << "the automatic time step created energy (max KE " << maxKE
                                              << " J > stored elastic energy " << E0 << " J) without a StabilityError";
}

}  // namespace
}  // namespace dsem

// The integrator's rotation quaternion takes the sine and cosine of a half
// angle below 2^-27 as the half angle and 1, without the library call: it
// must give Eigen's Quat(AngleAxisd) to the bit, below that bound (where the
// shortcut is taken) and above it, for any axis and sign.
TEST(NewtonIntegrator, AngleAxisQuaternionHasTheBitsOfEigens) {
  using dsem::Quat, dsem::Vec3;
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  long compared = 0, differing = 0, shortcut = 0;
  for (int i = 0; i < 200000; ++i) {
    const double angle = std::ldexp(std::abs(u(rng)), -40 + static_cast<int>(i % 40));  // 2^-41 .. 2^-1
    const Vec3 axis = i % 3 == 0 ? Vec3(0, 0, u(rng) < 0 ? -1.0 : 1.0) : Vec3(u(rng), u(rng), u(rng)).normalized();
    const Quat expected(Eigen::AngleAxisd(angle, axis)), got = dsem::angleAxisQuaternion(angle, axis);
    differing += std::memcmp(expected.coeffs().data(), got.coeffs().data(), 4 * sizeof(double)) != 0;
    shortcut += 0.5 * angle < 0x1p-27;
    ++compared;
  }
  std::printf("[ figures ] %ld rotations compared, %ld through the shortcut, %ld differing\n", compared, shortcut,
              differing);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(shortcut, compared / 4);
  EXPECT_LT(shortcut, compared * 3 / 4);
}

// The planar turn's shortcut (no norm, no axis division) against the general
// rotation of the vector (0, 0, a), as the integrator computed it before:
// the same bits over the whole range of magnitudes, both signs, the edges of
// the shortcut's range and the special values.
TEST(NewtonIntegrator, PlanarRotationQuaternionHasTheBitsOfTheGeneralOne) {
  using dsem::Quat, dsem::Vec3;
  auto general = [](double a) {
    const Vec3 rotation(0, 0, a);
    const double angle = rotation.norm();
    if (angle <= 0) return Quat(Quat::Identity());
    return dsem::angleAxisQuaternion(angle, rotation / angle);
  };
  auto sameBits = [](const Quat& x, const Quat& y) {
    for (int k = 0; k < 4; ++k) {
      const double a = x.coeffs()[k], b = y.coeffs()[k];
      if (std::isnan(a) && std::isnan(b)) continue;
      if (std::memcmp(&a, &b, sizeof a) != 0) return false;
    }
    return true;
  };
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(1, 2);
  std::vector<double> angles = {0.0,
                                -0.0,
                                INFINITY,
                                -INFINITY,
                                NAN,
                                0x1p-500,
                                -0x1p-500,
                                0x1p500,
                                -0x1p500,
                                std::nextafter(0x1p-500, 0.0),
                                std::nextafter(0x1p500, INFINITY),
                                1e-300,
                                1e300};
  for (int i = 0; i < 300000; ++i) {
    const double a = std::ldexp(u(rng), -600 + static_cast<int>(i % 1200));  // 2^-600 .. 2^600
    angles.push_back(i % 2 ? a : -a);
  }
  long differing = 0, nonFinite = 0;
  for (double a : angles) {
    const Quat expected = general(a), got = dsem::planarRotationQuaternion(a);
    differing += !sameBits(expected, got);
    nonFinite += !got.coeffs().allFinite();
  }
  std::printf("[ figures ] %zu angles compared, %ld differing, %ld giving a non-finite rotation\n", angles.size(),
              differing, nonFinite);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(nonFinite, 0);  // the infinities and NaN came through, as the general code gives them
}

// The integrator's step-length test against the square root it spares, at
// and around the limit (within a few ulps of limit^2 either way), far from
// it, and at the edges: zero, subnormal and huge limits, infinities and NaN.
TEST(NewtonIntegrator, MovedTooFarAnswersAsTheSquareRoot) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.5, 2);
  long compared = 0, differing = 0, nearLimit = 0;
  auto check = [&](double squaredStep, double limit) {
    const bool expected = std::sqrt(squaredStep) > limit;
    differing += dsem::movedTooFar(squaredStep, limit) != expected;
    ++compared;
  };
  for (int i = 0; i < 200000; ++i) {
    const double limit = std::ldexp(u(rng), -560 + static_cast<int>(i % 1100));
    const double limit2 = limit * limit;
    double s = limit2;
    const int ulps = static_cast<int>(i % 9) - 4;
    for (int k = 0; k < std::abs(ulps); ++k) s = std::nextafter(s, ulps > 0 ? INFINITY : 0.0);
    check(s, limit);
    nearLimit += std::sqrt(s) > limit;
    check(limit2 * u(rng), limit);
    check(limit2 * (1 + 1e-9 * (u(rng) - 1.25)), limit);
  }
  for (double limit : {0.0, 1e-320, 1e-160, 1e150, 1e300, double(INFINITY)})
    for (double s : {0.0, 1e-320, 1e-300, 1e-12, 1.0, 1e300, double(INFINITY), double(NAN)}) check(s, limit);
  std::printf("[ figures ] %ld tests compared, %ld within a few ulps of the limit were past it, %ld differing\n",
              compared, nearLimit, differing);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(nearLimit, 0);
}
