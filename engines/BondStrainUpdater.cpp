#include "engines/BondStrainUpdater.hpp"

#include "scene/OrderedReduction.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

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

namespace {

// Only where Eigen orders its sums as the lanes below do: 3.4 with SSE2.
#if defined(__x86_64__) && defined(__GNUC__) && EIGEN_VERSION_AT_LEAST(3, 4, 0) && !EIGEN_VERSION_AT_LEAST(3, 5, 0) && \
    defined(EIGEN_VECTORIZE_SSE2)
#define DSEM_HAVE_AVX2_BONDS 1
// bondState and the torques of BondStrainUpdater::run for four bonds, one per
// lane. Eigen (3.4, SSE2) turns a vector by a 3 x 3 matrix as
// (R00 v0 + R01 v1) + R02 v2 for x and y, a column pair per register, and as
// R20 v0 + (R21 v1 + R22 v2) for z (computed here as (R22 v2 + R21 v1) +
// R20 v0, the same by commutativity); dots and squared norms run x, y, z; a
// normalised vector is v / sqrt(|v|^2) where |v|^2 > 0. The lanes do the same.
struct Lanes3 {
  __m256d x, y, z;
};
struct BondLanes {  // the four bonds' inputs
  const Bond* bond[4];
  const Body* body1[4];
  const Body* body2[4];
};
struct BondResults {  // per lane
  double strainNormal[4], strainTangential[4];
  double force[3][4], torque1[3][4], torque2[3][4];
};

[[gnu::target("avx2"), gnu::always_inline]] inline __m256d fourOf(const double* a, const double* b, const double* c,
                                                                  const double* d) {
  return _mm256_set_pd(*d, *c, *b, *a);
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 vectorOf(const Vec3* const v[4]) {
  return {fourOf(&v[0]->x(), &v[1]->x(), &v[2]->x(), &v[3]->x()),
          fourOf(&v[0]->y(), &v[1]->y(), &v[2]->y(), &v[3]->y()),
          fourOf(&v[0]->z(), &v[1]->z(), &v[2]->z(), &v[3]->z())};
}
// Four rotation matrices, entry by entry.
struct Rotation4 {
  __m256d r00, r10, r20, r01, r11, r21, r02, r12, r22;
};
// Quaternion::toRotationMatrix of the four bodies' orientations, lane by
// lane in Eigen's (3.4) operations: read from the bodies' lines, which the
// bond reads for their positions anyway, where a matrix per body computed
// beforehand took a pass over the bodies, a barrier, and 144 bytes more
// read per bond.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d coefficientOf(const Body* const body[4], int i) {
  return fourOf(body[0]->orientation.coeffs().data() + i, body[1]->orientation.coeffs().data() + i,
                body[2]->orientation.coeffs().data() + i, body[3]->orientation.coeffs().data() + i);
}
[[gnu::target("avx2"), gnu::always_inline]] inline Rotation4 rotationOf(const Body* const body[4]) {
  // Eigen's storage: x, y, z, w.
  const __m256d x = coefficientOf(body, 0), y = coefficientOf(body, 1), z = coefficientOf(body, 2),
                w = coefficientOf(body, 3);
  const __m256d two = _mm256_set1_pd(2.0), one = _mm256_set1_pd(1.0);
  const __m256d tx = _mm256_mul_pd(two, x), ty = _mm256_mul_pd(two, y), tz = _mm256_mul_pd(two, z);
  const __m256d twx = _mm256_mul_pd(tx, w), twy = _mm256_mul_pd(ty, w), twz = _mm256_mul_pd(tz, w);
  const __m256d txx = _mm256_mul_pd(tx, x), txy = _mm256_mul_pd(ty, x), txz = _mm256_mul_pd(tz, x);
  const __m256d tyy = _mm256_mul_pd(ty, y), tyz = _mm256_mul_pd(tz, y), tzz = _mm256_mul_pd(tz, z);
  Rotation4 R;
  R.r00 = _mm256_sub_pd(one, _mm256_add_pd(tyy, tzz));
  R.r01 = _mm256_sub_pd(txy, twz);
  R.r02 = _mm256_add_pd(txz, twy);
  R.r10 = _mm256_add_pd(txy, twz);
  R.r11 = _mm256_sub_pd(one, _mm256_add_pd(txx, tzz));
  R.r12 = _mm256_sub_pd(tyz, twx);
  R.r20 = _mm256_sub_pd(txz, twy);
  R.r21 = _mm256_add_pd(tyz, twx);
  R.r22 = _mm256_sub_pd(one, _mm256_add_pd(txx, tyy));
  return R;
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 turned(const Rotation4& R, const Lanes3& v) {
  const __m256d r00 = R.r00, r10 = R.r10, r20 = R.r20, r01 = R.r01, r11 = R.r11, r21 = R.r21, r02 = R.r02, r12 = R.r12,
                r22 = R.r22;
  return {_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r00, v.x), _mm256_mul_pd(r01, v.y)), _mm256_mul_pd(r02, v.z)),
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r10, v.x), _mm256_mul_pd(r11, v.y)), _mm256_mul_pd(r12, v.z)),
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r22, v.z), _mm256_mul_pd(r21, v.y)), _mm256_mul_pd(r20, v.x))};
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 plus(const Lanes3& a, const Lanes3& b) {
  return {_mm256_add_pd(a.x, b.x), _mm256_add_pd(a.y, b.y), _mm256_add_pd(a.z, b.z)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 minus(const Lanes3& a, const Lanes3& b) {
  return {_mm256_sub_pd(a.x, b.x), _mm256_sub_pd(a.y, b.y), _mm256_sub_pd(a.z, b.z)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d dot(const Lanes3& a, const Lanes3& b) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a.x, b.x), _mm256_mul_pd(a.y, b.y)), _mm256_mul_pd(a.z, b.z));
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 scaled(__m256d s, const Lanes3& v) {
  return {_mm256_mul_pd(s, v.x), _mm256_mul_pd(s, v.y), _mm256_mul_pd(s, v.z)};
}
[[gnu::target("avx2"), gnu::always_inline]] inline Lanes3 cross(const Lanes3& a, const Lanes3& b) {
  return {_mm256_sub_pd(_mm256_mul_pd(a.y, b.z), _mm256_mul_pd(a.z, b.y)),
          _mm256_sub_pd(_mm256_mul_pd(a.z, b.x), _mm256_mul_pd(a.x, b.z)),
          _mm256_sub_pd(_mm256_mul_pd(a.x, b.y), _mm256_mul_pd(a.y, b.x))};
}
[[gnu::target("avx2"), gnu::always_inline]] inline void store(const Lanes3& v, double (&out)[3][4]) {
  _mm256_storeu_pd(out[0], v.x);
  _mm256_storeu_pd(out[1], v.y);
  _mm256_storeu_pd(out[2], v.z);
}

[[gnu::target("avx2")]] void bondStates4(const BondLanes& in, double bn, double bt, BondResults& out) {
  const Vec3 *normal1[4], *normal2[4], *anchor1[4], *anchor2[4], *position1[4], *position2[4];
  for (int l = 0; l < 4; ++l) {
    normal1[l] = &in.bond[l]->normal1;
    normal2[l] = &in.bond[l]->normal2;
    anchor1[l] = &in.bond[l]->anchor1;
    anchor2[l] = &in.bond[l]->anchor2;
    position1[l] = &in.body1[l]->position;
    position2[l] = &in.body2[l]->position;
  }
  const __m256d L0 = fourOf(&in.bond[0]->length, &in.bond[1]->length, &in.bond[2]->length, &in.bond[3]->length);
  const __m256d A = fourOf(&in.bond[0]->area, &in.bond[1]->area, &in.bond[2]->area, &in.bond[3]->area);
  const __m256d zero = _mm256_setzero_pd();
  // n = (R1 n1 - R2 n2).normalized()
  const Rotation4 R1 = rotationOf(in.body1), R2 = rotationOf(in.body2);
  const Lanes3 u = minus(turned(R1, vectorOf(normal1)), turned(R2, vectorOf(normal2)));
  const __m256d uu = dot(u, u);
  const __m256d unitScale = _mm256_sqrt_pd(uu);
  const __m256d positive = _mm256_cmp_pd(uu, zero, _CMP_GT_OS);
  const Lanes3 n = {_mm256_blendv_pd(u.x, _mm256_div_pd(u.x, unitScale), positive),
                    _mm256_blendv_pd(u.y, _mm256_div_pd(u.y, unitScale), positive),
                    _mm256_blendv_pd(u.z, _mm256_div_pd(u.z, unitScale), positive)};
  const Lanes3 x1 = vectorOf(position1), x2 = vectorOf(position2);
  const Lanes3 p1 = plus(x1, turned(R1, vectorOf(anchor1)));
  const Lanes3 p2 = plus(x2, turned(R2, vectorOf(anchor2)));
  const Lanes3 D = minus(p2, p1);
  const __m256d dn = dot(D, n);
  const Lanes3 td = minus(D, scaled(dn, n));
  const __m256d strainNormal = _mm256_div_pd(_mm256_sub_pd(dn, L0), L0);
  const __m256d strainTangential = _mm256_div_pd(_mm256_sqrt_pd(dot(td, td)), L0);
  // (bn A max(eps_n, 0)) n + (bt A / L0) td; std::max(e, 0.0) is maxpd(0, e)
  const __m256d normalPart = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(bn), A), _mm256_max_pd(zero, strainNormal));
  const __m256d shearPart = _mm256_div_pd(_mm256_mul_pd(_mm256_set1_pd(bt), A), L0);
  const Lanes3 f = plus(scaled(normalPart, n), scaled(shearPart, td));
  const Lanes3 point = scaled(_mm256_set1_pd(0.5), plus(p1, p2));
  const Lanes3 t1 = cross(minus(point, x1), f);
  const Lanes3 t2 = cross(minus(point, x2), f);
  const __m256d sign = _mm256_set1_pd(-0.0);
  _mm256_storeu_pd(out.strainNormal, strainNormal);
  _mm256_storeu_pd(out.strainTangential, strainTangential);
  store(f, out.force);
  store(t1, out.torque1);
  store({_mm256_xor_pd(t2.x, sign), _mm256_xor_pd(t2.y, sign), _mm256_xor_pd(t2.z, sign)}, out.torque2);
}
#endif

}  // namespace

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
  terms_.resize(bonds.size());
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

// A hot kernel, over 100 lines: the bond loop of every step (the strains, the
// forces, the reductions in a fixed order) in one pass over the bonds, with
// its vector (AVX2) and scalar paths side by side (docs/performance.md).
void BondStrainUpdater::run(Scene& scene) {
  std::vector<Bond>& bonds = scene.bonds.bonds;
  const long nb = static_cast<long>(bonds.size());
  // No-ops unless bonds were added since prepare(): the buffers only grow.
  terms_.resize(nb);
  const double bn = normalModulus, bt = tangentialModulus;
  // The baseline code: each body's rotation matrix once per step (a body
  // carries several bonds, and a matrix turns a vector in half the work of a
  // quaternion). The AVX2 code makes the matrices of four bodies at a time
  // from their orientations (rotationOf).
  const long bodies = static_cast<long>(scene.bodies.size());
  const double modulus = std::max(bn, bt);
  // A broken bond's terms: none.
  auto skip = [&](long k) { terms_[k].body1 = -1; };
  auto measure = [&](long k) {
    Bond& bd = bonds[k];
    if (bd.broken) return skip(k);
    const Body& b1 = scene.bodies[bd.body1];
    const Body& b2 = scene.bodies[bd.body2];
    const BondState st = bondState(bd, b1, b2, rotation_[bd.body1], rotation_[bd.body2], bn, bt);
    bd.strainNormal = st.strainNormal;
    bd.strainTangential = st.strainTangential;
    const Vec3& f1 = st.force1;
    const Vec3& x = st.point;
    terms_[k] = {
        f1,      (x - b1.position).cross(f1), -(x - b2.position).cross(f1), modulus * bd.area / bd.length, bd.body1,
        bd.body2};
  };
  // Each bond's terms to its two bodies, in the serial order (OrderedReduction).
  auto add = [&](long k, int side) {
    const BondTerms& terms = terms_[k];
    if (terms.body1 < 0) return;
    if (side == 0) {
      scene.stiffness[terms.body1] += terms.stiffness;
      scene.force[terms.body1] += terms.force1;
      scene.torque[terms.body1] += terms.torque1;
    } else {
      scene.stiffness[terms.body2] += terms.stiffness;
      scene.force[terms.body2] -= terms.force1;
      scene.torque[terms.body2] += terms.torque2;
    }
  };
  // Bonds are interactions like contacts: the same fork threshold applies.
  const int team = teamFor(nb, parallelThresholds.contacts);
  if (!reduction_.plannedFor(nb, team, 0))
    reduction_.plan(
        nb, team, bodies, 0, [&](long k) { return bonds[k].body1; }, [&](long k) { return bonds[k].body2; });
  // Past the caches the second body of a bond is anywhere in memory (the
  // first is the last bonds' or the next body): its position and
  // orientation are prefetched a few bonds ahead (prefetchFromBonds).
  bool wide = false;
#if defined(DSEM_HAVE_AVX2_BONDS)
  const bool prefetch = nb >= prefetchFromBonds;
  constexpr long kPrefetchAhead = 16;
  wide = wideInstructions && processorHasAvx2();
#endif
  wideInstructionsUsed_ = wide;
  // Only the baseline code reads the matrices: the AVX2 code holds none (72
  // bytes a body, 21 MB at 300,000 cells).
  if (!wide)
    rotation_.resize(bodies);
  else if (!rotation_.empty())
    std::vector<Eigen::Matrix3d>().swap(rotation_);
#pragma omp parallel num_threads(team) if (team > 1)
  {
    if (!wide) {
#pragma omp for schedule(static)
      for (long i = 0; i < bodies; ++i) rotation_[i] = scene.bodies[i].orientation.toRotationMatrix();
      reduction_.measureAndAdd([&](long k, int) { measure(k); }, add);
    } else {
#if defined(DSEM_HAVE_AVX2_BONDS)
      // Intact bonds gathered four at a time; the last group of a share is
      // filled up with its last bond again, whose spare results are dropped.
      long group[4];
      int held = 0;
      auto flush = [&]() {
        if (held == 0) return;
        BondLanes in;
        for (int l = 0; l < 4; ++l) {
          const Bond& bd = bonds[group[std::min(l, held - 1)]];
          in.bond[l] = &bd;
          in.body1[l] = &scene.bodies[bd.body1];
          in.body2[l] = &scene.bodies[bd.body2];
        }
        BondResults r;
        bondStates4(in, bn, bt, r);
        for (int l = 0; l < held; ++l) {
          const long k = group[l];
          Bond& bd = bonds[k];
          bd.strainNormal = r.strainNormal[l];
          bd.strainTangential = r.strainTangential[l];
          terms_[k] = {Vec3(r.force[0][l], r.force[1][l], r.force[2][l]),
                       Vec3(r.torque1[0][l], r.torque1[1][l], r.torque1[2][l]),
                       Vec3(r.torque2[0][l], r.torque2[1][l], r.torque2[2][l]),
                       modulus * bd.area / bd.length,
                       bd.body1,
                       bd.body2};
        }
        held = 0;
      };
      reduction_.measureAndAdd(
          [&](long k, int) {
            if (prefetch && k + kPrefetchAhead < nb) {
              const Bond& ahead = bonds[k + kPrefetchAhead];
              __builtin_prefetch(&scene.bodies[ahead.body2]);
              __builtin_prefetch(reinterpret_cast<const char*>(&scene.bodies[ahead.body2]) + 64);
            }
            if (bonds[k].broken) return skip(k);
            group[held++] = k;
            if (held == 4) flush();
          },
          [&](int) { flush(); }, add);
#endif
    }
  }
}

}  // namespace dsem
