#include "engines/FailureChecker.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsem {

// The normal strain the criterion reads (see the header on compression).
double FailureChecker::countedNormalStrain(double epsN) const {
  return compressionCountsTowardFailure ? epsN : std::max(epsN, 0.0);
}

bool FailureChecker::exceeds(double epsN, double epsT) const {
  epsN = countedNormalStrain(epsN);
  if (criterion == FailureCriterion::Quadratic) return epsN * epsN + epsT * epsT > strainThreshold * strainThreshold;
  return std::abs(epsN) + std::abs(epsT) > strainThreshold;
}

double FailureChecker::ratio(double epsN, double epsT) const {
  epsN = countedNormalStrain(epsN);
  if (criterion == FailureCriterion::Quadratic) return std::sqrt(epsN * epsN + epsT * epsT) / strainThreshold;
  return (std::abs(epsN) + std::abs(epsT)) / strainThreshold;
}

double FailureChecker::worstRatio(const Scene& scene) const {
  double worst = 0;
  for (const Bond& b : scene.bonds.bonds)
    if (!b.broken) worst = std::max(worst, ratio(b.strainNormal, b.strainTangential));
  return worst;
}

void FailureChecker::checkOwnParameters(const Scene*) const {
  ParameterRules(*this).inInterval("eps_th", strainThreshold, 0, true, 1, true, nullptr, "strainThreshold");
}

void FailureChecker::prepare(Scene& scene) {
  checkParameters(&scene);
  // Strains are only as fresh as the last BondStrainUpdater run: before it in
  // the list, this engine would judge the previous step's state.
  int self = -1, updater = -1;
  for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k) {
    if (scene.engines[k].get() == this) self = k;
    if (updater < 0 && dynamic_cast<const BondStrainUpdater*>(scene.engines[k].get())) updater = k;
  }
  if (self >= 0 && (updater < 0 || updater > self))
    throw std::invalid_argument(
        "FailureChecker reads the bond strains: put a BondStrainUpdater before it in the engine list");
}

void breakBond(Scene& scene, int k) {
  Bond& b = scene.bonds.bonds[k];
  b.broken = true;
  const Body& b1 = scene.bodies[b.body1];
  const Body& b2 = scene.bodies[b.body2];
  BondBreak br;
  br.step = scene.clock.step;
  br.time = scene.clock.time;
  br.bond = k;
  br.position = 0.5 * ((b1.position + b1.orientation * b.anchor1) + (b2.position + b2.orientation * b.anchor2));
  br.strainNormal = b.strainNormal;
  br.strainTangential = b.strainTangential;
  br.mode = b.strainNormal > b.strainTangential ? BreakMode::ModeI : BreakMode::ModeII;
  scene.bonds.breaks.push_back(br);
}

void FailureChecker::run(Scene& scene) {
  auto& bonds = scene.bonds.bonds;
  const long nb = static_cast<long>(bonds.size());
  // Most steps break nothing: find the first bond past the threshold in
  // parallel (a read-only scan), then break from there on in bond order,
  // one thread, as a serial loop would. A break changes only its own bond,
  // so the breaks and their order are the serial loop's.
  long first = nb;
#pragma omp parallel for schedule(static) reduction(min : first) if (nb >= parallelThresholds.contacts)
  for (long k = 0; k < nb; ++k)
    if (k < first && !bonds[k].broken && exceeds(bonds[k].strainNormal, bonds[k].strainTangential)) first = k;
  for (int k = static_cast<int>(first); k < static_cast<int>(nb); ++k) {
    Bond& b = bonds[k];
    if (b.broken || !exceeds(b.strainNormal, b.strainTangential)) continue;
    breakBond(scene, k);
  }
}

}  // namespace dsem
