#pragma once
// The two strain gauges of a uniaxial compression test (ISRM): an axial pair
// of material points on the loading axis and a lateral pair across it. Each
// gauge's strain is the change of its points' separation along its fixed world
// axis over the separation at set-up, in the rock-mechanics convention,
// COMPRESSION POSITIVE for both:
//
//   axial   = -((pB - pA) . y - L0) / L0   > 0 as the specimen shortens
//   lateral = -((qB - qA) . x - W0) / W0   < 0 as it bulges
//
// so Young's modulus is d stress / d axial and Poisson's ratio
// -d lateral / d axial. The points are anchored in their bodies' frames, as the
// CmodRecorder's are, so they follow translation and rotation.
//
// It reads the positions every step (four bodies: cheap) and keeps the strains
// of each step the HistoryRecorder keeps a row for, so history.csv can carry
// them beside the load (apps/SceneRun). For that it runs after the
// HistoryRecorder and before the integrator (checked at prepare()): a sample
// then describes the configuration its row does.
#include "scene/Body.hpp"
#include "scene/Engine.hpp"

#include <vector>

namespace dsem {

class HistoryRecorder;

// One pair of material points and the axis their separation is read along.
struct StrainGauge {
  int bodyA = -1, bodyB = -1;
  Vec3 anchorA = Vec3::Zero(), anchorB = Vec3::Zero();  // body frames
  Vec3 axis = Vec3::UnitY();                            // unit, world
  double length0 = 0;                                   // (pB - pA) . axis at set-up, m
};

class StrainGaugeRecorder : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    gaugeFields(f, "axial_", axial_);
    gaugeFields(f, "lateral_", lateral_);
    f("axial_strain", axialStrain_)("lateral_strain", lateralStrain_)("last_step", lastStep_);
    f("sample_steps", sampleSteps_);
    f("sample_axial", sampleAxial_)("sample_lateral", sampleLateral_);
  }

  std::string name() const override { return "StrainGaugeRecorder"; }
  // The axial gauge: pA below pB on the loading axis (y). Throws
  // std::invalid_argument for bad body indices or pB not above pA.
  void setAxialPoints(const Scene& scene, int bodyA, const Vec3& worldA, int bodyB, const Vec3& worldB);
  // The lateral gauge: qA at -x, qB at +x. The same checks along x.
  void setLateralPoints(const Scene& scene, int bodyA, const Vec3& worldA, int bodyB, const Vec3& worldB);
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  double axialStrain() const { return axialStrain_; }      // at the last run, compression positive
  double lateralStrain() const { return lateralStrain_; }  // at the last run, compression positive
  const StrainGauge& axialGauge() const { return axial_; }
  const StrainGauge& lateralGauge() const { return lateral_; }

  // The strains at `step`: those kept with the history row of that step, or
  // the last measured when `step` is the last step run (the row a run appends
  // when it stops between rows). False when there are none for that step.
  bool strainsAt(long step, double& axial, double& lateral) const;

 private:
  template <class Fields>
  static void gaugeFields(Fields& f, const std::string& prefix, StrainGauge& g) {
    f((prefix + "body_a").c_str(), g.bodyA)((prefix + "body_b").c_str(), g.bodyB);
    f((prefix + "anchor_a").c_str(), g.anchorA)((prefix + "anchor_b").c_str(), g.anchorB);
    f((prefix + "axis").c_str(), g.axis)((prefix + "length").c_str(), g.length0);
  }
  void checkGauge(const Scene& scene, const StrainGauge& g, const std::string& prefix) const;

  StrainGauge axial_, lateral_;
  double axialStrain_ = 0, lateralStrain_ = 0;
  long lastStep_ = -1;             // the step the two strains above were measured at; -1 before
  std::vector<long> sampleSteps_;  // the history rows' steps, increasing
  std::vector<double> sampleAxial_, sampleLateral_;
  const HistoryRecorder* history_ = nullptr;  // found at prepare()
};

}  // namespace dsem
