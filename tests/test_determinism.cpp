// 1 and 2 OpenMP threads must give bit-identical trajectories (docs/design.md section 1:
// forces are summed in a fixed order). Each scene is built twice from the same
// seed, run under each thread count with contacts active throughout, and every
// body's state is compared bit for bit.
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/Parallel.hpp"
#include "scene/Scene.hpp"
#include "specimens/DemoScenes.hpp"
#include "tests/TestThreads.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

namespace dsem {
namespace {

using testing::ScopedForceParallel;
using testing::ScopedThreads;

int threadsInParallelRegion() {
  int n = 0;
#pragma omp parallel
  {
#pragma omp single
    n = omp_get_num_threads();
  }
  return n;
}

// Every body's position, orientation, velocity and angular velocity, and the
// per-body force and torque of the last step, as raw doubles.
std::vector<double> snapshot(const Scene& s) {
  std::vector<double> out;
  out.reserve(s.bodies.size() * 19);
  auto put = [&](const double* p, int n) { out.insert(out.end(), p, p + n); };
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    put(b.position.data(), 3);
    put(b.orientation.coeffs().data(), 4);
    put(b.velocity.data(), 3);
    put(b.angularVelocity.data(), 3);
    put(s.force[i].data(), 3);
    put(s.torque[i].data(), 3);
  }
  return out;
}

struct RunResult {
  std::vector<double> state;
  std::vector<std::vector<double>> checkpoints;  // snapshots along the run
  std::vector<long> activePairs;                 // per step
  long rebuilds = 0;
  int threadsSeen = 0;
  double dt = 0;
  double maxKineticEnergy = 0;
};

using Builder = std::function<void(Scene&)>;

// Runs `steps` steps under `threads` OpenMP threads; every `rebuildEvery` steps the
// contact list is rebuilt by hand (the parallel narrow phase) even if no body
// moved past the skin.
RunResult runWith(int threads, const Builder& build, long steps, long rebuildEvery) {
  const ScopedThreads scoped(threads);
  [[maybe_unused]] const ScopedForceParallel forceParallel;
  RunResult r;
  r.threadsSeen = threadsInParallelRegion();
  Scene scene;
  build(scene);
  auto* law = scene.findEngine<ContactLaw>();
  auto* collider = scene.findEngine<Collider>();
  if (!law || !collider) return r;
  for (long n = 0; n < steps; ++n) {
    scene.step();
    r.activePairs.push_back(law->activePairs());
    r.maxKineticEnergy = std::max(r.maxKineticEnergy, scene.kineticEnergy());
    if ((n + 1) % rebuildEvery == 0) {
      collider->rebuild(scene);
      r.checkpoints.push_back(snapshot(scene));
    }
  }
  r.state = snapshot(scene);
  r.rebuilds = collider->rebuildCount();
  r.dt = scene.clock.dt;
  return r;
}

// Reports the first body whose state differs (for a readable failure).
::testing::AssertionResult bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  if (a.empty()) return ::testing::AssertionFailure() << "empty state";
  if (std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0) return ::testing::AssertionSuccess();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0)
      return ::testing::AssertionFailure() << "first difference at body " << i / 19 << " field " << i % 19 << ": "
                                           << a[i] << " vs " << b[i] << " (diff " << a[i] - b[i] << ")";
  return ::testing::AssertionFailure() << "memcmp differs";
}

// The dense packing, 5 x 5 x 5 sphero-cubes each overlapping its neighbours, with
// the outer shell fixed: the 27 inner cubes stay caged in contact with 3-6
// neighbours each (so their force sums have up to 6 terms, where the order
// matters), and are set rattling with random velocities and spins. Restitution
// 0.9 keeps them moving. The time step is set by hand to 0.03 x the critical
// estimate, so that the test does not lean on the estimate being right (it was not
// for contact networks at 8d657cf; see
// IntegratorStabilityNetwork.AutomaticDtKeepsCagedDensePackingEnergyBounded).
constexpr int kCagedSide = 5;
void cagedDensePacking(Scene& scene) {
  buildDensePacking(scene, kCagedSide * kCagedSide * kCagedSide, 7);
  scene.materials[0].restitution = 0.9;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < static_cast<int>(scene.bodies.size()); ++k) {
    const int i[3] = {k % kCagedSide, (k / kCagedSide) % kCagedSide, k / (kCagedSide * kCagedSide)};
    Body& b = scene.bodies[k];
    bool shell = false;
    for (int a : i) shell = shell || a == 0 || a == kCagedSide - 1;
    if (shell) {
      b.fixedDofs = kDofAll;
    } else {
      b.velocity = Vec3(u(rng), u(rng), u(rng));
      b.angularVelocity = 100.0 * Vec3(u(rng), u(rng), u(rng));
    }
  }
  scene.clock.dt = 0.03 * criticalTimeStep(scene).dt;
}

// The dense packing left free, its cubes thrown at random: neighbours press in or
// pull away, so the set of touching feature pairs changes from step to step.
void thrownDensePacking(Scene& scene) {
  buildDensePacking(scene, 64, 11);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& b : scene.bodies) {
    b.velocity = 0.5 * Vec3(u(rng), u(rng), u(rng));
    b.angularVelocity = 50.0 * Vec3(u(rng), u(rng), u(rng));
  }
  scene.clock.dt = 0.03 * criticalTimeStep(scene).dt;
}

TEST(Determinism, CagedDensePackingOneAndTwoThreadsBitIdentical) {
  const int before = omp_get_max_threads();
  const long steps = 160;
  const RunResult one = runWith(1, cagedDensePacking, steps, 40);
  const RunResult two = runWith(2, cagedDensePacking, steps, 40);
  EXPECT_EQ(omp_get_max_threads(), before);  // thread count restored
  ASSERT_EQ(one.threadsSeen, 1);
  ASSERT_EQ(two.threadsSeen, 2);
  ASSERT_EQ(one.activePairs.size(), static_cast<std::size_t>(steps));
  const auto [lo, hi] = std::minmax_element(one.activePairs.begin(), one.activePairs.end());
  std::printf(
      "[ figures  ] caged packing: 125 bodies (27 free), %ld steps of %.3g s, active feature pairs "
      "%ld..%ld, max KE %.3g J\n",
      steps, one.dt, *lo, *hi, one.maxKineticEnergy);
  // Contacts carry the forces at every step: a reordered reduction would show.
  ASSERT_GT(*lo, 27 * 6);  // every free cube keeps touching its neighbours
  EXPECT_EQ(one.dt, two.dt);
  EXPECT_EQ(one.activePairs, two.activePairs);
  ASSERT_EQ(one.checkpoints.size(), two.checkpoints.size());
  for (std::size_t c = 0; c < one.checkpoints.size(); ++c)
    EXPECT_TRUE(bitIdentical(one.checkpoints[c], two.checkpoints[c])) << "checkpoint " << c;
  EXPECT_TRUE(bitIdentical(one.state, two.state));
}

TEST(Determinism, ThrownDensePackingOneAndTwoThreadsBitIdentical) {
  const long steps = 80;
  const RunResult one = runWith(1, thrownDensePacking, steps, 10);
  const RunResult two = runWith(2, thrownDensePacking, steps, 10);
  ASSERT_EQ(two.threadsSeen, 2);
  ASSERT_EQ(one.activePairs.size(), static_cast<std::size_t>(steps));
  const auto [lo, hi] = std::minmax_element(one.activePairs.begin(), one.activePairs.end());
  long changes = 0;
  for (std::size_t n = 1; n < one.activePairs.size(); ++n) changes += one.activePairs[n] != one.activePairs[n - 1];
  std::printf(
      "[ figures  ] thrown packing: 64 bodies, %ld steps of %.3g s, active feature pairs %ld..%ld, "
      "changing on %ld steps\n",
      steps, one.dt, *lo, *hi, changes);
  // Contacts open and close (0.1 um overlaps) but some are pressed at every step.
  ASSERT_GT(*lo, 8);
  ASSERT_GT(*hi, 1000);
  EXPECT_GT(changes, steps / 4);  // the contact set really evolves
  EXPECT_EQ(one.activePairs, two.activePairs);
  ASSERT_EQ(one.checkpoints.size(), two.checkpoints.size());
  for (std::size_t c = 0; c < one.checkpoints.size(); ++c)
    EXPECT_TRUE(bitIdentical(one.checkpoints[c], two.checkpoints[c])) << "checkpoint " << c;
  EXPECT_TRUE(bitIdentical(one.state, two.state));
}

// Control: the comparison is sensitive. Moving one caged body by one ulp (the size
// of a reordering error in a force sum) changes the final bits of most bodies, so
// a thread-count-dependent summation order could not pass the tests above.
TEST(Determinism, OneUlpPerturbationChangesTheBits) {
  const long steps = 160;
  const RunResult ref = runWith(1, cagedDensePacking, steps, 40);
  const RunResult perturbed = runWith(
      1,
      [](Scene& s) {
        cagedDensePacking(s);
        double& x = s.bodies[62].position.x();  // the centre body
        ASSERT_FALSE(s.bodies[62].isFixed(kDofAll));
        x = std::nextafter(x, 1.0);
      },
      steps, 40);
  ASSERT_EQ(ref.state.size(), perturbed.state.size());
  // Kinematic state only (fixed bodies never move, so only free ones can differ).
  int differing = 0;
  const int free = (kCagedSide - 2) * (kCagedSide - 2) * (kCagedSide - 2);
  for (std::size_t i = 0; i < ref.state.size(); i += 19)
    if (std::memcmp(&ref.state[i], &perturbed.state[i], 13 * sizeof(double)) != 0) ++differing;
  std::printf(
      "[ figures  ] 1-ulp shift of the centre body: %d of %d free bodies end in different bits after %ld "
      "steps\n",
      differing, free, steps);
  EXPECT_GE(differing, free / 2);
}

}  // namespace
}  // namespace dsem
