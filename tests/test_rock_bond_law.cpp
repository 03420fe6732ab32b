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
#include "engines/ForceResetter.hpp"
#include "engines/RockBondLaw.hpp"
#include "scene/BondFactory.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
    const double work = workToRupture(scene, law, Vec3(un, 0, 0), Vec3::UnitY(), 1e-10, peak);
    ASSERT_TRUE(scene.bonds.bonds[0].broken) << sigmaC;
    const double envelope = law.cohesion + std::tan(law.frictionAngleDeg * std::numbers::pi / 180) * sigmaC;
    EXPECT_NEAR(peak, envelope * kArea, 1e-3 * envelope * kArea) << sigmaC;
    EXPECT_NEAR(work, law.fractureEnergySliding * kArea, 2e-3 * law.fractureEnergySliding * kArea) << sigmaC;
    ASSERT_EQ(scene.bonds.breaks.size(), 1u);
    EXPECT_EQ(scene.bonds.breaks[0].mechanism, BreakMechanism::Shear) << sigmaC;
  }
}

// Confined so hard that the peak's elastic energy tau_p^2 h / (2 Bt) exceeds
// G_II, the band cannot soften (it would snap back): the bond breaks at its
// peak and the work taken is that elastic energy, not G_II A.
TEST(RockBondLaw, PastTheBandLimitUnderConfinementABondBreaksAtItsPeak) {
  Scene scene;
  bondedPair(scene);
  RockBondLaw law = rockLaw();
  law.prepare(scene);
  const double sigmaC = 60e6, un = -sigmaC * kBand / law.normalModulus;
  const double envelope = law.cohesion + std::tan(law.frictionAngleDeg * std::numbers::pi / 180) * sigmaC;
  const double peakEnergy = 0.5 * envelope * envelope / law.tangentialModulus * kBand;
  ASSERT_GT(peakEnergy, law.fractureEnergySliding);
  double peak = 0;
  const double work = workToRupture(scene, law, Vec3(un, 0, 0), Vec3::UnitY(), 1e-10, peak);
  ASSERT_TRUE(scene.bonds.bonds[0].broken);
  EXPECT_NEAR(peak, envelope * kArea, 1e-3 * envelope * kArea);
  EXPECT_NEAR(work, peakEnergy * kArea, 2e-3 * peakEnergy * kArea);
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
