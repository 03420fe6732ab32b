#pragma once
// The whole CCNBD test as one scene (docs/design.md section 6): the bonded specimen,
// two rigid platens touching it at +-y, and the engine list that loads it:
//
//   ForceResetter, Collider, ContactLaw, BondStrainUpdater, FailureChecker,
//   PlatenLoader, CmodRecorder, HistoryRecorder, NewtonIntegrator (planar)
//
// Only the engines the test needs; planar motion because the specimen is an
// extrusion loaded in its plane (x, y and the rotation about z move).
//
// Platens: sphero-boxes whose flat face touches the specimen's extreme core
// points at exactly zero overlap (face at y = +-(max core |y| + r + r_platen)).
// Their core spans the specimen's core thickness (B - 2r) so that their edges
// meet the prisms' edges in the same planes as the prisms meet each other. Their
// sweep radius is larger than the particles' (MechSys's Brazilian test uses 5x,
// tdem/brazil_test.cpp): the interpenetration guard of the contact law trips when
// a particle core comes within half a sweep radius of the platen core, and the
// load concentrated on the few particles under a flat platen needs overlaps of
// tens of micrometres. They use the specimen's material, so the pair stiffness is
// the particles' Kn (harmonic mean of equal values).
#include "engines/FailureChecker.hpp"
#include "specimens/CcnbdSpecimen.hpp"

namespace dsem {

class Scene;
class PlatenLoader;
class CmodRecorder;
class NewtonIntegrator;
class BondStrainUpdater;
class RockBondLaw;
class HistoryRecorder;
class QuasiStaticSolver;

// How the test is solved: explicit dynamics (NewtonIntegrator), one
// equilibrium per load increment (QuasiStaticSolver), or static until the
// first break and dynamics from there (hybrid).
enum class SolutionMethod { Dynamic, Static, Hybrid };

// Which bond law the specimen's bonds follow: the paper's (Eq. 1-2: tension
// only, a strain threshold; BondStrainUpdater and FailureChecker) or the rock
// law (elastic in compression too, a tension cut-off and Mohr-Coulomb,
// softening with a fracture energy; RockBondLaw).
enum class BondLaw { Paper, Rock };
inline const char* bondLawName(BondLaw l) { return l == BondLaw::Paper ? "paper" : "rock"; }

// The rock law's strengths and fracture energies (RockBondLaw); its moduli are
// the options' Bn and Bt, per unit of the crack band.
struct RockStrength {
  double tensileStrength = 10e6;       // sigma_t, Pa
  double cohesion = 30e6;              // c, Pa
  double frictionAngleDeg = 40;        // phi, deg
  double fractureEnergyOpening = 50;   // G_I, J/m^2
  double fractureEnergySliding = 500;  // G_II, J/m^2
};

struct CcnbdSceneOptions {
  SpecimenOptions specimen;             // geometry, mesh, sweep radius, contact material
  double bondNormalModulus = 50e9;      // Bn, Pa (paper Table 4)
  double bondTangentialModulus = 10e9;  // Bt, Pa
  FailureCriterion criterion = FailureCriterion::Linear;
  double strainThreshold = 0.015;              // eps_th
  bool compressionCountsTowardFailure = true;  // paper Eq. 2 as written; see FailureChecker
  BondLaw bondLaw = BondLaw::Paper;
  RockStrength rock;  // the rock law's (bondLaw Rock)
  double strainRate = 1.0;                     // 1/s: platen closing speed / D
  double targetLoad = 0;                       // N; 0 = run to failure
  // s: the platens' speed ramps up over this time (PlatenLoader::rampTime);
  // negative: automatic, none under the paper's law (as calibrated) and two
  // wave transits of the diameter, 2 D / sqrt(Bn / density), under the rock law.
  double rampTime = -1;
  double failureDropFraction = 0.5;            // failure: load below this fraction of the peak
  double platenSweepRadiusFactor = 5;          // platen sweep radius / particle sweep radius
  // Pa/m: the platens meet the disc through a bearing strip of this stiffness
  // per unit area of the rim (bearingStripPairStiffness); 0: the disc's own
  // Kn and Kt per feature pair, as calibrated for the paper's law.
  double platenStiffness = 0;
  double timeStep = 0;                         // s; 0 = automatic (timeStepSafety x the stability limit)
  // 0.7 of the Gershgorin limit: measured to change neither the CMOD nor the
  // peak load against 0.35 (docs/ccnbd.md), and twice as fast.
  double timeStepSafety = 0.7;
  bool planar = true;
  // In planar runs, measure the feature pairs in the plane (ContactLaw::planar);
  // off: the 3D kernels, for comparison.
  bool planarContactKernels = true;
  // Cundall's non-viscous damping in the integrator (NewtonIntegrator::damping):
  // 0, the default, is the paper's model; quasi-static DEM tests often use
  // 0.1-0.4 to calm the ringing of the bond network after a burst of breaks
  // (the bonds have no dashpot, only the contacts do).
  double numericalDamping = 0;
  SolutionMethod method = SolutionMethod::Dynamic;
  // Explicit law: load pairs of level edges at the overlap-weighted mean of
  // their end points (ContactLaw::segmentMeanForcePoint, the static law's
  // point) instead of at their closest points.
  bool edgeMeanForcePoint = false;
  // Static and hybrid: platen closure / D per load increment (an increment
  // that crosses a bond's criterion is shortened to end there).
  double staticIncrementStrain = 4e-5;
  // Hybrid: hand over to dynamics when the most strained bond reaches this
  // fraction of its criterion (1: just before the first break, the default:
  // its full-size peak came within 0.3 % of the explicit run's,
  // docs/methods.md); 0: static for as long as static equilibrium
  // holds (a burst of breaks, a solve that does not converge), then dynamics.
  double handoverRatio = 1.0;
};

struct CcnbdScene {
  Specimen specimen;
  int topPlaten = -1, bottomPlaten = -1;
  PlatenLoader* loader = nullptr;
  CmodRecorder* cmod = nullptr;
  FailureChecker* failure = nullptr;
  BondStrainUpdater* bonds = nullptr;  // the paper's law (with `failure`)
  RockBondLaw* rockLaw = nullptr;      // the rock law
  HistoryRecorder* history = nullptr;
  NewtonIntegrator* integrator = nullptr;  // dynamic method
  QuasiStaticSolver* solver = nullptr;     // static and hybrid methods
};

// Builds everything into an empty scene, and records its inputs in scene.info
// (beta_deg, diameter_m, ...: what a run from a saved copy reports) (it throws std::invalid_argument, naming
// the input, for anything out of range: the specimen's checks plus the moduli,
// threshold, rate and platen factor here). The scene is not prepared.
CcnbdScene buildCcnbdScene(Scene& scene, const CcnbdSceneOptions& options);

// The ramp time the options give (rampTime, or the automatic one), s.
double platenRampTime(const CcnbdSceneOptions& options);
// length / sqrt(Bn / rho): the time a wave takes across a bonded specimen (s).
double waveTransitTime(double length, double bondNormalModulus, double density);
// The disc's: D / sqrt(Bn / rho).
double waveTransitTime(const CcnbdSceneOptions& options);

// The bearing strip (CcnbdSceneOptions::platenStiffness, k_s, Pa/m): a rim
// face of edge length `edge` pressed flat on a platen is held by
// kFlatFacePlatenPairs feature pairs (its corners on the platen's face, its
// edges on the platen's edges: tests/test_platens.cpp counts them), so that
// each pair's stiffness k_s edge B / kFlatFacePlatenPairs makes it carry k_s
// per unit of its area. `edge` is the mesh's mean cell edge, the side of the
// equilateral triangle of the mean cell area: under a flat platen the strip
// then spreads the load over the same width at every cell size, where one
// stiffness per pair concentrates it on fewer, smaller cells as the mesh is
// refined (a line load on one cell splits it as a wedge, under the platen).
constexpr int kFlatFacePlatenPairs = 18;
double bearingStripPairStiffness(double stiffnessPerArea, double edge, double thickness);
// The mean cell edge of a disc of `cells` cells (the side of the equilateral
// triangle of the mean cell area, m).
double meanCellEdge(const DiscGeometry& g, long cells);
// The platens' material: the disc's, with the Kn and Kt whose harmonic means
// with the disc's (ContactLaw::combine) are `pairNormal` and `pairNormal` Kt / Kn.
Material bearingStripMaterial(const Material& disc, double pairNormal);

// Checks every option without building anything, by the rules of the disc
// (specimens/DiscMesh.hpp), the material and the clock (scene/ParameterRules.hpp),
// each engine the test builds (Engine::checkParameters) and the test's own. A
// refusal is a ParameterError whose `field` is the option's flag name ("kn",
// "eps-th", "damping", "notch-width"), and whose message words it as the option.
void validateCcnbdSceneOptions(const CcnbdSceneOptions& options);

}  // namespace dsem
