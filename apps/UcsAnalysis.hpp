#pragma once
// What a uniaxial compression run is reported by (ISRM suggested method):
// the uniaxial compressive strength, and the tangent Young's modulus and
// Poisson's ratio at half the peak stress, from the history rows and the
// strain gauges kept with them (engines/StrainGaugeRecorder: strains
// compression positive). dsem ucs and dsem run of a UCS scene report these.
#include <string>
#include <utility>
#include <vector>

#include "io/RunOutput.hpp"

namespace dsem {
class Scene;
class HistoryRecorder;
class StrainGaugeRecorder;
}  // namespace dsem

namespace dsem::cli {

// The stress-strain curve: one point per history row that has its strains.
struct UcsCurve {
  std::vector<double> stress;   // load / (W B), Pa, compression positive
  std::vector<double> axial;    // compression positive
  std::vector<double> lateral;  // compression positive (bulging reads < 0)
};

struct UcsMeasures {
  double width = 0, height = 0, thickness = 0;  // m, from Scene::info
  double peakLoad = 0;                          // N, the loader's (every step)
  double strength = 0;                          // UCS = peak load / (W B), Pa
  double axialAtPeak = 0, lateralAtPeak = 0;    // at the row of the largest load
  // Tangent at 50 % of the peak stress: least-squares slopes over the rows of
  // the rising branch with stress in [kFitLow, kFitHigh] x peak; NaN with
  // fewer than kMinFitRows there.
  static constexpr double kFitLow = 0.4, kFitHigh = 0.6;
  static constexpr int kMinFitRows = 3;
  double youngsModulus = 0;  // d stress / d axial, Pa
  double poissonRatio = 0;   // -d lateral / d axial
  long fitRows = 0;
  // Where the bonds broke: within W/2 of a loaded face (the end zones, where
  // the platens' friction confines the prism) or in the middle.
  long breaksNearPlatens = 0, breaksInMiddle = 0;
};

// True when the scene is a UCS test (Scene::info builder "dsem ucs", a
// StrainGaugeRecorder, and the prism's sizes in Scene::info).
bool isUcsScene(const Scene& scene);

UcsCurve ucsCurve(const HistoryRecorder& history, const StrainGaugeRecorder& gauges, double width, double thickness);

// `peakLoad` from the PlatenLoader. The curve's rows after its largest stress
// are the falling branch, left out of the fit.
UcsMeasures measureUcs(const Scene& scene, const HistoryRecorder& history, const StrainGaugeRecorder& gauges,
                       double peakLoad);

// The summary fields (ucs_Pa, youngs_modulus_Pa, poisson_ratio, ...): NaN
// values are written as null.
std::vector<std::pair<std::string, JsonValue>> ucsSummaryFields(const UcsMeasures& m);

// The report's lines ("  UCS 71.3 MPa, E 21.4 GPa, nu 0.21 ...").
void printUcsReport(const UcsMeasures& m);

// stress_strain.png and cracks.png in `dir` from its history.csv and
// cracks.csv; "" on success, else why not (io/Plots.hpp).
std::string drawUcsPlots(const std::string& dir, const UcsMeasures& m, const std::string& title);

}  // namespace dsem::cli
