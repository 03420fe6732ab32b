#pragma once
// Crack mouth opening displacement (docs/design.md section 6): the relative
// displacement, along the notch normal, of two material points on opposite faces
// of the notch at its centre; positive when the notch opens.
//
//   cmod = (pB - pA) . n - s0,   s0 = (pB - pA) . n at setPoints()
//
// pA, pB are material points of bodyA and bodyB (stored as anchors in each body's
// frame, so they follow the bodies' translations and rotations); pA lies on the -n
// side of the notch, pB on the +n side. n is the unit normal of the notch as it
// was at set-up, kept fixed in the world frame: for the small rotations of a
// loaded disc this is the standard CMOD gauge (a clip gauge measures along its
// fixed axis). A rigid rotation theta of the whole specimen then reads
// s0 (cos theta - 1), second order, provided pA and pB face each other along n;
// a tangential offset t between them would add about t sin theta.
//
// The measure needs only the bodies' present state, so the engine may sit
// anywhere in the list; after the NewtonIntegrator it reports the new positions.
#include "scene/Body.hpp"
#include "scene/Engine.hpp"

namespace dsem {

class CmodRecorder : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("body_a", bodyA_)("body_b", bodyB_)("anchor_a", anchorA_)("anchor_b", anchorB_)("normal", normal_);
    f("initial_separation", separation0_)("cmod", cmod_);
  }

  std::string name() const override { return "CmodRecorder"; }
  // Throws std::invalid_argument when the bodies do not exist or are the same,
  // n is zero or not finite, or (pB - pA) . n <= 0 (points on the wrong sides).
  void setPoints(const Scene& scene, int bodyA, const Vec3& worldPointA, int bodyB, const Vec3& worldPointB,
                 const Vec3& notchNormalWorld);
  void prepare(Scene& scene) override;  // checks that setPoints() was called for this scene's bodies

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;                             // updates cmod()

  // CMOD of the scene as it is now (m); run() stores it.
  double measure(const Scene& scene) const;
  double cmod() const { return cmod_; }  // m, at the last run

  int bodyA() const { return bodyA_; }
  int bodyB() const { return bodyB_; }
  const Vec3& normal() const { return normal_; }
  double initialSeparation() const { return separation0_; }  // s0, m

 private:
  int bodyA_ = -1, bodyB_ = -1;
  Vec3 anchorA_ = Vec3::Zero(), anchorB_ = Vec3::Zero();  // body frames
  Vec3 normal_ = Vec3::UnitX();                           // unit, world
  double separation0_ = 0;
  double cmod_ = 0;
};

}  // namespace dsem
