#pragma once
// Bond strains and bond forces (docs/design.md section 4; paper section on the DSEM
// cohesive model). For every intact bond, from the bodies' present state:
//   p1, p2  the anchors (BondFactory.hpp) in world; at rest p2 - p1 = L0 n
//   n       = (n1 - n2) / |n1 - n2|, world face normals: from body1 towards body2
//   D       = p2 - p1
//   eps_n   = (D . n - L0) / L0          tension positive, stored signed
//   t_d     = D - (D . n) n,  eps_t = |t_d| / L0
//   F       = Bn A max(eps_n, 0) n + Bt A t_d / L0   on body1, -F on body2,
// applied at (p1 + p2) / 2 with torques about each body's centre.
//
// Signs: a stretched bond has D . n > L0, so F on body1 points along +n, towards
// body2, and body2 gets -F, towards body1: the bond pulls the pair together. A
// sheared bond has t_d along the displacement of body2's anchor relative to
// body1's; body1 is pulled along t_d and body2 back against it, which resists
// the shear. The normal part is clamped at zero in compression: as in MechSys,
// compression is carried by the contact law between the faces, and a bond that
// pushed as well would count that stiffness twice. eps_n itself stays signed
// for the failure criterion (FailureChecker).
//
// Bond forces go into per-bond slots in parallel, then one thread adds them to
// the bodies in bond order: the same bits for any thread count.
#include "scene/Body.hpp"
#include "scene/Engine.hpp"
#include "scene/OrderedReduction.hpp"

#include <vector>

namespace dsem {

struct Bond;

// One bond's strains and force at the bodies' present poses (R1, R2 their
// rotation matrices), as the updater computes them; the QuasiStaticSolver
// judges its events with the same numbers.
struct BondState {
  double strainNormal, strainTangential;
  Vec3 force1;  // on body1, N
  Vec3 point;   // where it acts, world
};
BondState bondState(const Bond& bond, const Body& b1, const Body& b2, const Eigen::Matrix3d& R1,
                    const Eigen::Matrix3d& R2, double normalModulus, double tangentialModulus);

class BondStrainUpdater : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("bn", normalModulus)("bt", tangentialModulus);
  }

  std::string name() const override { return "BondStrainUpdater"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;
  // Per body, the sum over its intact bonds of max(Bn, Bt) A / L0: a bond is a
  // normal and a tangential spring on the same pair, the stiffer one sets the step.
  double stiffnessBound(const Scene& scene) const override;
  void addStiffnessBounds(const Scene& scene, std::vector<double>& perBody) const override;

  double normalModulus = 50e9;      // Bn, Pa (paper Table 4)
  double tangentialModulus = 10e9;  // Bt, Pa
  // On a processor with AVX2, compute four bonds at a time, one per lane of
  // an AVX register: lane by lane bondState's operations in the order Eigen
  // gives them, no fused multiply-add, so the same bits (tested); the
  // divisions and square roots of four bonds overlap. Off only to compare
  // against (a test, a benchmark); not saved.
  bool wideInstructions = true;
  // From this many bonds on (a disc of about 30,000 cells), each bond's
  // second body is prefetched a few bonds ahead in the AVX2 code. No effect
  // on any result; not saved.
  long prefetchFromBonds = 50000;
  // Whether the last run used the AVX2 code.
  bool wideInstructionsUsed() const { return wideInstructionsUsed_; }

 private:
  // Per bond, what it adds to its two bodies, in one stream the reduction
  // reads without the bond records (152 bytes each, over two or three lines).
  struct BondTerms {
    Vec3 force1 = Vec3::Zero();  // on body1; body2 gets -force1
    Vec3 torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
    double stiffness = 0;        // max(Bn, Bt) A / L0
    int body1 = -1, body2 = -1;  // body1 -1: broken, nothing to add
  };
  std::vector<BondTerms> terms_;
  std::vector<Eigen::Matrix3d> rotation_;  // per body, this step (the baseline code only)
  OrderedReduction reduction_;             // the parallel, fixed-order sum into the bodies
  bool wideInstructionsUsed_ = false;
};

}  // namespace dsem
