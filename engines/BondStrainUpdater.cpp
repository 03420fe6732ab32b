#include "engines/BondStrainUpdater.hpp"

#include "scene/OrderedReduction.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dsem {

BondState bondState(const Bond& bd, const Body& b1, const Body& b2, const Eigen::Matrix3d& R1,
                    const Eigen::Matrix3d& R2, double bn, double bt) {
  const Vec3 n = (R1 * bd.normal1 - R2 * bd.normal2).normalized();
  const Vec3 p1 = b1.position + R1 * bd.anchor1;
  const Vec3 p2 = b2.position + R2 * bd.anchor2;
  const Vec3 D = p2 - p1;
  const double L0 = bd.length, A = bd.area;
  const double dn = D.dot(n);
  const Vec3 td = D - dn * n;
  BondState st;
  st.strainNormal = (dn - L0) / L0;
  st.strainTangential = td.norm() / L0;
  st.force1 = (bn * A * std::max(st.strainNormal, 0.0)) * n + (bt * A / L0) * td;
  st.point = 0.5 * (p1 + p2);
  return st;
}

void BondStrainUpdater::checkOwnParameters(const Scene*) const {
  const ParameterRules rules(*this);
  rules.positive("bn", normalModulus, "Pa, Bn", "normalModulus");
  rules.positive("bt", tangentialModulus, "Pa, Bt", "tangentialModulus");
}

void BondStrainUpdater::prepare(Scene& scene) {
  checkParameters(&scene);
  const int nb = static_cast<int>(scene.bodies.size());
  const auto& bonds = scene.bonds.bonds;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const Bond& b = bonds[k];
    if (b.body1 < 0 || b.body1 >= nb || b.body2 < 0 || b.body2 >= nb || b.body1 == b.body2)
      throw std::invalid_argument("BondStrainUpdater: bond " + std::to_string(k) + " joins no valid body pair");
    if (!(b.area > 0) || !(b.length > 0))
      throw std::invalid_argument("BondStrainUpdater: bond " + std::to_string(k) + " needs area > 0 and length > 0");
  }
  force1_.resize(bonds.size());
  torque1_.resize(bonds.size());
  torque2_.resize(bonds.size());
  reduction_ = OrderedReduction{};  // the bonds may be others than at the last prepare
}

void BondStrainUpdater::addStiffnessBounds(const Scene& scene, std::vector<double>& perBody) const {
  const double modulus = std::max(normalModulus, tangentialModulus);
  for (const Bond& b : scene.bonds.bonds) {
    if (b.broken) continue;
    const double k = modulus * b.area / b.length;
    perBody[b.body1] += k;
    perBody[b.body2] += k;
  }
}

double BondStrainUpdater::stiffnessBound(const Scene& scene) const {
  std::vector<double> perBody(scene.bodies.size(), 0.0);
  addStiffnessBounds(scene, perBody);
  double k = 0;
  for (double v : perBody) k = std::max(k, v);
  return k;
}

void BondStrainUpdater::run(Scene& scene) {
  std::vector<Bond>& bonds = scene.bonds.bonds;
  const long nb = static_cast<long>(bonds.size());
  // No-ops unless bonds were added since prepare(): the buffers only grow.
  force1_.resize(nb);
  torque1_.resize(nb);
  torque2_.resize(nb);
  const double bn = normalModulus, bt = tangentialModulus;
  // Each body's rotation matrix once per step: a body carries several bonds,
  // and a matrix turns a vector in half the work of a quaternion.
  const long bodies = static_cast<long>(scene.bodies.size());
  rotation_.resize(bodies);
  auto measure = [&](long k) {
    Bond& bd = bonds[k];
    if (bd.broken) return;
    const Body& b1 = scene.bodies[bd.body1];
    const Body& b2 = scene.bodies[bd.body2];
    const BondState st = bondState(bd, b1, b2, rotation_[bd.body1], rotation_[bd.body2], bn, bt);
    bd.strainNormal = st.strainNormal;
    bd.strainTangential = st.strainTangential;
    const Vec3& f1 = st.force1;
    const Vec3& x = st.point;
    force1_[k] = f1;
    torque1_[k] = (x - b1.position).cross(f1);
    torque2_[k] = -(x - b2.position).cross(f1);
  };
  // Each bond's terms to its two bodies, in the serial order (OrderedReduction).
  const double modulus = std::max(bn, bt);
  auto add = [&](long k, int side) {
    const Bond& bd = bonds[k];
    if (bd.broken) return;
    const double stiff = modulus * bd.area / bd.length;
    if (side == 0) {
      scene.stiffness[bd.body1] += stiff;
      scene.force[bd.body1] += force1_[k];
      scene.torque[bd.body1] += torque1_[k];
    } else {
      scene.stiffness[bd.body2] += stiff;
      scene.force[bd.body2] -= force1_[k];
      scene.torque[bd.body2] += torque2_[k];
    }
  };
  // Bonds are interactions like contacts: the same fork threshold applies.
  const int team = teamFor(nb, parallelThresholds.contacts);
  if (!reduction_.plannedFor(nb, team, 0))
    reduction_.plan(
        nb, team, bodies, 0, [&](long k) { return bonds[k].body1; }, [&](long k) { return bonds[k].body2; });
#pragma omp parallel num_threads(team) if (team > 1)
  {
#pragma omp for schedule(static)
    for (long i = 0; i < bodies; ++i) rotation_[i] = scene.bodies[i].orientation.toRotationMatrix();
    reduction_.measureAndAdd([&](long k, int) { measure(k); }, add);
  }
}

}  // namespace dsem
