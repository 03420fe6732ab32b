#include "engines/StrainGaugeRecorder.hpp"

#include "engines/HistoryRecorder.hpp"
#include "engines/Integrator.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dsem {
namespace {

// The gauge through two world points, anchored in the bodies as they are now.
StrainGauge makeGauge(const Scene& scene, int bodyA, const Vec3& worldA, int bodyB, const Vec3& worldB,
                      const Vec3& axis, const char* which) {
  const int n = static_cast<int>(scene.bodies.size());
  if (bodyA < 0 || bodyA >= n || bodyB < 0 || bodyB >= n || bodyA == bodyB) {
    std::ostringstream msg;
    msg << "StrainGaugeRecorder: the " << which << " gauge's bodies " << bodyA << " and " << bodyB
        << " must be two different body indices (the scene has " << n << " bodies)";
    throw std::invalid_argument(msg.str());
  }
  const double length = (worldB - worldA).dot(axis);
  // The sign convention rests on B lying along +axis from A.
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument(std::string("StrainGaugeRecorder: the ") + which +
                                " gauge's second point must lie along +axis from its first");
  const Body& a = scene.bodies[bodyA];
  const Body& b = scene.bodies[bodyB];
  StrainGauge g;
  g.bodyA = bodyA;
  g.bodyB = bodyB;
  g.anchorA = a.orientation.conjugate() * (worldA - a.position);
  g.anchorB = b.orientation.conjugate() * (worldB - b.position);
  g.axis = axis;
  g.length0 = length;
  return g;
}

// Compression positive: the shortening of the separation over its initial length.
double strainOf(const Scene& scene, const StrainGauge& g) {
  const Body& a = scene.bodies[g.bodyA];
  const Body& b = scene.bodies[g.bodyB];
  const Vec3 pA = a.position + a.orientation * g.anchorA;
  const Vec3 pB = b.position + b.orientation * g.anchorB;
  return -((pB - pA).dot(g.axis) - g.length0) / g.length0;
}

}  // namespace

void StrainGaugeRecorder::setAxialPoints(const Scene& scene, int bodyA, const Vec3& worldA, int bodyB,
                                         const Vec3& worldB) {
  axial_ = makeGauge(scene, bodyA, worldA, bodyB, worldB, Vec3::UnitY(), "axial");
}

void StrainGaugeRecorder::setLateralPoints(const Scene& scene, int bodyA, const Vec3& worldA, int bodyB,
                                           const Vec3& worldB) {
  lateral_ = makeGauge(scene, bodyA, worldA, bodyB, worldB, Vec3::UnitX(), "lateral");
}

void StrainGaugeRecorder::checkGauge(const Scene& scene, const StrainGauge& g, const std::string& prefix) const {
  const ParameterRules rules(*this);
  const std::string bodyA = prefix + "body_a", bodyB = prefix + "body_b";
  if (g.bodyA < 0 || g.bodyB < 0)
    rules.fail(g.bodyA < 0 ? bodyA : bodyB, "set the " + prefix + "gauge's points before the first step");
  rules.bodyIndex(bodyA.c_str(), g.bodyA, scene);
  rules.bodyIndex(bodyB.c_str(), g.bodyB, scene);
  if (g.bodyA == g.bodyB) rules.fail(bodyA, bodyA + " and " + bodyB + " are the same body");
  rules.finite((prefix + "anchor_a").c_str(), g.anchorA);
  rules.finite((prefix + "anchor_b").c_str(), g.anchorB);
  if (!g.axis.allFinite() || std::abs(g.axis.norm() - 1) > 1e-9) rules.fail(prefix + "axis", "axis must be a unit vector");
  rules.positive((prefix + "length").c_str(), g.length0, "m");
}

void StrainGaugeRecorder::checkOwnParameters(const Scene* scene) const {
  // The gauges are what the set-up placed on the scene's bodies: nothing to check without them.
  if (!scene) return;
  checkGauge(*scene, axial_, "axial_");
  checkGauge(*scene, lateral_, "lateral_");
  if (!restored) return;
  const ParameterRules rules(*this);
  rules.finite("axial_strain", axialStrain_);
  rules.finite("lateral_strain", lateralStrain_);
  if (sampleAxial_.size() != sampleSteps_.size() || sampleLateral_.size() != sampleSteps_.size())
    rules.fail("sample_steps", "sample_steps, sample_axial and sample_lateral must have the same length");
  if (!std::is_sorted(sampleSteps_.begin(), sampleSteps_.end()))
    rules.fail("sample_steps", "sample_steps must be in increasing order");
}

void StrainGaugeRecorder::prepare(Scene& scene) {
  checkParameters(&scene);
  history_ = nullptr;
  int self = -1, historyAt = -1, integratorAt = -1;
  for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k) {
    Engine* e = scene.engines[k].get();
    if (e == this) self = k;
    if (auto* h = dynamic_cast<HistoryRecorder*>(e); h && !history_) history_ = h, historyAt = k;
    if (dynamic_cast<Integrator*>(e) && integratorAt < 0) integratorAt = k;
  }
  if (self < 0) return;
  // After the recorder, so that it knows whether this step has a row; before
  // the integrator, so that it reads the configuration that row describes.
  if (history_ && historyAt > self)
    throw std::invalid_argument("StrainGaugeRecorder keeps its strains with the history rows: put it after the "
                                "HistoryRecorder");
  if (integratorAt >= 0 && integratorAt < self)
    throw std::invalid_argument("StrainGaugeRecorder must run before the NewtonIntegrator (or QuasiStaticSolver)");
}

void StrainGaugeRecorder::run(Scene& scene) {
  axialStrain_ = strainOf(scene, axial_);
  lateralStrain_ = strainOf(scene, lateral_);
  lastStep_ = scene.clock.step;
  if (!history_ || history_->rows().empty() || history_->rows().back().step != scene.clock.step) return;
  if (!sampleSteps_.empty() && sampleSteps_.back() == scene.clock.step) return;
  sampleSteps_.push_back(scene.clock.step);
  sampleAxial_.push_back(axialStrain_);
  sampleLateral_.push_back(lateralStrain_);
}

bool StrainGaugeRecorder::strainsAt(long step, double& axial, double& lateral) const {
  const auto it = std::lower_bound(sampleSteps_.begin(), sampleSteps_.end(), step);
  if (it != sampleSteps_.end() && *it == step) {
    const auto k = static_cast<std::size_t>(it - sampleSteps_.begin());
    axial = sampleAxial_[k];
    lateral = sampleLateral_[k];
    return true;
  }
  if (step != lastStep_ || lastStep_ < 0) return false;
  axial = axialStrain_;
  lateral = lateralStrain_;
  return true;
}

}  // namespace dsem
