#include "engines/RockBondLaw.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "engines/Collider.hpp"
#include "engines/FailureChecker.hpp"
#include "scene/Format.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/BondFactory.hpp"
#include "scene/Scene.hpp"
#include "scene/Shape.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dsem {

double rockDamage(double r, double rFinal) {
  if (!(r > 1)) return 0;
  if (!(rFinal > r)) return 1;
  return 1 - (rFinal - r) / (r * (rFinal - 1));
}

RockPointResponse rockPointResponse(const Vec3& D, const Vec3& n, double gap, double h, double damageBefore,
                                    const RockBondConstants& k) {
  const double dn = D.dot(n);
  const Vec3 slide = D - dn * n;
  RockPointResponse out;
  out.strainNormal = (dn - gap) / h;
  out.strainTangential = slide.norm() / h;
  const double sigma0 = k.bn * out.strainNormal, tau0 = k.bt * out.strainTangential;
  // The shear envelope read at the cut-off beyond it, where the cut-off governs.
  const double shearStrength = k.cohesion - k.frictionCoefficient * std::min(sigma0, k.tensileStrength);
  const double rTension = sigma0 / k.tensileStrength, rShear = tau0 / shearStrength;
  out.tensionGoverns = rTension >= rShear;
  out.onsetRatio = std::max(rTension, rShear);
  const double tension = std::max(sigma0, 0.0);
  const double openingEnergy = 0.5 * tension * tension / k.bn * h, slidingEnergy = 0.5 * tau0 * tau0 / k.bt * h;
  out.released = openingEnergy + slidingEnergy;
  double d = damageBefore;
  if (out.onsetRatio > 1 && out.released > 0) {
    out.slidingShare = slidingEnergy / out.released;
    const double Gc = k.fractureEnergyOpening + (k.fractureEnergySliding - k.fractureEnergyOpening) * out.slidingShare;
    const double r = out.onsetRatio;
    d = std::max(d, rockDamage(r, Gc * r * r / out.released));
  }
  out.damage = d;
  const double sigma = sigma0 > 0 ? (1 - d) * sigma0 : sigma0;
  out.traction1 = sigma * n + ((1 - d) * k.bt / h) * slide;
  return out;
}

RockBondResponse rockBondResponse(const Bond& bd, const RockBondState& st, const Body& b1, const Body& b2,
                                  const RockBondConstants& k) {
  const Vec3 n = (b1.orientation * bd.normal1 - b2.orientation * bd.normal2).normalized();
  const Vec3 c1 = b1.orientation * bd.anchor1, c2 = b2.orientation * bd.anchor2;
  const Vec3 a1 = b1.orientation * st.spread1[0], b1s = b1.orientation * st.spread1[1];
  const Vec3 a2 = b2.orientation * st.spread2[0], b2s = b2.orientation * st.spread2[1];
  const double h = st.band, weight = 0.25 * bd.area;
  RockBondResponse out;
  double meanNormal = 0;
  Vec3 meanSlide = Vec3::Zero();
  bool onsetNow = false;
  for (int j = 0; j < RockBondState::kPoints; ++j) {
    const double* sign = kRockPointSigns[j];
    const Vec3 r1 = c1 + sign[0] * a1 + sign[1] * b1s;  // from body 1's centre
    const Vec3 r2 = c2 + sign[0] * a2 + sign[1] * b2s;
    const Vec3 D = (b2.position + r2) - (b1.position + r1);
    const RockPointResponse p = rockPointResponse(D, n, bd.length, h, st.damage[j], k);
    out.damage[j] = p.damage;
    out.pressed = out.pressed || p.strainNormal < 0;
    out.worstRatio = std::max(out.worstRatio, p.onsetRatio);
    if (p.damage > st.damage[j]) {
      const double released = weight * p.released * (p.damage - st.damage[j]);
      out.dissipatedSliding += released * p.slidingShare;
      out.dissipatedOpening += released * (1 - p.slidingShare);
      if (!onsetNow) out.onset = p.tensionGoverns ? BreakMechanism::Tension : BreakMechanism::Shear;
      onsetNow = true;
    }
    const double sigma0 = k.bn * p.strainNormal, tau0 = k.bt * p.strainTangential;
    const double normalKept = sigma0 > 0 ? 1 - p.damage : 1;
    out.elasticEnergy += 0.5 * weight * h * (normalKept * sigma0 * sigma0 / k.bn + (1 - p.damage) * tau0 * tau0 / k.bt);
    const Vec3 f = weight * p.traction1;
    // Acting halfway between the point's two anchors.
    const Vec3 mid1 = 0.5 * (r1 + (b2.position - b1.position) + r2);
    out.force1 += f;
    out.torque1 += mid1.cross(f);
    out.torque2 -= (mid1 + b1.position - b2.position).cross(f);
    meanNormal += 0.25 * p.strainNormal;
    meanSlide += 0.25 * (D - D.dot(n) * n);
  }
  out.strainNormal = meanNormal;
  out.strainTangential = meanSlide.norm() / h;
  return out;
}

double latticeYoungsModulus(double bn, double bt) {
  const double a = bt / bn;
  return 4 * a * bn / (1 + 3 * a);
}

double latticePoissonRatio(double bn, double bt) {
  const double a = bt / bn;
  return (1 - a) / (1 + 3 * a);
}

BreakMechanism breakMechanism(const RockBondState& s) {
  const double total = s.dissipatedOpening + s.dissipatedSliding;
  const double opening = total > 0 ? s.dissipatedOpening / total : (s.onset == BreakMechanism::Tension ? 1 : 0);
  if (s.onset == BreakMechanism::Tension && opening >= 0.75) return BreakMechanism::Tension;
  if (s.onset == BreakMechanism::Shear && opening <= 0.25) return BreakMechanism::Shear;
  return BreakMechanism::Mixed;
}

RockBondConstants RockBondLaw::constants() const {
  RockBondConstants k;
  k.bn = normalModulus;
  k.bt = tangentialModulus;
  k.tensileStrength = tensileStrength;
  k.cohesion = cohesion;
  k.frictionCoefficient = std::tan(frictionAngleDeg * std::numbers::pi / 180);
  k.fractureEnergyOpening = fractureEnergyOpening;
  k.fractureEnergySliding = fractureEnergySliding;
  return k;
}

void RockBondLaw::checkOwnParameters(const Scene*) const {
  const ParameterRules rules(*this);
  rules.positive("bn", normalModulus, "Pa, Bn", "normalModulus");
  rules.positive("bt", tangentialModulus, "Pa, Bt", "tangentialModulus");
  rules.positive("tensile_strength", tensileStrength, "Pa, sigma_t", "tensileStrength");
  rules.positive("cohesion", cohesion, "Pa, c", "cohesion");
  rules.inInterval("friction_angle_deg", frictionAngleDeg, 0, false, 90, true, "deg, phi", "frictionAngleDeg");
  rules.positive("fracture_energy_opening", fractureEnergyOpening, "J/m^2, G_I", "fractureEnergyOpening");
  rules.positive("fracture_energy_sliding", fractureEnergySliding, "J/m^2, G_II", "fractureEnergySliding");
  // The Mohr-Coulomb line must stay above zero up to the cut-off.
  const double reach = constants().frictionCoefficient * tensileStrength;
  if (!(cohesion > reach))
    rules.fail("cohesion",
               "cohesion = " + formatNumber(cohesion) + " Pa must exceed tan(phi) sigma_t = " + formatNumber(reach) +
                   " Pa (the shear envelope would close before the tension cut-off)",
               formatNumber(cohesion), "must exceed tan(phi) sigma_t");
}

// The face's band and its principal half-spreads, from face 1 of the bond
// (the two faces of a bond coincide at creation).
void RockBondLaw::initialiseState(const Scene& scene, int k, RockBondState& st) const {
  const Bond& b = scene.bonds.bonds[k];
  const Body &b1 = scene.bodies[b.body1], &b2 = scene.bodies[b.body2];
  const Vec3 n = (b1.orientation * b.normal1 - b2.orientation * b.normal2).normalized();
  st.band = (b2.position - b1.position).dot(n);
  if (!(st.band > b.length))
    throw std::invalid_argument("RockBondLaw: bond " + std::to_string(k) + "'s cell centroids are " +
                                formatNumber(st.band) + " m apart across its face, not more than its gap " +
                                formatNumber(b.length) + " m");
  const Shape& shape = scene.shapes[b1.shape];
  const Face& face = shape.faces[b.face1];
  const FaceArea fa = faceAreaCentroid(shape, b.face1);
  // Second moment of the face about its centroid, body 1's frame: a fan of
  // triangles (c, v_i, v_i+1), each A_t / 12 (sum v v^T + (sum v)(sum v)^T)
  // relative to c.
  Mat3 moment = Mat3::Zero();
  const std::size_t m = face.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3 p = shape.vertices[face.vertices[i]] - fa.centroid;
    const Vec3 q = shape.vertices[face.vertices[(i + 1) % m]] - fa.centroid;
    const double area = 0.5 * p.cross(q).dot(face.normal);
    moment += area / 12 * (p * p.transpose() + q * q.transpose() + (p + q) * (p + q).transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(moment);
  // The two largest eigenvalues lie in the face's plane; the smallest (~0) is along its normal.
  const Mat3 toBody2 = (b2.orientation.conjugate() * b1.orientation).toRotationMatrix();
  for (int a = 0; a < 2; ++a) {
    const double lambda = std::max(eig.eigenvalues()[2 - a], 0.0);
    const Vec3 spread = std::sqrt(lambda / fa.area) * eig.eigenvectors().col(2 - a);
    st.spread1[a] = spread;
    st.spread2[a] = toBody2 * spread;
  }
}

void RockBondLaw::initialiseStates(Scene& scene) const {
  auto& bonds = scene.bonds.bonds;
  auto& rock = scene.bonds.rock;
  if (rock.size() == bonds.size()) return;
  if (!rock.empty())
    throw std::invalid_argument("RockBondLaw: the scene holds " + std::to_string(rock.size()) + " bond states for " +
                                std::to_string(bonds.size()) + " bonds");
  rock.resize(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) initialiseState(scene, static_cast<int>(k), rock[k]);
}

// A band wider than 2 G Bn / sigma^2 would release more energy at the peak
// than the crack may dissipate: the softening branch would snap back.
void RockBondLaw::checkCrackBands(const Scene& scene) const {
  const RockBondConstants k = constants();
  const double limitOpening = 2 * k.fractureEnergyOpening * k.bn / (k.tensileStrength * k.tensileStrength);
  const double limitSliding = 2 * k.fractureEnergySliding * k.bt / (k.cohesion * k.cohesion);
  const double limit = std::min(limitOpening, limitSliding);
  double widest = 0;
  for (const RockBondState& s : scene.bonds.rock) widest = std::max(widest, s.band);
  if (widest >= limit)
    throw std::invalid_argument("RockBondLaw: the widest crack band, h = " + formatNumber(widest) +
                                " m (the cells' centroid distance), is not below the crack-band limit " +
                                (limitOpening <= limitSliding ? "2 G_I Bn / sigma_t^2 = " : "2 G_II Bt / c^2 = ") +
                                formatNumber(limit) + " m: use smaller cells or a larger fracture energy");
}

void RockBondLaw::prepare(Scene& scene) {
  checkParameters(&scene);
  for (const auto& e : scene.engines) {
    if (dynamic_cast<const BondStrainUpdater*>(e.get()) || dynamic_cast<const FailureChecker*>(e.get()))
      throw std::invalid_argument(
          "RockBondLaw replaces the BondStrainUpdater and the FailureChecker: a list may hold one law, not both");
    if (const auto* c = dynamic_cast<const Collider*>(e.get()); c && !c->skipBondedPairs)
      throw std::invalid_argument(
          "RockBondLaw carries compression across bonded faces: the Collider must skip bonded pairs "
          "(skip_bonded_pairs), or the contact law would carry it again");
  }
  const int nb = static_cast<int>(scene.bodies.size());
  const auto& bonds = scene.bonds.bonds;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const Bond& b = bonds[k];
    if (b.body1 < 0 || b.body1 >= nb || b.body2 < 0 || b.body2 >= nb || b.body1 == b.body2)
      throw std::invalid_argument("RockBondLaw: bond " + std::to_string(k) + " joins no valid body pair");
    if (!(b.area > 0) || !(b.length > 0))
      throw std::invalid_argument("RockBondLaw: bond " + std::to_string(k) + " needs area > 0 and length > 0");
  }
  initialiseStates(scene);
  checkCrackBands(scene);
  terms_.resize(bonds.size());
  reduction_ = OrderedReduction{};
}

void RockBondLaw::addStiffnessBounds(const Scene& scene, std::vector<double>& perBody) const {
  const double modulus = std::max(normalModulus, tangentialModulus);
  const auto& bonds = scene.bonds.bonds;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds[k].broken) continue;
    // Before the first prepare the band is not known yet: the gap bounds it from below.
    const double h = k < scene.bonds.rock.size() ? scene.bonds.rock[k].band : bonds[k].length;
    const double s = modulus * bonds[k].area / h;
    perBody[bonds[k].body1] += s;
    perBody[bonds[k].body2] += s;
  }
}

double RockBondLaw::stiffnessBound(const Scene& scene) const {
  std::vector<double> perBody(scene.bodies.size(), 0.0);
  addStiffnessBounds(scene, perBody);
  double k = 0;
  for (double v : perBody) k = std::max(k, v);
  return k;
}

void RockBondLaw::run(Scene& scene) {
  std::vector<Bond>& bonds = scene.bonds.bonds;
  std::vector<RockBondState>& rock = scene.bonds.rock;
  const long nb = static_cast<long>(bonds.size());
  terms_.resize(nb);
  const RockBondConstants k = constants();
  const double modulus = std::max(k.bn, k.bt);
  auto measure = [&](long i) {
    Bond& bd = bonds[i];
    BondTerms& t = terms_[i];
    if (bd.broken) {
      t.body1 = -1;
      return;
    }
    RockBondState& s = rock[i];
    const Body &b1 = scene.bodies[bd.body1], &b2 = scene.bodies[bd.body2];
    const RockBondResponse r = rockBondResponse(bd, s, b1, b2, k);
    bd.strainNormal = r.strainNormal;
    bd.strainTangential = r.strainTangential;
    // Softened through, a face breaks once it no longer presses on itself: a
    // closed crack handed to the contact law would meet the contact springs
    // at its present overlap, which are stiffer than the bond, and gain
    // energy it never stored.
    bool through = !r.pressed;
    for (int j = 0; j < RockBondState::kPoints; ++j) {
      s.damage[j] = r.damage[j];
      through = through && r.damage[j] >= 1;
    }
    s.dissipatedOpening += r.dissipatedOpening;
    s.dissipatedSliding += r.dissipatedSliding;
    if (s.onset == BreakMechanism::None) s.onset = r.onset;
    t = {r.force1, r.torque1, r.torque2, modulus * bd.area / s.band, bd.body1, bd.body2, through};
  };
  auto add = [&](long i, int side) {
    const BondTerms& t = terms_[i];
    if (t.body1 < 0) return;
    if (side == 0) {
      scene.stiffness[t.body1] += t.stiffness;
      scene.force[t.body1] += t.force1;
      scene.torque[t.body1] += t.torque1;
    } else {
      scene.stiffness[t.body2] += t.stiffness;
      scene.force[t.body2] -= t.force1;
      scene.torque[t.body2] += t.torque2;
    }
  };
  const int team = teamFor(nb, parallelThresholds.contacts);
  if (!reduction_.plannedFor(nb, team, 0))
    reduction_.plan(
        nb, team, static_cast<long>(scene.bodies.size()), 0, [&](long i) { return bonds[i].body1; },
        [&](long i) { return bonds[i].body2; });
#pragma omp parallel num_threads(team) if (team > 1)
  reduction_.measureAndAdd([&](long i, int) { measure(i); }, add);
  breakSoftenedBonds(scene);
}

// One thread, in bond order: the breaks and their order are the serial loop's.
void RockBondLaw::breakSoftenedBonds(Scene& scene) {
  const long nb = static_cast<long>(scene.bonds.bonds.size());
  for (long i = 0; i < nb; ++i) {
    if (terms_[i].body1 < 0 || !terms_[i].breaks) continue;
    breakBond(scene, static_cast<int>(i));
    scene.bonds.breaks.back().mechanism = breakMechanism(scene.bonds.rock[i]);
  }
}

double RockBondLaw::worstRatio(const Scene& scene) const {
  const RockBondConstants k = constants();
  const auto& bonds = scene.bonds.bonds;
  double worst = 0;
  for (std::size_t i = 0; i < bonds.size() && i < scene.bonds.rock.size(); ++i) {
    if (bonds[i].broken) continue;
    const Bond& b = bonds[i];
    worst = std::max(
        worst, rockBondResponse(b, scene.bonds.rock[i], scene.bodies[b.body1], scene.bodies[b.body2], k).worstRatio);
  }
  return worst;
}

double RockBondLaw::elasticEnergy(const Scene& scene) const {
  const RockBondConstants k = constants();
  const auto& bonds = scene.bonds.bonds;
  double e = 0;
  for (std::size_t i = 0; i < bonds.size() && i < scene.bonds.rock.size(); ++i) {
    if (bonds[i].broken) continue;
    const Bond& b = bonds[i];
    e += rockBondResponse(b, scene.bonds.rock[i], scene.bodies[b.body1], scene.bodies[b.body2], k).elasticEnergy;
  }
  return e;
}

double RockBondLaw::dissipatedEnergy(const Scene& scene) const {
  double e = 0;
  for (const RockBondState& s : scene.bonds.rock) e += s.dissipatedOpening + s.dissipatedSliding;
  return e;
}

}  // namespace dsem
