#include "engines/ContactLaw.hpp"

#include "scene/FeatureDistance.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dsem {

PairParameters ContactLaw::combine(const Material& a, const Material& b) {
  auto harmonic = [](double x, double y) { return x + y > 0 ? 2.0 * x * y / (x + y) : 0.0; };
  const double e = std::min(a.restitution, b.restitution);
  const double lnE = std::log(e);
  return {harmonic(a.normalStiffness, b.normalStiffness), harmonic(a.tangentialStiffness, b.tangentialStiffness),
          std::min(a.friction, b.friction), std::abs(lnE) / std::sqrt(std::numbers::pi * std::numbers::pi + lnE * lnE)};
}

void ContactLaw::prepare(Scene& scene) {
  materialCount_ = static_cast<int>(scene.materials.size());
  table_.resize(static_cast<std::size_t>(materialCount_) * materialCount_);
  for (int i = 0; i < materialCount_; ++i)
    for (int j = 0; j < materialCount_; ++j) table_[i * materialCount_ + j] = combine(scene.materials[i], scene.materials[j]);
}

double ContactLaw::stiffnessBound(const Scene& scene) const {
  double k = 0;
  for (const auto& a : scene.materials)
    for (const auto& b : scene.materials) {
      const PairParameters p = combine(a, b);
      k = std::max({k, p.kn, p.kt});
    }
  return k;
}

void ContactLaw::run(Scene& scene) {
  const WorldGeometry& g = scene.geometry;
  ContactList& list = scene.contacts;
  const long nc = static_cast<long>(list.contacts.size());
  force2_.resize(nc);
  torque1_.resize(nc);
  torque2_.resize(nc);
  active_.resize(nc);
  const double dt = scene.clock.dt;

#pragma omp parallel for schedule(static)
  for (long c = 0; c < nc; ++c) {
    const Contact& ct = list.contacts[c];
    const Body& b1 = scene.bodies[ct.body1];
    const Body& b2 = scene.bodies[ct.body2];
    const double r1 = scene.shapes[b1.shape].sweepRadius, r2 = scene.shapes[b2.shape].sweepRadius;
    const PairParameters& pp = table_[b1.material * materialCount_ + b2.material];
    FeaturePair* pairs = list.pairs.data() + ct.firstPair;

    // Pass 1: closest points, and how many feature pairs touch (for the damping share).
    // The scratch buffer only grows, so steady state allocates nothing.
    static thread_local std::vector<ClosestPoints> closest;
    if (closest.size() < static_cast<std::size_t>(ct.pairCount)) closest.resize(ct.pairCount);
    int touching = 0;
    for (int k = 0; k < ct.pairCount; ++k) {
      closest[k] = featureClosestPoints(g, pairs[k].kind, pairs[k].first, pairs[k].second);
      if (closest[k].distance < r1 + r2 && closest[k].distance > 0) ++touching;
    }
    Vec3 f2 = Vec3::Zero(), t1 = Vec3::Zero(), t2 = Vec3::Zero();
    if (touching > 0) {
      const double invMassSum = b1.inverseMass() + b2.inverseMass();
      const double mEff = invMassSum > 0 ? 1.0 / invMassSum : 0.0;
      const double damping = 2.0 * pp.dampingRatio * std::sqrt(pp.kn * mEff / touching);
      for (int k = 0; k < ct.pairCount; ++k) {
        FeaturePair& fp = pairs[k];
        const ClosestPoints& cp = closest[k];
        const double delta = r1 + r2 - cp.distance;
        if (!(delta > 0) || !(cp.distance > 0)) {
          fp.shear.setZero();  // the spring lives only while the features touch
          continue;
        }
        const Vec3 n = (cp.onSecond - cp.onFirst) / cp.distance;  // from body1 to body2
        // Contact point: middle of the overlap of the two swept spheres.
        const Vec3 point = cp.onFirst + (r1 - 0.5 * delta) * n;
        const Vec3 vRel = (b2.velocity + b2.angularVelocity.cross(point - b2.position)) -
                          (b1.velocity + b1.angularVelocity.cross(point - b1.position));
        const double vn = vRel.dot(n);
        // Tangential spring: keep it in the current tangent plane, then add the slip.
        fp.shear -= fp.shear.dot(n) * n;
        fp.shear += (vRel - vn * n) * dt;
        const double elastic = pp.kn * delta;
        const double cap = pp.friction * elastic;
        const double shearForce = pp.kt * fp.shear.norm();
        if (shearForce > cap) fp.shear *= cap / shearForce;
        const double fn = std::max(0.0, elastic - damping * vn);
        const Vec3 f = fn * n - pp.kt * fp.shear;  // on body2
        f2 += f;
        t1 -= (point - b1.position).cross(f);
        t2 += (point - b2.position).cross(f);
      }
    } else {
      for (int k = 0; k < ct.pairCount; ++k) pairs[k].shear.setZero();
    }
    force2_[c] = f2;
    torque1_[c] = t1;
    torque2_[c] = t2;
    active_[c] = touching;
  }

  // Fixed-order reduction.
  long active = 0;
  for (long c = 0; c < nc; ++c) {
    const Contact& ct = list.contacts[c];
    scene.force[ct.body1] -= force2_[c];
    scene.force[ct.body2] += force2_[c];
    scene.torque[ct.body1] += torque1_[c];
    scene.torque[ct.body2] += torque2_[c];
    active += active_[c];
  }
  activePairs_ = active;
}

}  // namespace dsem
