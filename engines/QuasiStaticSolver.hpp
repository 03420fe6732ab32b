#pragma once
// The quasi-static method: takes the NewtonIntegrator's place at the end of the
// engine list and, each step, applies one load increment and solves for the
// equilibrium of every free degree of freedom (planar: x, y and the rotation
// about z of each body) instead of integrating inertia.
//
// One step:
//  1. The prescribed degrees of freedom (the platens) move by their prescribed
//     velocity times the increment's duration, clock.dt.
//  2. Newton iterations on the out-of-balance forces R(u) of the contact pairs
//     and bonds (engines/EquilibriumKernels.hpp): the consistent tangent dR/du
//     by automatic differentiation of the force law itself, assembled sparse by
//     body blocks, solved by Eigen's SparseLU. Unilateral contacts and
//     tension-only bonds are an active set that each iterate re-reads from its
//     own geometry (a semismooth Newton method); Coulomb friction is a return
//     mapping of each tangential spring from the increment's start. The kinks
//     of the law are solved smoothed over kinkWidth; where plain Newton from
//     the previous increment's rate does not converge (the first increment, a
//     break), continuation over wider kinks first, and pseudo-transient
//     damping where Newton cycles. The Collider rebuilds the contact list at a
//     converged state whenever a body has moved more than half its skin, and
//     the solve is repeated on the new list, so new feature pairs are found as
//     in a dynamic run.
//  3. Bonds break one event at a time (sequentially linear, event by event):
//     when an increment takes some bond past its criterion, the increment is
//     first shortened, by regula falsi on the worst bond's criterion, so that it
//     ends where that bond just passes (locateEvents); then the bond furthest
//     past its criterion breaks, the disc re-equilibrates at the same platen
//     position, and so on until no bond is past its criterion.
//  4. Every body is left at rest (velocity zero, so the ContactLaw of the next
//     step reads the same forces, with no dashpot and no new spring slip), and
//     clock.dt is set to the increment actually taken.
//
// Where it stops being valid it says so rather than drawing a wrong curve:
// when Newton does not converge even after the increment has been halved
// maxCuts times, or a solve after a break does not converge, or a burst of more
// than maxEventsPerIncrement breaks happens at one platen position,
// equilibrium is lost there (a snap-back, a loose particle): stopped() latches
// with stopReason(), the last converged state is kept, and the run driver
// stops (exit status 5). With handoverOnInstability it hands over instead.
//
// Hybrid (handoverRatio > 0): static until the most strained bond reaches
// handoverRatio of its criterion (1: just before the first break; the
// increment is shortened to land there), then handoverDue() latches and the run
// driver puts a NewtonIntegrator in its place (handOverToDynamics), with every
// body moving at its rate over the last increment: the quasi-static velocity
// field, so dynamics starts from equilibrium at the loading rate.
#include "engines/ContactLaw.hpp"
#include "engines/Integrator.hpp"
#include "scene/Body.hpp"
#include "scene/PlanarFeatures.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace dsem {

class Collider;
class BondStrainUpdater;
class FailureChecker;
class RockBondLaw;
struct Bond;

class QuasiStaticSolver : public Integrator {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("planar", planar)("increment_time", incrementTime)("relative_tolerance", relativeTolerance);
    f("max_iterations", maxIterations)("max_cuts", maxCuts)("locate_events", locateEvents);
    f("event_tolerance", eventTolerance)("max_events_per_increment", maxEventsPerIncrement);
    f("handover_ratio", handoverRatio)("dynamic_safety_factor", dynamicSafetyFactor)("dynamic_damping", dynamicDamping);
    f("kink_width", kinkWidth)("handover_on_instability", handoverOnInstability)("handover_reason", handoverReason_);
    f("length_scale", lengthScale_)("unknown_inertia", inertiaOfUnknown_)("stopped", stopped_);
    f("stop_reason", stopReason_)("handover_due", handoverDue_)("residual", residual_)("iterations", iterations_);
    f("solves", solves_)("events", events_)("cuts", cuts_)("rates", rate_)("turn_rates", turnRate_);
  }

  QuasiStaticSolver() { planar = true; }
  std::string name() const override { return "QuasiStaticSolver"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  double incrementTime = 0;         // s per increment; clock.dt when it is 0 (> 0 required)
  double relativeTolerance = 1e-3;  // of the largest reaction (at least 1 N): out-of-balance force allowed
  int maxIterations = 60;           // Newton iterations per solve
  int maxCuts = 6;                  // halvings of an increment that does not converge
  bool locateEvents = true;         // shorten an increment to end at the first criterion crossing
  double eventTolerance = 1e-3;     // criterion ratio window of a located event
  long maxEventsPerIncrement = 200;
  // The law's kinks (a contact's onset, a bond's tension-only normal, the
  // Coulomb cap) are solved smoothed over this width, in strain (softRamp in
  // engines/EquilibriumKernels.hpp): a bond's force then differs from the
  // explicit law's by at most Bn A kinkWidth ln 2 (0.16 N for a CCNBD bond
  // at 1e-7, whose force at 2 kN is tens of newtons), a contact pair's by Kn (r1 + r2) kinkWidth ln 2. Exactly on the
  // kinks (0) Newton cycles between active sets.
  double kinkWidth = 1e-7;  // breaks at one platen position before equilibrium counts as lost
  // Hybrid: hand over to dynamics when the worst bond reaches this fraction of
  // its criterion (0: never, the static method). The integrator that takes
  // over gets these settings:
  double handoverRatio = 0;
  // Hybrid: hand over where static equilibrium is lost (a burst of breaks, a
  // solve that does not converge) instead of stopping; the bonds broken so
  // far broke one event at a time. handoverRatio > 0 hands over earlier.
  bool handoverOnInstability = false;
  double dynamicSafetyFactor = 0.7;
  double dynamicDamping = 0;

  bool stopped() const { return stopped_; }
  const std::string& stopReason() const { return stopReason_; }
  bool handoverDue() const { return handoverDue_; }
  const std::string& handoverReason() const { return handoverReason_; }
  // The largest out-of-balance force (N, rotations as torque / lengthScale) on
  // a free body at the last converged state, and the Newton iterations, solves
  // and events so far.
  double residual() const { return residual_; }
  long iterations() const { return iterations_; }
  long solves() const { return solves_; }
  long events() const { return events_; }
  long cuts() const { return cuts_; }
  long continuations() const { return continuations_; }
  double lengthScale() const { return lengthScale_; }
  // The quasi-static velocity of body i over the last increment (m/s, rad/s about z).
  Vec3 rateOf(int i) const;
  double turnRateOf(int i) const;

 private:
  struct Start {
    std::vector<Vec3> position;
    std::vector<Quat> orientation;
  };
  enum class Solve { Converged, NotConverged, Singular };

  Solve solve(Scene& scene);        // solveOnList, rebuilding the contact list at the solution
  Solve solveOnList(Scene& scene);  // newton, then continuation if need be
  Solve newton(Scene& scene, double pseudoStep);
  double evaluate(Scene& scene, bool tangent);  // fills residual_ vector (and matrix); returns max norm
  void interactionLoads(Scene& scene, bool tangent);  // each contact's and bond's loads (and 6x6 blocks)
  void contactLoads(Scene& scene, bool tangent);
  void bondLoads(Scene& scene, bool tangent);
  void gatherResidual(const Scene& scene);              // rhs_ and the reactions, in a fixed order
  void assembleTangent(long contacts, const std::vector<Bond>& bonds);  // matrix_ from the blocks
  void moveTo(Scene& scene, double fraction);   // the increment's prescribed motion, from the start state
  void applyCorrection(Scene& scene, const Eigen::VectorXd& du, double alpha);
  void saveStart(const Scene& scene);
  void restoreStart(Scene& scene);
  void commit(Scene& scene);  // the converged state becomes the start of what follows
  double worstBond(Scene& scene, int& which);
  double worstRockBond(Scene& scene, int& which);
  void checkRockLaw(const Scene& scene);
  void refreshList(Scene& scene);
  void buildPattern(const Scene& scene);
  void stop(const std::string& why);
  // One increment of run(), at its seams.
  Solve solveAt(Scene& scene, double fraction);  // from the start state, the increment's share `fraction`
  void loseEquilibrium(const std::string& why);
  double convergedFraction(Scene& scene);
  void landInWindow(Scene& scene, double before, double low, double high, double& fraction, double& worst,
                    int& which);
  void breakOneAtATime(Scene& scene, double& worst, int& which);

  // Found at prepare().
  Collider* collider_ = nullptr;
  const BondStrainUpdater* bondEngine_ = nullptr;
  const FailureChecker* failure_ = nullptr;
  const RockBondLaw* rockLaw_ = nullptr;
  double rockModuli_[2] = {0, 0};  // the rock law's Bn, Bt (Pa)
  const ContactLaw* contactLaw_ = nullptr;
  double lengthScale_ = 1;
  double stepCap_ = INFINITY;  // m: the largest change of one unknown per Newton iteration (prepare)

  // State carried between steps (saved).
  bool stopped_ = false, handoverDue_ = false;
  std::string stopReason_, handoverReason_;
  double residual_ = 0;
  long iterations_ = 0, solves_ = 0, events_ = 0, cuts_ = 0, continuations_ = 0;
  std::vector<Vec3> rate_;        // per body, m/s
  std::vector<double> turnRate_;  // per body, rad/s

  // Scratch.
  Start start_;
  std::vector<double> turned_;  // per body: rotation about z since the start
  std::vector<int> dof_;        // per body x 3: unknown index or -1
  int unknowns_ = 0;
  PlanarFeatures features_;
  std::vector<PlanarPair> reduced_;
  std::uint64_t reducedRevision_ = ~std::uint64_t{0};
  std::uint64_t patternRevision_ = ~std::uint64_t{0};
  std::vector<Vec3> trialSprings_;                     // per listed pair
  std::vector<double> contactLoads_, contactTangent_;  // per contact: 6, 36
  std::vector<double> bondLoads_, bondTangent_;        // per bond: 6, 36
  std::vector<long> contactOffsets_, bondOffsets_;     // per contact/bond: 36 offsets into the matrix values, -1 none
  std::vector<long> diagonalOffsets_;                  // per unknown
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  bool analyzed_ = false;
  Eigen::VectorXd rhs_;
  std::vector<Eigen::Matrix3d> rotation_;  // per body, at the last evaluation
  std::vector<Vec3> reaction_;             // per body: the interaction loads (Fx, Fy, Tz)
  std::vector<PairParameters> table_;      // materials x materials
  double reactionScale_ = 0;
  static constexpr double kPlainNewton = 1e300;     // a pseudo time step so large that the damping vanishes
  std::vector<double> inertiaOfUnknown_, scratch_;  // per unknown: mass, or I_zz / lengthScale^2
  // A spring on every unknown in the tangent only (not in the forces), this
  // fraction of the stiffest: a body or rigid turn nothing holds then takes a
  // bounded step instead of an arbitrary one.
  double regularization_ = 1e-8;
  double smoothing_ = 0;   // continuation width of the kinks (strain), 0: the law itself
  bool nearKinks_ = true;  // the tangent counts pairs and bonds on the verge of touching or tension
};

// Replaces the QuasiStaticSolver of the scene by a NewtonIntegrator with its
// dynamic settings and sets every free body moving at its quasi-static rate
// (fixed ones at their prescribed velocity); the clock's step becomes automatic.
// Call between steps; the scene must be prepared again (it is invalidated).
void handOverToDynamics(Scene& scene);

}  // namespace dsem
