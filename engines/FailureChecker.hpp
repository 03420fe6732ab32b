#pragma once
// Bond failure (docs/design.md section 4; paper Eq. 1 and 2). Reads the strains that
// BondStrainUpdater stored this step, so it runs after it (checked at prepare()).
// A bond over the criterion breaks for good; its faces then meet only through the
// contact law. Each break is appended to scene.bonds.breaks, in bond index order
// within a step (one thread: deterministic), with its dominant strain:
// eps_n > eps_t is a mode I (tensile) micro-crack, otherwise mode II (shear).
//
// Criteria, both strict (> 1: a bond exactly on the failure surface holds):
//   Quadratic, paper Eq. 1:  (eps_n / eps_th)^2 + (eps_t / eps_th)^2 > 1
//   Linear,    paper Eq. 2:  (|eps_n| + |eps_t|) / eps_th > 1  (the paper's choice)
// with eps_n read as below.
// They are evaluated as eps_n^2 + eps_t^2 > eps_th^2 and |eps_n| + |eps_t| > eps_th,
// which is the same for eps_th > 0 and leaves no division to round.
//
// Compression: by default eps_n enters as |eps_n|, as paper Eq. 2 is written
// (and docs/design.md section 4): a bond can break under compression alone, at
// eps_n = -eps_th, although its bond force is zero in compression (the contact
// law carries it). Such a break has eps_n < 0 <= eps_t and is recorded as mode II.
// With compressionCountsTowardFailure = false, eps_n enters both criteria as
// max(eps_n, 0), the strain the bond carries. That is what one version of
// MechSys, the paper's code, does (lib/dem/interacton.h, BInteracton::CalcForce
// clamps its normal strain at zero ahead of the breaking test); which one the
// paper ran is not stated. The difference is large: in a 300-cell CCNBD with the
// Table 4 parameters the clamped disc carried 16 kN with no break (its most
// strained bond at 6 % of the criterion at 3.8 kN), while the paper's Eq. 2
// crushes bonds between the notch tips and the platens and fails at 1.9 kN
// (docs/ccnbd.md).
#include "scene/Engine.hpp"

#include <stdexcept>
#include <string>

namespace dsem {

enum class FailureCriterion { Linear, Quadratic };

// The criterion's name in scene files, material files, flags and reports.
inline const char* criterionName(FailureCriterion c) { return c == FailureCriterion::Linear ? "linear" : "quadratic"; }
// The criterion a name means; false, leaving `c` alone, for any other name.
// criterionOrRefuse throws std::invalid_argument "<who> must be linear or
// quadratic: criterion '<name>' is neither" instead: the one wording of that
// refusal, for flags, material files and scene files alike.
inline bool criterionFromName(const std::string& name, FailureCriterion& c) {
  if (name == "linear")
    c = FailureCriterion::Linear;
  else if (name == "quadratic")
    c = FailureCriterion::Quadratic;
  else
    return false;
  return true;
}
inline FailureCriterion criterionOrRefuse(const std::string& name, const std::string& who) {
  FailureCriterion c = FailureCriterion::Linear;
  if (!criterionFromName(name, c))
    throw std::invalid_argument(who + " must be linear or quadratic: criterion '" + name + "' is neither");
  return c;
}

class Scene;
// Breaks bond k for good and appends the break to scene.bonds.breaks (with the
// strains it has stored, its position and its mode): what the FailureChecker
// does to each bond over the criterion, and the QuasiStaticSolver to one at a time.
void breakBond(Scene& scene, int k);

class FailureChecker : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    std::string name = criterionName(criterion);  // by name, so that an XML file says what it means
    f("criterion", name);
    criterion = criterionOrRefuse(name, "FailureChecker: criterion");
    f("eps_th", strainThreshold)("compression_counts", compressionCountsTowardFailure);
  }

  std::string name() const override { return "FailureChecker"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  // Whether a bond with these strains fails under the present criterion.
  bool exceeds(double epsN, double epsT) const;
  // The criterion's left-hand side (> 1 breaks): how close a bond is to failure.
  double ratio(double epsN, double epsT) const;
  // Largest ratio() among the intact bonds of the scene, from the strains the
  // last BondStrainUpdater run stored (0 when none is intact): how near the
  // specimen is to its next break, for progress reports. Computed on demand,
  // not in the time step.
  double worstRatio(const Scene& scene) const;

  FailureCriterion criterion = FailureCriterion::Linear;
  double strainThreshold = 0.015;  // eps_th (paper Table 4)
  bool compressionCountsTowardFailure = true;

 private:
  double countedNormalStrain(double epsN) const;
};

}  // namespace dsem
