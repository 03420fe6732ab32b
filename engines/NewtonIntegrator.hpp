#pragma once
// Moves the bodies: leapfrog (kick–drift) in translation, second order and
// symplectic; rigid rotation by the splitting of the free rigid body into exact
// rotations about the principal axes (Dullweber, Leimkuhler & McLachlan, J. Chem.
// Phys. 107, 5840, 1997), which keeps world angular momentum exactly and energy
// to O(dt^2) without drift. Quaternions are normalised every step.
//
// Fixed DOFs move at their prescribed velocity. Optional Cundall non-viscous
// damping (off by default). Planar mode moves only x, y and the rotation about z.
// Consumes Scene::force/torque (it does not clear them: ForceResetter does).
//
// Time step: at prepare() the critical step
//   dt_crit = min over bodies sqrt(1 / (k_max (1/m + R^2 / I_min)))
// is taken from the stiffest interaction any engine can create (k_max) and each
// body's inverse mass at its bounding radius R (translation and rotation). A zero
// clock.dt becomes safety * dt_crit; a larger given dt than dt_crit is refused.
#include "engines/Engine.hpp"
#include "scene/Body.hpp"

namespace dsem {

struct CriticalTimeStep {
  double dt = 0;         // s
  double stiffness = 0;  // N/m, the k_max used
  int body = -1;         // the limiting body
};
CriticalTimeStep criticalTimeStep(const Scene& scene);

class NewtonIntegrator : public Engine {
 public:
  std::string name() const override { return "NewtonIntegrator"; }
  void prepare(Scene& scene) override;
  void run(Scene& scene) override;

  Vec3 gravity = Vec3::Zero();  // m/s^2
  double damping = 0;           // Cundall non-viscous damping coefficient, 0 = off
  bool planar = false;          // only x, y, rotation about z move
  double safetyFactor = 0.3;    // dt = safetyFactor * dt_crit when dt is automatic
  // A body moving more than this fraction of its bounding radius in one step is
  // taken as the signature of an unstable time step.
  double maxStepFraction = 0.25;

  const CriticalTimeStep& critical() const { return critical_; }

 private:
  CriticalTimeStep critical_;
  bool autoDt_ = false;
};

}  // namespace dsem
