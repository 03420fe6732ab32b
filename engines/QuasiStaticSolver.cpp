#include "engines/QuasiStaticSolver.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "engines/RockBondLaw.hpp"
#include "scene/Format.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/EquilibriumKernels.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace dsem {
namespace {

using equilibrium::Ad;
using equilibrium::P2;
using equilibrium::P3;
using Der = Eigen::Matrix<double, 6, 1>;

inline Quat turnAboutZ(double angle) { return Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())); }

// A world point of a body as an Ad pair: its derivatives along x, y and theta
// of that body (slots base .. base + 2).
inline P2<Ad> adPoint(double px, double py, const Vec3& centre, int base) {
  Der dx = Der::Zero(), dy = Der::Zero();
  dx[base] = 1;
  dy[base + 1] = 1;
  dx[base + 2] = -(py - centre.y());
  dy[base + 2] = px - centre.x();
  return P2<Ad>(Ad(px, dx), Ad(py, dy));
}
// A world direction that turns with a body: derivative along theta only.
inline P3<Ad> adDirection(const Vec3& n, int base) {
  Der dx = Der::Zero(), dy = Der::Zero();
  dx[base + 2] = -n.y();
  dy[base + 2] = n.x();
  return P3<Ad>(Ad(n.x(), dx), Ad(n.y(), dy), Ad(n.z(), Der::Zero()));
}
inline P3<Ad> adAnchor(const Vec3& p, const Vec3& centre, int base) {
  const P2<Ad> xy = adPoint(p.x(), p.y(), centre, base);
  return P3<Ad>(xy.x(), xy.y(), Ad(p.z(), Der::Zero()));
}

}  // namespace

Vec3 QuasiStaticSolver::rateOf(int i) const {
  return i >= 0 && static_cast<std::size_t>(i) < rate_.size() ? rate_[i] : Vec3::Zero();
}
double QuasiStaticSolver::turnRateOf(int i) const {
  return i >= 0 && static_cast<std::size_t>(i) < turnRate_.size() ? turnRate_[i] : 0.0;
}

void QuasiStaticSolver::stop(const std::string& why) {
  stopped_ = true;
  stopReason_ = why;
}

void QuasiStaticSolver::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  if (!planar)
    rules.fail("planar", "planar = false: it solves planar scenes only (planar = true: x, y and the rotation about z)");
  rules.positive("increment_time", incrementTime, "s", "incrementTime");
  rules.inInterval("relative_tolerance", relativeTolerance, 0, true, 0.01, true, nullptr, "relativeTolerance");
  rules.atLeast("max_iterations", maxIterations, 1, nullptr, "maxIterations");
  rules.atLeast("max_cuts", maxCuts, 0, nullptr, "maxCuts");
  rules.inInterval("event_tolerance", eventTolerance, 0, true, 0.1, true, nullptr, "eventTolerance");
  rules.atLeast("max_events_per_increment", maxEventsPerIncrement, 1, nullptr, "maxEventsPerIncrement");
  rules.inInterval("handover_ratio", handoverRatio, 0, false, 1, false, "0: static to the end", "handoverRatio");
  checkTimeStepSafety(rules, "dynamic_safety_factor", dynamicSafetyFactor, "dynamicSafetyFactor");
  checkDamping(rules, "dynamic_damping", dynamicDamping, "dynamicDamping");
  rules.inInterval("kink_width", kinkWidth, 0, false, 1e-6, false, "m", "kinkWidth");
  if (!scene || !restored) return;
  rules.perBody("rates", rate_.size(), *scene, "per-body rates");
  if (turnRate_.size() != rate_.size()) rules.fail("turn_rates", "its rates and turn rates differ in length");
  for (const Vec3& v : rate_) rules.finite("rates", v, "a rate");
  for (double v : turnRate_) rules.finite("turn_rates", v, "a turn rate");
  rules.finite("residual", residual_);
}

void QuasiStaticSolver::prepare(Scene& scene) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("QuasiStaticSolver: " + what); };
  checkParameters(&scene);
  collider_ = scene.findEngine<Collider>();
  contactLaw_ = scene.findEngine<ContactLaw>();
  bondEngine_ = scene.findEngine<BondStrainUpdater>();
  failure_ = scene.findEngine<FailureChecker>();
  rockLaw_ = scene.findEngine<RockBondLaw>();
  if (!collider_ || !contactLaw_) bad("needs a Collider and a ContactLaw in the engine list");
  checkRockLaw(scene);
  for (const auto& e : scene.engines)
    if (dynamic_cast<const NewtonIntegrator*>(e.get())) bad("takes the NewtonIntegrator's place: the list has both");
  if (failure_ && !bondEngine_) bad("a FailureChecker needs a BondStrainUpdater");

  const std::size_t n = scene.bodies.size();
  dof_.assign(3 * n, -1);
  unknowns_ = 0;
  double radius = 0;
  int free = 0;
  double thinnest = INFINITY;
  for (const Body& b : scene.bodies) thinnest = std::min(thinnest, scene.shapes[b.shape].sweepRadius);
  stepCap_ = std::isfinite(thinnest) && thinnest > 0 ? 0.25 * thinnest : INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    const std::uint8_t fixed[3] = {kDofX, kDofY, kDofRotZ};
    for (int k = 0; k < 3; ++k)
      if (!(b.fixedDofs & fixed[k])) dof_[3 * i + k] = unknowns_++;
    if (b.isFixed(kDofAll)) continue;
    const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
    double r = 0;
    for (const auto& v : scene.shapes[b.shape].vertices) r = std::max(r, (R * v).head<2>().norm());
    radius += r;
    ++free;
  }
  // From a checkpoint: the scales the run was solved with (recomputing them
  // from the present orientations would round differently, and the solves
  // with them), as the NewtonIntegrator keeps its planar inertias.
  const bool keepScales =
      restored && inertiaOfUnknown_.size() == static_cast<std::size_t>(unknowns_) && lengthScale_ > 0;
  if (!keepScales) {
    // Rotations are solved as theta times this length, so that every unknown
    // is a length and every equation a force.
    lengthScale_ = free > 0 && radius > 0 ? radius / free : 1.0;
    inertiaOfUnknown_.assign(unknowns_, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Body& b = scene.bodies[i];
      const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
      const double izz = (R * b.inertia.asDiagonal() * R.transpose())(2, 2);
      for (int k = 0; k < 3; ++k)
        if (dof_[3 * i + k] >= 0)
          inertiaOfUnknown_[dof_[3 * i + k]] = k < 2 ? b.mass : izz / (lengthScale_ * lengthScale_);
    }
  }
  if (rate_.size() != n || !restored) {
    rate_.assign(n, Vec3::Zero());
    turnRate_.assign(n, 0.0);
  }
  // The static method keeps every body at rest: the contact law then reads no
  // dashpot and adds no slip of its own. The platens keep their prescribed velocity.
  for (Body& b : scene.bodies) {
    b.velocity.setZero();
    b.angularVelocity.setZero();
  }
  if (!(scene.clock.dt > 0)) scene.clock.dt = incrementTime;
  const std::size_t m = scene.materials.size();
  table_.resize(m * m);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) table_[i * m + j] = ContactLaw::combine(scene.materials[i], scene.materials[j]);
  features_.classify(scene);
  reducedRevision_ = patternRevision_ = ~std::uint64_t{0};
  analyzed_ = false;
  turned_.assign(n, 0.0);
}

void QuasiStaticSolver::saveStart(const Scene& scene) {
  start_.position.resize(scene.bodies.size());
  start_.orientation.resize(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    start_.position[i] = scene.bodies[i].position;
    start_.orientation[i] = scene.bodies[i].orientation;
  }
  std::fill(turned_.begin(), turned_.end(), 0.0);
}

void QuasiStaticSolver::restoreStart(Scene& scene) {
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    scene.bodies[i].position = start_.position[i];
    scene.bodies[i].orientation = start_.orientation[i];
  }
  std::fill(turned_.begin(), turned_.end(), 0.0);
  scene.geometry.updatePositions(scene);
}

void QuasiStaticSolver::moveTo(Scene& scene, double fraction) {
  const double h = fraction * incrementTime;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    Body& b = scene.bodies[i];
    Vec3 x = start_.position[i];
    for (int k = 0; k < 2; ++k) x[k] += h * ((b.fixedDofs & (kDofX << k)) ? b.prescribedVelocity[k] : rate_[i][k]);
    b.position = x;
    const double turn = h * ((b.fixedDofs & kDofRotZ) ? b.prescribedAngularVelocity.z() : turnRate_[i]);
    b.orientation = (turnAboutZ(turn) * start_.orientation[i]).normalized();
    turned_[i] = turn;
  }
  scene.geometry.updatePositions(scene);
}

void QuasiStaticSolver::applyCorrection(Scene& scene, const Eigen::VectorXd& du, double alpha) {
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    Body& b = scene.bodies[i];
    for (int k = 0; k < 2; ++k)
      if (dof_[3 * i + k] >= 0) b.position[k] += alpha * du[dof_[3 * i + k]];
    if (dof_[3 * i + 2] >= 0) {
      const double turn = alpha * du[dof_[3 * i + 2]] / lengthScale_;
      b.orientation = (turnAboutZ(turn) * b.orientation).normalized();
      turned_[i] += turn;
    }
  }
  scene.geometry.updatePositions(scene);
}

void QuasiStaticSolver::refreshList(Scene& scene) {
  ContactList& list = scene.contacts;
  list.syncSprings();  // the springs the contact law holds (a hybrid run) are read below
  if (reducedRevision_ != list.revision || reduced_.size() != list.pairs.size()) {
    long reduced = 0, twins = 0;
    reduceContactList(features_, scene.geometry, list, reduced_, contactLaw_->mergeTwins, reduced, twins);
    const long general = static_cast<long>(list.pairs.size()) - reduced;
    if (general > 0)
      throw std::invalid_argument("QuasiStaticSolver: " + std::to_string(general) +
                                  " listed feature pairs do not reduce to the plane (bodies that are not extrusions, "
                                  "or features on different levels); the static method needs a planar scene of "
                                  "extruded bodies: use the dynamic method");
    reducedRevision_ = list.revision;
    trialSprings_.assign(list.pairs.size(), Vec3::Zero());
  }
  if (patternRevision_ != list.revision) buildPattern(scene);
}

void QuasiStaticSolver::buildPattern(const Scene& scene) {
  const ContactList& list = scene.contacts;
  const auto& bonds = scene.bonds.bonds;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(36 * (list.contacts.size() + bonds.size()) + unknowns_);
  auto blockRows = [&](int b1, int b2, int a) { return dof_[3 * (a < 3 ? b1 : b2) + a % 3]; };
  auto addBlock = [&](int b1, int b2) {
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) {
        const int r = blockRows(b1, b2, a), col = blockRows(b1, b2, c);
        if (r >= 0 && col >= 0) triplets.emplace_back(r, col, 0.0);
      }
  };
  for (const Contact& c : list.contacts) addBlock(c.body1, c.body2);
  for (const Bond& b : bonds) addBlock(b.body1, b.body2);
  for (int u = 0; u < unknowns_; ++u) triplets.emplace_back(u, u, 0.0);
  matrix_.resize(unknowns_, unknowns_);
  matrix_.setFromTriplets(triplets.begin(), triplets.end());
  matrix_.makeCompressed();
  auto offset = [&](int r, int col) -> long {
    if (r < 0 || col < 0) return -1;
    const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
    const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
    const int* at = std::lower_bound(begin, end, r);
    return at - matrix_.innerIndexPtr();
  };
  auto blockOffsets = [&](int b1, int b2, long* out) {
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) out[6 * a + c] = offset(blockRows(b1, b2, a), blockRows(b1, b2, c));
  };
  contactOffsets_.resize(36 * list.contacts.size());
  for (std::size_t c = 0; c < list.contacts.size(); ++c)
    blockOffsets(list.contacts[c].body1, list.contacts[c].body2, contactOffsets_.data() + 36 * c);
  bondOffsets_.resize(36 * bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k)
    blockOffsets(bonds[k].body1, bonds[k].body2, bondOffsets_.data() + 36 * k);
  diagonalOffsets_.resize(unknowns_);
  for (int u = 0; u < unknowns_; ++u) diagonalOffsets_[u] = offset(u, u);
  patternRevision_ = list.revision;
  analyzed_ = false;
}

double QuasiStaticSolver::evaluate(Scene& scene, bool tangent) {
  refreshList(scene);
  interactionLoads(scene, tangent);
  gatherResidual(scene);
  if (tangent) assembleTangent(static_cast<long>(scene.contacts.contacts.size()), scene.bonds.bonds);
  return unknowns_ > 0 ? rhs_.lpNorm<Eigen::Infinity>() : 0.0;
}

// Each interaction's loads on its two bodies, and with `tangent` their 6x6
// derivative by forward-mode automatic differentiation.
void QuasiStaticSolver::interactionLoads(Scene& scene, bool tangent) {
  contactLoads(scene, tangent);
  bondLoads(scene, tangent);
}

// Each contact's loads on its two bodies, summed over its feature pairs (the
// trial springs kept for the accepted state), and with `tangent` their 6x6
// blocks; in parallel.
void QuasiStaticSolver::contactLoads(Scene& scene, bool tangent) {
  ContactList& list = scene.contacts;
  const WorldGeometry& g = scene.geometry;
  const long nc = static_cast<long>(list.contacts.size());
  contactLoads_.assign(6 * nc, 0.0);
  if (tangent) contactTangent_.assign(36 * nc, 0.0);
  const int materials = static_cast<int>(scene.materials.size());

  auto motion = [&](int body, auto scalar, int base) {
    using S = decltype(scalar);
    const Body& b = scene.bodies[body];
    equilibrium::BodyMotion<S> m;
    const Vec3 moved = b.position - start_.position[body];
    if constexpr (std::is_same_v<S, double>) {
      m.centre = P2<double>(b.position.x(), b.position.y());
      m.moved = P2<double>(moved.x(), moved.y());
      m.turned = turned_[body];
    } else {
      m.centre = P2<Ad>(Ad(b.position.x(), 6, base), Ad(b.position.y(), 6, base + 1));
      m.moved = P2<Ad>(Ad(moved.x(), 6, base), Ad(moved.y(), 6, base + 1));
      m.turned = Ad(turned_[body], 6, base + 2);
    }
    return m;
  };

  auto contactKernel = [&](long c, auto scalar) {
    using S = decltype(scalar);
    const Contact& ct = list.contacts[c];
    const Body& b1 = scene.bodies[ct.body1];
    const Body& b2 = scene.bodies[ct.body2];
    const PairParameters& pp = table_[b1.material * materials + b2.material];
    const double r1 = scene.shapes[b1.shape].sweepRadius, r2 = scene.shapes[b2.shape].sweepRadius;
    const equilibrium::ContactSetting cs{
        r1,        r2, pp.kn, pp.kt, pp.friction, std::is_same_v<S, double> || !nearKinks_ ? 0.0 : 1e-9 * (r1 + r2),
        smoothing_};
    const equilibrium::BodyMotion<S> m1 = motion(ct.body1, scalar, 0), m2 = motion(ct.body2, scalar, 3);
    auto xy = [&](int v) -> P2<S> {
      const Vec3& p = g.vertex[v];
      if constexpr (std::is_same_v<S, double>) {
        return P2<double>(p.x(), p.y());
      } else {
        const bool first = g.bodyOfVertex[v] == ct.body1;
        return adPoint(p.x(), p.y(), first ? b1.position : b2.position, first ? 0 : 3);
      }
    };
    equilibrium::PairLoads<S> loads;
    loads.clear();
    for (int k = 0; k < ct.pairCount; ++k) {
      const long index = ct.firstPair + k;
      const PlanarPair& pl = reduced_[index];
      trialSprings_[index].setZero();
      if (pl.kind == PlanarKind::Twin || pl.kind == PlanarKind::General) continue;
      const Vec3& s0 = list.pairs[index].shear;
      Eigen::Vector2d spring;
      double overlap = 0;
      if (equilibrium::addContactPair<S>(g, pl, xy, m1, m2, cs, Eigen::Vector2d(s0.x(), s0.y()), spring, overlap,
                                         loads))
        trialSprings_[index] = Vec3(spring.x(), spring.y(), 0.0);
    }
    for (int a = 0; a < 6; ++a) {
      contactLoads_[6 * c + a] = equilibrium::val(loads.f[a]);
      if constexpr (!std::is_same_v<S, double>)
        for (int d = 0; d < 6; ++d) contactTangent_[36 * c + 6 * a + d] = loads.f[a].derivatives()[d];
    }
  };
#pragma omp parallel for schedule(static) if (nc >= parallelThresholds.contacts)
  for (long c = 0; c < nc; ++c) {
    if (tangent)
      contactKernel(c, Ad(0.0));
    else
      contactKernel(c, 0.0);
  }
}

// Each intact bond's loads (the paper's law or the rock law's four points),
// and with `tangent` their 6x6 blocks; in parallel.
void QuasiStaticSolver::bondLoads(Scene& scene, bool tangent) {
  const auto& bonds = scene.bonds.bonds;
  const long nb = static_cast<long>(bonds.size());
  bondLoads_.assign(6 * nb, 0.0);
  if (tangent) bondTangent_.assign(36 * nb, 0.0);
  std::vector<Eigen::Matrix3d>& rotation = rotation_;
  rotation.resize(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) rotation[i] = scene.bodies[i].orientation.toRotationMatrix();
  const double bn = bondEngine_ ? bondEngine_->normalModulus : 0, bt = bondEngine_ ? bondEngine_->tangentialModulus : 0;
  auto bondKernel = [&](long k, auto scalar) {
    using S = decltype(scalar);
    const Bond& bd = bonds[k];
    const Body& b1 = scene.bodies[bd.body1];
    const Body& b2 = scene.bodies[bd.body2];
    const Vec3 p1 = b1.position + rotation[bd.body1] * bd.anchor1, p2 = b2.position + rotation[bd.body2] * bd.anchor2;
    const Vec3 n1 = rotation[bd.body1] * bd.normal1, n2 = rotation[bd.body2] * bd.normal2;
    equilibrium::PairLoads<S> loads;
    loads.clear();
    if constexpr (std::is_same_v<S, double>) {
      equilibrium::addBond<double>(p1, p2, n1, n2, b1.position.head<2>(), b2.position.head<2>(), bd.length, bd.area, bn,
                                   bt, 0.0, smoothing_, loads);
    } else {
      const P2<Ad> c1(Ad(b1.position.x(), 6, 0), Ad(b1.position.y(), 6, 1));
      const P2<Ad> c2(Ad(b2.position.x(), 6, 3), Ad(b2.position.y(), 6, 4));
      equilibrium::addBond<Ad>(adAnchor(p1, b1.position, 0), adAnchor(p2, b2.position, 3), adDirection(n1, 0),
                               adDirection(n2, 3), c1, c2, bd.length, bd.area, bn, bt, nearKinks_ ? 1e-9 : 0.0,
                               smoothing_, loads);
    }
    for (int a = 0; a < 6; ++a) {
      bondLoads_[6 * k + a] = equilibrium::val(loads.f[a]);
      if constexpr (!std::is_same_v<S, double>)
        for (int d = 0; d < 6; ++d) bondTangent_[36 * k + 6 * a + d] = loads.f[a].derivatives()[d];
    }
  };

  auto rockKernel = [&](long k, auto scalar) {
    using S = decltype(scalar);
    const Bond& bd = bonds[k];
    const RockBondState& st = scene.bonds.rock[k];
    const Body& b1 = scene.bodies[bd.body1];
    const Body& b2 = scene.bodies[bd.body2];
    const Eigen::Matrix3d &R1 = rotation[bd.body1], &R2 = rotation[bd.body2];
    const Vec3 n1 = R1 * bd.normal1, n2 = R2 * bd.normal2;
    equilibrium::PairLoads<S> loads;
    loads.clear();
    for (int j = 0; j < RockBondState::kPoints; ++j) {
      const double* sign = kRockPointSigns[j];
      const Vec3 p1 = b1.position + R1 * (bd.anchor1 + sign[0] * st.spread1[0] + sign[1] * st.spread1[1]);
      const Vec3 p2 = b2.position + R2 * (bd.anchor2 + sign[0] * st.spread2[0] + sign[1] * st.spread2[1]);
      if constexpr (std::is_same_v<S, double>) {
        equilibrium::addRockBondPoint<double>(p1, p2, n1, n2, b1.position.head<2>(), b2.position.head<2>(),
                                              bd.length, st.band, 0.25 * bd.area, rockModuli_[0], rockModuli_[1],
                                              loads);
      } else {
        const P2<Ad> c1(Ad(b1.position.x(), 6, 0), Ad(b1.position.y(), 6, 1));
        const P2<Ad> c2(Ad(b2.position.x(), 6, 3), Ad(b2.position.y(), 6, 4));
        equilibrium::addRockBondPoint<Ad>(adAnchor(p1, b1.position, 0), adAnchor(p2, b2.position, 3),
                                          adDirection(n1, 0), adDirection(n2, 3), c1, c2, bd.length, st.band,
                                          0.25 * bd.area, rockModuli_[0], rockModuli_[1], loads);
      }
    }
    for (int a = 0; a < 6; ++a) {
      bondLoads_[6 * k + a] = equilibrium::val(loads.f[a]);
      if constexpr (!std::is_same_v<S, double>)
        for (int d = 0; d < 6; ++d) bondTangent_[36 * k + 6 * a + d] = loads.f[a].derivatives()[d];
    }
  };

  if (bondEngine_) {
#pragma omp parallel for schedule(static) if (nb >= parallelThresholds.contacts)
    for (long k = 0; k < nb; ++k) {
      if (bonds[k].broken) continue;
      if (tangent)
        bondKernel(k, Ad(0.0));
      else
        bondKernel(k, 0.0);
    }
  } else if (rockLaw_) {
#pragma omp parallel for schedule(static) if (nb >= parallelThresholds.contacts)
    for (long k = 0; k < nb; ++k) {
      if (bonds[k].broken) continue;
      if (tangent)
        rockKernel(k, Ad(0.0));
      else
        rockKernel(k, 0.0);
    }
  }

}

// Fixed-order sums: the same bits for any number of threads.
void QuasiStaticSolver::gatherResidual(const Scene& scene) {
  const auto& list = scene.contacts;
  const auto& bonds = scene.bonds.bonds;
  const long nc = static_cast<long>(list.contacts.size());
  const long nb = static_cast<long>(bonds.size());
  rhs_.setZero(unknowns_);
  std::vector<Vec3>& reaction = reaction_;
  reaction.assign(scene.bodies.size(), Vec3::Zero());
  const double scale[3] = {1.0, 1.0, 1.0 / lengthScale_};
  auto gather = [&](int b1, int b2, const double* f) {
    for (int a = 0; a < 6; ++a) {
      const int body = a < 3 ? b1 : b2;
      const int u = dof_[3 * body + a % 3];
      if (u >= 0) rhs_[u] -= scale[a % 3] * f[a];
      reaction[body][a % 3] += f[a];
    }
  };
  for (long c = 0; c < nc; ++c) gather(list.contacts[c].body1, list.contacts[c].body2, &contactLoads_[6 * c]);
  if (bondEngine_ || rockLaw_)
    for (long k = 0; k < nb; ++k)
      if (!bonds[k].broken) gather(bonds[k].body1, bonds[k].body2, &bondLoads_[6 * k]);
  reactionScale_ = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].isFixed(kDofAll)) reactionScale_ = std::max(reactionScale_, reaction[i].head<2>().norm());

}

void QuasiStaticSolver::assembleTangent(long nc, const std::vector<Bond>& bonds) {
  const long nb = static_cast<long>(bonds.size());
  const double scale[3] = {1.0, 1.0, 1.0 / lengthScale_};
  {
    double* values = matrix_.valuePtr();
    std::fill(values, values + matrix_.nonZeros(), 0.0);
    auto scatter = [&](const double* block, const long* offsets) {
      for (int a = 0; a < 6; ++a)
        for (int d = 0; d < 6; ++d)
          if (offsets[6 * a + d] >= 0) values[offsets[6 * a + d]] += scale[a % 3] * scale[d % 3] * block[6 * a + d];
    };
    for (long c = 0; c < nc; ++c) scatter(&contactTangent_[36 * c], &contactOffsets_[36 * c]);
    if (bondEngine_ || rockLaw_)
      for (long k = 0; k < nb; ++k)
        if (!bonds[k].broken) scatter(&bondTangent_[36 * k], &bondOffsets_[36 * k]);
    // A body no interaction holds has a zero row; a tiny spring on every
    // unknown keeps the factorization defined (its motion then shows up as a
    // huge correction, which the line search and the iteration cap refuse).
    double largest = 0;
    for (int u = 0; u < unknowns_; ++u) largest = std::max(largest, std::abs(values[diagonalOffsets_[u]]));
    for (int u = 0; u < unknowns_; ++u) values[diagonalOffsets_[u]] -= regularization_ * largest;
  }
}

QuasiStaticSolver::Solve QuasiStaticSolver::solve(Scene& scene) {
  // Iterates may wander far from the solution, so the contact list is rebuilt
  // only at a converged state: if some body has moved more than half the skin
  // since the list was built, new feature pairs may touch there; rebuild and
  // solve again from that state.
  Solve s = Solve::NotConverged;
  for (int pass = 0; pass < 4; ++pass) {
    s = solveOnList(scene);
    if (s != Solve::Converged || !(2.0 * collider_->maxDisplacementSinceRebuild(scene) > collider_->skin())) return s;
    collider_->rebuild(scene);
  }
  return s;
}

QuasiStaticSolver::Solve QuasiStaticSolver::solveOnList(Scene& scene) {
  // Plain semismooth Newton first: from a good predictor it lands in a few
  // iterations. Where it does not (the first increment from rest, a break),
  // continuation: the kinks of every contact and bond smoothed over a width
  // that shrinks tenfold per solve, each solve from the last, ending with the
  // law itself (w = 0).
  std::vector<Vec3> entryPosition(scene.bodies.size());
  std::vector<Quat> entryOrientation(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    entryPosition[i] = scene.bodies[i].position;
    entryOrientation[i] = scene.bodies[i].orientation;
  }
  const std::vector<double> entryTurned = turned_;
  smoothing_ = kinkWidth;
  const int fullIterations = maxIterations;
  maxIterations = std::min(fullIterations, 12);
  bool predictor = false;
  for (const Vec3& v : rate_) predictor = predictor || !v.isZero(0);
  Solve s = predictor ? newton(scene, kPlainNewton) : Solve::NotConverged;
  maxIterations = fullIterations;
  if (s == Solve::Converged) return s;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    scene.bodies[i].position = entryPosition[i];
    scene.bodies[i].orientation = entryOrientation[i];
  }
  turned_ = entryTurned;
  scene.geometry.updatePositions(scene);
  ++continuations_;
  for (double w = 1e-5;; w *= 0.1) {
    smoothing_ = std::max(w, kinkWidth);
    s = newton(scene, kPlainNewton);
    if (s == Solve::Singular || smoothing_ <= kinkWidth) break;
  }
  return s;
}

QuasiStaticSolver::Solve QuasiStaticSolver::newton(Scene& scene, double pseudoStep) {
  // Semismooth Newton on a piecewise smooth system: every contact and bond
  // normal is a kink between a stiff and a soft (or zero) side, so each
  // iteration re-reads the active set from its own geometry (a primal-dual
  // active-set method). Its path to the solution may pass through large
  // residuals; what it must not do is cycle between two active sets near the
  // solution, where some bonds sit on their kink. Once it has come within
  // reach of the tolerance and the residual jumps up, it goes back to the best
  // iterate and continues with pseudo-transient continuation (Kelley & Keyes,
  // SIAM J. Numer. Anal. 35, 508, 1998): (K + D / tau) du = R, D the tangent's
  // diagonal, tau growing as the residual falls, which damps the flips.
  // The very first iterate of a solve from rest also counts the pairs and
  // bonds on the verge of touching or tension (nearKinks_): at rest every
  // bonded face sits on both kinks, and the plain tangent there is singular.
  std::vector<Vec3> bestPosition(scene.bodies.size());
  std::vector<Quat> bestOrientation(scene.bodies.size());
  std::vector<double> bestTurned;
  double best = INFINITY, previous = INFINITY;
  double tau = pseudoStep;  // infinite: plain Newton
  double tauCap = 1e300;
  bool damped = tau < 1e12;
  for (int it = 0;; ++it) {
    nearKinks_ = it == 0 && !(smoothing_ > 0);
    const double r = evaluate(scene, true);
    const double tolerance = relativeTolerance * std::max(reactionScale_, 1.0);
    if (!std::isfinite(r)) return Solve::NotConverged;
    // A smoothed solve only prepares the next: a looser goal.
    if (r <= (smoothing_ > kinkWidth ? 10 : 1) * tolerance) {
      residual_ = r;
      return Solve::Converged;
    }
    if (r < best) {
      best = r;
      for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
        bestPosition[i] = scene.bodies[i].position;
        bestOrientation[i] = scene.bodies[i].orientation;
      }
      bestTurned = turned_;
    } else if (it >= 6 && r > 100 * best && best < 1e3 * tolerance) {
      // Cycling near the solution: back to the best iterate, damped from here,
      // and never again as little as where it cycled.
      for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
        scene.bodies[i].position = bestPosition[i];
        scene.bodies[i].orientation = bestOrientation[i];
      }
      turned_ = bestTurned;
      scene.geometry.updatePositions(scene);
      tauCap = damped ? 0.25 * tau : 100.0;
      tau = tauCap;
      damped = true;
      previous = INFINITY;
      evaluate(scene, true);
    }
    if (damped && std::isfinite(previous)) tau = std::min(tauCap, tau * std::clamp(previous / r, 0.2, 4.0));
    previous = std::isfinite(previous) ? std::min(r, previous * 1e3) : r;
    residual_ = best;
    if (it >= maxIterations) return Solve::NotConverged;
    ++iterations_;
    if (damped && tau < 1e12) {
      // D: the inertia of each unknown times the median of K_ii / m_i, so that
      // stiff unknowns take nearly Newton's step and soft ones (a body held by
      // a few contacts, the disc's rigid turn) the short step of a damped
      // implicit dynamic step: dynamic relaxation, implicit.
      double* values = matrix_.valuePtr();
      std::vector<double>& ratio = scratch_;
      ratio.resize(unknowns_);
      for (int u = 0; u < unknowns_; ++u) ratio[u] = std::abs(values[diagonalOffsets_[u]]) / inertiaOfUnknown_[u];
      std::nth_element(ratio.begin(), ratio.begin() + unknowns_ / 2, ratio.end());
      const double omega2 = ratio[unknowns_ / 2];
      for (int u = 0; u < unknowns_; ++u) values[diagonalOffsets_[u]] -= inertiaOfUnknown_[u] * omega2 / tau;
    }
    if (!analyzed_) {
      lu_.analyzePattern(matrix_);
      analyzed_ = true;
    }
    lu_.factorize(matrix_);
    if (lu_.info() != Eigen::Success) return Solve::Singular;
    Eigen::VectorXd du = lu_.solve(rhs_);
    if (!du.allFinite()) return Solve::Singular;
    // A trust region: no iterate moves a body (or turns it, as the arc at the
    // length scale) by more than a quarter of the thinnest sweep radius. A full
    // step from a far predictor, such as a large first increment from rest,
    // could otherwise carry a core vertex through a platen's core face, where
    // the unsigned distance grows again and the contact lets go: a converged
    // state of the wrong branch, with the disc free of load.
    const double longest = du.lpNorm<Eigen::Infinity>();
    applyCorrection(scene, du, longest > stepCap_ ? stepCap_ / longest : 1.0);
  }
}

double QuasiStaticSolver::worstBond(Scene& scene, int& which) {
  which = -1;
  if (rockLaw_) return worstRockBond(scene, which);
  if (!failure_ || !bondEngine_) return 0;
  auto& bonds = scene.bonds.bonds;
  rotation_.resize(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) rotation_[i] = scene.bodies[i].orientation.toRotationMatrix();
  double worst = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    Bond& bd = bonds[k];
    if (bd.broken) continue;
    const BondState st = bondState(bd, scene.bodies[bd.body1], scene.bodies[bd.body2], rotation_[bd.body1],
                                   rotation_[bd.body2], bondEngine_->normalModulus, bondEngine_->tangentialModulus);
    bd.strainNormal = st.strainNormal;
    bd.strainTangential = st.strainTangential;
    const double r = failure_->ratio(st.strainNormal, st.strainTangential);
    if (r > worst) worst = r, which = static_cast<int>(k);
  }
  return worst;
}

// The rock law's onset ratio r (its envelope reached at 1) in place of the
// paper's criterion ratio.
double QuasiStaticSolver::worstRockBond(Scene& scene, int& which) {
  const RockBondConstants k = rockLaw_->constants();
  auto& bonds = scene.bonds.bonds;
  double worst = 0;
  for (std::size_t i = 0; i < bonds.size(); ++i) {
    Bond& bd = bonds[i];
    if (bd.broken) continue;
    const RockBondResponse r =
        rockBondResponse(bd, scene.bonds.rock[i], scene.bodies[bd.body1], scene.bodies[bd.body2], k);
    bd.strainNormal = r.strainNormal;
    bd.strainTangential = r.strainTangential;
    if (r.worstRatio > worst) worst = r.worstRatio, which = static_cast<int>(i);
  }
  return worst;
}

// The solver follows the rock law's elastic branch only (linear in tension
// and compression): the softening branch's tangent turns negative as a point
// softens, and a quasi-static path through it snaps back where the band's
// energy is released faster than the crack dissipates it, which needs the
// inertia the dynamic method has. So the static method refuses the rock law,
// and the hybrid must hand over before any point reaches its envelope.
void QuasiStaticSolver::checkRockLaw(const Scene& scene) {
  if (!rockLaw_) return;
  auto bad = [](const std::string& what) { throw std::invalid_argument("QuasiStaticSolver: " + what); };
  if (bondEngine_ || failure_) bad("the rock law replaces the BondStrainUpdater and the FailureChecker");
  if (!(handoverRatio > 0) || handoverRatio > 1)
    bad("under the rock law (bond-law = rock) the static method follows the elastic branch only: it hands over to "
        "dynamics before the first bond softens (handover_ratio in (0, 1], got " + formatNumber(handoverRatio) +
        "); --method static is not available, use hybrid or dynamic");
  if (scene.bonds.rock.size() != scene.bonds.bonds.size())
    bad("the rock law's bond states are missing (the RockBondLaw prepares them; it must come before the solver)");
  for (std::size_t k = 0; k < scene.bonds.rock.size(); ++k)
    if (!scene.bonds.bonds[k].broken && scene.bonds.rock[k].meanDamage() > 0)
      bad("bond " + std::to_string(k) + " has softened: the static method follows the rock law's elastic branch "
          "only; go on with the dynamic method");
  rockModuli_[0] = rockLaw_->normalModulus;
  rockModuli_[1] = rockLaw_->tangentialModulus;
}

void QuasiStaticSolver::commit(Scene& scene) {
  ContactList& list = scene.contacts;
  list.syncSprings();  // written below: nothing held may be written back over them later
  for (std::size_t k = 0; k < list.pairs.size(); ++k)
    if (reduced_[k].kind != PlanarKind::Twin) list.pairs[k].shear = trialSprings_[k];
  for (const Contact& c : list.contacts)
    for (int k = 0; k < c.pairCount; ++k) {
      const PlanarPair& pl = reduced_[c.firstPair + k];
      if (pl.kind == PlanarKind::Twin) list.pairs[c.firstPair + k].shear = list.pairs[c.firstPair + pl.v[0]].shear;
    }
  ++list.springEdits;  // springs of pairs the contact law had left behind may have changed
  saveStart(scene);
}

QuasiStaticSolver::Solve QuasiStaticSolver::solveAt(Scene& scene, double fraction) {
  restoreStart(scene);
  moveTo(scene, fraction);
  ++solves_;
  return solve(scene);
}

// Where static equilibrium is lost: the hybrid method hands over to dynamics
// from the last equilibrium, the static method stops there.
void QuasiStaticSolver::loseEquilibrium(const std::string& why) {
  if (handoverOnInstability) {
    handoverDue_ = true;
    handoverReason_ = why;
  } else {
    stop(why);
  }
}

// The share of the increment that converges, halved up to maxCuts times.
double QuasiStaticSolver::convergedFraction(Scene& scene) {
  double fraction = 1;
  int cut = 0;
  Solve result;
  while ((result = solveAt(scene, fraction)) != Solve::Converged) {
    if (++cut > maxCuts) {
      restoreStart(scene);
      std::ostringstream msg;
      msg << "static equilibrium lost at step " << scene.clock.step << ": Newton "
          << (result == Solve::Singular ? "met a singular tangent (a body nothing holds)" : "did not converge")
          << " even with the increment halved " << maxCuts << " times (out-of-balance force " << residual_
          << " N); the load path cannot be followed statically from here";
      loseEquilibrium(msg.str());
      break;
    }
    ++cuts_;
    fraction *= 0.5;
  }
  return fraction;
}

// Shortens an increment that carried the worst bond across [low, high) so
// that it ends inside: regula falsi (Illinois) on the increment's fraction.
// Under the hybrid an increment not landed keeps its last state below.
void QuasiStaticSolver::landInWindow(Scene& scene, double before, double low, double high, double& fraction,
                                     double& worst, int& which) {
  const bool hybrid = handoverRatio > 0;
  double a = 0, fa = before - 0.5 * (low + high), b = fraction, fb = worst - 0.5 * (low + high);
  int side = 0;
  for (int it = 0; it < 30 && !(worst >= low && worst < high); ++it) {
    const double f = std::clamp(a - fa * (b - a) / (fb - fa), a + 1e-6 * (b - a), b - 1e-6 * (b - a));
    if (solveAt(scene, f) != Solve::Converged) break;
    worst = worstBond(scene, which);
    fraction = f;
    const double ff = worst - 0.5 * (low + high);
    if ((ff > 0) == (fb > 0)) {
      b = f, fb = ff;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = f, fa = ff;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  if (hybrid && worst >= high) {  // not landed: take the last state below
    solveAt(scene, a);
    fraction = a;
    worst = worstBond(scene, which);
  }
}

// The static method at one platen position: the bonds past their criterion
// break one at a time, the worst first, each followed by a new equilibrium.
void QuasiStaticSolver::breakOneAtATime(Scene& scene, double& worst, int& which) {
  long burst = 0;
  while (!stopped_ && !handoverDue_ && worst > 1.0) {
    if (++burst > maxEventsPerIncrement) {
      std::ostringstream msg;
      msg << "static equilibrium lost at step " << scene.clock.step << ": more than " << maxEventsPerIncrement
          << " bonds broke at one platen position (unstable crack growth: the quasi-static load path snaps back "
             "here); the curve so far holds, what follows needs dynamics (--method hybrid or dynamic)";
      loseEquilibrium(msg.str());
      break;
    }
    breakBond(scene, which);
    ++events_;
    ++solves_;
    const Solve s = solve(scene);
    if (s != Solve::Converged) {
      std::ostringstream msg;
      msg << "static equilibrium lost at step " << scene.clock.step << " after bond " << which << " broke: Newton "
          << (s == Solve::Singular ? "met a singular tangent (a body nothing holds)" : "did not converge")
          << " (out-of-balance force " << residual_ << " N); what follows needs dynamics (--method hybrid or dynamic)";
      restoreStart(scene);
      loseEquilibrium(msg.str());
      break;
    }
    commit(scene);
    worst = worstBond(scene, which);
  }
}

void QuasiStaticSolver::run(Scene& scene) {
  if (stopped_ || handoverDue_) return;  // the driver stops here, or hands over
  saveStart(scene);
  int which = -1;
  const double before = worstBond(scene, which);
  double fraction = convergedFraction(scene);
  const bool lost = stopped_ || handoverDue_;
  double worst = lost ? before : worstBond(scene, which);
  const bool hybrid = handoverRatio > 0;
  // The window an increment that crosses a criterion is shortened into.
  const double low = hybrid ? handoverRatio - eventTolerance : 1.0;
  const double high = hybrid ? handoverRatio : 1.0 + eventTolerance;
  if (!lost && locateEvents && worst >= high && before < low)
    landInWindow(scene, before, low, high, fraction, worst, which);
  const double taken = fraction * incrementTime;
  if (!lost) {
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      rate_[i] = (scene.bodies[i].position - start_.position[i]) / taken;
      turnRate_[i] = turned_[i] / taken;
    }
    commit(scene);
  }
  if (hybrid && !lost && worst >= low) {
    handoverDue_ = true;
    std::ostringstream why;
    why << "the most strained bond reached " << handoverRatio << " of its criterion";
    handoverReason_ = why.str();
  }
  if (!hybrid && !lost) breakOneAtATime(scene, worst, which);
  for (Body& b : scene.bodies) {
    b.velocity.setZero();
    b.angularVelocity.setZero();
  }
  scene.clock.dt = taken;
}

void handOverToDynamics(Scene& scene) {
  int at = -1;
  for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k)
    if (dynamic_cast<const QuasiStaticSolver*>(scene.engines[k].get())) at = k;
  if (at < 0) throw std::logic_error("handOverToDynamics: the scene has no QuasiStaticSolver");
  const auto& solver = static_cast<const QuasiStaticSolver&>(*scene.engines[at]);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    Body& b = scene.bodies[i];
    const Vec3 rate = solver.rateOf(static_cast<int>(i));
    for (int k = 0; k < 3; ++k)
      b.velocity[k] = (b.fixedDofs & (kDofX << k)) ? b.prescribedVelocity[k] : (k < 2 ? rate[k] : 0.0);
    b.angularVelocity =
        Vec3(0, 0, (b.fixedDofs & kDofRotZ) ? b.prescribedAngularVelocity.z() : solver.turnRateOf(static_cast<int>(i)));
  }
  auto integrator = std::make_unique<NewtonIntegrator>();
  integrator->planar = solver.planar;
  integrator->safetyFactor = solver.dynamicSafetyFactor;
  integrator->damping = solver.dynamicDamping;
  integrator->period = solver.period;
  scene.engines[at] = std::move(integrator);
  scene.clock.dt = 0;
  scene.invalidate();
}

}  // namespace dsem
