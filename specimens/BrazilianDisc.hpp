#pragma once
// Closed forms of the Brazilian (split-cylinder) disc test, for a disc of
// diameter D and thickness B loaded by diametral line loads P.
//
// Tensile strength (ISRM suggested method; Hondros 1959): the stress across the
// loaded diameter is uniform tension 2P / (pi D B) away from the loading points,
// so the strength is that value at the peak load.
//
// Young's modulus from the lateral extension: integrating the plane-stress
// strain (sigma_xx - nu sigma_yy) / E of the point-load solution along the
// diameter across the load gives
//     dD_lateral = P (4/pi - 1 + nu) / (E B),
// so E = (4/pi - 1 + nu) / (B dD/dP). The derivation is in docs/validation.md;
// the flat platens' spread load changes it by a few per cent (to second order
// in the contact half-width over D).
#include <numbers>

namespace dsem {

inline double brazilianTensileStrength(double peakLoad, double diameter, double thickness) {
  return 2 * peakLoad / (std::numbers::pi * diameter * thickness);
}

inline double youngsModulusFromLateralExtension(double extensionPerLoad, double thickness, double poisson) {
  return (4 / std::numbers::pi - 1 + poisson) / (thickness * extensionPerLoad);
}

// Table 1 of the paper gives 0.22-0.26 for Brisbane tuff; the midpoint is
// assumed where the model's own ratio is not measured.
inline constexpr double kAssumedPoissonRatio = 0.24;

}  // namespace dsem
