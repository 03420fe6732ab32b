#pragma once
// The ISRM uniaxial compression test as one scene: the bonded prism
// (specimens/UcsSpecimen), two rigid platens on its end faces, and
//
//   ForceResetter, Collider, ContactLaw, the bond law's engines, PlatenLoader,
//   HistoryRecorder, StrainGaugeRecorder, NewtonIntegrator (planar)
//
// as the CCNBD scene has them (specimens/CcnbdScene.hpp), the CMOD gauge
// replaced by the axial and lateral strain gauges. The platens are that
// scene's: sphero-boxes facing the extreme core points (a gap of r / 1000),
// sweep radius platenSweepRadiusFactor x r, the specimen's material, moving at
// strainRate x H. The test runs to failure: the load falling below
// failureDropFraction of its peak (PlatenLoader).
#include "engines/RockBondLaw.hpp"  // latticeYoungsModulus, latticePoissonRatio
#include "specimens/CcnbdScene.hpp"
#include "specimens/UcsSpecimen.hpp"

namespace dsem {

class StrainGaugeRecorder;

struct UcsSceneOptions {
  // The material, the bond law and its strengths, the loading and the clock,
  // as dsem ccnbd takes them. Its mesh options are the prism's (targetCells:
  // the prism's own count, rectangleCellsForDiscCellSize() for a disc's cell
  // size); its disc geometry and notch are not used. strainRate is the platens'
  // closing speed / H; method must be dynamic.
  CcnbdSceneOptions test;
  RectangleGeometry geometry;  // W x H x B, H / W in [2, 3]
};

struct UcsScene {
  UcsSpecimen specimen;
  int topPlaten = -1, bottomPlaten = -1;
  PlatenLoader* loader = nullptr;
  StrainGaugeRecorder* gauges = nullptr;
  FailureChecker* failure = nullptr;   // the paper's law (with `bonds`)
  BondStrainUpdater* bonds = nullptr;  // the paper's law
  RockBondLaw* rockLaw = nullptr;      // the rock law
  HistoryRecorder* history = nullptr;
  NewtonIntegrator* integrator = nullptr;
};

// Checks every option without building anything: the rectangle's rules
// (specimens/RectangleMesh.hpp), the sweep radius, and the material, engine
// and test rules of the CCNBD scene's options (validateCcnbdSceneOptions; a
// refusal names the option as its flag, "kn", "tensile-strength"). Static and
// hybrid solutions are refused: the quasi-static solver is built for the disc.
void validateUcsSceneOptions(const UcsSceneOptions& options);

// Builds everything into an empty scene and records its inputs in scene.info
// (builder = "dsem ucs", width_m, height_m, thickness_m, ...: what a run of a
// saved copy reports). Throws std::invalid_argument naming the input. The scene
// is not prepared.
UcsScene buildUcsScene(Scene& scene, const UcsSceneOptions& options);


// The axial strain below which a load peak is the platens' first contact
// ringing, not the prism's strength (PlatenLoader::minimumPeak is the load
// this strain gives at the lattice modulus above): a tenth of the strain at
// which rock-like prisms fail.
inline constexpr double kSeatingStrain = 1e-4;

// The platens' speed ramp (PlatenLoader::rampTime), s: test.rampTime, or
// automatic, two wave transits 2 H / sqrt(Bn / density), under either law.
double ucsRampTime(const UcsSceneOptions& options);

}  // namespace dsem
