#include "engines/CmodRecorder.hpp"

#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dsem {

void CmodRecorder::setPoints(const Scene& scene, int bodyA, const Vec3& worldPointA, int bodyB, const Vec3& worldPointB,
                             const Vec3& notchNormalWorld) {
  const int n = static_cast<int>(scene.bodies.size());
  if (bodyA < 0 || bodyA >= n || bodyB < 0 || bodyB >= n || bodyA == bodyB) {
    std::ostringstream msg;
    msg << "CmodRecorder: bodyA = " << bodyA << " and bodyB = " << bodyB
        << " must be two different body indices (the scene has " << n << " bodies)";
    throw std::invalid_argument(msg.str());
  }
  const double len = notchNormalWorld.norm();
  if (!(len > 0) || !std::isfinite(len))
    throw std::invalid_argument("CmodRecorder: the notch normal must be a finite, nonzero vector");
  const Vec3 normal = notchNormalWorld / len;
  const double s0 = (worldPointB - worldPointA).dot(normal);
  // The sign convention (positive opens) rests on pB being across the notch from
  // pA along +n; points the other way round would report opening as closing.
  if (!(s0 > 0)) {
    std::ostringstream msg;
    msg << "CmodRecorder: (pB - pA) . n = " << s0
        << " m must be > 0: pA goes on the -n side of the notch, pB on the +n side";
    throw std::invalid_argument(msg.str());
  }
  const Body& a = scene.bodies[bodyA];
  const Body& b = scene.bodies[bodyB];
  bodyA_ = bodyA;
  bodyB_ = bodyB;
  anchorA_ = a.orientation.conjugate() * (worldPointA - a.position);
  anchorB_ = b.orientation.conjugate() * (worldPointB - b.position);
  normal_ = normal;
  separation0_ = s0;
  cmod_ = 0;
}

void CmodRecorder::checkOwnParameters(const Scene* scene) const {
  // The gauge is what setPoints() placed on the scene's bodies: nothing to check without them.
  if (!scene) return;
  const ParameterRules rules(*this);
  if (bodyA_ < 0 || bodyB_ < 0)
    rules.fail(bodyA_ < 0 ? "body_a" : "body_b",
               "call setPoints() before the first step (body_a = " + std::to_string(bodyA_) +
                   ", body_b = " + std::to_string(bodyB_) + ")");
  rules.bodyIndex("body_a", bodyA_, *scene);
  rules.bodyIndex("body_b", bodyB_, *scene);
  if (bodyA_ == bodyB_) rules.fail("body_a", "body_a and body_b are the same body");
  rules.finite("anchor_a", anchorA_);
  rules.finite("anchor_b", anchorB_);
  if (!normal_.allFinite() || std::abs(normal_.norm() - 1) > 1e-9) rules.fail("normal", "normal must be a unit vector");
  rules.positive("initial_separation", separation0_, "m");
  if (restored) rules.finite("cmod", cmod_);  // the state it goes on from
}

void CmodRecorder::prepare(Scene& scene) { checkParameters(&scene); }

double CmodRecorder::measure(const Scene& scene) const {
  const Body& a = scene.bodies[bodyA_];
  const Body& b = scene.bodies[bodyB_];
  const Vec3 pA = a.position + a.orientation * anchorA_;
  const Vec3 pB = b.position + b.orientation * anchorB_;
  return (pB - pA).dot(normal_) - separation0_;
}

void CmodRecorder::run(Scene& scene) { cmod_ = measure(scene); }

}  // namespace dsem
