// The automatic time step in planar mode (in-plane lever, world I_zz) is stable
// on a bonded sphero-prism specimen: with the bodies given random in-plane
// velocities and no external work, energy can only be exchanged or dissipated,
// so the kinetic energy may never exceed its initial value by more than the
// leapfrog shadow-energy wiggle. An unstable step grows it exponentially.
#include "engines/BondStrainUpdater.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdSpecimen.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace dsem {
namespace {

TEST(PlanarSpecimen, AutomaticTimeStepIsStableAndMuchLargerThanIn3D) {
  Scene scene;
  SpecimenOptions options;
  options.mesh.targetCells = 300;
  const Specimen specimen = buildCcnbdSpecimen(scene, options);
  scene.addEngine<ForceResetter>();
  scene.addEngine<Collider>();
  scene.addEngine<ContactLaw>();
  scene.addEngine<BondStrainUpdater>();
  auto& newton = scene.addEngine<NewtonIntegrator>();
  newton.planar = true;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1e-3);
  for (int b : specimen.particleBodies) {
    scene.bodies[b].velocity = Vec3(g(rng), g(rng), 0);
    scene.bodies[b].angularVelocity = Vec3(0, 0, 1e3 * g(rng));
  }
  scene.prepare();
  const double planarDt = scene.clock.dt;
  const double ek0 = scene.kineticEnergy();
  double maxEk = ek0;
  for (int s = 0; s < 3000; ++s) {
    scene.step();
    maxEk = std::max(maxEk, scene.kineticEnergy());
  }
  // The same specimen integrated in 3D: the long prisms' in-plane-axis rotations
  // (lever ~B/2) would set the step.
  newton.planar = false;
  scene.clock.dt = 0;
  scene.invalidate();
  scene.prepare();
  const double spatialDt = scene.clock.dt;
  std::printf("[ figures  ] planar dt %.3g s vs 3D dt %.3g s (x%.1f); max Ek / Ek0 over 3000 steps = %.4f\n", planarDt,
              spatialDt, planarDt / spatialDt, maxEk / ek0);
  EXPECT_LT(maxEk, 1.05 * ek0);
  EXPECT_GT(planarDt, 5 * spatialDt);
}

}  // namespace
}  // namespace dsem
