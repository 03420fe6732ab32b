#pragma once
// Bond failure (DESIGN.md section 4; paper Eq. 1 and 2). Reads the strains that
// BondStrainUpdater stored this step, so it runs after it (checked at prepare()).
// A bond over the criterion breaks for good; its faces then meet only through the
// contact law. Each break is appended to scene.bonds.breaks, in bond index order
// within a step (one thread: deterministic), with its dominant strain:
// eps_n > eps_t is a mode I (tensile) micro-crack, otherwise mode II (shear).
//
// Criteria, both strict (> 1: a bond exactly on the failure surface holds):
//   Quadratic, paper Eq. 1:  (eps_n / eps_th)^2 + (eps_t / eps_th)^2 > 1
//   Linear,    paper Eq. 2:  (|eps_n| + |eps_t|) / eps_th > 1  (the paper's choice)
// They are evaluated as eps_n^2 + eps_t^2 > eps_th^2 and |eps_n| + |eps_t| > eps_th,
// which is the same for eps_th > 0 and leaves no division to round.
//
// The linear criterion takes |eps_n|, so compression counts towards breakage just
// as tension does, as the paper writes it (and MechSys codes it): a bond can break
// under compression alone at eps_n = -eps_th, although its bond force is zero in
// compression. Such a break has eps_n < 0 <= eps_t and is recorded as mode II.
#include "engines/Engine.hpp"

namespace dsem {

enum class FailureCriterion { Linear, Quadratic };

class FailureChecker : public Engine {
 public:
  std::string name() const override { return "FailureChecker"; }
  void prepare(Scene& scene) override;
  void run(Scene& scene) override;

  // Whether a bond with these strains fails under the present criterion.
  bool exceeds(double epsN, double epsT) const;

  FailureCriterion criterion = FailureCriterion::Linear;
  double strainThreshold = 0.015;  // eps_th (paper Table 4)
};

}  // namespace dsem
