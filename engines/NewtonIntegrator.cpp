#include "engines/NewtonIntegrator.hpp"

#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

namespace dsem {
// Quat(Eigen::AngleAxisd(angle, axis)) (Eigen 3.4: w = cos(angle / 2),
// vec = sin(angle / 2) axis), with the sine and cosine of a half angle below
// 2^-27 taken as the half angle and 1 without calling the library: they are
// the correctly rounded values (x - sin x is below half an ulp of x there,
// and 1 - cos x below half an ulp of 1), which glibc returns (tested). A
// body's half turn in one step is about 1e-8 rad on a loaded disc, and the
// call cost a few per cent of the step.
Quat angleAxisQuaternion(double angle, const Vec3& axis) {
  const double half = 0.5 * angle;
  const bool tiny = std::abs(half) < 0x1p-27;
  const double s = tiny ? half : std::sin(half), c = tiny ? 1.0 : std::cos(half);
  Quat q;
  q.w() = c;
  q.vec() = s * axis;
  return q;
}

namespace {

// Exact free rotation about body axis `axis` for time h: the body turns by
// phi = h pi_a / I_a about that axis, so body-frame angular momentum turns by -phi.
inline void rotateAboutAxis(int axis, double h, const Vec3& inertia, Vec3& pi, Quat& q) {
  const double phi = h * pi[axis] / inertia[axis];
  // One sincos of the half angle serves both the quaternion and the rotation. The
  // angle per step is tiny in practice, where a 4-term series is exact to rounding.
  const double x = 0.5 * phi, x2 = x * x;
  double ch, sh;
  if (std::abs(x) < 1e-2) {
    sh = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
    ch = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
  } else {
    ch = std::cos(x);
    sh = std::sin(x);
  }
  const double c = 1.0 - 2.0 * sh * sh, s = 2.0 * sh * ch;
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  const double pj = pi[j], pk = pi[k];
  pi[j] = c * pj + s * pk;
  pi[k] = -s * pj + c * pk;
  Quat dq;
  dq.w() = ch;
  dq.vec() = Vec3::Zero();
  dq.vec()[axis] = sh;
  q = q * dq;
}

inline Quat rotationQuaternion(const Vec3& rotation) {
  const double angle = rotation.norm();
  if (angle <= 0) return Quat::Identity();
  return angleAxisQuaternion(angle, rotation / angle);
}

}  // namespace

// rotationQuaternion(Vec3(0, 0, a)) reads the norm sqrt(0 + 0 + a^2), which is
// |a| exactly (in binary floating point the correctly rounded square root of
// a correctly rounded square gives |a| back, unless the square underflows or
// overflows), and the axis (0 / |a|, 0 / |a|, a / |a|) = (+0, +0, +-1). The
// same inputs to angleAxisQuaternion, without the square root and the two
// divisions, which held the divider for a fifth of the integrator's time.
// Outside the range where that holds (and for 0, NaN, infinity), the general
// code.
Quat planarRotationQuaternion(double angle) {
  const double magnitude = std::abs(angle);
  if (!(magnitude >= 0x1p-500 && magnitude <= 0x1p500)) return rotationQuaternion(Vec3(0, 0, angle));
  return angleAxisQuaternion(magnitude, Vec3(0, 0, angle > 0 ? 1.0 : -1.0));
}

// The root taken only near the limit: below (1 - 1e-9) limit^2 the root is
// below the limit however the square, the product and the root round, above
// (1 + 1e-9) limit^2 above it. A square that is subnormal or infinite loses
// that margin: the root then.
bool movedTooFar(double squaredStep, double limit) {
  const double limit2 = limit * limit;
  if (limit2 >= 0x1p-1000 && std::isfinite(limit2)) {
    if (squaredStep < (1 - 1e-9) * limit2) return false;
    if (squaredStep > (1 + 1e-9) * limit2) return true;
  }
  return std::sqrt(squaredStep) > limit;
}

double inverseMassAtSurface(const Scene& scene, const Body& b, bool planar) {
  const Shape& s = scene.shapes[b.shape];
  if (!planar) {
    const double R = s.boundingRadius();
    return 1.0 / b.mass + R * R / b.inertia.minCoeff();
  }
  // Planar: only the rotation about z is free, so the lever is the in-plane
  // radius and the inertia the world I_zz (both invariant under z-rotations).
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  double rxy = 0;
  for (const auto& v : s.vertices) rxy = std::max(rxy, (R * v).head<2>().norm());
  rxy += s.sweepRadius;
  const double izz = (R * b.inertia.asDiagonal() * R.transpose())(2, 2);
  return 1.0 / b.mass + rxy * rxy / izz;
}

CriticalTimeStep criticalTimeStep(const Scene& scene) {
  const NewtonIntegrator* newton = scene.findEngine<NewtonIntegrator>();
  const bool planar = newton && newton->planar;
  CriticalTimeStep c;
  // Each body's own stiffness, summed over the engines (contacts and bonds on
  // one body add up), against its own inverse mass.
  std::vector<double> perBody(scene.bodies.size(), 0.0);
  for (const auto& e : scene.engines) e->addStiffnessBounds(scene, perBody);
  c.dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    if (b.isFixed(kDofAll) || !(perBody[i] > 0)) continue;
    const double dt = std::sqrt(2.0 / (perBody[i] * inverseMassAtSurface(scene, b, planar)));
    if (dt < c.dt) c.dt = dt, c.body = static_cast<int>(i), c.stiffness = perBody[i];
  }
  return c;
}

void NewtonIntegrator::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  rules.finite("gravity", gravity);
  checkDamping(rules, "damping", damping, nullptr);
  checkTimeStepSafety(rules, "safety_factor", safetyFactor, "safetyFactor");
  rules.positive("max_step_fraction", maxStepFraction, nullptr, "maxStepFraction");
  if (!scene || !restored) return;
  rules.perBody("inverse_mass", inverseMass_.size(), *scene, "per-body arrays");
  rules.perBody("planar_inertia", planarInertia_.size(), *scene, "per-body arrays");
  for (double w : inverseMass_)
    if (!(w >= 0) || !std::isfinite(w)) rules.fail("inverse_mass", "an inverse mass is negative or not finite");
  for (double i : planarInertia_) rules.positive("planar_inertia", i);
  if (!inverseMass_.empty() && !(critical_.dt > 0)) rules.fail("critical", "the critical time step must be > 0");
}

void NewtonIntegrator::prepare(Scene& scene) {
  checkParameters(&scene);
  for (const auto& b : scene.bodies)
    if (!(b.mass > 0) || !(b.inertia.minCoeff() > 0))
      throw std::invalid_argument("every body needs mass and inertia > 0");
  const std::size_t n = scene.bodies.size();
  // Per body, read in body order by the step-size guard: a Shape's radii sit
  // on a cache line of their own.
  boundingRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) boundingRadius_[i] = scene.shapes[scene.bodies[i].shape].boundingRadius();
  if (restored && inverseMass_.size() == n && planarInertia_.size() == n && scene.clock.dt > 0) {
    // From a checkpoint: the step, the limit and the planar inertias it was run
    // with. Recomputing I_zz from the present orientations would round
    // differently, and a new automatic dt would change the trajectory.
    if (scene.clock.dt > critical_.dt) {
      std::ostringstream msg;
      msg << "time step " << scene.clock.dt << " s is past the stability limit " << critical_.dt
          << " s this scene was run with; use dt <= " << safetyFactor * critical_.dt << " s";
      throw StabilityError(msg.str());
    }
    if (scene.log) *scene.log << "time step: dt = " << scene.clock.dt << " s (as saved)\n";
    return;
  }
  critical_ = criticalTimeStep(scene);
  inverseMass_.resize(scene.bodies.size());
  // World I_zz is invariant under rotations about z: constant for a planar run.
  planarInertia_.resize(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Eigen::Matrix3d R = scene.bodies[i].orientation.toRotationMatrix();
    planarInertia_[i] = (R * scene.bodies[i].inertia.asDiagonal() * R.transpose())(2, 2);
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    inverseMass_[i] = scene.bodies[i].isFixed(kDofAll) ? 0.0 : inverseMassAtSurface(scene, scene.bodies[i], planar);

  if (scene.clock.dt <= 0 || autoDt_) {
    autoDt_ = true;
    if (!std::isfinite(critical_.dt))
      throw std::invalid_argument("cannot choose a time step: no engine reports a stiffness; set clock.dt");
    scene.clock.dt = safetyFactor * critical_.dt;
  } else if (stabilityGuard && scene.clock.dt > critical_.dt) {
    std::ostringstream msg;
    msg << "time step " << scene.clock.dt << " s is past the stability limit " << critical_.dt << " s (stiffness "
        << critical_.stiffness << " N/m on body " << critical_.body << "); use dt <= " << safetyFactor * critical_.dt
        << " s or let dsem choose it";
    throw StabilityError(msg.str());
  }
  if (scene.log) {
    *scene.log << "time step: dt = " << scene.clock.dt << " s";
    if (std::isfinite(critical_.dt))
      *scene.log << " (" << (autoDt_ ? "automatic, " : "") << scene.clock.dt / critical_.dt << " x critical "
                 << critical_.dt << " s from stiffness " << critical_.stiffness << " N/m on body " << critical_.body
                 << ")";
    *scene.log << "\n";
  }
}

void NewtonIntegrator::run(Scene& scene) {
  const double dt = scene.clock.dt;
  const long n = static_cast<long>(scene.bodies.size());
  long unstable = -1, overstiff = -1;
#pragma omp parallel for schedule(static) reduction(max : unstable, overstiff) if (n >= parallelThresholds.bodies)
  for (long i = 0; i < n; ++i) {
    Body& b = scene.bodies[i];
    // Gershgorin bound of the body's highest frequency: sufficient for stability.
    if (stabilityGuard && dt * dt * scene.stiffness[i] * inverseMass_[i] > 2.0) overstiff = std::max(overstiff, i);
    Vec3 f = scene.force[i];
    Vec3 t = scene.torque[i];
    if (damping > 0) {
      for (int k = 0; k < 3; ++k) {
        f[k] -= damping * std::abs(f[k]) * (b.velocity[k] > 0 ? 1.0 : (b.velocity[k] < 0 ? -1.0 : 0.0));
        t[k] -= damping * std::abs(t[k]) * (b.angularVelocity[k] > 0 ? 1.0 : (b.angularVelocity[k] < 0 ? -1.0 : 0.0));
      }
    }
    // Translation: kick then drift.
    Vec3 v = b.velocity;
    for (int k = 0; k < 3; ++k) {
      const bool fixed = (b.fixedDofs & (kDofX << k)) || (planar && k == 2);
      v[k] = fixed ? (planar && k == 2 && !(b.fixedDofs & kDofZ) ? 0.0 : b.prescribedVelocity[k])
                   : v[k] + dt * (f[k] / b.mass + gravity[k]);
    }
    const Vec3 x = b.position + dt * v;

    // Rotation.
    Vec3 w = b.angularVelocity;
    Quat q = b.orientation;
    const std::uint8_t rotFixed = b.fixedDofs & kDofRotation;
    if (planar) {
      w.x() = w.y() = 0;
      if (b.fixedDofs & kDofRotZ) {
        w.z() = b.prescribedAngularVelocity.z();
      } else {
        w.z() += dt * t.z() / planarInertia_[i];
      }
      q = planarRotationQuaternion(w.z() * dt) * q;
    } else if (rotFixed == 0) {
      const Eigen::Matrix3d R = q.toRotationMatrix();
      const Vec3 L = R * b.inertia.cwiseProduct(R.transpose() * w) + dt * t;  // kick
      Vec3 pi = R.transpose() * L;
      // Symmetric composition: 1(h/2) 2(h/2) 3(h) 2(h/2) 1(h/2).
      rotateAboutAxis(0, 0.5 * dt, b.inertia, pi, q);
      rotateAboutAxis(1, 0.5 * dt, b.inertia, pi, q);
      rotateAboutAxis(2, dt, b.inertia, pi, q);
      rotateAboutAxis(1, 0.5 * dt, b.inertia, pi, q);
      rotateAboutAxis(0, 0.5 * dt, b.inertia, pi, q);
      q.normalize();
      w = q * pi.cwiseQuotient(b.inertia);
    } else {
      // Partly fixed rotation: prescribed components, the free ones driven by the
      // torque through the world-frame inertia diagonal (no gyroscopic term).
      const Eigen::Matrix3d R = q.toRotationMatrix();
      const Eigen::Matrix3d Iw = R * b.inertia.asDiagonal() * R.transpose();
      for (int k = 0; k < 3; ++k)
        w[k] = (rotFixed & (kDofRotX << k)) ? b.prescribedAngularVelocity[k] : w[k] + dt * t[k] / Iw(k, k);
      q = rotationQuaternion(w * dt) * q;
    }
    q.normalize();

    const bool finite = x.allFinite() && v.allFinite() && w.allFinite() && q.coeffs().allFinite();
    if (!finite || movedTooFar((x - b.position).squaredNorm(), maxStepFraction * boundingRadius_[i])) {
      unstable = std::max(unstable, i);
      continue;  // leave this body as it was: never write a non-finite state
    }
    b.velocity = v;
    b.position = x;
    b.angularVelocity = w;
    b.orientation = q;
  }
  if (overstiff >= 0) {
    const double k = scene.stiffness[overstiff];
    std::ostringstream msg;
    msg << "time step past the stability limit at step " << scene.clock.step << " (t = " << scene.clock.time
        << " s): body " << overstiff << " now carries " << k
        << " N/m of interaction stiffness, which needs dt <= " << std::sqrt(2.0 / (k * inverseMass_[overstiff]))
        << " s, but dt = " << dt << " s — set a smaller time step (or lower the stiffness)";
    throw StabilityError(msg.str());
  }
  if (unstable >= 0) {
    std::ostringstream msg;
    msg << "unstable at step " << scene.clock.step << " (t = " << scene.clock.time << " s): body " << unstable
        << " moved more than " << maxStepFraction << " of its size in one step; the time step dt = " << dt
        << " s is past the stability limit of this scene (critical estimate " << critical_.dt
        << " s) — reduce dt or the stiffness";
    throw StabilityError(msg.str());
  }
}

}  // namespace dsem
