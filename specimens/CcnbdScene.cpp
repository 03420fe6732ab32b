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
#include "scene/Format.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace dsem {
namespace {

void require(bool ok, const std::string& what, double value, const std::string& rule) {
  if (ok) return;
  throw std::invalid_argument(what + " = " + formatNumber(value) + ": " + rule);
}

}  // namespace

void validateCcnbdSceneOptions(const CcnbdSceneOptions& o) {
  require(std::isfinite(o.bondNormalModulus) && o.bondNormalModulus > 0, "bond normal modulus Bn", o.bondNormalModulus,
          "must be > 0 Pa");
  require(std::isfinite(o.bondTangentialModulus) && o.bondTangentialModulus > 0, "bond tangential modulus Bt",
          o.bondTangentialModulus, "must be > 0 Pa");
  require(std::isfinite(o.strainThreshold) && o.strainThreshold > 0 && o.strainThreshold < 1, "eps_th",
          o.strainThreshold, "must be in (0, 1)");
  require(std::isfinite(o.strainRate) && o.strainRate > 0 && o.strainRate <= 1e4, "strain rate", o.strainRate,
          "must be in (0, 1e4] 1/s");
  require(std::isfinite(o.targetLoad) && o.targetLoad >= 0, "target load", o.targetLoad, "must be >= 0 N (0: none)");
  require(o.failureDropFraction > 0 && o.failureDropFraction < 1, "failure drop fraction", o.failureDropFraction,
          "must be in (0, 1)");
  require(
      std::isfinite(o.platenSweepRadiusFactor) && o.platenSweepRadiusFactor >= 1 && o.platenSweepRadiusFactor <= 100,
      "platen sweep radius factor", o.platenSweepRadiusFactor, "must be in [1, 100]");
  require(o.timeStepSafety > 0 && o.timeStepSafety <= 1, "time step safety factor", o.timeStepSafety,
          "must be in (0, 1]");
  require(o.numericalDamping >= 0 && o.numericalDamping < 1, "numerical damping", o.numericalDamping,
          "must be in [0, 1)");
  require(std::isfinite(o.timeStep) && o.timeStep >= 0, "time step", o.timeStep, "must be >= 0 s (0: automatic)");
  require(std::isfinite(o.staticIncrementStrain) && o.staticIncrementStrain > 0 && o.staticIncrementStrain <= 1e-3,
          "static increment (closure / D)", o.staticIncrementStrain, "must be in (0, 1e-3]");
  require(o.handoverRatio >= 0 && o.handoverRatio <= 1, "handover ratio", o.handoverRatio,
          "must be in [0, 1] (0: where static equilibrium is lost)");
  require(o.method == SolutionMethod::Dynamic || o.planar, "method", 0,
          "static and hybrid need planar motion (the solver is planar)");
}

CcnbdScene buildCcnbdScene(Scene& scene, const CcnbdSceneOptions& o) {
  if (!scene.bodies.empty() || !scene.engines.empty())
    throw std::invalid_argument("buildCcnbdScene: the scene must be empty");
  validateCcnbdSceneOptions(o);
  CcnbdScene t;
  t.specimen = buildCcnbdSpecimen(scene, o.specimen);
  const Specimen& sp = t.specimen;
  const DiscGeometry& g = o.specimen.geometry;
  const double r = o.specimen.sweepRadius;
  const double rp = o.platenSweepRadiusFactor * r;

  // The platens touch the extreme core points of the specimen at zero overlap.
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
  t.topPlaten = scene.addBody(platenShape, sp.material, Vec3(0, yMax + r + rp + halfHeight, 0));
  t.bottomPlaten = scene.addBody(platenShape, sp.material, Vec3(0, yMin - r - rp - halfHeight, 0));
  for (int p : {t.topPlaten, t.bottomPlaten}) scene.bodies[p].fixedDofs = kDofAll;

  scene.addEngine<ForceResetter>();
  // Planar runs of the extruded specimen keep its mirror symmetry about z = 0.
  scene.addEngine<Collider>().planarMirror = o.planar;
  auto& law = scene.addEngine<ContactLaw>();
  law.planar = o.planar && o.planarContactKernels;
  law.segmentMeanForcePoint = o.edgeMeanForcePoint;
  auto& bonds = scene.addEngine<BondStrainUpdater>();
  bonds.normalModulus = o.bondNormalModulus;
  bonds.tangentialModulus = o.bondTangentialModulus;
  auto& failure = scene.addEngine<FailureChecker>();
  failure.criterion = o.criterion;
  failure.strainThreshold = o.strainThreshold;
  failure.compressionCountsTowardFailure = o.compressionCountsTowardFailure;
  auto& loader = scene.addEngine<PlatenLoader>();
  loader.topPlaten = t.topPlaten;
  loader.bottomPlaten = t.bottomPlaten;
  loader.strainRate = o.strainRate;
  loader.specimenHeight = g.diameter;
  loader.targetLoad = o.targetLoad;
  loader.failureDropFraction = o.failureDropFraction;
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
  t.history = &scene.addEngine<HistoryRecorder>();
  t.history->rowEvery = 0;  // automatic: the run driver spaces ~5,000 rows to its closure cap
  if (o.method == SolutionMethod::Dynamic) {
    auto& integrator = scene.addEngine<NewtonIntegrator>();
    integrator.planar = o.planar;
    integrator.safetyFactor = o.timeStepSafety;
    integrator.damping = o.numericalDamping;
    t.integrator = &integrator;
  } else {
    auto& solver = scene.addEngine<QuasiStaticSolver>();
    solver.incrementTime = o.staticIncrementStrain / o.strainRate;
    solver.handoverRatio = o.method == SolutionMethod::Hybrid ? o.handoverRatio : 0.0;
    solver.handoverOnInstability = o.method == SolutionMethod::Hybrid;
    solver.dynamicSafetyFactor = o.timeStepSafety;
    solver.dynamicDamping = o.numericalDamping;
    t.solver = &solver;
  }
  scene.clock.dt = o.method == SolutionMethod::Dynamic ? o.timeStep : 0.0;

  // The inputs, for the reports of runs made from a saved copy of this scene.
  auto put = [&](const char* key, double v) {
    // The shortest text that reads back as the same double (0.075, not 0.07499...).
    char text[40];
    for (int digits = 6; digits <= 17; ++digits) {
      std::snprintf(text, sizeof text, "%.*g", digits, v);
      if (std::strtod(text, nullptr) == v) break;
    }
    scene.info[key] = text;
  };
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
  put("bn_Pa", o.bondNormalModulus);
  put("bt_Pa", o.bondTangentialModulus);
  put("eps_th", o.strainThreshold);
  scene.info["criterion"] = criterionName(o.criterion);
  scene.info["compression_breaks"] = o.compressionCountsTowardFailure ? "yes" : "no";
  put("strain_rate_per_s", o.strainRate);
  put("numerical_damping", o.numericalDamping);
  // Dynamic scenes carry no method key, as before the static method existed.
  if (o.method != SolutionMethod::Dynamic)
    scene.info["method"] = o.method == SolutionMethod::Static ? "static" : "hybrid";
  if (o.method != SolutionMethod::Dynamic) put("static_increment_strain", o.staticIncrementStrain);
  if (o.edgeMeanForcePoint) scene.info["edge_force_point"] = "mean";
  if (o.method == SolutionMethod::Hybrid) put("handover_ratio", o.handoverRatio);
  scene.info["seed"] = std::to_string(o.specimen.mesh.seed);
  scene.info["target_cells"] = std::to_string(o.specimen.mesh.targetCells);

  t.loader = &loader;
  t.failure = &failure;
  t.bonds = &bonds;
  return t;
}

}  // namespace dsem
