#include "specimens/CcnbdScene.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/QuasiStaticSolver.hpp"
#include "engines/RockBondLaw.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace dsem {
namespace {

// The options' engine parameters, set the same way for the scene and for the
// check of the options before it is built.
void setBondParameters(BondStrainUpdater& bonds, const CcnbdSceneOptions& o) {
  bonds.normalModulus = o.bondNormalModulus;
  bonds.tangentialModulus = o.bondTangentialModulus;
}
void setRockParameters(RockBondLaw& law, const CcnbdSceneOptions& o) {
  law.normalModulus = o.bondNormalModulus;
  law.tangentialModulus = o.bondTangentialModulus;
  law.tensileStrength = o.rock.tensileStrength;
  law.cohesion = o.rock.cohesion;
  law.frictionAngleDeg = o.rock.frictionAngleDeg;
  law.fractureEnergyOpening = o.rock.fractureEnergyOpening;
  law.fractureEnergySliding = o.rock.fractureEnergySliding;
}
void setFailureParameters(FailureChecker& failure, const CcnbdSceneOptions& o) {
  failure.criterion = o.criterion;
  failure.strainThreshold = o.strainThreshold;
  failure.compressionCountsTowardFailure = o.compressionCountsTowardFailure;
}
void setLoaderParameters(PlatenLoader& loader, const CcnbdSceneOptions& o) {
  loader.strainRate = o.strainRate;
  loader.specimenHeight = o.specimen.geometry.diameter;
  loader.targetLoad = o.targetLoad;
  loader.failureDropFraction = o.failureDropFraction;
  loader.rampTime = platenRampTime(o);
  // Under the rock law fragments strike the platens: the peak is read over
  // one wave transit.
  if (o.bondLaw == BondLaw::Rock) loader.loadFilterTime = waveTransitTime(o);
}
void setIntegratorParameters(NewtonIntegrator& integrator, const CcnbdSceneOptions& o) {
  integrator.planar = o.planar;
  integrator.safetyFactor = o.timeStepSafety;
  integrator.damping = o.numericalDamping;
}
void setSolverParameters(QuasiStaticSolver& solver, const CcnbdSceneOptions& o) {
  solver.incrementTime = o.staticIncrementStrain / o.strainRate;
  solver.handoverRatio = o.method == SolutionMethod::Hybrid ? o.handoverRatio : 0.0;
  solver.handoverOnInstability = o.method == SolutionMethod::Hybrid;
  solver.dynamicSafetyFactor = o.timeStepSafety;
  solver.dynamicDamping = o.numericalDamping;
}

}  // namespace

double waveTransitTime(double length, double bondNormalModulus, double density) {
  return length / std::sqrt(bondNormalModulus / density);
}

double waveTransitTime(const CcnbdSceneOptions& o) {
  return waveTransitTime(o.specimen.geometry.diameter, o.bondNormalModulus, o.specimen.material.density);
}

double platenRampTime(const CcnbdSceneOptions& o) {
  if (o.rampTime >= 0) return o.rampTime;
  if (o.bondLaw == BondLaw::Paper) return 0;
  return 2 * waveTransitTime(o);
}

namespace {

// Which option set each engine or material field, in the options' own words:
// `option` is the name dsem ccnbd's flag and the material files give it.
struct OptionName {
  const char* owner;
  const char* field;
  const char* option;
  const char* label;
};
constexpr OptionName kOptionNames[] = {
    {"BondStrainUpdater", "bn", "bn", "bond normal modulus Bn"},
    {"BondStrainUpdater", "bt", "bt", "bond tangential modulus Bt"},
    {"FailureChecker", "eps_th", "eps-th", "eps_th"},
    {"RockBondLaw", "bn", "bn", "bond normal modulus Bn"},
    {"RockBondLaw", "bt", "bt", "bond tangential modulus Bt"},
    {"RockBondLaw", "tensile_strength", "tensile-strength", "bond tensile strength"},
    {"RockBondLaw", "cohesion", "cohesion", "bond cohesion"},
    {"RockBondLaw", "friction_angle_deg", "friction-angle", "bond friction angle"},
    {"RockBondLaw", "fracture_energy_opening", "fracture-energy-i", "fracture energy G_I"},
    {"RockBondLaw", "fracture_energy_sliding", "fracture-energy-ii", "fracture energy G_II"},
    {"PlatenLoader", "strain_rate", "strain-rate", "strain rate"},
    {"PlatenLoader", "target_load", "until-load", "target load"},
    {"PlatenLoader", "failure_drop_fraction", "failure-drop-fraction", "failure drop fraction"},
    {"PlatenLoader", "ramp_time", "ramp-time", "platen speed ramp time"},
    {"NewtonIntegrator", "safety_factor", "dt-safety", "time step safety factor"},
    {"NewtonIntegrator", "damping", "damping", "numerical damping"},
    {"QuasiStaticSolver", "dynamic_safety_factor", "dt-safety", "time step safety factor"},
    {"QuasiStaticSolver", "dynamic_damping", "damping", "numerical damping"},
    {"QuasiStaticSolver", "handover_ratio", "handover-ratio", "handover ratio"},
    {"material", "density", "density", "particle density"},
    {"material", "kn", "kn", "contact normal stiffness Kn"},
    {"material", "kt", "kt", "contact tangential stiffness Kt"},
    {"material", "restitution", "restitution", "contact restitution e"},
    {"material", "friction", "mu", "contact friction mu"},
    {"clock", "dt", "dt", "time step"},
};

// Runs `check` and words what it refuses as the option that set it.
template <class Check>
void asOption(Check check) {
  try {
    check();
  } catch (const ParameterError& e) {
    for (const OptionName& n : kOptionNames)
      if (e.engine == n.owner && e.field == n.field && !e.rule.empty())
        throw ParameterError("CCNBD test", n.option, std::string(n.label) + " = " + e.value + " " + e.rule, e.value,
                             e.rule);
    // Not set by an option: its own words, and no option name to go by.
    throw std::invalid_argument(e.what());
  }
}

// The rules of the test itself, beyond its engines' and its material's
// (which see, for instance, that the strain rate is > 0).
void checkTestOptions(const CcnbdSceneOptions& o) {
  const ParameterRules rules("CCNBD test");
  // Faster than this the platens strike the disc instead of loading it.
  if (o.strainRate > 1e4)
    rules.fail("strain-rate", "strain rate = " + formatNumber(o.strainRate) + " must be at most 1e4 1/s",
               formatNumber(o.strainRate), "must be at most 1e4 1/s");
  rules.inInterval("platen-sweep-radius-factor", o.platenSweepRadiusFactor, 1, false, 100, false,
                   "platen sweep radius factor");
  rules.nonNegative("platen-stiffness", o.platenStiffness, "Pa/m, platen stiffness per unit area of the rim");
  // The solver checks the increment's time (this over the strain rate) is > 0;
  // larger increments are read between too few balanced states (docs/methods.md).
  rules.inInterval("static-increment", o.staticIncrementStrain, 0, true, 1e-3, false,
                   "platen closure / D per load increment");
  if (o.method != SolutionMethod::Dynamic && !o.planar)
    rules.fail("method", "static and hybrid need planar motion (the solver is planar)");
  // The solver follows the rock law's elastic branch, not its softening
  // (QuasiStaticSolver::checkRockLaw): under it the hybrid hands over to
  // dynamics before the first bond softens, and the static method is refused.
  if (o.method == SolutionMethod::Static && o.bondLaw == BondLaw::Rock)
    rules.fail("method", "the static method follows the rock law's elastic branch only, not its softening: "
                         "under the rock law (bond-law = rock) use --method hybrid or dynamic");
  if (o.method == SolutionMethod::Hybrid && o.bondLaw == BondLaw::Rock && !(o.handoverRatio > 0 && o.handoverRatio <= 1))
    rules.fail("handover-ratio",
               "handover ratio = " + formatNumber(o.handoverRatio) +
                   " must lie in (0, 1] under the rock law (the hybrid hands over before the first bond softens)",
               formatNumber(o.handoverRatio), "must lie in (0, 1] under the rock law");
}

// The bond law's engines, after the contact law.
void addBondEngines(Scene& scene, const CcnbdSceneOptions& o, CcnbdScene& t) {
  if (o.bondLaw == BondLaw::Rock) {
    t.rockLaw = &scene.addEngine<RockBondLaw>();
    setRockParameters(*t.rockLaw, o);
    return;
  }
  t.bonds = &scene.addEngine<BondStrainUpdater>();
  setBondParameters(*t.bonds, o);
  t.failure = &scene.addEngine<FailureChecker>();
  setFailureParameters(*t.failure, o);
}

// The bond law's inputs in scene.info; the paper's keys as before the rock law.
void recordBondLaw(Scene& scene, const CcnbdSceneOptions& o) {
  auto put = [&](const char* key, double v) { scene.info[key] = formatExact(v); };
  put("bn_Pa", o.bondNormalModulus);
  put("bt_Pa", o.bondTangentialModulus);
  if (o.bondLaw == BondLaw::Rock) {
    scene.info["bond_law"] = "rock";
    put("bond_tensile_strength_Pa", o.rock.tensileStrength);
    put("bond_cohesion_Pa", o.rock.cohesion);
    put("bond_friction_angle_deg", o.rock.frictionAngleDeg);
    put("fracture_energy_I_J_per_m2", o.rock.fractureEnergyOpening);
    put("fracture_energy_II_J_per_m2", o.rock.fractureEnergySliding);
    return;
  }
  put("eps_th", o.strainThreshold);
  scene.info["criterion"] = criterionName(o.criterion);
  scene.info["compression_breaks"] = o.compressionCountsTowardFailure ? "yes" : "no";
}

}  // namespace

// The stiffness a step's sums hold: a bond's or contact's force, squared and
// summed over the disc (the out-of-balance force, the energies), overflows a
// double past about 1e150 N/m; no rock comes near 1e18 N/m at any cell size.
constexpr double kLargestStiffness = 1e18;  // N/m

// Each stiffness input, and what it derives for the step: a bond's stiffness
// is its modulus per unit of area over the crack band, B A / h, about B times
// the disc's thickness at any cell size. A value whose derived stiffness is
// past kLargestStiffness is refused by the option's name, before it turns
// into an infinite force at the first step.
void checkStiffnessScale(const CcnbdSceneOptions& o) {
  const double thickness = o.specimen.geometry.thickness;
  const struct {
    const char* option;
    double value, derived;
    const char* unit;
  } inputs[] = {{"bn", o.bondNormalModulus, o.bondNormalModulus * thickness, "Pa"},
                {"bt", o.bondTangentialModulus, o.bondTangentialModulus * thickness, "Pa"},
                {"kn", o.specimen.material.normalStiffness, o.specimen.material.normalStiffness, "N/m"},
                {"kt", o.specimen.material.tangentialStiffness, o.specimen.material.tangentialStiffness, "N/m"}};
  for (const auto& in : inputs) {
    if (in.derived <= kLargestStiffness) continue;
    const double largest = kLargestStiffness / (in.derived / in.value);
    const std::string rule = "must be at most " + formatNumber(largest) + " " + in.unit +
                             " (the stiffness it gives a bond or contact, " + formatNumber(in.derived) +
                             " N/m, is past the 1e+18 N/m a step's sums hold)";
    throw ParameterError("CCNBD test", in.option, std::string(in.option) + " = " + formatNumber(in.value) + " " + rule,
                         formatNumber(in.value), rule);
  }
}

void validateCcnbdSceneOptions(const CcnbdSceneOptions& o) {
  validateDiscInputs(o.specimen.geometry, o.specimen.mesh);
  checkSweepRadius(o.specimen.sweepRadius);
  asOption([&] { checkMaterial(o.specimen.material); });
  checkStiffnessScale(o);
  asOption([&] { checkTimeStep(o.timeStep); });
  checkTestOptions(o);
  // Every engine the test may build, the integrator and the solver both, so
  // that an option is checked whichever method uses it.
  BondStrainUpdater bonds;
  setBondParameters(bonds, o);
  FailureChecker failure;
  setFailureParameters(failure, o);
  RockBondLaw rockLaw;
  setRockParameters(rockLaw, o);
  PlatenLoader loader;
  setLoaderParameters(loader, o);
  NewtonIntegrator integrator;
  setIntegratorParameters(integrator, o);
  QuasiStaticSolver solver;
  setSolverParameters(solver, o);
  solver.handoverRatio = o.handoverRatio;
  const Engine* law[2] = {&bonds, &failure};
  if (o.bondLaw == BondLaw::Rock) law[0] = law[1] = &rockLaw;
  for (const Engine* e : std::initializer_list<const Engine*>{law[0], law[1], &loader, &integrator, &solver})
    asOption([&] { e->checkParameters(nullptr); });
}

double bearingStripPairStiffness(double stiffnessPerArea, double edge, double thickness) {
  return stiffnessPerArea * edge * thickness / kFlatFacePlatenPairs;
}

double meanCellEdge(const DiscGeometry& g, long cells) {
  const double area = 0.25 * std::numbers::pi * g.diameter * g.diameter;
  return std::sqrt(4 * area / (std::sqrt(3.0) * static_cast<double>(cells)));
}

Material bearingStripMaterial(const Material& disc, double pairNormal) {
  // harmonic(a, b) = 2 a b / (a + b) = H  <=>  b = H a / (2 a - H)
  auto partner = [](double a, double h) {
    if (!(h < 2 * a))
      throw std::invalid_argument("platen stiffness: a feature pair's " + formatNumber(h) +
                                  " N/m is not below twice the disc's " + formatNumber(a) +
                                  " N/m (ContactLaw::combine takes their harmonic mean): lower --platen-stiffness "
                                  "or raise --kn/--kt");
    return h * a / (2 * a - h);
  };
  Material m = disc;
  m.normalStiffness = partner(disc.normalStiffness, pairNormal);
  m.tangentialStiffness =
      partner(disc.tangentialStiffness, pairNormal * disc.tangentialStiffness / disc.normalStiffness);
  return m;
}

namespace {

// The two platens, fixed, touching the specimen's extreme core points at zero
// overlap; returns the bearing strip's stiffness per feature pair (0: none).
double addPlatens(Scene& scene, const CcnbdSceneOptions& o, CcnbdScene& t) {
  const Specimen& sp = t.specimen;
  const DiscGeometry& g = o.specimen.geometry;
  const double r = o.specimen.sweepRadius;
  const double rp = o.platenSweepRadiusFactor * r;
  double yMax = -INFINITY, yMin = INFINITY;
  for (int b : sp.particleBodies) {
    const Body& body = scene.bodies[b];
    for (const Vec3& v : scene.shapes[body.shape].vertices) {
      const double y = (body.position + body.orientation * v).y();
      yMax = std::max(yMax, y);
      yMin = std::min(yMin, y);
    }
  }
  const double halfWidth = 0.3 * g.diameter;           // wider than any contact zone up to failure
  const double halfHeight = 0.05 * g.diameter;         // stiff enough to be rigid, it is fixed anyway
  const double halfThickness = 0.5 * g.thickness - r;  // the particles' core thickness
  const int platenShape = scene.addShape(boxShape(Vec3(halfWidth, halfHeight, halfThickness), rp));
  int platenMaterial = sp.material;
  double pairStiffness = 0;
  if (o.platenStiffness > 0) {
    const double edge = meanCellEdge(g, static_cast<long>(sp.particleBodies.size()));
    pairStiffness = bearingStripPairStiffness(o.platenStiffness, edge, g.thickness);
    platenMaterial = scene.addMaterial(bearingStripMaterial(o.specimen.material, pairStiffness));
  }
  t.topPlaten = scene.addBody(platenShape, platenMaterial, Vec3(0, yMax + r + rp + halfHeight, 0));
  t.bottomPlaten = scene.addBody(platenShape, platenMaterial, Vec3(0, yMin - r - rp - halfHeight, 0));
  for (int p : {t.topPlaten, t.bottomPlaten}) scene.bodies[p].fixedDofs = kDofAll;
  return pairStiffness;
}

// The CMOD gauge across the notch mouth, or a plain disc's lateral gauge.
void addGauge(Scene& scene, const CcnbdSceneOptions& o, CcnbdScene& t) {
  const Specimen& sp = t.specimen;
  const DiscGeometry& g = o.specimen.geometry;
  if (sp.notchBodies[0] >= 0 && sp.notchBodies[1] >= 0) {  // a plain Brazilian disc has no CMOD gauge
    auto& cmod = scene.addEngine<CmodRecorder>();
    const Eigen::Vector2d n = notchFrame(g).normal;
    cmod.setPoints(scene, sp.notchBodies[1], sp.notchPoints[1], sp.notchBodies[0], sp.notchPoints[0],
                   Vec3(n.x(), n.y(), 0));
    t.cmod = &cmod;
  } else if (sp.lateralBodies[0] >= 0 && sp.lateralBodies[1] >= 0) {
    // A plain disc measures its lateral extension instead (the CMOD column of
    // its history, scene.info gauge = lateral).
    auto& lateral = scene.addEngine<CmodRecorder>();
    lateral.setPoints(scene, sp.lateralBodies[0], sp.lateralPoints[0], sp.lateralBodies[1], sp.lateralPoints[1],
                      Vec3::UnitX());
    t.cmod = &lateral;
  }
}

// The inputs, for the reports of runs made from a saved copy of this scene.
void recordInputs(Scene& scene, const CcnbdSceneOptions& o, double pairStiffness) {
  const DiscGeometry& g = o.specimen.geometry;
  const double r = o.specimen.sweepRadius;
  auto put = [&](const char* key, double v) { scene.info[key] = formatExact(v); };
  scene.info["builder"] = "dsem ccnbd";
  put("beta_deg", g.notchAngleDeg);
  put("diameter_m", g.diameter);
  put("thickness_m", g.thickness);
  put("notch_width_m", g.notchWidth);
  put("notch_half_length_m", g.notchHalfLength);
  scene.info["notch"] = o.specimen.mesh.notch ? "yes" : "no";
  scene.info["gauge"] = o.specimen.mesh.notch ? "cmod" : "lateral";
  put("sweep_radius_m", r);
  put("kn_N_per_m", o.specimen.material.normalStiffness);
  put("kt_N_per_m", o.specimen.material.tangentialStiffness);
  put("restitution", o.specimen.material.restitution);
  put("mu", o.specimen.material.friction);
  put("density_kg_per_m3", o.specimen.material.density);
  if (o.platenStiffness > 0) {
    put("platen_stiffness_Pa_per_m", o.platenStiffness);
    put("platen_pair_kn_N_per_m", pairStiffness);
  }
  recordBondLaw(scene, o);
  put("strain_rate_per_s", o.strainRate);
  if (platenRampTime(o) > 0) put("ramp_time_s", platenRampTime(o));
  put("numerical_damping", o.numericalDamping);
  // Dynamic scenes carry no method key, as before the static method existed.
  if (o.method != SolutionMethod::Dynamic)
    scene.info["method"] = o.method == SolutionMethod::Static ? "static" : "hybrid";
  if (o.method != SolutionMethod::Dynamic) put("static_increment_strain", o.staticIncrementStrain);
  if (o.edgeMeanForcePoint) scene.info["edge_force_point"] = "mean";
  if (o.method == SolutionMethod::Hybrid) put("handover_ratio", o.handoverRatio);
  scene.info["seed"] = std::to_string(o.specimen.mesh.seed);
  scene.info["target_cells"] = std::to_string(o.specimen.mesh.targetCells);
  // Scenes in the mesher's order carry no key, as before the Hilbert order existed.
  if (o.specimen.mesh.cellOrder != CellOrder::Mesher)
    scene.info["cell_order"] = cellOrderName(o.specimen.mesh.cellOrder);
}

}  // namespace

CcnbdScene buildCcnbdScene(Scene& scene, const CcnbdSceneOptions& o) {
  if (!scene.bodies.empty() || !scene.engines.empty())
    throw std::invalid_argument("buildCcnbdScene: the scene must be empty");
  validateCcnbdSceneOptions(o);
  CcnbdScene t;
  t.specimen = buildCcnbdSpecimen(scene, o.specimen);
  const double pairStiffness = addPlatens(scene, o, t);

  scene.addEngine<ForceResetter>();
  // Planar runs of the extruded specimen keep its mirror symmetry about z = 0.
  auto& collider = scene.addEngine<Collider>();
  collider.planarMirror = o.planar;
  collider.skipBondedPairs = o.bondLaw == BondLaw::Rock;
  auto& law = scene.addEngine<ContactLaw>();
  law.planar = o.planar && o.planarContactKernels;
  law.segmentMeanForcePoint = o.edgeMeanForcePoint;
  addBondEngines(scene, o, t);
  auto& loader = scene.addEngine<PlatenLoader>();
  loader.topPlaten = t.topPlaten;
  loader.bottomPlaten = t.bottomPlaten;
  setLoaderParameters(loader, o);
  addGauge(scene, o, t);
  t.history = &scene.addEngine<HistoryRecorder>();
  t.history->rowEvery = 0;  // automatic: the run driver spaces ~5,000 rows to its closure cap
  if (o.method == SolutionMethod::Dynamic) {
    auto& integrator = scene.addEngine<NewtonIntegrator>();
    setIntegratorParameters(integrator, o);
    t.integrator = &integrator;
  } else {
    auto& solver = scene.addEngine<QuasiStaticSolver>();
    setSolverParameters(solver, o);
    t.solver = &solver;
  }
  scene.clock.dt = o.method == SolutionMethod::Dynamic ? o.timeStep : 0.0;

  recordInputs(scene, o, pairStiffness);
  t.loader = &loader;
  return t;
}

}  // namespace dsem
