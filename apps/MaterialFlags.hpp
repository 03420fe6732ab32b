#pragma once
// The micro-parameter flags that dsem ccnbd, brazilian and ucs share (--kn
// through --density: the contact law, the bond moduli, the bond laws and their
// strengths, the density), declared in one place so that a material file
// (apps/MaterialFiles), whose keys are these flags' names, reads the same for
// every command. Each flag stores into the options; the rules are checked once
// every flag is read (validateCcnbdSceneOptions, validateUcsSceneOptions).
#include "apps/Units.hpp"

#include <CLI/CLI.hpp>

#include <vector>

namespace dsem {
struct CcnbdSceneOptions;
}

namespace dsem::cli {

// A number a material sets: its key (the flag's name without --), its unit
// kind, what it is, and the option it sets. One table for the command's
// flags (declareMaterialFlags) and for programs that build the test without
// the command line (applyMaterial).
struct MaterialQuantity {
  const char* key;
  Quantity quantity;
  const char* meaning;
  double& (*field)(CcnbdSceneOptions&);
};
const std::vector<MaterialQuantity>& materialQuantities();

// Declares --kn, --kt, --restitution, --mu, --bn, --bt, --eps-th, --bond-law,
// --tensile-strength, --cohesion, --friction-angle, --fracture-energy-i,
// --fracture-energy-ii and --density, in that order, with the values in
// `options` now as the defaults the help shows.
void declareMaterialFlags(CLI::App& app, CcnbdSceneOptions& options);

}  // namespace dsem::cli
