#include "apps/MaterialFlags.hpp"

#include "apps/Flags.hpp"
#include "scene/Format.hpp"
#include "specimens/CcnbdScene.hpp"

#include <string>

namespace dsem::cli {

const std::vector<MaterialQuantity>& materialQuantities() {
  using O = CcnbdSceneOptions;
  static const std::vector<MaterialQuantity> table = {
      {"kn", Quantity::Stiffness, "contact normal stiffness per feature pair",
       [](O& o) -> double& { return o.specimen.material.normalStiffness; }},
      {"kt", Quantity::Stiffness, "contact tangential stiffness per feature pair",
       [](O& o) -> double& { return o.specimen.material.tangentialStiffness; }},
      {"restitution", Quantity::Dimensionless, "contact restitution e",
       [](O& o) -> double& { return o.specimen.material.restitution; }},
      {"mu", Quantity::Dimensionless, "contact friction coefficient",
       [](O& o) -> double& { return o.specimen.material.friction; }},
      {"bn", Quantity::Pressure, "bond normal modulus Bn", [](O& o) -> double& { return o.bondNormalModulus; }},
      {"bt", Quantity::Pressure, "bond tangential modulus Bt", [](O& o) -> double& { return o.bondTangentialModulus; }},
      {"eps-th", Quantity::Dimensionless, "bond failure strain threshold (paper law)",
       [](O& o) -> double& { return o.strainThreshold; }},
      {"tensile-strength", Quantity::Pressure, "rock law: bond tensile strength sigma_t",
       [](O& o) -> double& { return o.rock.tensileStrength; }},
      {"cohesion", Quantity::Pressure, "rock law: bond cohesion c", [](O& o) -> double& { return o.rock.cohesion; }},
      {"friction-angle", Quantity::Angle, "rock law: bond friction angle phi",
       [](O& o) -> double& { return o.rock.frictionAngleDeg; }},
      {"fracture-energy-i", Quantity::EnergyPerArea, "rock law: mode I fracture energy G_I",
       [](O& o) -> double& { return o.rock.fractureEnergyOpening; }},
      {"fracture-energy-ii", Quantity::EnergyPerArea, "rock law: mode II fracture energy G_II",
       [](O& o) -> double& { return o.rock.fractureEnergySliding; }},
      {"platen-stiffness", Quantity::StiffnessPerArea,
       "the discs' platen contact stiffness per unit area of the rim: a bearing strip (ASTM D3967);\n"
       "0: the disc's own Kn and Kt per feature pair",
       [](O& o) -> double& { return o.platenStiffness; }},
      {"density", Quantity::Density, "particle density", [](O& o) -> double& { return o.specimen.material.density; }},
  };
  return table;
}

void declareMaterialFlags(CLI::App& app, CcnbdSceneOptions& t) {
  for (const MaterialQuantity& q : materialQuantities()) {
    double& target = q.field(t);
    quantityFlag(app, std::string("--") + q.key, q.quantity,
                 std::string(q.meaning) + " (default " + formatNumber(target) + ")",
                 [&target](double v) { target = v; });
    if (std::string(q.key) == "eps-th")  // the law, between its two sets of values
      choiceFlag(app, "--bond-law", {"paper", "rock"},
                 std::string("the bonds' law: the paper's (Eq. 1-2, tension only, --eps-th) or the rock law\n"
                             "(elastic in compression, tension cut-off and Mohr-Coulomb, softening with G_I, G_II;\n"
                             "Bn, Bt per unit of the crack band) (default ") +
                     bondLawName(t.bondLaw) + ")",
                 [&t](std::size_t k) { t.bondLaw = k == 0 ? BondLaw::Paper : BondLaw::Rock; });
  }
}

}  // namespace dsem::cli
