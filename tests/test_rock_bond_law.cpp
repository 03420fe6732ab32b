// The rock bond law (engines/RockBondLaw.hpp) against closed forms:
//  - elastic: a bonded pair stretched, compressed and sheared by small
//    amounts carries Bn A u / h and Bt A s / h, compression included;
//  - one bond pulled apart quasi-statically to rupture takes work G_I A
//    (the area under its force-opening curve), and breaks in tension;
//  - one bond held in compression sigma_c and sheared peaks at
//    (c + tan(phi) sigma_c) A, takes G_II A of work beyond the friction-free
//    part, and breaks in shear;
//  - energy: over a dynamic softening run the work of the prescribed motion
//    equals the kinetic and elastic energy plus what the law dissipated;
//  - a regular (equilateral) lattice's stress under a uniform strain, with the
//    two sublattices' relative shift, is that of the closed-form E and nu;
//  - 1 and 2 threads give the same bits.
#include "TestThreads.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/RockBondLaw.hpp"
#include "scene/BondFactory.hpp"
#include "specimens/BondedExtrusion.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace dsem {
namespace {

// Two sphero-cubes along x touching on their sphero faces, as in test_bonds:
// A = (2 kH)^2, L0 = 2 kR, the band h = 2 (kH + kR) (the centroids' distance).
constexpr double kH = 1e-3, kR = 1e-4;
constexpr double kArea = 4 * kH * kH;
constexpr double kBand = 2 * (kH + kR);

RockBondLaw rockLaw() {
  RockBondLaw law;
  law.normalModulus = 30e9;
  law.tangentialModulus = 12e9;
  law.tensileStrength = 10e6;
  law.cohesion = 30e6;
  law.frictionAngleDeg = 35;
  law.fractureEnergyOpening = 40;
  law.fractureEnergySliding = 400;
  return law;
}

void bondedPair(Scene& scene) {
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  scene.addBody(shape, mat, Vec3::Zero());
  scene.addBody(shape, mat, Vec3(kBand, 0, 0));
  bondSharedFaces(scene, 0, 1, 1e-9);
}

// The bond's force on body 1 with body 2 displaced by `d` from where it was bonded.
Vec3 forceAt(Scene& scene, RockBondLaw& law, const Vec3& d) {
  scene.bodies[1].position = Vec3(kBand, 0, 0) + d;
  ForceResetter().run(scene);
  law.run(scene);
  return scene.force[0];
}

TEST(RockBondLaw, ElasticInTensionCompressionAndShear) {
  Scene scene;
  bondedPair(scene);
  RockBondLaw law = rockLaw();
  law.prepare(scene);
  ASSERT_NEAR(scene.bonds.rock[0].band, kBand, 1e-15);
  const double u = 1e-8, kn = law.normalModulus * kArea / kBand, kt = law.tangentialModulus * kArea / kBand;
  EXPECT_NEAR(forceAt(scene, law, Vec3(u, 0, 0)).x(), kn * u, 1e-9 * kn * u);
  EXPECT_NEAR(forceAt(scene, law, Vec3(-u, 0, 0)).x(), -kn * u, 1e-9 * kn * u);  // compression is carried
  const Vec3 shear = forceAt(scene, law, Vec3(0, u, 0));
  EXPECT_NEAR(shear.y(), kt * u, 1e-6 * kt * u);
  EXPECT_EQ(scene.bonds.rock[0].meanDamage(), 0.0);
  // Undamaged, the law stores as much energy as the spring's 1/2 k s^2.
  EXPECT_NEAR(law.elasticEnergy(scene), 0.5 * kt * u * u, 1e-6 * kt * u * u);
}

// Body 2 turned by a small angle about an axis through the face centre: the
// face bends (axis in its plane) with moment Bn I theta / h, I = A (2 kH)^2 / 12,
// or twists (axis along its normal) with torque Bt (I_y + I_z) theta / h; no
// net force to first order.
TEST(RockBondLaw, AFaceResistsBendingAndTwistWithItsAreaMoments) {
  constexpr double kTheta = 1e-6;
  const double inertia = kArea * (2 * kH) * (2 * kH) / 12;
  const Vec3 axes[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
  for (const Vec3& axis : axes) {
    Scene scene;
    bondedPair(scene);
    RockBondLaw law = rockLaw();
    law.prepare(scene);
    const Vec3 centre(kH + kR, 0, 0);
    const Eigen::AngleAxisd turn(kTheta, axis);
    scene.bodies[1].position = centre + turn * (Vec3(kBand, 0, 0) - centre);
    scene.bodies[1].orientation = Eigen::Quaterniond(turn) * scene.bodies[1].orientation;
    ForceResetter().run(scene);
    law.run(scene);
    const bool twist = axis == Vec3::UnitX();
    const double want = (twist ? law.tangentialModulus * 2 * inertia : law.normalModulus * inertia) * kTheta / kBand;
    // The moment about the face centre on body 1: its torque about its own
    // centre less the force's lever from there.
    const Vec3 moment = scene.torque[0] - (centre - scene.bodies[0].position).cross(scene.force[0]);
    EXPECT_NEAR(moment.dot(axis), want, 1e-4 * want) << axis.transpose();
    EXPECT_LT(scene.force[0].norm() * kH, 1e-4 * want) << axis.transpose();
  }
}

// Drives body 2 along `direction` from `start` in small steps until the bond
// breaks; returns the work of the bond's force on body 2 along the path
// (trapezoid rule), and leaves the largest force component along `direction`.
double workToRupture(Scene& scene, RockBondLaw& law, const Vec3& start, const Vec3& direction, double step,
                     double& peak) {
  double work = 0, s = 0;
  Vec3 before = -forceAt(scene, law, start);
  peak = before.dot(direction);
  for (int k = 0; k < 2000000 && !scene.bonds.bonds[0].broken; ++k) {
    s += step;
    const Vec3 now = -forceAt(scene, law, start + s * direction);
    // The bond resists: its force on body 2 points against the motion.
    work -= 0.5 * (before + now).dot(direction) * step;
    peak = std::max(peak, -now.dot(direction));
    before = now;
  }
  return work;
}

// As workToRupture, until every point of the face has softened through
// (under compression the bond then still stands, closed).
double workToSoftenThrough(Scene& scene, RockBondLaw& law, const Vec3& start, const Vec3& direction, double step,
                           double& peak) {
  double work = 0, s = 0;
  Vec3 before = -forceAt(scene, law, start);
  peak = before.dot(direction);
  auto through = [&] { return scene.bonds.bonds[0].broken || scene.bonds.rock[0].meanDamage() >= 1; };
  for (int k = 0; k < 2000000 && !through(); ++k) {
    s += step;
    const Vec3 now = -forceAt(scene, law, start + s * direction);
    work -= 0.5 * (before + now).dot(direction) * step;
    peak = std::max(peak, -now.dot(direction));
    before = now;
  }
  return work;
}

TEST(RockBondLaw, PulledToRuptureTakesTheModeIFractureEnergy) {
  Scene scene;
  bondedPair(scene);
  RockBondLaw law = rockLaw();
  law.prepare(scene);
  // Peak opening sigma_t h / Bn = 7.3e-7 m, full softening 2 G_I / sigma_t = 8e-6 m.
  double peak = 0;
  const double work = workToRupture(scene, law, Vec3::Zero(), Vec3::UnitX(), 1e-10, peak);
  ASSERT_TRUE(scene.bonds.bonds[0].broken);
  EXPECT_NEAR(peak, law.tensileStrength * kArea, 1e-3 * law.tensileStrength * kArea);
  EXPECT_NEAR(work, law.fractureEnergyOpening * kArea, 1e-3 * law.fractureEnergyOpening * kArea);
  EXPECT_NEAR(law.dissipatedEnergy(scene), law.fractureEnergyOpening * kArea, 2e-3 * law.fractureEnergyOpening * kArea);
  ASSERT_EQ(scene.bonds.breaks.size(), 1u);
  EXPECT_EQ(scene.bonds.breaks[0].mechanism, BreakMechanism::Tension);
  EXPECT_EQ(scene.bonds.breaks[0].mode, BreakMode::ModeI);
  // Broken: no force left.
  EXPECT_EQ(forceAt(scene, law, Vec3(1e-9, 0, 0)).norm(), 0.0);
}

TEST(RockBondLaw, ShearUnderCompressionPeaksAtMohrCoulomb) {
  // Up to 40 MPa the peak's elastic energy, tau_p^2 h / (2 Bt), stays below G_II.
  for (const double sigmaC : {0.0, 20e6, 40e6}) {
    Scene scene;
    bondedPair(scene);
    RockBondLaw law = rockLaw();
    law.prepare(scene);
    const double un = -sigmaC * kBand / law.normalModulus;
    double peak = 0;
    const double work = workToSoftenThrough(scene, law, Vec3(un, 0, 0), Vec3::UnitY(), 1e-10, peak);
    const double envelope = law.cohesion + std::tan(law.frictionAngleDeg * std::numbers::pi / 180) * sigmaC;
    EXPECT_NEAR(peak, envelope * kArea, 1e-3 * envelope * kArea) << sigmaC;
    EXPECT_NEAR(work, law.fractureEnergySliding * kArea, 2e-3 * law.fractureEnergySliding * kArea) << sigmaC;
    // A closed crack stays a bond while it presses on itself, and breaks,
    // in shear, once it opens.
    if (sigmaC > 0) {
      EXPECT_FALSE(scene.bonds.bonds[0].broken) << sigmaC;
      EXPECT_LT(forceAt(scene, law, Vec3(un, 3e-5, 0)).x(), 0.99 * -sigmaC * kArea) << "it carries its compression";
      forceAt(scene, law, Vec3(1e-9, 3e-5, 0));
    }
    ASSERT_TRUE(scene.bonds.bonds[0].broken) << sigmaC;
    ASSERT_EQ(scene.bonds.breaks.size(), 1u);
    EXPECT_EQ(scene.bonds.breaks[0].mechanism, BreakMechanism::Shear) << sigmaC;
  }
}

// Confined so hard that the peak's elastic energy tau_p^2 h / (2 Bt) exceeds
// G_II, the band cannot soften (it would snap back): the bond breaks at its
// peak and the work taken is that elastic energy, not G_II A.
TEST(RockBondLaw, PastTheBandLimitUnderConfinementAFaceSoftensThroughAtItsPeak) {
  Scene scene;
  bondedPair(scene);
  RockBondLaw law = rockLaw();
  law.prepare(scene);
  const double sigmaC = 60e6, un = -sigmaC * kBand / law.normalModulus;
  const double envelope = law.cohesion + std::tan(law.frictionAngleDeg * std::numbers::pi / 180) * sigmaC;
  const double peakEnergy = 0.5 * envelope * envelope / law.tangentialModulus * kBand;
  ASSERT_GT(peakEnergy, law.fractureEnergySliding);
  double peak = 0;
  const double work = workToSoftenThrough(scene, law, Vec3(un, 0, 0), Vec3::UnitY(), 1e-10, peak);
  EXPECT_NEAR(peak, envelope * kArea, 1e-3 * envelope * kArea);
  EXPECT_NEAR(work, peakEnergy * kArea, 2e-3 * peakEnergy * kArea);
}

// A free cell flung off its fixed neighbour, undamped: the kinetic energy it
// starts with is at every step its kinetic energy plus the bond's elastic
// energy plus what the softening has dissipated (leapfrog's error aside).
TEST(RockBondLaw, EnergyBalancesOverADynamicSofteningRun) {
  Scene scene;
  bondedPair(scene);
  scene.bodies[0].fixedDofs = kDofAll;
  scene.bodies[1].velocity = Vec3(1, 0.4, 0.1).normalized();
  scene.addEngine<ForceResetter>();
  RockBondLaw& law = scene.addEngine<RockBondLaw>() = rockLaw();
  auto& newton = scene.addEngine<NewtonIntegrator>();
  newton.damping = 0;
  // Leapfrog's energy error is of order (omega dt)^2: a small step keeps it
  // well below the tolerance.
  newton.safetyFactor = 0.02;
  // Flung with 5 G_II A: enough to soften through in any mix of modes.
  const double start = 5 * law.fractureEnergySliding * kArea;
  scene.bodies[1].velocity *= std::sqrt(2 * start / scene.bodies[1].mass);
  scene.prepare();
  ASSERT_NEAR(scene.kineticEnergy(), start, 1e-12 * start);
  double worst = 0, softened = 0;
  for (int k = 0; k < 20000 && !scene.bonds.bonds[0].broken; ++k) {
    scene.run(20);
    const double balance = scene.kineticEnergy() + law.elasticEnergy(scene) + law.dissipatedEnergy(scene);
    worst = std::max(worst, std::abs(balance / start - 1));
    softened = std::max(softened, scene.bonds.rock[0].meanDamage());
  }
  std::printf("[ figures  ] flung cell: worst energy misfit %.2e of %.3g J, dissipated %.3g J, broken %d\n", worst,
              start, law.dissipatedEnergy(scene), static_cast<int>(scene.bonds.bonds[0].broken));
  ASSERT_TRUE(scene.bonds.bonds[0].broken);
  EXPECT_GT(law.dissipatedEnergy(scene), 0.9 * law.fractureEnergyOpening * kArea);
  EXPECT_LT(worst, 5e-3);
}

// The kernel's bits do not depend on the thread count (OrderedReduction): a
// chain of bonded cells stretched and sheared past its peak, run on 1 and 2.
TEST(RockBondLaw, OneAndTwoThreadsGiveTheSameBits) {
  auto run = [](int threads) {
    dsem::testing::ScopedThreads scoped(threads);
    dsem::testing::ScopedForceParallel parallel;  // 39 bonds: below the threshold the loop would run serially
    Scene scene;
    const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
    const int mat = scene.addMaterial(Material{});
    constexpr int kCells = 40;
    for (int i = 0; i < kCells; ++i) scene.addBody(shape, mat, Vec3(i * kBand, 0, 0));
    for (int i = 0; i + 1 < kCells; ++i) bondSharedFaces(scene, i, i + 1, 1e-9);
    RockBondLaw law = rockLaw();
    law.prepare(scene);
    std::vector<double> out;
    for (int step = 0; step < 200; ++step) {
      for (int i = 0; i < kCells; ++i)
        scene.bodies[i].position = Vec3(i * kBand * (1 + 2e-5 * step), 1e-6 * step * std::sin(i), 0);
      ForceResetter().run(scene);
      law.run(scene);
      for (int i = 0; i < kCells; ++i) out.insert(out.end(), {scene.force[i].x(), scene.force[i].y(), scene.torque[i].z()});
    }
    out.push_back(static_cast<double>(scene.bonds.breaks.size()));
    return out;
  };
  const std::vector<double> one = run(1), two = run(2);
  EXPECT_GT(one.back(), 0);  // the run reached breaks
  EXPECT_TRUE(one == two);
}

TEST(RockBondLaw, RefusesABandPastTheCrackBandLimit) {
  Scene scene;
  bondedPair(scene);
  RockBondLaw law = rockLaw();
  // G_I = 2 J/m^2: 2 G_I Bn / sigma_t^2 = 1.2e-3 m, narrower than h = 2.2e-3 m.
  law.fractureEnergyOpening = 2;
  try {
    law.prepare(scene);
    FAIL() << "a band past the crack-band limit was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("crack-band limit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dsem

// ---------------------------------------------------------------- the regular lattice
namespace dsem {
namespace {

// Equilateral triangles of side `side` on a rows x columns patch, counter-clockwise.
TriangleMesh regularTriangles(double side, int columns, int rows) {
  TriangleMesh m;
  const double rise = side * std::sqrt(3.0) / 2;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) m.points.emplace_back(side * (i + 0.5 * (j % 2)), rise * j);
  auto at = [&](int i, int j) { return j * (columns + 1) + i; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
      if (j % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({b, d, c});
      } else {
        m.triangles.push_back({a, d, c});
        m.triangles.push_back({a, b, d});
      }
    }
  std::map<std::pair<int, int>, int> edgeOwner;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int p = m.triangles[t][k], q = m.triangles[t][(k + 1) % 3];
      const auto key = std::minmax(p, q);
      if (const auto it = edgeOwner.find(key); it != edgeOwner.end())
        m.neighbourPairs.push_back({it->second, t});
      else
        edgeOwner[key] = t;
    }
  return m;
}

// A uniform strain on the regular lattice, each cell's centroid moved
// affinely and shifted by the closed-form sublattice shift
//   s = h (1 - a) / (3 (1 + a)) sum_k (n_k . eps n_k) n_k   (n_k its outward edge normals)
// that balances every cell: the interior cells carry no net force and the
// bonds' stress, sum f (x) h n over one up and one down cell per their area,
// is that of E = 4 a Bn phi / (1 + 3 a), nu = (1 - a) / (1 + 3 a), with phi the
// bonded share of each edge's length (the erosion by r).
TEST(RockBondLaw, RegularLatticeHasTheClosedFormModuli) {
  constexpr double kSide = 2e-3, kThick = 1e-3, kSweep = 5e-5;
  const TriangleMesh mesh = regularTriangles(kSide, 8, 8);
  Scene scene;
  Material mat;
  const BondedExtrusion ex = buildBondedExtrusion(scene, mesh, kThick, kSweep, mat);
  RockBondLaw law = rockLaw();
  // The strains stay far below the strengths: elastic only.
  law.prepare(scene);
  const double a = law.tangentialModulus / law.normalModulus, h = kSide / std::sqrt(3.0);
  const double phi = scene.bonds.bonds[0].area / (kSide * kThick);
  const double E = 4 * a * law.normalModulus * phi / (1 + 3 * a), nu = (1 - a) / (1 + 3 * a);
  for (const Eigen::Matrix2d& eps : {Eigen::Matrix2d{{1e-6, 0}, {0, 0}}, Eigen::Matrix2d{{0, 0.7e-6}, {0.7e-6, 0}},
                                     Eigen::Matrix2d{{0.3e-6, 0.2e-6}, {0.2e-6, -0.5e-6}}}) {
    std::vector<Vec3> start;
    for (const Body& b : scene.bodies) start.push_back(b.position);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d d = mesh.points[mesh.triangles[t][(k + 1) % 3]] - mesh.points[mesh.triangles[t][k]];
        const Eigen::Vector2d n = Eigen::Vector2d(d.y(), -d.x()).normalized();
        sum += n.dot(eps * n) * n;
      }
      const Eigen::Vector2d shift = h * (1 - a) / (3 * (1 + a)) * sum;
      Body& b = scene.bodies[ex.particleBodies[t]];
      const Eigen::Vector2d x = start[ex.particleBodies[t]].head<2>();
      b.position.head<2>() = x + eps * x + shift;
    }
    ForceResetter().run(scene);
    law.run(scene);
    // An interior cell: its three bonds, and its net force.
    const int cell = 2 * (4 * 8 + 4);
    Eigen::Matrix2d stress = Eigen::Matrix2d::Zero();
    double scale = 0;
    for (const Bond& bd : scene.bonds.bonds) {
      if (bd.body1 != ex.particleBodies[cell] && bd.body2 != ex.particleBodies[cell]) continue;
      const Body &b1 = scene.bodies[bd.body1], &b2 = scene.bodies[bd.body2];
      const RockBondResponse r = rockBondResponse(bd, scene.bonds.rock[&bd - scene.bonds.bonds.data()], b1, b2,
                                                  law.constants());
      const Eigen::Vector2d arm = (start[bd.body2] - start[bd.body1]).head<2>();
      stress += r.force1.head<2>() * arm.transpose();
      scale = std::max(scale, r.force1.norm());
    }
    // One up and one down cell per three bonds: the area of two triangles, by B.
    stress /= (std::sqrt(3.0) / 2 * kSide * kSide) * kThick;
    const double lambda = E * nu / (1 - nu * nu), mu = E / (2 * (1 + nu));
    const Eigen::Matrix2d want = lambda * eps.trace() * Eigen::Matrix2d::Identity() + 2 * mu * eps;
    std::printf("[ figures  ] regular lattice: stress (%.5g %.5g %.5g) Pa, closed form (%.5g %.5g %.5g), net force %.2e of %.2e N\n",
                stress(0, 0), stress(1, 1), stress(0, 1), want(0, 0), want(1, 1), want(0, 1),
                scene.force[ex.particleBodies[cell]].norm(), scale);
    EXPECT_LT((stress - want).norm(), 1e-6 * want.norm());
    EXPECT_LT(scene.force[ex.particleBodies[cell]].norm(), 1e-6 * scale);
    for (std::size_t i = 0; i < start.size(); ++i) scene.bodies[i].position = start[i];
  }
}

}  // namespace
}  // namespace dsem
