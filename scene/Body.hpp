#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include "scene/Types.hpp"

namespace dsem {

// Degrees of freedom, as bit flags for Body::fixedDofs.
enum Dof : std::uint8_t {
  kDofX = 1,
  kDofY = 2,
  kDofZ = 4,
  kDofRotX = 8,
  kDofRotY = 16,
  kDofRotZ = 32,
  kDofTranslation = kDofX | kDofY | kDofZ,
  kDofRotation = kDofRotX | kDofRotY | kDofRotZ,
  kDofAll = kDofTranslation | kDofRotation,
};

// One rigid sphero-polyhedron. Its shape is stored in the body's principal frame:
// world point = position + orientation * body point.
struct Body {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();  // body frame -> world frame
  Vec3 velocity = Vec3::Zero();
  Vec3 angularVelocity = Vec3::Zero();  // world frame
  double mass = 0;
  Vec3 inertia = Vec3::Zero();  // principal moments, body frame
  int shape = -1;
  int material = -1;
  // A fixed DOF is not integrated from forces: it moves at the prescribed velocity
  // (zero unless set), like a displacement-controlled platen.
  std::uint8_t fixedDofs = 0;
  Vec3 prescribedVelocity = Vec3::Zero();
  Vec3 prescribedAngularVelocity = Vec3::Zero();  // world frame

  bool isFixed(std::uint8_t dofs) const { return (fixedDofs & dofs) == dofs; }
  // Zero when translation is fully prescribed: such a body acts as infinitely heavy.
  double inverseMass() const { return isFixed(kDofTranslation) ? 0.0 : 1.0 / mass; }
};

// How far any point within `radius` of a body's centre moves when the body turns
// from q0 to q: the chord 2 sin(theta/2) radius, and 2 sin(theta/2) = 2 |vec(q q0^-1)|.
// With the centre's own displacement it bounds every core point's motion. The
// engines use the axis-wise bound below, which is never looser.
inline double turnChord(const Quat& q, const Quat& q0, double radius) {
  return 2.0 * (q * q0.conjugate()).vec().norm() * radius;
}

// The same bound, tighter for a body long along one of its axes that turns
// about that axis (a CCNBD prism, 30 mm long and 1.5 mm across, turning about
// z in a planar run: 15 times tighter). A point p of the core (body frame)
// moves by exactly 2 |w x p|, w = vec(q0^-1 q) the turn in the body frame, and
// |w x p| <= sum_i |w_i| |e_i x p|: `axisRadii` holds, per body axis e_i, the
// largest distance of a core vertex from that axis (coreAxisRadii). The
// smaller of this and the plain chord at `radius`: both bound the motion.
inline double turnChord(const Quat& q, const Quat& q0, const Vec3& axisRadii, double radius) {
  const Vec3 w = (q0.conjugate() * q).vec();
  return 2.0 * std::min(w.norm() * radius, w.cwiseAbs().dot(axisRadii));
}

struct Material {
  double density = 2650;             // kg/m^3
  double normalStiffness = 1e7;      // Kn, N/m per contacting feature pair
  double tangentialStiffness = 1e7;  // Kt, N/m
  double restitution = 0.2;          // e in (0, 1]
  double friction = 0.3;             // Coulomb mu
};

}  // namespace dsem
