#include "specimens/UcsScene.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/RockBondLaw.hpp"
#include "engines/StrainGaugeRecorder.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsem {
namespace {

constexpr const char* kOwner = "UCS test";

UcsSpecimenOptions specimenOptions(const UcsSceneOptions& o) {
  UcsSpecimenOptions s;
  s.geometry = o.geometry;
  s.mesh = o.test.specimen.mesh;
  s.sweepRadius = o.test.specimen.sweepRadius;
  s.material = o.test.specimen.material;
  return s;
}

// The bond law's engines, after the contact law, set as the CCNBD scene sets them.
void addBondEngines(Scene& scene, const CcnbdSceneOptions& o, UcsScene& t) {
  if (o.bondLaw == BondLaw::Rock) {
    RockBondLaw& law = scene.addEngine<RockBondLaw>();
    law.normalModulus = o.bondNormalModulus;
    law.tangentialModulus = o.bondTangentialModulus;
    law.tensileStrength = o.rock.tensileStrength;
    law.cohesion = o.rock.cohesion;
    law.frictionAngleDeg = o.rock.frictionAngleDeg;
    law.fractureEnergyOpening = o.rock.fractureEnergyOpening;
    law.fractureEnergySliding = o.rock.fractureEnergySliding;
    t.rockLaw = &law;
    return;
  }
  t.bonds = &scene.addEngine<BondStrainUpdater>();
  t.bonds->normalModulus = o.bondNormalModulus;
  t.bonds->tangentialModulus = o.bondTangentialModulus;
  t.failure = &scene.addEngine<FailureChecker>();
  t.failure->criterion = o.criterion;
  t.failure->strainThreshold = o.strainThreshold;
  t.failure->compressionCountsTowardFailure = o.compressionCountsTowardFailure;
}

// The platens face the prism's extreme core points, as the disc's do; wider
// than the prism so that its bulging ends stay on them.
void addPlatens(Scene& scene, const UcsSceneOptions& o, UcsScene& t) {
  const UcsSpecimen& sp = t.specimen;
  const double r = o.test.specimen.sweepRadius;
  const double rp = o.test.platenSweepRadiusFactor * r;
  double yMax = -INFINITY, yMin = INFINITY;
  for (int b : sp.particleBodies) {
    const Body& body = scene.bodies[b];
    for (const Vec3& v : scene.shapes[body.shape].vertices) {
      const double y = (body.position + body.orientation * v).y();
      yMax = std::max(yMax, y);
      yMin = std::min(yMin, y);
    }
  }
  const double halfWidth = 0.75 * o.geometry.width;
  const double halfHeight = 0.05 * o.geometry.height;           // fixed anyway: its size does not matter
  const double halfThickness = 0.5 * o.geometry.thickness - r;  // the particles' core thickness
  const int shape = scene.addShape(boxShape(Vec3(halfWidth, halfHeight, halfThickness), rp));
  // A gap of a thousandth of r: at exactly zero overlap every cell of a flat
  // face touches at step 0, when the platens already move at full speed
  // (PlatenLoader::prepare), and the contacts' dashpots read that as a strike.
  const double gap = 1e-3 * r;
  t.topPlaten = scene.addBody(shape, sp.material, Vec3(0, yMax + r + rp + gap + halfHeight, 0));
  t.bottomPlaten = scene.addBody(shape, sp.material, Vec3(0, yMin - r - rp - gap - halfHeight, 0));
  for (int p : {t.topPlaten, t.bottomPlaten}) scene.bodies[p].fixedDofs = kDofAll;
}

void addLoader(Scene& scene, const UcsSceneOptions& o, UcsScene& t) {
  PlatenLoader& loader = scene.addEngine<PlatenLoader>();
  loader.topPlaten = t.topPlaten;
  loader.bottomPlaten = t.bottomPlaten;
  loader.strainRate = o.test.strainRate;
  loader.specimenHeight = o.geometry.height;
  loader.targetLoad = o.test.targetLoad;
  loader.failureDropFraction = o.test.failureDropFraction;
  loader.rampTime = ucsRampTime(o);
  // As the disc's: the peak is read over one wave transit of the prism's height.
  if (o.test.bondLaw == BondLaw::Rock)
    loader.loadFilterTime = waveTransitTime(o.geometry.height, o.test.bondNormalModulus, o.test.specimen.material.density);
  // The first contact of the flat faces rings (the contacts' dashpots meet the
  // moving platens all at once): a peak before the prism is strained by
  // kSeatingStrain is that, not the test's, and a drop after it no failure.
  loader.minimumPeak = kSeatingStrain * latticeYoungsModulus(o.test.bondNormalModulus, o.test.bondTangentialModulus) *
                       o.geometry.width * o.geometry.thickness;
  t.loader = &loader;
}

void addGauges(Scene& scene, UcsScene& t) {
  const UcsSpecimen& sp = t.specimen;
  StrainGaugeRecorder& gauges = scene.addEngine<StrainGaugeRecorder>();
  gauges.setAxialPoints(scene, sp.axialBodies[0], sp.axialPoints[0], sp.axialBodies[1], sp.axialPoints[1]);
  gauges.setLateralPoints(scene, sp.lateralBodies[0], sp.lateralPoints[0], sp.lateralBodies[1], sp.lateralPoints[1]);
  t.gauges = &gauges;
}

// The inputs, for the reports of runs made from a saved copy of this scene.
void recordInputs(Scene& scene, const UcsSceneOptions& u, const UcsScene& t) {
  const CcnbdSceneOptions& o = u.test;
  auto put = [&](const char* key, double v) { scene.info[key] = formatExact(v); };
  scene.info["builder"] = "dsem ucs";
  put("width_m", u.geometry.width);
  put("height_m", u.geometry.height);
  put("thickness_m", u.geometry.thickness);
  put("axial_gauge_length_m", t.gauges->axialGauge().length0);
  put("sweep_radius_m", o.specimen.sweepRadius);
  put("kn_N_per_m", o.specimen.material.normalStiffness);
  put("kt_N_per_m", o.specimen.material.tangentialStiffness);
  put("restitution", o.specimen.material.restitution);
  put("mu", o.specimen.material.friction);
  put("density_kg_per_m3", o.specimen.material.density);
  put("bn_Pa", o.bondNormalModulus);
  put("bt_Pa", o.bondTangentialModulus);
  scene.info["bond_law"] = bondLawName(o.bondLaw);
  if (o.bondLaw == BondLaw::Rock) {
    put("bond_tensile_strength_Pa", o.rock.tensileStrength);
    put("bond_cohesion_Pa", o.rock.cohesion);
    put("bond_friction_angle_deg", o.rock.frictionAngleDeg);
    put("fracture_energy_I_J_per_m2", o.rock.fractureEnergyOpening);
    put("fracture_energy_II_J_per_m2", o.rock.fractureEnergySliding);
  } else {
    put("eps_th", o.strainThreshold);
    scene.info["criterion"] = criterionName(o.criterion);
    scene.info["compression_breaks"] = o.compressionCountsTowardFailure ? "yes" : "no";
  }
  put("strain_rate_per_s", o.strainRate);
  if (ucsRampTime(u) > 0) put("ramp_time_s", ucsRampTime(u));
  put("numerical_damping", o.numericalDamping);
  scene.info["seed"] = std::to_string(o.specimen.mesh.seed);
  scene.info["target_cells"] = std::to_string(o.specimen.mesh.targetCells);
  scene.info["cell_order"] = cellOrderName(o.specimen.mesh.cellOrder);
}

}  // namespace

double ucsRampTime(const UcsSceneOptions& o) {
  if (o.test.rampTime >= 0) return o.test.rampTime;
  // Under both laws (the CCNBD test has none under the paper's, as it was
  // calibrated): a flat face meets the platen all at once, and at full speed
  // the dashpots of its contacts strike it.
  return 2 * waveTransitTime(o.geometry.height, o.test.bondNormalModulus, o.test.specimen.material.density);
}

void validateUcsSceneOptions(const UcsSceneOptions& o) {
  validateRectangleInputs(o.geometry, o.test.specimen.mesh);
  checkSweepRadius(o.test.specimen.sweepRadius, "UCS specimen");
  const ParameterRules rules(kOwner);
  if (o.test.method != SolutionMethod::Dynamic)
    rules.fail("method", "the UCS test runs with --method dynamic only (the quasi-static solver is built for the disc)");
  // The material, engine and loading rules are the CCNBD test's, checked on
  // its options with a valid disc in place of the prism (checked above).
  CcnbdSceneOptions rest = o.test;
  rest.specimen.geometry = DiscGeometry{};
  rest.specimen.mesh = DiscMeshOptions{};
  validateCcnbdSceneOptions(rest);
}

UcsScene buildUcsScene(Scene& scene, const UcsSceneOptions& o) {
  if (!scene.bodies.empty() || !scene.engines.empty()) throw std::invalid_argument("buildUcsScene: the scene must be empty");
  validateUcsSceneOptions(o);
  UcsScene t;
  t.specimen = buildUcsSpecimen(scene, specimenOptions(o));
  addPlatens(scene, o, t);
  scene.addEngine<ForceResetter>();
  // Planar runs of the extruded specimen keep its mirror symmetry about z = 0.
  auto& collider = scene.addEngine<Collider>();
  collider.planarMirror = o.test.planar;
  collider.skipBondedPairs = o.test.bondLaw == BondLaw::Rock;
  auto& law = scene.addEngine<ContactLaw>();
  law.planar = o.test.planar && o.test.planarContactKernels;
  law.segmentMeanForcePoint = o.test.edgeMeanForcePoint;
  addBondEngines(scene, o.test, t);
  addLoader(scene, o, t);
  t.history = &scene.addEngine<HistoryRecorder>();
  t.history->rowEvery = 0;  // automatic: the run driver spaces ~5,000 rows to its closure cap
  addGauges(scene, t);      // after the history: it keeps its strains with the rows
  auto& integrator = scene.addEngine<NewtonIntegrator>();
  integrator.planar = o.test.planar;
  integrator.safetyFactor = o.test.timeStepSafety;
  integrator.damping = o.test.numericalDamping;
  t.integrator = &integrator;
  scene.clock.dt = o.test.timeStep;
  recordInputs(scene, o, t);
  return t;
}

}  // namespace dsem
