#include "engines/ContactLaw.hpp"

#include "engines/EquilibriumKernels.hpp"
#include "engines/Integrator.hpp"
#include "scene/FeatureDistance.hpp"
#include "scene/OrderedReduction.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/PlanarDistance.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace dsem {

double clampedRestitution(double zeta) {
  // A linear spring-dashpot that may not pull separates when Kn delta + G delta' = 0,
  // before delta returns to zero (Schwager & Poeschel, Phys. Rev. E 78, 051304, 2008).
  if (zeta <= 0) return 1.0;
  if (std::abs(zeta - 1.0) < 1e-9) zeta = 1.0 + 1e-9;  // both branches meet here
  if (zeta < 1.0) {
    const double s = std::sqrt(1.0 - zeta * zeta);
    const double phase = std::numbers::pi - std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta);
    return std::exp(-zeta / s * phase);
  }
  const double s = std::sqrt(zeta * zeta - 1.0);
  const double x = std::atanh(2.0 * zeta * s / (2.0 * zeta * zeta - 1.0));
  return std::exp(-zeta * x / s) * (zeta / s * std::sinh(x) - std::cosh(x));
}

double dampingRatioForRestitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must be in (0, 1]");
  if (e == 1.0) return 0.0;
  // clampedRestitution falls monotonically from 1 (zeta = 0) towards 0: bisect.
  double lo = 0.0, hi = 1.0;
  while (clampedRestitution(hi) > e) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (clampedRestitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double stabilityStiffness(const PairParameters& p) {
  // Leapfrog with a velocity dashpot of ratio zeta is stable for
  // omega dt <= 2 (sqrt(1 + zeta^2) - zeta) instead of 2: count the spring as
  // stiffer by the square of that factor, so the integrator's undamped limit holds.
  const double z = p.dampingRatio;
  const double shrink = std::sqrt(1.0 + z * z) - z;
  return std::max(p.kn, p.kt) / (shrink * shrink);
}

PairParameters ContactLaw::combine(const Material& a, const Material& b) {
  auto harmonic = [](double x, double y) { return x + y > 0 ? 2.0 * x * y / (x + y) : 0.0; };
  const double e = std::min(a.restitution, b.restitution);
  return {harmonic(a.normalStiffness, b.normalStiffness), harmonic(a.tangentialStiffness, b.tangentialStiffness),
          std::min(a.friction, b.friction), dampingRatioForRestitution(e)};
}

void ContactLaw::checkOwnParameters(const Scene*) const {
  ParameterRules(*this).atLeast("minimum_pairs_per_body", minimumPairsPerBody, 0, nullptr, "minimumPairsPerBody");
}

void ContactLaw::prepare(Scene& scene) {
  checkParameters(&scene);
  // A planar run may have left twins' copies behind; from here on the law
  // may read them (planar switched off: every pair is its own).
  scene.contacts.syncSprings();
  materialCount_ = static_cast<int>(scene.materials.size());
  shapeRadii_ = turnRadii(scene.shapes);
  table_.resize(static_cast<std::size_t>(materialCount_) * materialCount_);
  for (int i = 0; i < materialCount_; ++i)
    for (int j = 0; j < materialCount_; ++j)
      table_[i * materialCount_ + j] = combine(scene.materials[i], scene.materials[j]);
  stiffest_.resize(table_.size());
  for (std::size_t k = 0; k < table_.size(); ++k) stiffest_[k] = stabilityStiffness(table_[k]);
  reduction_ = OrderedReduction{};
  travelRevision_ = kNoRevision;  // nothing is known quiet yet
  orderRevision_ = kNoRevision;
  planarPairCount_ = 0;
  twinPairCount_ = 0;
  if (planar) {
    const auto* integrator = scene.findEngine<Integrator>();
    if (!integrator || !integrator->planar)
      throw std::invalid_argument(
          "ContactLaw.planar needs a planar NewtonIntegrator or QuasiStaticSolver (motion in x, y and about z only)");
    // A prescribed motion out of the plane would move the levels classified here.
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
      const Body& body = scene.bodies[b];
      if (((body.fixedDofs & kDofZ) && body.prescribedVelocity.z() != 0) ||
          ((body.fixedDofs & kDofRotX) && body.prescribedAngularVelocity.x() != 0) ||
          ((body.fixedDofs & kDofRotY) && body.prescribedAngularVelocity.y() != 0))
        throw std::invalid_argument("ContactLaw.planar: body " + std::to_string(b) +
                                    " has a prescribed motion out of the plane (z velocity or spin about x or y)");
    }
    // Levels and sides are invariant under planar motion: classify once, from
    // every body's current pose (harmless for the Collider, which refreshes
    // the bodies it reads before every use).
    scene.geometry.updatePositions(scene);
    planarFeatures_.classify(scene);
  }
  // Planar: the Collider need not turn every body's normals at every step
  // (WorldGeometry::normalsEachStep); run() turns those the 3D kernels read.
  // Not planar (any more): every normal from now on, from the poses the
  // vertices were computed from.
  scene.geometry.setNormalsEachStep(!planar);
}

int faceToFaceTouchingPairs(const Shape& s) {
  if (!(s.sweepRadius > 0) || s.faces.empty()) return 0;
  auto area = [&](const Face& f) {
    Vec3 n = Vec3::Zero();
    for (std::size_t k = 0; k < f.vertices.size(); ++k)
      n += s.vertices[f.vertices[k]].cross(s.vertices[f.vertices[(k + 1) % f.vertices.size()]]);
    return n.norm();
  };
  const Face& f = *std::max_element(s.faces.begin(), s.faces.end(),
                                    [&](const Face& a, const Face& b) { return area(a) < area(b); });
  Vec3 c = Vec3::Zero();
  for (int v : f.vertices) c += s.vertices[v];
  c /= static_cast<double>(f.vertices.size());
  // The copy: turned half a revolution about an axis in the face plane, so its own
  // copy of the face lies on the same plane facing the other way, then pushed to
  // a hair under contact distance.
  const Vec3 axis = (s.vertices[f.vertices[1]] - s.vertices[f.vertices[0]]).normalized();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(std::numbers::pi, axis).toRotationMatrix();
  const Vec3 shift = f.normal * (2.0 * s.sweepRadius * (1.0 - 1e-6));
  std::vector<Vec3> other;
  for (const auto& v : s.vertices) other.push_back(c + R * (v - c) + shift);
  const double reach = 2.0 * s.sweepRadius;
  int count = 0;
  auto vertexFaces = [&](const std::vector<Vec3>& verts, const std::vector<Vec3>& faceVerts,
                         const Eigen::Matrix3d& rot) {
    for (const auto& p : verts)
      for (const auto& face : s.faces) {
        const double d = vertexFace(
                             p, [&](int k) -> const Vec3& { return faceVerts[face.vertices[k]]; },
                             static_cast<int>(face.vertices.size()), rot* face.normal)
                             .distance;
        if (d < reach) ++count;
      }
  };
  vertexFaces(s.vertices, other, R);
  vertexFaces(other, s.vertices, Eigen::Matrix3d::Identity());
  for (const auto& e1 : s.edges)
    for (const auto& e2 : s.edges)
      if (segmentSegment(s.vertices[e1[0]], s.vertices[e1[1]], other[e2[0]], other[e2[1]]).distance < reach) ++count;
  return count;
}

double ContactLaw::stiffnessBound(const Scene& scene) const {
  // A feature pair is one spring, and one body pair can touch through many at
  // once: an aligned face-to-face contact of two boxes has 56. The bound is the
  // larger of the stiffest body of the present contact network and the springs of
  // the worst face-to-face contact any shape of the scene can make.
  double single = 0;
  for (const auto& a : scene.materials)
    for (const auto& b : scene.materials) single = std::max(single, stabilityStiffness(combine(a, b)));
  std::vector<double> perBody(scene.bodies.size(), 0.0);
  const WorldGeometry& g = scene.geometry;
  for (const Contact& c : scene.contacts.contacts) {
    const double reach =
        scene.shapes[scene.bodies[c.body1].shape].sweepRadius + scene.shapes[scene.bodies[c.body2].shape].sweepRadius;
    int touching = 0;
    for (int k = c.firstPair; k < c.firstPair + c.pairCount; ++k) {
      const FeaturePair& p = scene.contacts.pairs[k];
      if (featureClosestPoints(g, p.kind, p.first, p.second).distance < reach) ++touching;
    }
    perBody[c.body1] += touching * single;
    perBody[c.body2] += touching * single;
  }
  int floorPairs = minimumPairsPerBody;
  std::vector<char> seen(scene.shapes.size(), 0);
  for (const auto& b : scene.bodies)
    if (!seen[b.shape] && !b.isFixed(kDofAll)) {  // a fixed body's own frequency is irrelevant
      seen[b.shape] = 1;
      floorPairs = std::max(floorPairs, faceToFaceTouchingPairs(scene.shapes[b.shape]));
    }
  double k = floorPairs * single;
  for (std::size_t i = 0; i < perBody.size(); ++i)
    if (!scene.bodies[i].isFixed(kDofAll)) k = std::max(k, perBody[i]);
  return k;
}

namespace {

struct ContactLoads {
  Vec3 force2 = Vec3::Zero(), torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
  double deepest = 0;     // overlap / (r1 + r2) of a pair whose cores are too close, else 0
  int touching = 0;       // feature pairs in contact, mirror images counted
  int paired = 0;         // planar pairs loaded two or four per register (loadPlanarPairs2, 4)
  int pairedSliding = 0;  // of those, how many slid (Coulomb)
};

struct PairSetting {
  const Body& b1;
  const Body& b2;
  double r1, r2;
  const PairParameters& pp;
  double damping, dt;
};

// One touching feature pair from its 3D closest points.
[[gnu::always_inline]] inline void loadPair(const PairSetting& s, const ClosestPoints& cp, FeaturePair& fp,
                                            ContactLoads& out) {
  const Body& b1 = s.b1;
  const Body& b2 = s.b2;
  const double delta = s.r1 + s.r2 - cp.distance;
  // Past this the cores almost touch and the normal, taken between the closest
  // core points, is about to flip: the contact would pull.
  if (cp.distance < 0.5 * std::min(s.r1, s.r2)) out.deepest = std::max(out.deepest, delta / (s.r1 + s.r2));
  const Vec3 n = (cp.onSecond - cp.onFirst) / cp.distance;  // from body1 to body2
  // Contact point: middle of the overlap of the two swept spheres.
  const Vec3 point = cp.onFirst + (s.r1 - 0.5 * delta) * n;
  const Vec3 vRel = (b2.velocity + b2.angularVelocity.cross(point - b2.position)) -
                    (b1.velocity + b1.angularVelocity.cross(point - b1.position));
  const double vn = vRel.dot(n);
  // Tangential spring: keep it in the current tangent plane, then add the slip.
  fp.shear -= fp.shear.dot(n) * n;
  fp.shear += (vRel - vn * n) * s.dt;
  const double elastic = s.pp.kn * delta;
  const double cap = s.pp.friction * elastic;
  const double shearForce = s.pp.kt * fp.shear.norm();
  if (shearForce > cap) fp.shear *= cap / shearForce;
  const double fn = std::max(0.0, elastic - s.damping * vn);
  const Vec3 f = fn * n - s.pp.kt * fp.shear;  // on body2
  if (fp.weight == 1) {
    out.force2 += f;
    out.torque1 -= (point - b1.position).cross(f);
    out.torque2 += (point - b2.position).cross(f);
  } else {
    // This pair and its mirror image (Collider::planarMirror): twice the
    // in-plane force and torque about z; the z force and x, y torques cancel.
    const Vec3 fw(2 * f.x(), 2 * f.y(), 0);
    out.force2 += fw;
    out.torque1.z() -= (point - b1.position).cross(fw).z();
    out.torque2.z() += (point - b2.position).cross(fw).z();
  }
}

// The same for a pair measured in the plane (planar mode: velocities in x, y,
// spins about z): loadPair with the z components, all zero, left out.
[[gnu::always_inline]] inline void loadPlanarPair(const PairSetting& s, const ClosestPoints2& cp, double distance,
                                                  Vec2& spring, int weight, ContactLoads& out,
                                                  const Vec2* forceFirst = nullptr) {
  const double delta = s.r1 + s.r2 - distance;
  if (distance < 0.5 * std::min(s.r1, s.r2)) out.deepest = std::max(out.deepest, delta / (s.r1 + s.r2));
  const Vec2 n = (cp.onSecond - cp.onFirst) / distance;
  const Vec2 point = (forceFirst ? *forceFirst : cp.onFirst) + (s.r1 - 0.5 * delta) * n;
  const Vec2 arm1 = point - s.b1.position.head<2>(), arm2 = point - s.b2.position.head<2>();
  const double w1 = s.b1.angularVelocity.z(), w2 = s.b2.angularVelocity.z();
  const Vec2 vRel = (s.b2.velocity.head<2>() + w2 * Vec2(-arm2.y(), arm2.x())) -
                    (s.b1.velocity.head<2>() + w1 * Vec2(-arm1.y(), arm1.x()));
  const double vn = vRel.dot(n);
  Vec2 shear = spring;
  shear -= shear.dot(n) * n;
  shear += (vRel - vn * n) * s.dt;
  const double elastic = s.pp.kn * delta;
  const double cap = s.pp.friction * elastic;
  const double shearForce = s.pp.kt * shear.norm();
  if (shearForce > cap) shear *= cap / shearForce;
  spring = shear;  // z is zero (ContactList::syncSprings writes it)
  const double fn = std::max(0.0, elastic - s.damping * vn);
  const Vec2 f = static_cast<double>(weight) * (fn * n - s.pp.kt * shear);  // on body2, with its mirror and twins
  out.force2.x() += f.x();
  out.force2.y() += f.y();
  out.torque1.z() -= cross2(arm1, f);
  out.torque2.z() += cross2(arm2, f);
}

#if defined(__SSE2__)
// loadPlanarPair for two pairs of one contact at once, one per lane of an SSE2
// register (x86-64's baseline): lane by lane the same operations in the same
// order, and the loads added to `out` pair after pair, so the bits are those
// of two calls of loadPlanarPair, as long as the compiler fuses no multiply
// and add (baseline x86-64 has no FMA; a build with FMA could fuse these and
// Eigen's differently). Fewer instructions: loadPlanarPair works on (x, y)
// pairs and spends its scalar steps one at a time (-9 % for the whole law).
struct PlanarLoadBatch {
  __m128d r1, reach, halfSmaller, half, kn, kt, friction, damping, dt, zero, sign;
  __m128d p1x, p1y, p2x, p2y, v1x, v1y, v2x, v2y, w1, w2;
  explicit PlanarLoadBatch(const PairSetting& s)
      : r1(_mm_set1_pd(s.r1)),
        reach(_mm_set1_pd(s.r1 + s.r2)),
        halfSmaller(_mm_set1_pd(0.5 * std::min(s.r1, s.r2))),
        half(_mm_set1_pd(0.5)),
        kn(_mm_set1_pd(s.pp.kn)),
        kt(_mm_set1_pd(s.pp.kt)),
        friction(_mm_set1_pd(s.pp.friction)),
        damping(_mm_set1_pd(s.damping)),
        dt(_mm_set1_pd(s.dt)),
        zero(_mm_setzero_pd()),
        sign(_mm_set1_pd(-0.0)),
        p1x(_mm_set1_pd(s.b1.position.x())),
        p1y(_mm_set1_pd(s.b1.position.y())),
        p2x(_mm_set1_pd(s.b2.position.x())),
        p2y(_mm_set1_pd(s.b2.position.y())),
        v1x(_mm_set1_pd(s.b1.velocity.x())),
        v1y(_mm_set1_pd(s.b1.velocity.y())),
        v2x(_mm_set1_pd(s.b2.velocity.x())),
        v2y(_mm_set1_pd(s.b2.velocity.y())),
        w1(_mm_set1_pd(s.b1.angularVelocity.z())),
        w2(_mm_set1_pd(s.b2.angularVelocity.z())) {}
};

[[gnu::always_inline]] inline void loadPlanarPairs2(const PairSetting& s, const PlanarLoadBatch& c,
                                                    const ClosestPoints2& cp0, const ClosestPoints2& cp1, Vec2& spring0,
                                                    Vec2& spring1, int weight0, int weight1, ContactLoads& out,
                                                    __m128d& force2, __m128d& turns) {
  auto lanes = [](const double* a, const double* b, __m128d& x, __m128d& y) {  // (x, y) of two points -> x's, y's
    const __m128d u = _mm_loadu_pd(a), v = _mm_loadu_pd(b);
    x = _mm_unpacklo_pd(u, v);
    y = _mm_unpackhi_pd(u, v);
  };
  const __m128d distance = _mm_sqrt_pd(_mm_set_pd(cp1.squaredDistance, cp0.squaredDistance));
  const __m128d delta = _mm_sub_pd(c.reach, distance);
  if (const int deep = _mm_movemask_pd(_mm_cmplt_pd(distance, c.halfSmaller))) {
    alignas(16) double d[2];
    _mm_store_pd(d, delta);
    for (int lane = 0; lane < 2; ++lane)
      if (deep & (1 << lane)) out.deepest = std::max(out.deepest, d[lane] / (s.r1 + s.r2));
  }
  __m128d fx, fy, sx, sy, shx, shy;
  lanes(cp0.onFirst.data(), cp1.onFirst.data(), fx, fy);
  lanes(cp0.onSecond.data(), cp1.onSecond.data(), sx, sy);
  lanes(spring0.data(), spring1.data(), shx, shy);
  const __m128d nx = _mm_div_pd(_mm_sub_pd(sx, fx), distance), ny = _mm_div_pd(_mm_sub_pd(sy, fy), distance);
  const __m128d along = _mm_sub_pd(c.r1, _mm_mul_pd(c.half, delta));
  const __m128d px = _mm_add_pd(fx, _mm_mul_pd(along, nx)), py = _mm_add_pd(fy, _mm_mul_pd(along, ny));
  const __m128d a1x = _mm_sub_pd(px, c.p1x), a1y = _mm_sub_pd(py, c.p1y);
  const __m128d a2x = _mm_sub_pd(px, c.p2x), a2y = _mm_sub_pd(py, c.p2y);
  // (v2 + w2 (-a2y, a2x)) - (v1 + w1 (-a1y, a1x))
  const __m128d vx = _mm_sub_pd(_mm_add_pd(c.v2x, _mm_mul_pd(c.w2, _mm_xor_pd(a2y, c.sign))),
                                _mm_add_pd(c.v1x, _mm_mul_pd(c.w1, _mm_xor_pd(a1y, c.sign))));
  const __m128d vy = _mm_sub_pd(_mm_add_pd(c.v2y, _mm_mul_pd(c.w2, a2x)), _mm_add_pd(c.v1y, _mm_mul_pd(c.w1, a1x)));
  const __m128d vn = _mm_add_pd(_mm_mul_pd(vx, nx), _mm_mul_pd(vy, ny));
  const __m128d sd = _mm_add_pd(_mm_mul_pd(shx, nx), _mm_mul_pd(shy, ny));
  shx = _mm_sub_pd(shx, _mm_mul_pd(sd, nx));
  shy = _mm_sub_pd(shy, _mm_mul_pd(sd, ny));
  shx = _mm_add_pd(shx, _mm_mul_pd(_mm_sub_pd(vx, _mm_mul_pd(vn, nx)), c.dt));
  shy = _mm_add_pd(shy, _mm_mul_pd(_mm_sub_pd(vy, _mm_mul_pd(vn, ny)), c.dt));
  const __m128d elastic = _mm_mul_pd(c.kn, delta);
  const __m128d cap = _mm_mul_pd(c.friction, elastic);
  const __m128d shearForce = _mm_mul_pd(c.kt, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(shx, shx), _mm_mul_pd(shy, shy))));
  const __m128d slides = _mm_cmpgt_pd(shearForce, cap);
  if (const int sliding = _mm_movemask_pd(slides)) {  // Coulomb: scaled back to the cap where it slides
    out.pairedSliding += (sliding & 1) + (sliding >> 1);
    const __m128d ratio = _mm_div_pd(cap, shearForce);
    shx = _mm_or_pd(_mm_and_pd(slides, _mm_mul_pd(shx, ratio)), _mm_andnot_pd(slides, shx));
    shy = _mm_or_pd(_mm_and_pd(slides, _mm_mul_pd(shy, ratio)), _mm_andnot_pd(slides, shy));
  }
  _mm_storeu_pd(spring0.data(), _mm_unpacklo_pd(shx, shy));
  _mm_storeu_pd(spring1.data(), _mm_unpackhi_pd(shx, shy));
  // max(0, x) as std::max(0.0, x): x where 0 < x, else +0 (NaN included).
  const __m128d fn = _mm_max_pd(_mm_sub_pd(elastic, _mm_mul_pd(c.damping, vn)), c.zero);
  const __m128d weight = _mm_set_pd(weight1, weight0);
  const __m128d forceX = _mm_mul_pd(weight, _mm_sub_pd(_mm_mul_pd(fn, nx), _mm_mul_pd(c.kt, shx)));
  const __m128d forceY = _mm_mul_pd(weight, _mm_sub_pd(_mm_mul_pd(fn, ny), _mm_mul_pd(c.kt, shy)));
  const __m128d turn1 = _mm_sub_pd(_mm_mul_pd(a1x, forceY), _mm_mul_pd(a1y, forceX));
  const __m128d turn2 = _mm_sub_pd(_mm_mul_pd(a2x, forceY), _mm_mul_pd(a2y, forceX));
  // Pair after pair, as the sums always ran: (force2 x, y) += (fx, fy) and
  // (torque1 z, torque2 z) += (-turn1, turn2), which is torque1 -= turn1
  // to the bit (a - b is a + (-b) in IEEE arithmetic), but for the sign of
  // a NaN, which the integrator refuses anyway (a non-finite state stops
  // the run and is never written).
  const __m128d minusTurn1 = _mm_xor_pd(turn1, c.sign);
  force2 = _mm_add_pd(force2, _mm_unpacklo_pd(forceX, forceY));
  turns = _mm_add_pd(turns, _mm_unpacklo_pd(minusTurn1, turn2));
  force2 = _mm_add_pd(force2, _mm_unpackhi_pd(forceX, forceY));
  turns = _mm_add_pd(turns, _mm_unpackhi_pd(minusTurn1, turn2));
}
#endif

inline void releaseSpring(FeaturePair& fp) {
  // A pair apart has no spring. Zeroing it only when it is not zero already
  // leaves the cache lines of the many pairs apart clean.
  if (fp.shear.x() != 0 || fp.shear.y() != 0 || fp.shear.z() != 0) fp.shear.setZero();
}
// The same for a held spring, whose z the write-back zeroes (ContactList::syncSprings).
inline void releaseSpring(Vec2& spring) {
  if (spring.x() != 0 || spring.y() != 0) spring.setZero();
}

// The constant part of a contact's damping coefficient (ContactDamping).
ContactDamping dampingOf(const Body& b1, const Body& b2, const PairParameters& pp) {
  const double invMassSum = b1.inverseMass() + b2.inverseMass();
  const double mEff = invMassSum > 0 ? 1.0 / invMassSum : 0.0;
  ContactDamping d;
  d.twiceRatio = 2.0 * pp.dampingRatio;
  d.knEffectiveMass = pp.kn * mEff;
  return d;
}

// Pass 1 finds the pairs that touch and how many (the damping share), pass 2
// loads them. Scratch buffers only grow, so steady state allocates nothing.
struct Touching3 {
  int pair;
  ClosestPoints cp;
};
struct Touching2 {
  int slot;    // within the contact's slots
  int weight;  // PlanarSlot::weight, so that pass 2 need not read the slot again
  ClosestPoints2 cp;
};

struct TouchBuffers {  // per thread; they only grow
  std::vector<Touching2> touch2;
  std::vector<Touching3> touch3;
  void fit(int pairCount) {
    if (touch2.size() < static_cast<std::size_t>(pairCount)) {
      touch2.resize(pairCount);
      touch3.resize(pairCount);
    }
  }
};
TouchBuffers& touchBuffers() {
  static thread_local TouchBuffers buffers;
  return buffers;
}

// A float at or below x, so that a threshold rounds towards "measure sooner".
inline float floatAtOrBelow(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -INFINITY);
  return f;
}

// The quiet pairs of one contact (ContactLaw.hpp): `until` is null when the
// Collider does not skip distant pairs, and then every pair is measured.
struct QuietPairs {
  float* until = nullptr;  // per pair of the contact
  double travel = 0;       // the contact's summed relative motion
  double margin = 0;       // covers the rounding of the distance kernels
  // Squared distance beyond which a pair apart is worth a threshold: a wait
  // shorter than about one step's relative motion saves nothing and costs the
  // bookkeeping (at first touch, nearly every bonded face is apart by rounding).
  double worthWaiting2 = INFINITY;
  bool active = false;  // the Collider skips distant pairs (planar slots hold their own thresholds)
  int skipped = 0;
  bool skipAt(float threshold) {
    if (!active || !(travel < static_cast<double>(threshold))) return false;
    ++skipped;
    return true;
  }
  bool skip(int k) { return until && skipAt(until[k]); }
  // A pair was measured `distance` apart (beyond reach): it cannot touch before
  // the contact's travel has grown by distance - reach.
  void apartAt(float& threshold, double distance, double reach) {
    if (active && distance >= reach) threshold = floatAtOrBelow(travel + (distance - reach) - margin);
  }
  void apart(int k, double distance, double reach) {
    if (until) apartAt(until[k], distance, reach);
  }
};

// The 3D kernel of one pair: true, with its closest points, when it touches.
// Only vertex-face pairs set a quiet threshold: an edge-edge distance of
// nearly parallel edges can be too long by more than rounding (see
// segmentSegmentLowerBound2), and the threshold must never be.
inline bool touches(const WorldGeometry& g, const FeaturePair& fp, float* threshold, double reach, ClosestPoints& cp,
                    QuietPairs& quiet) {
  if (!featuresMayTouch(g, fp.kind, fp.first, fp.second, reach)) return false;
  cp = featureClosestPoints(g, fp.kind, fp.first, fp.second);
  if (cp.distance < reach && cp.distance > 0) return true;
  if (threshold && fp.kind != FeatureKind::EdgeEdge && cp.distance * cp.distance > quiet.worthWaiting2)
    quiet.apartAt(*threshold, cp.distance, reach);
  return false;
}

// The distance a planar pair found apart may be trusted to, for its quiet
// threshold: the kernel's own for a point against anything (accurate to
// rounding), the lower bound for two segments.
inline double quietDistance(const WorldGeometry& g, PlanarKind kind, const int* v, const ClosestPoints2& cp) {
  if (kind != PlanarKind::SegmentSegment) return std::sqrt(cp.squaredDistance);
  auto xy = [&](int i) -> Vec2 { return g.vertex[i].head<2>(); };
  return segmentSegmentLowerBound2(xy(v[0]), xy(v[1]), xy(v[2]), xy(v[3]));
}

// The setting of pass 2: the damping coefficient shared by the touching pairs.
PairSetting withDamping(const PairSetting& base, ContactDamping& damping, int touching) {
  PairSetting s = base;
  s.damping = damping.of(touching);
  return s;
}

// A contact's pairs in the order the law visits them (ContactLaw::buildOrder):
// grouped by kind of problem, so that the branches on the kind go the same way
// pair after pair. Twins are not visited (ContactList::syncSprings).
struct VisitOrder {
  const int* order;  // pair indices within the contact
  int evaluable;     // the non-twin pairs, order[0, evaluable)
};

// `touch` holds at least visit.evaluable entries.
ContactLoads contactLoads(const WorldGeometry& g, FeaturePair* pairs, double slack, const PairSetting& base,
                          ContactDamping& damping, QuietPairs& quiet, VisitOrder visit, Touching3* touch) {
  int touching = 0, count = 0;
  const double reach = base.r1 + base.r2;
  for (int i = 0; i < visit.evaluable; ++i) {
    const int k = visit.order[i];
    FeaturePair& fp = pairs[k];
    if (static_cast<double>(fp.gap) <= slack && !quiet.skip(k) &&
        touches(g, fp, quiet.until ? quiet.until + k : nullptr, reach, touch[count].cp, quiet)) {
      touch[count++].pair = k;
      touching += fp.weight;
    } else {
      releaseSpring(fp);
    }
  }
  ContactLoads out;
  out.touching = touching;
  if (touching == 0) return out;
  const PairSetting s = withDamping(base, damping, touching);
  for (int j = 0; j < count; ++j) loadPair(s, touch[j].cp, pairs[touch[j].pair], out);
  return out;
}

#if defined(__x86_64__) && defined(__GNUC__)
// (x, y) of four points -> their x's and y's, lane k from point k.
[[gnu::target("avx2"), gnu::always_inline]] inline void lanes4(const double* a, const double* b, const double* c,
                                                               const double* d, __m256d& x, __m256d& y) {
  const __m256d ac = _mm256_set_m128d(_mm_loadu_pd(c), _mm_loadu_pd(a));  // (ax, ay, cx, cy)
  const __m256d bd = _mm256_set_m128d(_mm_loadu_pd(d), _mm_loadu_pd(b));  // (bx, by, dx, dy)
  x = _mm256_unpacklo_pd(ac, bd);
  y = _mm256_unpackhi_pd(ac, bd);
}

// loadPlanarPairs2 four pairs at a time, one per lane of an AVX register, for
// the AVX2 code (ContactLaw::wideInstructions): lane by lane the same
// operations in the same order (the comparisons, max and blends with the
// semantics of their SSE2 forms, NaN included), and the sums taken pair
// after pair, so the bits of loadPlanarPairs2 (and of loadPlanarPair). Loads
// all `count` touching pairs, adding to the two-lane sums `force2` and
// `turns` of loadTouching; returns `count`.
[[gnu::target("avx2")]] int loadPlanarPairs4(const PairSetting& s, const Touching2* touch, int count, Vec2* springs,
                                             ContactLoads& out, __m128d& force2, __m128d& turns) {
  const __m256d r1 = _mm256_set1_pd(s.r1), reach = _mm256_set1_pd(s.r1 + s.r2),
                halfSmaller = _mm256_set1_pd(0.5 * std::min(s.r1, s.r2)), half = _mm256_set1_pd(0.5),
                kn = _mm256_set1_pd(s.pp.kn), kt = _mm256_set1_pd(s.pp.kt), friction = _mm256_set1_pd(s.pp.friction),
                damping = _mm256_set1_pd(s.damping), dt = _mm256_set1_pd(s.dt), zero = _mm256_setzero_pd(),
                sign = _mm256_set1_pd(-0.0);
  const __m256d p1x = _mm256_set1_pd(s.b1.position.x()), p1y = _mm256_set1_pd(s.b1.position.y()),
                p2x = _mm256_set1_pd(s.b2.position.x()), p2y = _mm256_set1_pd(s.b2.position.y()),
                v1x = _mm256_set1_pd(s.b1.velocity.x()), v1y = _mm256_set1_pd(s.b1.velocity.y()),
                v2x = _mm256_set1_pd(s.b2.velocity.x()), v2y = _mm256_set1_pd(s.b2.velocity.y()),
                w1 = _mm256_set1_pd(s.b1.angularVelocity.z()), w2 = _mm256_set1_pd(s.b2.angularVelocity.z());
  // The last group's lanes past `count` repeat its last pair: lanes are
  // independent, so they change no bit of the others; their springs go to
  // `spare`, their force and torque terms are -0, which adds nothing to any
  // sum (x + -0 is x, -0 and +0 included), and they count for nothing.
  const __m256d zeroLanes = _mm256_set1_pd(-0.0);
  Vec2 spare[3];
  int j = 0;
  for (; j < count; j += 4) {
    const int lanesUsed = std::min(4, count - j);
    const Touching2 &t0 = touch[j], &t1 = touch[j + std::min(1, lanesUsed - 1)],
                    &t2 = touch[j + std::min(2, lanesUsed - 1)], &t3 = touch[j + std::min(3, lanesUsed - 1)];
    Vec2& spring0 = springs[t0.slot];
    Vec2& spring1 = lanesUsed > 1 ? springs[t1.slot] : (spare[0] = springs[t1.slot]);
    Vec2& spring2 = lanesUsed > 2 ? springs[t2.slot] : (spare[1] = springs[t2.slot]);
    Vec2& spring3 = lanesUsed > 3 ? springs[t3.slot] : (spare[2] = springs[t3.slot]);
    const int used = (1 << lanesUsed) - 1;  // the lanes of real pairs, as a movemask
    const __m256d usedLanes =
        _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_set1_epi64x(lanesUsed), _mm256_set_epi64x(3, 2, 1, 0)));
    const __m256d distance = _mm256_sqrt_pd(
        _mm256_set_pd(t3.cp.squaredDistance, t2.cp.squaredDistance, t1.cp.squaredDistance, t0.cp.squaredDistance));
    const __m256d delta = _mm256_sub_pd(reach, distance);
    if (const int deep = _mm256_movemask_pd(_mm256_cmp_pd(distance, halfSmaller, _CMP_LT_OS)) & used) {
      alignas(32) double d[4];
      _mm256_store_pd(d, delta);
      for (int lane = 0; lane < 4; ++lane)
        if (deep & (1 << lane)) out.deepest = std::max(out.deepest, d[lane] / (s.r1 + s.r2));
    }
    __m256d fx, fy, sx, sy, shx, shy;
    lanes4(t0.cp.onFirst.data(), t1.cp.onFirst.data(), t2.cp.onFirst.data(), t3.cp.onFirst.data(), fx, fy);
    lanes4(t0.cp.onSecond.data(), t1.cp.onSecond.data(), t2.cp.onSecond.data(), t3.cp.onSecond.data(), sx, sy);
    lanes4(spring0.data(), spring1.data(), spring2.data(), spring3.data(), shx, shy);
    const __m256d nx = _mm256_div_pd(_mm256_sub_pd(sx, fx), distance),
                  ny = _mm256_div_pd(_mm256_sub_pd(sy, fy), distance);
    const __m256d along = _mm256_sub_pd(r1, _mm256_mul_pd(half, delta));
    const __m256d px = _mm256_add_pd(fx, _mm256_mul_pd(along, nx)), py = _mm256_add_pd(fy, _mm256_mul_pd(along, ny));
    const __m256d a1x = _mm256_sub_pd(px, p1x), a1y = _mm256_sub_pd(py, p1y);
    const __m256d a2x = _mm256_sub_pd(px, p2x), a2y = _mm256_sub_pd(py, p2y);
    const __m256d vx = _mm256_sub_pd(_mm256_add_pd(v2x, _mm256_mul_pd(w2, _mm256_xor_pd(a2y, sign))),
                                     _mm256_add_pd(v1x, _mm256_mul_pd(w1, _mm256_xor_pd(a1y, sign))));
    const __m256d vy =
        _mm256_sub_pd(_mm256_add_pd(v2y, _mm256_mul_pd(w2, a2x)), _mm256_add_pd(v1y, _mm256_mul_pd(w1, a1x)));
    const __m256d vn = _mm256_add_pd(_mm256_mul_pd(vx, nx), _mm256_mul_pd(vy, ny));
    const __m256d sd = _mm256_add_pd(_mm256_mul_pd(shx, nx), _mm256_mul_pd(shy, ny));
    shx = _mm256_sub_pd(shx, _mm256_mul_pd(sd, nx));
    shy = _mm256_sub_pd(shy, _mm256_mul_pd(sd, ny));
    shx = _mm256_add_pd(shx, _mm256_mul_pd(_mm256_sub_pd(vx, _mm256_mul_pd(vn, nx)), dt));
    shy = _mm256_add_pd(shy, _mm256_mul_pd(_mm256_sub_pd(vy, _mm256_mul_pd(vn, ny)), dt));
    const __m256d elastic = _mm256_mul_pd(kn, delta);
    const __m256d cap = _mm256_mul_pd(friction, elastic);
    const __m256d shearForce =
        _mm256_mul_pd(kt, _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(shx, shx), _mm256_mul_pd(shy, shy))));
    const __m256d slides = _mm256_cmp_pd(shearForce, cap, _CMP_GT_OS);
    if (const int sliding = _mm256_movemask_pd(slides)) {  // Coulomb: scaled back to the cap where it slides
      out.pairedSliding += __builtin_popcount(static_cast<unsigned>(sliding & used));
      const __m256d ratio = _mm256_div_pd(cap, shearForce);
      shx = _mm256_or_pd(_mm256_and_pd(slides, _mm256_mul_pd(shx, ratio)), _mm256_andnot_pd(slides, shx));
      shy = _mm256_or_pd(_mm256_and_pd(slides, _mm256_mul_pd(shy, ratio)), _mm256_andnot_pd(slides, shy));
    }
    const __m256d springsLow = _mm256_unpacklo_pd(shx, shy), springsHigh = _mm256_unpackhi_pd(shx, shy);
    _mm_storeu_pd(spring0.data(), _mm256_castpd256_pd128(springsLow));
    _mm_storeu_pd(spring1.data(), _mm256_castpd256_pd128(springsHigh));
    _mm_storeu_pd(spring2.data(), _mm256_extractf128_pd(springsLow, 1));
    _mm_storeu_pd(spring3.data(), _mm256_extractf128_pd(springsHigh, 1));
    const __m256d fn = _mm256_max_pd(_mm256_sub_pd(elastic, _mm256_mul_pd(damping, vn)), zero);
    const __m256d weight = _mm256_set_pd(t3.weight, t2.weight, t1.weight, t0.weight);
    const __m256d forceX = _mm256_mul_pd(weight, _mm256_sub_pd(_mm256_mul_pd(fn, nx), _mm256_mul_pd(kt, shx)));
    const __m256d forceY = _mm256_mul_pd(weight, _mm256_sub_pd(_mm256_mul_pd(fn, ny), _mm256_mul_pd(kt, shy)));
    const __m256d turn1 = _mm256_sub_pd(_mm256_mul_pd(a1x, forceY), _mm256_mul_pd(a1y, forceX));
    const __m256d turn2 = _mm256_sub_pd(_mm256_mul_pd(a2x, forceY), _mm256_mul_pd(a2y, forceX));
    // Pair after pair, as in loadPlanarPairs2: lanes 0, 1, 2, 3 (-0 past the used ones).
    const __m256d minusTurn1 = _mm256_blendv_pd(zeroLanes, _mm256_xor_pd(turn1, sign), usedLanes);
    const __m256d forceXUsed = _mm256_blendv_pd(zeroLanes, forceX, usedLanes);
    const __m256d forceYUsed = _mm256_blendv_pd(zeroLanes, forceY, usedLanes);
    const __m256d turn2Used = _mm256_blendv_pd(zeroLanes, turn2, usedLanes);
    const __m256d forceLow = _mm256_unpacklo_pd(forceXUsed, forceYUsed),
                  forceHigh = _mm256_unpackhi_pd(forceXUsed, forceYUsed);
    const __m256d turnLow = _mm256_unpacklo_pd(minusTurn1, turn2Used),
                  turnHigh = _mm256_unpackhi_pd(minusTurn1, turn2Used);
    force2 = _mm_add_pd(force2, _mm256_castpd256_pd128(forceLow));
    turns = _mm_add_pd(turns, _mm256_castpd256_pd128(turnLow));
    force2 = _mm_add_pd(force2, _mm256_castpd256_pd128(forceHigh));
    turns = _mm_add_pd(turns, _mm256_castpd256_pd128(turnHigh));
    force2 = _mm_add_pd(force2, _mm256_extractf128_pd(forceLow, 1));
    turns = _mm_add_pd(turns, _mm256_extractf128_pd(turnLow, 1));
    force2 = _mm_add_pd(force2, _mm256_extractf128_pd(forceHigh, 1));
    turns = _mm_add_pd(turns, _mm256_extractf128_pd(turnHigh, 1));
  }
  return count;
}
#endif

// Pass 2 of a planar contact: loads the touching pairs pass 1 found, the
// planar ones (touch2, their springs held in `springs`) before the 3D ones
// (touch3, springs in the listed records `listed`), each list in visit order.
template <bool fourPerRegister>
[[gnu::always_inline]] inline ContactLoads loadTouching(const WorldGeometry& g, FeaturePair* listed,
                                                        const PlanarSlot* slots, Vec2* springs, int touching,
                                                        const Touching2* touch2, int count2, const Touching3* touch3,
                                                        int count3, const PairSetting& base, ContactDamping& damping,
                                                        bool segmentMeanForcePoint,
                                                        [[maybe_unused]] bool twoPairsPerRegister) {
  ContactLoads out;
  out.touching = touching;
  if (touching == 0) return out;
  const PairSetting s = withDamping(base, damping, touching);
  int j = 0;
#if defined(__SSE2__)
  if (twoPairsPerRegister && !segmentMeanForcePoint && count2 >= (fourPerRegister ? 1 : 2)) {
    // The sums in registers: out's are zero still.
    __m128d force2 = _mm_setzero_pd(), turns = _mm_setzero_pd();
#if defined(__x86_64__) && defined(__GNUC__)
    if constexpr (fourPerRegister) j = loadPlanarPairs4(s, touch2, count2, springs, out, force2, turns);  // all
#endif
    if constexpr (!fourPerRegister) {
      const PlanarLoadBatch batch(s);
      for (; j + 1 < count2; j += 2)
        loadPlanarPairs2(s, batch, touch2[j].cp, touch2[j + 1].cp, springs[touch2[j].slot], springs[touch2[j + 1].slot],
                         touch2[j].weight, touch2[j + 1].weight, out, force2, turns);
    }
    out.paired = j;
    _mm_storeu_pd(out.force2.data(), force2);  // x, y; z stays zero
    out.torque1.z() = _mm_cvtsd_f64(turns);
    out.torque2.z() = _mm_cvtsd_f64(_mm_unpackhi_pd(turns, turns));
  }
#endif
  for (; j < count2; ++j) {
    const PlanarSlot& slot = slots[touch2[j].slot];
    Vec2& spring = springs[touch2[j].slot];
    if (segmentMeanForcePoint && slot.kind == PlanarKind::SegmentSegment) {
      auto xy = [&](int v) -> Vec2 { return g.vertex[v].head<2>(); };
      equilibrium::Closest<double> c{touch2[j].cp.onFirst, touch2[j].cp.onSecond};
      const PlanarPair pl{slot.kind, slot.weight, {slot.v[0], slot.v[1], slot.v[2], slot.v[3]}};
      const auto m = equilibrium::segmentForcePoints<double>(pl, xy, base.r1 + base.r2, c);
      loadPlanarPair(s, touch2[j].cp, std::sqrt(touch2[j].cp.squaredDistance), spring, touch2[j].weight, out,
                     &m.onFirst);
    } else {
      loadPlanarPair(s, touch2[j].cp, std::sqrt(touch2[j].cp.squaredDistance), spring, touch2[j].weight, out);
    }
  }
  for (int j3 = 0; j3 < count3; ++j3) loadPair(s, touch3[j3].cp, listed[touch3[j3].pair], out);
  return out;
}

// A planar contact: pass 1 over the `count` slots it walks (visit order), then
// pass 2 (loadTouching). `listed` is the whole list's pairs (ContactList::pairs),
// read for the pairs on the 3D kernels only.
// `touch2` and `touch3` hold at least `count` entries each.
template <bool fourPerRegister>
[[gnu::always_inline]] inline ContactLoads planarContactLoads(const WorldGeometry& g, FeaturePair* listed,
                                                              PlanarSlot* slots, Vec2* springs, int count, double slack,
                                                              const PairSetting& base, ContactDamping& damping,
                                                              QuietPairs& quiet, Touching2* touch2, Touching3* touch3,
                                                              bool segmentMeanForcePoint, bool twoPairsPerRegister) {
  int touching = 0, count2 = 0, count3 = 0;
  const double reach = base.r1 + base.r2, reach2 = reach * reach;
  // The quiet test's inputs in locals: the stores into touch2 below could
  // alias `quiet` for all the compiler knows, and it would read them again
  // for every pair.
  const bool quietActive = quiet.active;
  const double travel = quiet.travel, worthWaiting2 = quiet.worthWaiting2;
  int skipped = 0;
  for (int i = 0; i < count; ++i) {
    PlanarSlot& slot = slots[i];
    const PlanarKind kind = slot.kind;
    const int weight = slot.weight;
    const bool general = kind == PlanarKind::General;
    // QuietPairs::skipAt, counted here.
    const bool inSlack = static_cast<double>(slot.gap) <= slack;
    const bool quietNow = inSlack && quietActive && travel < static_cast<double>(slot.quietUntil);
    skipped += quietNow;
    if (!inSlack || quietNow) {
      if (general)
        releaseSpring(listed[slot.pair]);
      else
        releaseSpring(springs[i]);
      continue;
    }
    if (general) {
      if (touches(g, listed[slot.pair], quietActive ? &slot.quietUntil : nullptr, reach, touch3[count3].cp, quiet)) {
        touch3[count3++].pair = slot.pair;
        touching += weight;
      } else {
        releaseSpring(listed[slot.pair]);
      }
      continue;
    }
    // Measured into the next entry of touch2 in place, kept (count2 moves on)
    // only if it touches: no copy, and no branch on the way for the many
    // that touch.
    Touching2& entry = touch2[count2];
    entry.cp = kind == PlanarKind::PointCap || kind == PlanarKind::CapPoint ? capSlotClosestPoints(g, kind, slot.v)
                                                                            : planarClosestPoints(g, kind, slot.v);
    entry.slot = i;
    entry.weight = weight;
    const double d2 = entry.cp.squaredDistance;
    const bool touched = d2 < reach2 && d2 > 0;
    count2 += touched;
    touching += touched ? weight : 0;
    if (!touched) {
      if (d2 > worthWaiting2) quiet.apartAt(slot.quietUntil, quietDistance(g, kind, slot.v, entry.cp), reach);
      releaseSpring(springs[i]);
    }
  }
  quiet.skipped += skipped;
  // The twins' copies of their first twin's spring are left behind
  // (ContactList::syncSprings).
  return loadTouching<fourPerRegister>(g, listed, slots, springs, touching, touch2, count2, touch3, count3, base,
                                       damping, segmentMeanForcePoint, twoPairsPerRegister);
}

// The per-contact code's AVX2 copy (ContactLaw::measureContactsAvx2).
#if defined(__x86_64__) && defined(__GNUC__)
#define DSEM_HAVE_AVX2_LAW 1
#endif

}  // namespace

void ContactLaw::buildOrder(Scene& scene) {
  ContactList& list = scene.contacts;
  const long np = static_cast<long>(list.pairs.size()), nc = static_cast<long>(list.contacts.size());
  evaluable_.resize(nc);
  contactConstants_.resize(nc);
  if (planar) {
    startReduction(list, mergeTwins);  // the springs are taken up from the listed pairs below
    order_.clear();
    slots_.resize(np);
    list.heldSpring.resize(np);
    list.heldPair.assign(np, -1);
    contactHasGeneral_.assign(nc, 0);
  } else {
    order_.resize(np);
  }
  const WorldGeometry& g = scene.geometry;
  long reducedCount = 0, twinCount = 0;
  bool tooMany = false;
  // Contact by contact, independent: in parallel (it runs after every rebuild).
#pragma omp parallel for schedule(static) reduction(+ : reducedCount, twinCount) reduction(|| : tooMany) \
    if (nc >= parallelThresholds.contacts)
  for (long c = 0; c < nc; ++c) {
    const Contact& ct = list.contacts[c];
    const Body &b1 = scene.bodies[ct.body1], &b2 = scene.bodies[ct.body2];
    const int parameters = b1.material * materialCount_ + b2.material;
    contactConstants_[c] = {scene.shapes[b1.shape].sweepRadius, scene.shapes[b2.shape].sweepRadius, parameters,
                            dampingOf(b1, b2, table_[parameters])};
    if (!planar) {
      int* order = order_.data() + ct.firstPair;
      for (int k = 0; k < ct.pairCount; ++k) order[k] = k;
      evaluable_[c] = ct.pairCount;
      continue;
    }
    // Planar: the contact's reduction, its visit order, then its slots.
    struct Scratch {  // per thread; it only grows
      std::vector<PlanarPair> reduced;
      std::vector<int> order;
    };
    static thread_local Scratch scratch;
    if (scratch.reduced.size() < static_cast<std::size_t>(ct.pairCount)) {
      scratch.reduced.resize(ct.pairCount);
      scratch.order.resize(ct.pairCount);
    }
    const PlanarPair* reduced = scratch.reduced.data();
    int* order = scratch.order.data();
    const PlanarReduction counts = reduceContact(planarFeatures_, g, list, ct, scratch.reduced.data(), mergeTwins);
    reducedCount += counts.reduced;
    twinCount += counts.twins;
    int n = 0;
    for (int k = 0; k < ct.pairCount; ++k)
      if (reduced[k].kind != PlanarKind::Twin) order[n++] = k;
    evaluable_[c] = n;  // twins are not visited (ContactList::syncSprings)
    // The list keeps each contact's pairs by feature kind already; the planar
    // kinds interleave within edge-edge pairs.
    std::stable_sort(order, order + n, [&](int a, int b) { return reduced[a].kind < reduced[b].kind; });
    if (n > 65536) {
      tooMany = true;
      continue;
    }
    for (int i = 0; i < n; ++i) {
      const int pair = ct.firstPair + order[i];
      const PlanarPair& pl = reduced[order[i]];
      PlanarSlot& slot = slots_[ct.firstPair + i];
      slot = PlanarSlot{pl.kind, pl.weight, static_cast<std::uint16_t>(i),       list.pairs[pair].gap,
                        0.0f,    pair,      {pl.v[0], pl.v[1], pl.v[2], pl.v[3]}};
      if (pl.kind == PlanarKind::PointCap || pl.kind == PlanarKind::CapPoint) writeCapSlot(g, pl, slot.v);
      if (pl.kind == PlanarKind::General) contactHasGeneral_[c] = 1;
      list.heldPair[ct.firstPair + i] = pl.kind == PlanarKind::General ? -1 : pair;
      list.heldSpring[ct.firstPair + i] = list.pairs[pair].shear.head<2>();
    }
  }
  if (tooMany)
    throw std::invalid_argument("ContactLaw.planar: a body pair lists more than 65,536 feature pairs to measure");
  if (planar) {
    generalBodies_.clear();
    for (long c = 0; c < nc; ++c)
      if (contactHasGeneral_[c]) {
        generalBodies_.push_back(list.contacts[c].body1);
        generalBodies_.push_back(list.contacts[c].body2);
      }
    std::sort(generalBodies_.begin(), generalBodies_.end());
    generalBodies_.erase(std::unique(generalBodies_.begin(), generalBodies_.end()), generalBodies_.end());
    planarPairCount_ = reducedCount;
    twinPairCount_ = twinCount;
    list.heldRevision = list.revision;
    list.heldSpringsStale = false;
    slotSpringEdits_ = list.springEdits;
  }
  orderRevision_ = list.revision;
  orderPlanar_ = planar;
  walkEverything(scene);
}

void ContactLaw::arrangeSlots(Scene& scene, long c, double bound, bool gather) {
  ContactList& list = scene.contacts;
  const Contact& ct = list.contacts[c];
  const int n = evaluable_[c];
  PlanarSlot* slots = slots_.data() + ct.firstPair;
  Vec2* springs = list.heldSpring.data() + ct.firstPair;
  int* owners = list.heldPair.data() + ct.firstPair;
  struct Scratch {  // per thread; it only grows
    std::vector<PlanarSlot> slots;
    std::vector<Vec2> springs;
    std::vector<int> byRank;
  };
  static thread_local Scratch scratch;
  if (scratch.slots.size() < static_cast<std::size_t>(n)) {
    scratch.slots.resize(n);
    scratch.springs.resize(n);
    scratch.byRank.resize(n);
  }
  int walked = 0;
  double next = INFINITY;
  for (int i = 0; i < n; ++i) {
    scratch.slots[i] = slots[i];
    scratch.springs[i] = springs[i];
    scratch.byRank[slots[i].rank] = i;
    if (static_cast<double>(slots[i].gap) <= bound)
      ++walked;
    else
      next = std::min(next, static_cast<double>(slots[i].gap));
  }
  // In visit order, the walked pairs first: the order of walk_ (selectWalk).
  int front = 0, back = walked;
  for (int r = 0; r < n; ++r) {
    const int from = scratch.byRank[r];
    const PlanarSlot& slot = scratch.slots[from];
    const int to = static_cast<double>(slot.gap) <= bound ? front++ : back++;
    slots[to] = slot;
    springs[to] =
        gather && slot.kind != PlanarKind::General ? list.pairs[slot.pair].shear.head<2>() : scratch.springs[from];
    owners[to] = slot.kind == PlanarKind::General ? -1 : slot.pair;
  }
  walkEvaluable_[c] = walked;
  nextGap_[c] = next;
}

void ContactLaw::walkEverything(Scene& scene) {
  ContactList& list = scene.contacts;
  const long nc = static_cast<long>(list.contacts.size());
  walkSpringEdits_ = list.springEdits;
  // Sized for selectWalk, which fills a contact's entries; until then the walk is order_ (planar: the slots).
  walk_.resize(planar ? 0 : list.pairs.size());  // planar: the slots are the walk (arrangeSlots)
  walkEvaluable_.resize(nc);
  nextGap_.resize(nc);
  walkBound_.assign(nc, INFINITY);
  // Planar slots in visit order, every one walked, and the springs another
  // engine wrote taken up (a no-op after buildOrder, which gathered them).
  if (planar && slots_.size() == list.pairs.size() && list.heldRevision == list.revision &&
      walkSpringEdits_ != slotSpringEdits_) {
    // Whoever wrote them wrote the held ones back first (ContactList::syncSprings).
    if (list.heldSpringsStale)
      throw std::logic_error("ContactLaw: springs were written (ContactList::springEdits) over held ones");
#pragma omp parallel for schedule(static) if (nc >= parallelThresholds.contacts)
    for (long c = 0; c < nc; ++c) arrangeSlots(scene, c, INFINITY, true);
  }
  slotSpringEdits_ = walkSpringEdits_;
}

void ContactLaw::selectWalk(Scene& scene, long c, double bound) {
  if (planar) {
    arrangeSlots(scene, c, bound, false);
    walkBound_[c] = bound;
    return;
  }
  const ContactList& list = scene.contacts;
  const Contact& ct = list.contacts[c];
  const FeaturePair* pairs = list.pairs.data() + ct.firstPair;
  const int* order = order_.data() + ct.firstPair;
  int* walk = walk_.data() + ct.firstPair;
  double next = INFINITY;
  int n = 0;
  auto take = [&](int k, float gap) {
    if (static_cast<double>(gap) <= bound)
      walk[n++] = k;
    else
      next = std::min(next, static_cast<double>(gap));
  };
  for (int i = 0; i < evaluable_[c]; ++i) take(order[i], pairs[order[i]].gap);
  walkEvaluable_[c] = n;  // twins are never walked (ContactList::syncSprings)
  walkBound_[c] = bound;
  nextGap_[c] = next;
}

void ContactLaw::updateTravel(const Scene& scene) {
  // Motion is taken between the poses the world geometry was computed from, the
  // positions the distances are measured at, so the bound holds whatever the
  // engine order and the Collider's period.
  const ContactList& list = scene.contacts;
  const WorldGeometry& g = scene.geometry;
  const long n = static_cast<long>(scene.bodies.size());
  if (travelRevision_ != list.revision || travel_.size() != list.contacts.size() ||
      quietUntil_.size() != (planar ? 0 : list.pairs.size()) || lastPosition_.size() != static_cast<std::size_t>(n) ||
      g.posedPosition.size() != static_cast<std::size_t>(n)) {
    // A new list: nothing is known quiet, travel counts from here.
    travel_.assign(list.contacts.size(), 0.0);
    quietUntil_.assign(planar ? 0 : list.pairs.size(), 0.0f);  // planar: in the slots
    for (PlanarSlot& slot : slots_) slot.quietUntil = 0.0f;
    lastPosition_ = g.posedPosition;
    lastOrientation_ = g.posedOrientation;
    lastPosition_.resize(n, Vec3::Zero());
    lastOrientation_.resize(n, Quat::Identity());
    bodyStep_.assign(n, BodyStep{});
    for (long i = 0; i < n; ++i)
      bodyStep_[i].scale = lastPosition_[i].norm() + scene.shapes[scene.bodies[i].shape].coreRadius;
    travelRevision_ = list.revision;
    return;
  }
  // prepare() fills them; a shape added since without prepare() is read here first.
  if (shapeRadii_.size() != scene.shapes.size()) shapeRadii_ = turnRadii(scene.shapes);
  // The Collider's bound on a core point's motion, from pose to pose: |dx| plus
  // the turn chord (axis by axis, turnChord), padded by a few roundings of the
  // point's coordinates, which the sum over many steps would otherwise gather.
  constexpr double kRounding = 8 * std::numeric_limits<double>::epsilon();
#pragma omp parallel for schedule(static) if (n >= parallelThresholds.bodies)
  for (long i = 0; i < n; ++i) {
    const Vec3& x = g.posedPosition[i];
    const Quat& q = g.posedOrientation[i];
    const TurnRadii& radii = shapeRadii_[scene.bodies[i].shape];
    const double rho = radii.core;
    BodyStep& step = bodyStep_[i];
    step.scale = x.norm() + rho;
    step.move = x - lastPosition_[i];
    step.turn = turnChord(q, lastOrientation_[i], radii.axis, rho) + kRounding * step.scale;
    lastPosition_[i] = x;
    lastOrientation_[i] = q;
  }
}

// A line every 64 bytes from `from` (a range's last line may be left out):
// fewer prefetches than the exact lines of each range, which measured slower
// at 100,000 cells and at 3,000. A function, not a lambda: g++ 12 drops the
// prefetches of a lambda's loop (objdump -d finds none).
namespace {
[[gnu::always_inline]] inline void prefetchLines(const void* from, std::size_t bytes) {
  const char* p = static_cast<const char*>(from);
  for (std::size_t offset = 0; offset < bytes; offset += 64) __builtin_prefetch(p + offset);
}
}  // namespace

struct ContactLaw::RunInputs {
  Scene& scene;
  bool haveSlack;  // the Collider gave slack bounds (else every pair is measured)
  bool prefetch;   // prefetchFromPairs
};

// The per-contact code of run() over one thread's share [begin, end): one
// function, so that the AVX2 code (measureContactsAvx2) holds all of it,
// its constants in registers from contact to contact, where a call per
// contact passed a dozen arguments and set everything up again.
template <bool fourPerRegister>
[[gnu::always_inline]] inline void ContactLaw::measureContacts(const RunInputs& in, long begin, long end,
                                                               ThreadTally& mine) {
  Scene& scene = in.scene;
  const WorldGeometry& g = scene.geometry;
  ContactList& list = scene.contacts;
  const double dt = scene.clock.dt;
  const bool haveSlack = in.haveSlack;
  constexpr long kPrefetchAhead = 8;
  TouchBuffers& buffers = touchBuffers();
  Touching2* touch2 = buffers.touch2.data();
  Touching3* touch3 = buffers.touch3.data();
  std::size_t held = buffers.touch2.size();
  for (long c = begin; c < end; ++c) {
    // Within this thread's share only: the lines of another thread's
    // contacts are of no use here, and their walks are being rewritten.
    if (in.prefetch && c + kPrefetchAhead < end) {
      const Contact& ahead = list.contacts[c + kPrefetchAhead];
      const int far = ahead.body2;             // body1 is the last contacts' (the list is sorted by it)
      prefetchLines(&scene.bodies[far], 160);  // position to material: what the law reads of it
      const std::size_t vertexBytes = sizeof(Vec3) * (g.vertexBegin[far + 1] - g.vertexBegin[far]);
      prefetchLines(g.vertex.data() + g.vertexBegin[far],
                    std::min<std::size_t>(vertexBytes, 288));  // up to 12 vertices
      if (planar) {  // the slots it will walk, their springs, and listed records only for 3D kernels
        const long a = c + kPrefetchAhead;
        const int walked = walkBound_[a] == INFINITY ? evaluable_[a] : walkEvaluable_[a];
        prefetchLines(slots_.data() + ahead.firstPair, sizeof(PlanarSlot) * walked);
        prefetchLines(list.heldSpring.data() + ahead.firstPair, sizeof(Vec2) * walked);
        if (contactHasGeneral_[a])
          prefetchLines(list.pairs.data() + ahead.firstPair, sizeof(FeaturePair) * ahead.pairCount);
      } else {
        prefetchLines(list.pairs.data() + ahead.firstPair, sizeof(FeaturePair) * ahead.pairCount);
      }
      if (haveSlack) {
        __builtin_prefetch(&bodyStep_[far]);
        if (!planar) {
          prefetchLines(quietUntil_.data() + ahead.firstPair, sizeof(float) * ahead.pairCount);
          prefetchLines(walk_.data() + ahead.firstPair, sizeof(int) * ahead.pairCount);  // order_ at a first walk
        }
      }
      // Planar: a triangular cap's corners are in its slots (writeCapSlot), so
      // its face's normal and corner list are not read, nor prefetched (the
      // few caps of other shapes, the platens', still read them).
    }
    const Contact& ct = list.contacts[c];
    const Body& b1 = scene.bodies[ct.body1];
    const Body& b2 = scene.bodies[ct.body2];
    ContactConstants& constants = contactConstants_[c];
    const PairSetting base{b1, b2, constants.r1, constants.r2, table_[constants.parameters], 0.0, dt};
    const double slack = haveSlack ? list.slack[c] : INFINITY;
    QuietPairs quiet;
    if (haveSlack) {
      const BodyStep &step1 = bodyStep_[ct.body1], &step2 = bodyStep_[ct.body2];
      travel_[c] += (step1.move - step2.move).norm() + step1.turn + step2.turn;
      quiet.active = true;
      if (!planar) quiet.until = quietUntil_.data() + ct.firstPair;
      quiet.travel = travel_[c];
      // The distance kernels round at the scale of the coordinates and of the features.
      const double reach = base.r1 + base.r2, waitBeyond = (1 + 1e-6) * reach;
      quiet.margin = 1e-9 * reach + 64 * std::numeric_limits<double>::epsilon() * (step1.scale + step2.scale);
      quiet.worthWaiting2 = waitBeyond * waitBeyond;
    }
    // The first run after a build walks every pair (the walk is order_, or all the slots); from
    // the next on, only those within its slack and any larger one since.
    const bool firstWalk = walkBound_[c] == INFINITY;
    if (!firstWalk && slack > walkBound_[c]) {
      if (slack >= nextGap_[c])
        selectWalk(scene, c, slack);
      else
        walkBound_[c] = slack;
    }
    const int walked = firstWalk ? evaluable_[c] : walkEvaluable_[c];
    if (held < static_cast<std::size_t>(walked)) {
      buffers.fit(walked);
      touch2 = buffers.touch2.data();
      touch3 = buffers.touch3.data();
      held = buffers.touch2.size();
    }
    ContactLoads loads;
    if (planar) {
      // The slots are in visit order already, the walked ones first (arrangeSlots).
      loads = planarContactLoads<fourPerRegister>(
          g, list.pairs.data(), slots_.data() + ct.firstPair, list.heldSpring.data() + ct.firstPair, walked, slack,
          base, constants.damping, quiet, touch2, touch3, segmentMeanForcePoint, twoPairsPerRegister);
    } else if constexpr (!fourPerRegister) {  // the AVX2 copy runs in planar mode only (run() chooses it so)
      loads = contactLoads(g, list.pairs.data() + ct.firstPair, slack, base, constants.damping, quiet,
                           VisitOrder{(firstWalk ? order_.data() : walk_.data()) + ct.firstPair, walked}, touch3);
    }
    if (firstWalk && slack < INFINITY) selectWalk(scene, c, slack);
    // The stiffness here, not in the reduction: this thread has the constants' line already.
    terms_[c] = {loads.force2, loads.torque1, loads.torque2, loads.touching * stiffest_[constants.parameters]};
    mine.paired += loads.paired;
    mine.pairedSliding += loads.pairedSliding;
    if (loads.deepest > 0 && mine.deepContact < 0) mine.deepContact = c, mine.deepest = loads.deepest;
    mine.active += loads.touching;
    mine.quiet += quiet.skipped;
  }
}

void ContactLaw::measureContactsBaseline(const RunInputs& in, long begin, long end, ThreadTally& mine) {
  measureContacts<false>(in, begin, end, mine);
}

#if defined(DSEM_HAVE_AVX2_LAW)
// The same SSE2 operations in AVX2's three-operand encoding, which spares the
// register copies and reloads of the two-operand one, and every touching
// pair loaded four per AVX register (loadPlanarPairs4;
// ContactLaw::wideInstructions). Neither code may fuse a multiply and an add
// (AVX2 does not bring FMA), so both give the same bits. Planar mode only.
[[gnu::target("avx2")]] void ContactLaw::measureContactsAvx2(const RunInputs& in, long begin, long end,
                                                             ThreadTally& mine) {
  measureContacts<true>(in, begin, end, mine);
}
#endif

void ContactLaw::run(Scene& scene) {
  ContactList& list = scene.contacts;
  const long nc = static_cast<long>(list.contacts.size());
  terms_.resize(nc);
  if (planar && planarFeatures_.classifiedBodies() != scene.bodies.size())
    throw std::logic_error("ContactLaw.planar was switched on after prepare(): prepare the scene again");
  if (!planar) list.syncSprings();  // switched off without prepare(): twins are pairs of their own again
  if (orderRevision_ != list.revision || orderPlanar_ != planar || evaluable_.size() != list.contacts.size() ||
      (!planar && order_.size() != list.pairs.size()) ||
      (planar && (list.heldRevision != list.revision || slots_.size() != list.pairs.size() ||
                  list.heldPair.size() != list.pairs.size() || list.heldSpring.size() != list.pairs.size())))
    buildOrder(scene);
  else if (walkSpringEdits_ != list.springEdits)
    walkEverything(scene);  // someone else wrote springs: any pair may have one

  WorldGeometry& g = scene.geometry;
  if (!planar) {
    g.setNormalsEachStep(true);  // switched off since prepare(): every normal is read from now on
  } else if (!g.normalsEachStep) {
    // The pairs on the 3D kernels read whole normals: their bodies', turned by
    // the poses their vertices were computed from.
    for (int b : generalBodies_) g.refreshNormals(b);
  }
  const bool haveSlack = list.slack.size() == list.contacts.size();  // else evaluate every pair
  if (haveSlack)
    updateTravel(scene);
  else
    travelRevision_ = kNoRevision;
  const RunInputs in{scene, haveSlack, static_cast<long>(list.pairs.size()) >= prefetchFromPairs};
  prefetched_ = in.prefetch;
  bool wide = false;
#if defined(DSEM_HAVE_AVX2_LAW)
  wide = planar && wideInstructions && processorHasAvx2();
#endif
  wideInstructionsUsed_ = wide;
  // Each contact's terms to its two bodies, in the serial order (OrderedReduction).
  auto add = [&](long c, int side) {
    const Contact& ct = list.contacts[c];
    const ContactTerms& terms = terms_[c];
    if (side == 0) {
      scene.stiffness[ct.body1] += terms.stiffness;
      scene.force[ct.body1] -= terms.force2;
      scene.torque[ct.body1] += terms.torque1;
    } else {
      scene.stiffness[ct.body2] += terms.stiffness;
      scene.force[ct.body2] += terms.force2;
      scene.torque[ct.body2] += terms.torque2;
    }
  };
  const int team = teamFor(nc, parallelThresholds.contacts);
  if (!reduction_.plannedFor(nc, team, list.revision))
    reduction_.plan(
        nc, team, static_cast<long>(scene.bodies.size()), list.revision, [&](long c) { return list.contacts[c].body1; },
        [&](long c) { return list.contacts[c].body2; });
  std::vector<ThreadTally>& tally = tally_;
  tally.assign(team, ThreadTally{});
#pragma omp parallel num_threads(team) if (team > 1)
  {
    reduction_.measureRangeAndAdd(
        [&](long begin, long end, int t) {
#if defined(DSEM_HAVE_AVX2_LAW)
          if (wide) return measureContactsAvx2(in, begin, end, tally[t]);
#endif
          measureContactsBaseline(in, begin, end, tally[t]);
        },
        add);
  }
  long active = 0, quietPairs = 0, paired = 0, pairedSliding = 0;
  long deepContact = -1;
  double deepest = 0;
  for (const ThreadTally& tt : tally) {  // shares in order: the first deep contact is the first found
    active += tt.active;
    quietPairs += tt.quiet;
    paired += tt.paired;
    pairedSliding += tt.pairedSliding;
    if (deepContact < 0) deepContact = tt.deepContact, deepest = tt.deepest;
  }
  // The first twins' springs moved on; their twins' copies did not.
  if (planar && twinPairCount_ > 0) list.twinSpringsStale = true;
  if (planar) list.heldSpringsStale = true;  // the listed pairs' springs lag behind the held ones
  activePairs_ = active;
  quietPairs_ = quietPairs;
  pairedLoads_ = paired;
  pairedSliding_ = pairedSliding;
  if (deepContact >= 0) {
    const Contact& ct = list.contacts[deepContact];
    std::ostringstream msg;
    msg << "bodies " << ct.body1 << " and " << ct.body2 << " interpenetrate at step " << scene.clock.step
        << ": overlap " << deepest << " of r1 + r2, their cores are closer than half a sweep radius"
        << " and the contact would soon pull them together; the load is too high for Kn, or the impact too fast"
        << " for the time step";
    throw StabilityError(msg.str());
  }
}

}  // namespace dsem
