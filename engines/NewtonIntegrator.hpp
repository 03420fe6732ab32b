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
// Time step: the stability limit of a body carrying total interaction stiffness K is
//   dt_crit = sqrt(2 / (K w)),  w = 1/m + R^2 / I_min,
// w being its inverse mass at its bounding radius R (translation and rotation
// together; in planar mode R is the in-plane radius and I_min the world I_zz,
// which for a long extruded prism allows a far larger step). By Gershgorin's theorem no mode of the linearised system
// is faster, so dt below it is stable; for two equal masses on one spring it is the exact leapfrog limit. At prepare()
// K is each body's stiffness bound summed over the engines (Engine::addStiffnessBounds; for contacts: the stiffest body
// of the present network, at least a few springs, charged to every body; for bonds: the body's own bonds), and dt_crit
// is the smallest over the moving bodies: a zero clock.dt becomes safety * dt_crit, a larger dt than dt_crit is
// refused. Every step, each body's stiffness of that step (Scene::stiffness) is checked against the same limit, so a
// network that stiffens past dt stops the run with a clear message before anything blows up.
#include "engines/Integrator.hpp"
#include "scene/Body.hpp"

#include <vector>

namespace dsem {

struct CriticalTimeStep {
  double dt = 0;         // s
  double stiffness = 0;  // N/m, the stiffness bound of the limiting body
  int body = -1;         // the limiting body
};
CriticalTimeStep criticalTimeStep(const Scene& scene);
// w = 1/m + R^2 / I at the body's bounding radius; in planar mode the in-plane
// radius and the world I_zz, since only the rotation about z moves.
double inverseMassAtSurface(const Scene& scene, const Body& body, bool planar);

// The rotation by `angle` about the unit `axis`: the bits of
// Quat(Eigen::AngleAxisd(angle, axis)), with no library call for the sine and
// cosine of a half angle below 2^-27 (NewtonIntegrator.cpp says why).
Quat angleAxisQuaternion(double angle, const Vec3& axis);

// The rotation by `angle` about z, a planar body's turn in one step: the bits
// of the general rotation of the rotation vector (0, 0, angle) (its norm as
// the angle, the vector over it as the axis), without the norm's square root
// and the axis's divisions where they are exact (NewtonIntegrator.cpp).
Quat planarRotationQuaternion(double angle);

// sqrt(squaredStep) > limit, the integrator's test of a step too long for
// stability (Eigen's norm() is the root of squaredNorm()), with the same
// answer for every input with limit >= 0 (the integrator's is positive), the
// root mostly spared.
bool movedTooFar(double squaredStep, double limit);

class NewtonIntegrator : public Integrator {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("gravity", gravity)("damping", damping)("planar", planar)("safety_factor", safetyFactor);
    f("max_step_fraction", maxStepFraction)("automatic_dt", autoDt_)("critical", critical_);
    f("inverse_mass", inverseMass_)("planar_inertia", planarInertia_);
  }

  std::string name() const override { return "NewtonIntegrator"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  Vec3 gravity = Vec3::Zero();  // m/s^2
  double damping = 0;           // Cundall non-viscous damping coefficient, 0 = off
  double safetyFactor = 0.3;    // dt = safetyFactor * dt_crit when dt is automatic
  // A body moving more than this fraction of its bounding radius in one step is
  // taken as the signature of an unstable time step.
  double maxStepFraction = 0.25;
  // Off only in the benchmark that charts the guard against the real edge
  // (bench/bench_stability_edge): no refusal of a dt past dt_crit, no
  // per-step stiffness check; the step-size check stays, as the detector of a
  // blow-up. Not saved: a scene file always runs guarded.
  bool stabilityGuard = true;

  const CriticalTimeStep& critical() const { return critical_; }

 private:
  CriticalTimeStep critical_;
  std::vector<double> inverseMass_;     // w per body, 0 for fully fixed bodies
  std::vector<double> boundingRadius_;  // per body, from its shape (prepare; not saved)
  std::vector<double> planarInertia_;   // world I_zz per body
  bool autoDt_ = false;
};

}  // namespace dsem
