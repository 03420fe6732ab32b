#pragma once
// Contact forces on every listed feature pair (docs/design.md section 3):
//   normal      Fn = Kn delta - G (v_rel . n), never tensile;
//   tangential  incremental spring xi += v_t dt, |Kt xi| <= mu Kn delta (Coulomb);
//   damping     G chosen so that the body pair's total normal stiffness
//               (Kn times the number of its feature pairs in contact, N) with the
//               pair's effective mass has restitution e:
//               G = 2 zeta sqrt(Kn m_eff / N).
//               Dividing by sqrt(N) keeps e right when several feature pairs share
//               one impact (face on face). zeta is not the classical
//               |ln e| / sqrt(pi^2 + ln^2 e): that holds for a dashpot that may
//               pull, and with the no-tension clamp the bodies part early and
//               rebound faster (e = 0.2 would come out as 0.32). zeta solves the
//               clamped model's restitution instead (dampingRatioForRestitution).
// Pair parameters: Kn and Kt are the harmonic means 2 k1 k2 / (k1 + k2) of the two
// materials (equal materials give exactly their own value), e and mu the smaller
// of the two. This is the only place parameters are combined.
//
// A feature pair whose cores come closer than half the smaller sweep radius
// stops the run with a StabilityError: beyond that the contact normal is about
// to flip and the force would pull.
//
// Planar mode (`planar`, for planar runs of extruded bodies such as the CCNBD
// prisms): feature pairs that reduce to two dimensions (scene/PlanarFeatures.hpp)
// are measured and loaded in the plane, the rest with the 3D kernels. The same
// springs, the same forces up to rounding, at a fraction of the arithmetic.
// prepare() refuses it without a planar NewtonIntegrator. Twins, pairs that pose
// one problem in the plane, are measured once with the weight of all
// (`mergeTwins`, PlanarFeatures::mergeTwins).
//
// Pairs found apart are skipped until they could touch: after a pair is measured
// at distance d > r1 + r2, it cannot touch before its two bodies have moved by
// d - r1 - r2 relative to each other, and the law sums that motion per contact
// from step to step (`travel`), between the poses the world geometry was
// computed from. This is what spares the faces of opened bonds,
// listed at zero gap and a fraction of a micrometre apart once pulled open,
// which the Collider's rebuild-time gap cannot skip. It only leaves out pairs
// whose result would be "apart", so the forces are bit-identical with and
// without it; it follows Collider::skipDistantPairs (off: every pair is measured).
//
// Forces are computed per contact in parallel into per-contact slots, then added
// to the bodies in contact order (OrderedReduction: in parallel, each body's
// terms in the serial order): the sum, and so the trajectory, is bit-identical
// for any number of threads.
//
// Each contact's pairs are walked only as far as they could have touched since
// the list was built (walk_ below; in planar mode the slots, see held
// springs): the first run after a build, or after another engine wrote
// springs (ContactList::springEdits), walks them all.
//
// Held springs (planar mode): what the law reads of a pair at every step (its
// reduction, gap and quiet threshold: PlanarSlot, 32 bytes) and its in-plane
// spring (16 bytes, ContactList::heldSpring) sit in slots of the contact's own
// range, the pairs it walks first, in the order it visits them, the rest
// after them; twins have none. A step then streams the few lines of the pairs
// it walks, not the listed records (40 bytes each, with their reductions
// beside them and twins in between), which past the caches is where the
// time of a large disc went (docs/performance.md). The springs go back into
// the listed pairs whenever anyone reads them (ContactList::syncSprings).
// The order of visits, and with it every sum, is the one the listed records
// gave: the same bits. In planar mode the slots are the walk (walk_, order_
// and quietUntil_ below serve the 3D mode).
#include "scene/Body.hpp"
#include "scene/Engine.hpp"
#include "scene/OrderedReduction.hpp"
#include "scene/PlanarFeatures.hpp"
#include "scene/Shape.hpp"

#include <cmath>
#include <cstdint>

#include <vector>

namespace dsem {

struct PairParameters {
  double kn, kt, friction, dampingRatio;  // dampingRatio = zeta from e
};

// Restitution of a linear spring-dashpot whose force is clamped at zero, as a
// function of the damping ratio zeta; and its inverse.
double clampedRestitution(double zeta);
double dampingRatioForRestitution(double e);

// Feature pairs that touch when a shape meets a copy of itself flat on its largest
// face: how many springs one landing can switch on at once.
int faceToFaceTouchingPairs(const Shape& shape);

// Stiffness (N/m) one feature pair counts for in the time-step limit: the larger
// of Kn and Kt, raised to account for the damping's narrowing of leapfrog's limit.
double stabilityStiffness(const PairParameters& p);

// Planar mode: one pair as the law reads it at every step it walks it (held
// springs above). A body pair may list up to 65,536 pairs that are not twins
// (`rank`); buildOrder refuses more with an error that says so.
struct PlanarSlot {
  PlanarKind kind = PlanarKind::General;
  std::uint8_t weight = 1;  // PlanarPair::weight
  std::uint16_t rank = 0;   // its place in the contact's visit order
  float gap = 0;            // FeaturePair::gap
  float quietUntil = 0;     // the travel below which it cannot touch (0: measure it)
  int pair = -1;            // the listed pair (an index into ContactList::pairs)
  int v[4] = {0, 0, 0, 0};  // PlanarPair::v; a cap pair's as writeCapSlot writes them (PlanarFeatures.hpp)
};
static_assert(sizeof(PlanarSlot) == 32, "two slots a cache line");

// A contact's damping coefficient G = 2 zeta sqrt(Kn m_eff / N), kept from
// step to step: N, its feature pairs in contact, changes seldom, and the
// four divisions and the square root cost a contact about as much as
// loading two of its pairs. The same operations in the same order as from
// scratch: the same bits. m_eff is taken from the bodies' masses and fixed
// degrees of freedom when the contact list is built (ContactLaw::prepare
// and every Collider rebuild), as the sweep radii and material pair are:
// whoever changes a mass or a fixed DOF during a run prepares the scene
// again (nothing in dsem does).
struct ContactDamping {
  double twiceRatio = 0;       // 2 zeta
  double knEffectiveMass = 0;  // Kn m_eff
  int touching = 0;            // the N `coefficient` is for; 0: none yet
  double coefficient = 0;
  double of(int n) {
    if (n != touching) {
      touching = n;
      coefficient = twiceRatio * std::sqrt(knEffectiveMass / n);
    }
    return coefficient;
  }
};

class ContactLaw : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("minimum_pairs_per_body", minimumPairsPerBody);
    f.since(2, "planar", planar);  // version 1: 3D kernels only
    // Version 2 and before: the closest points, the only force point then.
    f.since(3, "segment_mean_force_point", segmentMeanForcePoint);
  }

  std::string name() const override { return "ContactLaw"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;
  double stiffnessBound(const Scene& scene) const override;

  static PairParameters combine(const Material& a, const Material& b);
  // Smallest floor of the time-step stiffness bound, in springs (see stiffnessBound).
  int minimumPairsPerBody = 4;
  bool planar = false;
  // Planar mode: measure and load twin pairs once (PlanarFeatures.hpp). Off
  // only to compare against (a test, a benchmark); not saved.
  bool mergeTwins = true;
  // Planar mode: load the touching pairs measured in the plane two at a
  // time, one per lane of an SSE2 register, lane by lane the operations of
  // one at a time: the same bits (with no fused multiply-add, as on baseline
  // x86-64), fewer instructions. Pairs on the 3D kernels are loaded one at a
  // time, and so is every pair when segmentMeanForcePoint is on. Off only to
  // compare against (a test, a benchmark); not saved. No effect where SSE2 is
  // missing.
  bool twoPairsPerRegister = true;
  // Planar mode: on a processor with AVX2, run the per-contact code (the
  // pairs' kernels and loads) compiled for it: the same SSE2 operations in
  // the three-operand encoding, and every touching pair loaded four per
  // AVX register (with twoPairsPerRegister), lane by lane the operations of
  // the baseline code. No fused multiply-add, so the same bits as x86-64's
  // baseline code, which runs elsewhere (tested), but for the sign of a NaN:
  // about 10 % of the law on a loaded disc (docs/performance.md). Off only
  // to compare against (a test, a benchmark); not saved.
  bool wideInstructions = true;
  // Whether the last run used the AVX2 code (wideInstructions).
  bool wideInstructionsUsed() const { return wideInstructionsUsed_; }
  // From this many listed feature pairs on, each contact's data (the second
  // body, its vertices and motion bounds, the contact's pair records,
  // thresholds and walk; in planar mode its walked slots and held springs
  // instead of the records) is prefetched a few contacts ahead. Past
  // the caches (a disc of 10,000 cells and more) the records are read at
  // indices the hardware prefetcher does not follow, the visit order jumping
  // between kinds, and the second body is anywhere in memory; below, every
  // line is in cache already and the prefetches only cost (docs/performance.md,
  // "Twins' springs when read, and prefetching past the caches"). No effect on
  // any result; not saved.
  long prefetchFromPairs = 400000;
  // Planar mode: load a pair of two level edges at the overlap-weighted mean of
  // its end-to-segment closest points (equilibrium::segmentForcePoints), as
  // the QuasiStaticSolver does, instead of at its closest points. The closest
  // points of two nearly parallel segments jump from one end to the other
  // when the tilt changes sign, and the torque with them; the mean is
  // continuous. Off: the law the calibration was made with
  // (docs/methods.md measures the difference); `--edge-force-point mean`.
  bool segmentMeanForcePoint = false;
  // Listed feature pairs measured in the plane at the last run (planar mode).
  long planarPairs() const { return planarPairCount_; }
  // Of those, how many are twins of an earlier pair of their contact.
  long twinPairs() const { return twinPairCount_; }
  // Feature pairs in contact (delta > 0) at the last run.
  long activePairs() const { return activePairs_; }
  // Listed feature pairs left out at the last run because they were measured
  // apart and their bodies have not moved enough since (see above).
  long quietPairs() const { return quietPairs_; }
  // Touching pairs loaded two or four per register at the last run, and how
  // many of them slid (twoPairsPerRegister, wideInstructions).
  long pairedLoads() const { return pairedLoads_; }
  long pairedSliding() const { return pairedSliding_; }
  // Whether the last run prefetched (prefetchFromPairs).
  bool prefetched() const { return prefetched_; }

 private:
  std::vector<PairParameters> table_;  // materials x materials
  std::vector<double> stiffest_;       // max(kn, kt) per material pair
  int materialCount_ = 0;
  // Per contact, what it adds to its two bodies, on two cache lines of one
  // stream (written by the measure, read by the reduction).
  struct ContactTerms {
    Vec3 force2 = Vec3::Zero();  // on body2; body1 gets -force2
    Vec3 torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
    double stiffness = 0;  // its pairs' share of the time-step bound
  };
  std::vector<ContactTerms> terms_;
  long activePairs_ = 0;
  long quietPairs_ = 0;
  long pairedLoads_ = 0, pairedSliding_ = 0;
  bool prefetched_ = false;
  bool wideInstructionsUsed_ = false;
  // Quiet-pair bookkeeping: the poses at the last run, the bound on relative
  // motion summed per contact since the contact list was built, and per pair the
  // travel below which it cannot touch (0: measure it).
  std::vector<Vec3> lastPosition_;
  std::vector<Quat> lastOrientation_;
  // Per body, on one cache line: a contact's second body is anywhere in memory.
  struct alignas(64) BodyStep {
    Vec3 move = Vec3::Zero();  // translation since the last run
    double turn = 0;           // bound on a core point's turn since the last run
    double scale = 0;          // |x| + core radius, the scale kernels round at
  };
  std::vector<BodyStep> bodyStep_;
  std::vector<TurnRadii> shapeRadii_;  // per shape, for BodyStep::turn (filled by prepare())
  // Per contact, from its bodies' shapes and materials when the list was
  // built: read in contact order, where the shapes would be read anywhere.
  struct ContactConstants {
    double r1 = 0, r2 = 0;  // sweep radii
    int parameters = 0;     // index into table_ and stiffest_
    ContactDamping damping;
  };
  std::vector<ContactConstants> contactConstants_;
  std::vector<double> travel_;     // per contact
  std::vector<float> quietUntil_;  // per listed pair (not planar)
  PlanarFeatures planarFeatures_;
  static constexpr std::uint64_t kNoRevision = ~std::uint64_t{0};
  long planarPairCount_ = 0;
  long twinPairCount_ = 0;
  std::uint64_t travelRevision_ = kNoRevision;  // the contact list revision travel_ belongs to
  // The order pairs are visited in, per contact: by kind; twins are not
  // visited (ContactList::syncSprings). Planar mode keeps it in the slots
  // (PlanarSlot::rank) and order_, walk_ and quietUntil_ stay empty.
  std::vector<int> order_;      // per listed pair slot: an index within its contact
  std::vector<int> evaluable_;  // per contact: how many of its slots order_ fills (its pairs but the twins)
  std::uint64_t orderRevision_ = kNoRevision;
  bool orderPlanar_ = false;  // the planar setting order_ was built for
  // The pairs the law walks, per contact: those of order_ before the twins
  // whose gap is within the largest slack the contact has had since the list
  // was built, in order_'s order (twins are never walked:
  // ContactList::syncSprings). A pair past it has not been near
  // enough to touch since the first run after the build, which walks every
  // pair and releases the springs of those apart: nothing to measure or to
  // release. The walk is redone when the bound passes the next gap left out.
  std::vector<int> walk_;           // per listed pair (a contact's walk at its firstPair)
  std::vector<int> walkEvaluable_;  // per contact: walked pairs
  std::vector<double> walkBound_;   // per contact: the slack walked to, INFINITY before the first run
  std::vector<double> nextGap_;     // per contact: the smallest gap left out of the walk
  // The parallel, fixed-order sum of the contacts' terms into the bodies.
  OrderedReduction reduction_;
  struct alignas(64) ThreadTally {  // a line each: no false sharing
    long active = 0, quiet = 0, deepContact = -1, paired = 0, pairedSliding = 0;
    double deepest = 0;  // the overlap ratio of deepContact
  };
  std::vector<ThreadTally> tally_;  // per thread
  // What run() hands the per-contact code (ContactLaw.cpp), and that code
  // over one thread's share of the contacts: compiled for x86-64's baseline,
  // and in planar mode for processors with AVX2 (wideInstructions).
  struct RunInputs;
  template <bool fourPerRegister>
  void measureContacts(const RunInputs& in, long begin, long end, ThreadTally& mine);
  void measureContactsBaseline(const RunInputs& in, long begin, long end, ThreadTally& mine);
  void measureContactsAvx2(const RunInputs& in, long begin, long end, ThreadTally& mine);
  void buildOrder(Scene& scene);
  void selectWalk(Scene& scene, long contact, double bound);
  // The walk of the first run after a build: every pair (and walkBound_ reset).
  void walkEverything(Scene& scene);
  std::uint64_t walkSpringEdits_ = 0;  // ContactList::springEdits the walk was chosen at
  // Planar mode: per listed pair slot, the slots of each contact's range
  // (held springs above); per contact, whether any of its pairs keeps the 3D
  // kernels (then its listed records are read, and prefetched, as well).
  std::vector<PlanarSlot> slots_;
  std::vector<char> contactHasGeneral_;
  std::vector<int> generalBodies_;     // the bodies of those contacts, sorted (their normals are turned each run)
  std::uint64_t slotSpringEdits_ = 0;  // ContactList::springEdits the held springs were taken up at
  // A contact's slots in visit order again, the walked ones (gap <= bound)
  // first; with `gather`, their springs taken up from the listed pairs.
  void arrangeSlots(Scene& scene, long contact, double bound, bool gather);
  void updateTravel(const Scene& scene);
};

}  // namespace dsem
