#include "apps/MaterialFlags.hpp"

#include "apps/Flags.hpp"
#include "scene/Format.hpp"
#include "specimens/CcnbdScene.hpp"

#include <string>

namespace dsem::cli {

void declareMaterialFlags(CLI::App& app, CcnbdSceneOptions& t) {
  Material& m = t.specimen.material;
  auto def = [](double v) { return " (default " + formatNumber(v) + ")"; };
  auto quantity = [&](const char* name, Quantity q, const std::string& meaning, double& target) {
    quantityFlag(app, std::string("--") + name, q, meaning + def(target), [&target](double v) { target = v; });
  };
  quantity("kn", Quantity::Stiffness, "contact normal stiffness per feature pair", m.normalStiffness);
  quantity("kt", Quantity::Stiffness, "contact tangential stiffness per feature pair", m.tangentialStiffness);
  quantity("restitution", Quantity::Dimensionless, "contact restitution e", m.restitution);
  quantity("mu", Quantity::Dimensionless, "contact friction coefficient", m.friction);
  quantity("bn", Quantity::Pressure, "bond normal modulus Bn", t.bondNormalModulus);
  quantity("bt", Quantity::Pressure, "bond tangential modulus Bt", t.bondTangentialModulus);
  quantity("eps-th", Quantity::Dimensionless, "bond failure strain threshold (paper law)", t.strainThreshold);
  choiceFlag(app, "--bond-law", {"paper", "rock"},
             std::string("the bonds' law: the paper's (Eq. 1-2, tension only, --eps-th) or the rock law\n"
                         "(elastic in compression, tension cut-off and Mohr-Coulomb, softening with G_I, G_II;\n"
                         "Bn, Bt per unit of the crack band) (default ") +
                 bondLawName(t.bondLaw) + ")",
             [&t](std::size_t k) { t.bondLaw = k == 0 ? BondLaw::Paper : BondLaw::Rock; });
  quantity("tensile-strength", Quantity::Pressure, "rock law: bond tensile strength sigma_t", t.rock.tensileStrength);
  quantity("cohesion", Quantity::Pressure, "rock law: bond cohesion c", t.rock.cohesion);
  quantity("friction-angle", Quantity::Angle, "rock law: bond friction angle phi", t.rock.frictionAngleDeg);
  quantity("fracture-energy-i", Quantity::EnergyPerArea, "rock law: mode I fracture energy G_I",
           t.rock.fractureEnergyOpening);
  quantity("fracture-energy-ii", Quantity::EnergyPerArea, "rock law: mode II fracture energy G_II",
           t.rock.fractureEnergySliding);
  quantity("platen-stiffness", Quantity::StiffnessPerArea,
           "the discs' platen contact stiffness per unit area of the rim: a bearing strip (ASTM D3967);\n"
           "0: the disc's own Kn and Kt per feature pair",
           t.platenStiffness);
  quantity("density", Quantity::Density, "particle density", m.density);
}

}  // namespace dsem::cli
