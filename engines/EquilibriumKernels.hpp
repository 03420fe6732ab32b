#pragma once
// The planar contact and bond forces of the QuasiStaticSolver, written once for
// any scalar: with double they give the out-of-balance forces, with an
// automatic-differentiation scalar (Eigen's AutoDiffScalar, six directions:
// x, y, theta of body1 and of body2) the same forces and their exact
// derivatives, the consistent tangent of the law as it is coded, branches
// (clamped segment ends, slip) included.
//
// They follow the explicit engines step for step:
//  - contact (ContactLaw's loadPlanarPair with every velocity zero): closest
//    points of the reduced pair (scene/PlanarDistance.hpp), delta = r1 + r2 - d,
//    Fn = Kn delta, the spring of the increment's start projected onto the
//    present tangent plus the tangential displacement of the contact point over
//    the increment, capped at mu Kn delta (return mapping);
//  - bond (BondStrainUpdater, bondState): eps_n, eps_t from the anchors and the
//    face normals, F1 = Bn A max(eps_n, 0) n + Bt A t_d / L0.
// The contact point's displacement over the increment is the rigid motion of
// each body at that point, dx + dtheta x (c - x): the increment form of the
// explicit law's v_rel dt, summed over one increment instead of one step.
#include "scene/PlanarFeatures.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <type_traits>

namespace dsem::equilibrium {

using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
template <class S>
using P2 = Eigen::Matrix<S, 2, 1>;

inline double val(double x) { return x; }
inline double val(const Ad& x) { return x.value(); }
template <class S>
S dot2(const P2<S>& a, const P2<S>& b) {
  return a.x() * b.x() + a.y() * b.y();
}
template <class S>
S cross(const P2<S>& a, const P2<S>& b) {
  return a.x() * b.y() - a.y() * b.x();
}
template <class S>
P2<S> perp(const P2<S>& a) {
  return P2<S>(-a.y(), a.x());
}
inline double squareRoot(double x) { return std::sqrt(x); }
inline Ad squareRoot(const Ad& x) { return Eigen::sqrt(x); }

// closestOnSegment2 for any scalar: an end when the projection falls outside,
// so that a clamped end moves with its own body.
template <class S>
P2<S> closestOnSegment(const P2<S>& p, const P2<S>& a, const P2<S>& b) {
  const P2<S> d = b - a;
  const S dd = dot2(d, d);
  if (!(val(dd) > 0)) return a;
  const S t = dot2<S>(p - a, d) / dd;
  if (val(t) <= 0) return a;
  if (val(t) >= 1) return b;
  return a + t * d;
}

template <class S>
struct Closest {
  P2<S> onFirst, onSecond;
};

// segmentSegment2 for any scalar, branch for branch.
template <class S>
Closest<S> segmentSegment(const P2<S>& p0, const P2<S>& p1, const P2<S>& q0, const P2<S>& q1) {
  const P2<S> d1 = p1 - p0, d2 = q1 - q0, w = p0 - q0;
  const S a = dot2(d1, d1), e = dot2(d2, d2), f = dot2(d2, w);
  auto clamp01 = [](const S& x) -> S { return val(x) < 0 ? S(0.0) : (val(x) > 1 ? S(1.0) : x); };
  S s(0.0), t(0.0);
  if (val(a) <= 0 && val(e) <= 0) {
  } else if (val(a) <= 0) {
    t = clamp01(f / e);
  } else {
    const S c = dot2(d1, w);
    if (val(e) <= 0) {
      s = clamp01(-c / a);
    } else {
      const S b = dot2(d1, d2);
      const S denom = a * e - b * b;
      if (val(denom) <= 1e-15 * val(a) * val(e)) {
        const S s0 = -c / a, s1 = (b - c) / a;
        const S lo = clamp01(val(s0) < val(s1) ? s0 : s1), hi = clamp01(val(s0) < val(s1) ? s1 : s0);
        const bool overlap = val(lo) <= val(hi);
        s = overlap ? S(0.5 * (lo + hi)) : S(std::min(val(s0), val(s1)) > 1.0 ? 1.0 : 0.0);
        t = clamp01((b * s + f) / e);
        if (!overlap) s = clamp01((b * t - c) / a);
      } else {
        s = clamp01((b * f - c * e) / denom);
        t = (b * s + f) / e;
        if (val(t) < 0) {
          t = S(0.0);
          s = clamp01(-c / a);
        } else if (val(t) > 1) {
          t = S(1.0);
          s = clamp01((b - c) / a);
        }
      }
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

// pointOnLevelFace2 for any scalar: the nearest point of the cap's boundary
// (inside the cap: the point itself, distance zero, no contact).
template <class S, class CornerAt>
Closest<S> pointOnCapBoundary(const P2<S>& p, const CornerAt& cornerAt, int count, double orientation) {
  bool inside = true;
  for (int k = 0; k < count && inside; ++k) {
    const P2<S> a = cornerAt(k), b = cornerAt(k + 1 == count ? 0 : k + 1);
    inside = orientation * val(cross<S>(b - a, p - a)) >= 0;
  }
  Closest<S> r{p, p};
  if (inside) return r;
  double best = INFINITY;
  for (int k = 0; k < count; ++k) {
    const P2<S> a = cornerAt(k), b = cornerAt(k + 1 == count ? 0 : k + 1);
    const P2<S> q = closestOnSegment(p, a, b);
    const double d2 = val(dot2<S>(q - p, q - p));
    if (d2 < best) best = d2, r.onSecond = q;
  }
  return r;
}

// The closest points of a reduced pair; xy(v) gives vertex v in the plane.
template <class S, class XY>
Closest<S> planarClosest(const WorldGeometry& g, const PlanarPair& pl, const XY& xy) {
  switch (pl.kind) {
    case PlanarKind::PointSegment: {
      const P2<S> p = xy(pl.v[0]);
      return {p, closestOnSegment(p, xy(pl.v[1]), xy(pl.v[2]))};
    }
    case PlanarKind::SegmentPoint: {
      const P2<S> p = xy(pl.v[2]);
      return {closestOnSegment(p, xy(pl.v[0]), xy(pl.v[1])), p};
    }
    case PlanarKind::PointPoint:
      return {xy(pl.v[0]), xy(pl.v[1])};
    case PlanarKind::SegmentSegment:
      return segmentSegment(xy(pl.v[0]), xy(pl.v[1]), xy(pl.v[2]), xy(pl.v[3]));
    default: {  // PointCap, CapPoint (General and Twin pairs never come here)
      const bool capFirst = pl.kind == PlanarKind::CapPoint;
      const int face = capFirst ? pl.v[0] : pl.v[1];
      const int* corner = g.faceCorner.data() + g.faceCornerBegin[face];
      const int corners = g.faceCornerBegin[face + 1] - g.faceCornerBegin[face];
      Closest<S> c = pointOnCapBoundary<S>(
          xy(capFirst ? pl.v[1] : pl.v[0]), [&](int k) { return xy(corner[k]); }, corners,
          g.normal[face].z() > 0 ? 1.0 : -1.0);
      if (capFirst) std::swap(c.onFirst, c.onSecond);
      return c;
    }
  }
}

// Generalized forces of one interaction on its two bodies: (Fx, Fy, Tz) of
// body1, then of body2.
template <class S>
struct PairLoads {
  S f[6];
  void clear() {
    for (auto& x : f) x = S(0.0);
  }
};

// One body as an interaction sees it: its centre and its motion since the
// increment began (values; an Ad scalar adds the derivative directions).
template <class S>
struct BodyMotion {
  P2<S> centre;
  P2<S> moved;  // displacement since the increment began
  S turned;     // rotation about z since the increment began
};

struct ContactSetting {
  double r1, r2, kn, kt, friction;
  // Tangent only: a pair this close to touching (overlap > -nearContact,
  // metres) or a bond this close to tension (eps_n > -nearTension) counts with
  // its stiffness, at zero force. Bonded faces sit at zero overlap and zero
  // strain to rounding; taking the stiffer side of those kinks in the tangent
  // makes a Newton step undershoot, where the softer side would overshoot a
  // hundredfold into the stiff one.
  double nearContact = 0;
  // Continuation only: the overlap's kink max(delta, 0) smoothed over
  // smoothing x (r1 + r2) (0: the law itself; see softRamp).
  double smoothing = 0;
};

// max(x, 0) smoothed over a width w: w log(1 + exp(x / w)), the softplus; w = 0
// is max itself. The solver's continuation solves with a decreasing w, each
// solve from the last, and ends with w = 0.
template <class S>
S softRamp(const S& x, double w) {
  if (!(w > 0)) return val(x) > 0 ? x : S(0.0);
  using std::exp;
  using std::log1p;
  const double z = val(x) / w;
  if (z > 40) return x;
  if (z < -40) return S(0.0) * x;
  if constexpr (std::is_same_v<S, double>) {
    return z > 0 ? x + w * log1p(exp(-z)) : w * log1p(exp(z));
  } else {
    const double value = z > 0 ? val(x) + w * log1p(exp(-z)) : w * log1p(exp(z));
    const double slope = 1.0 / (1.0 + exp(-z));
    S out = x;
    out.value() = value;
    out.derivatives() = slope * x.derivatives();
    return out;
  }
}

// Adds `term` to `sum` with or without its value (derivatives always).
inline void addTerm(double& sum, double term, bool withValue) {
  if (withValue) sum += term;
}
inline void addTerm(Ad& sum, const Ad& term, bool withValue) {
  if (withValue)
    sum += term;
  else
    sum.derivatives() += term.derivatives();
}

// Where the force of two overlapping segments acts: the closest points of
// nearly parallel segments jump from one end to the other as the tilt changes
// sign, and the torque with them. Taken instead as the overlap-weighted mean
// of the four end-to-segment closest points, which is the closest end when
// only one end is in reach and the middle when the segments are parallel.
template <class S, class XY>
Closest<S> segmentForcePoints(const PlanarPair& pl, const XY& xy, double reach, const Closest<S>& closest) {
  const P2<S> p0 = xy(pl.v[0]), p1 = xy(pl.v[1]), q0 = xy(pl.v[2]), q1 = xy(pl.v[3]);
  Closest<S> c[4] = {{p0, closestOnSegment(p0, q0, q1)},
                     {p1, closestOnSegment(p1, q0, q1)},
                     {closestOnSegment(q0, p0, p1), q0},
                     {closestOnSegment(q1, p0, p1), q1}};
  S total(0.0);
  Closest<S> mean{P2<S>(S(0.0), S(0.0)), P2<S>(S(0.0), S(0.0))};
  for (const auto& e : c) {
    const P2<S> g = e.onSecond - e.onFirst;
    const S d = squareRoot(dot2(g, g));
    if (!(val(d) < reach)) continue;
    const S w = reach - d;
    total += w;
    mean.onFirst += w * e.onFirst;
    mean.onSecond += w * e.onSecond;
  }
  if (!(val(total) > 0)) return closest;
  mean.onFirst /= total;
  mean.onSecond /= total;
  return mean;
}

// One contact pair: adds its loads to `out` and returns true when it touches,
// with the spring after the return mapping in `spring`.
template <class S, class XY>
bool addContactPair(const WorldGeometry& g, const PlanarPair& pl, const XY& xy, const BodyMotion<S>& m1,
                    const BodyMotion<S>& m2, const ContactSetting& cs, const Eigen::Vector2d& spring0,
                    Eigen::Vector2d& spring, double& overlap, PairLoads<S>& out) {
  const Closest<S> cp = planarClosest<S>(g, pl, xy);
  const P2<S> gap = cp.onSecond - cp.onFirst;
  const S d2 = dot2(gap, gap);
  const double reach = cs.r1 + cs.r2, near = reach + cs.nearContact + 40 * cs.smoothing * reach;
  const bool touching =
      cs.smoothing > 0 ? val(d2) < near * near && val(d2) > 0 : val(d2) < reach * reach && val(d2) > 0;
  if (!touching && !(val(d2) < near * near && val(d2) > 0)) return false;
  const S d = squareRoot(d2);
  const P2<S> n = gap / d;
  const S delta = reach - d;
  overlap = val(delta);
  P2<S> point = cp.onFirst + (cs.r1 - 0.5 * delta) * n;
  if (pl.kind == PlanarKind::SegmentSegment) {
    const Closest<S> m = segmentForcePoints<S>(pl, xy, reach, cp);
    point = m.onFirst + (cs.r1 - 0.5 * delta) * n;
  }
  const P2<S> arm1 = point - m1.centre, arm2 = point - m2.centre;
  const P2<S> slip = (m2.moved + m2.turned * perp(arm2)) - (m1.moved + m1.turned * perp(arm1));
  const P2<S> start(S(spring0.x()), S(spring0.y()));
  P2<S> xi = start - dot2(start, n) * n;
  xi += slip - dot2(slip, n) * n;
  const S elastic = cs.kn * (cs.smoothing > 0 ? softRamp<S>(delta, cs.smoothing * reach) : delta);
  const S cap = cs.friction * elastic;
  const S shear = cs.kt * squareRoot(dot2(xi, xi));
  if (cs.smoothing > 0 && touching && val(shear) > 0) {
    // Continuation: the return mapping's kink min(shear, cap) smoothed too,
    // as shear - softRamp(shear - cap), over the same relative width.
    const S capped = shear - softRamp<S>(shear - cap, cs.smoothing * (val(cap) + val(shear)));
    xi *= capped / shear;
  } else if (touching && val(shear) > val(cap)) {
    xi *= cap / shear;  // a pair not yet touching counts as sticking
  }
  spring = Eigen::Vector2d(val(xi.x()), val(xi.y()));
  const P2<S> f = static_cast<double>(pl.weight) * (elastic * n - cs.kt * xi);  // on body2
  addTerm(out.f[0], -f.x(), touching);
  addTerm(out.f[1], -f.y(), touching);
  addTerm(out.f[2], -cross(arm1, f), touching);
  addTerm(out.f[3], f.x(), touching);
  addTerm(out.f[4], f.y(), touching);
  addTerm(out.f[5], cross(arm2, f), touching);
  if (!touching) spring.setZero();
  return touching;
}

template <class S>
using P3 = Eigen::Matrix<S, 3, 1>;

// A bond between the present anchors p1, p2 and face normals n1, n2 (world):
// BondStrainUpdater's force, added to `out`; returns eps_n.
template <class S>
S addBond(const P3<S>& p1, const P3<S>& p2, const P3<S>& n1, const P3<S>& n2, const P2<S>& c1, const P2<S>& c2,
          double length, double area, double bn, double bt, double nearTension, double smoothing, PairLoads<S>& out) {
  P3<S> n = n1 - n2;
  n /= squareRoot(n.x() * n.x() + n.y() * n.y() + n.z() * n.z());
  const P3<S> D = p2 - p1;
  const S dn = D.x() * n.x() + D.y() * n.y() + D.z() * n.z();
  const P3<S> td = D - dn * n;
  const S epsN = (dn - length) / length;
  // Tension only; near zero strain the tangent takes the tension side (see ContactSetting).
  S normal = bn * area * (smoothing > 0 ? softRamp<S>(epsN, smoothing) : epsN);
  if (!(smoothing > 0) && !(val(epsN) > 0)) {
    if constexpr (std::is_same_v<S, double>)
      normal = 0;
    else if (val(epsN) > -nearTension)
      normal.value() = 0;
    else
      normal = S(0.0);
  }
  const P3<S> f1 = normal * n + (bt * area / length) * td;
  const P2<S> x(0.5 * (p1.x() + p2.x()), 0.5 * (p1.y() + p2.y()));
  const P2<S> f(f1.x(), f1.y());
  out.f[0] += f.x();
  out.f[1] += f.y();
  out.f[2] += cross<S>(x - c1, f);
  out.f[3] -= f.x();
  out.f[4] -= f.y();
  out.f[5] -= cross<S>(x - c2, f);
  return epsN;
}

// One point of an intact rock-law bond (RockBondLaw, rockPointResponse with
// no damage: linear in tension and in compression), between its anchors p1, p2
// on the two faces, with the face normals n1, n2 (world): weight (A / 4) times
// the traction Bn (D . n - gap) / h n + Bt / h (D - (D . n) n) on body 1,
// acting halfway between the anchors, added to `out`. The hybrid method hands
// over to dynamics before any point softens, so the static solver never needs
// the softening branch.
template <class S>
void addRockBondPoint(const P3<S>& p1, const P3<S>& p2, const P3<S>& n1, const P3<S>& n2, const P2<S>& c1,
                      const P2<S>& c2, double gap, double band, double weight, double bn, double bt,
                      PairLoads<S>& out) {
  P3<S> n = n1 - n2;
  n /= squareRoot(n.x() * n.x() + n.y() * n.y() + n.z() * n.z());
  const P3<S> D = p2 - p1;
  const S dn = D.x() * n.x() + D.y() * n.y() + D.z() * n.z();
  const P3<S> slide = D - dn * n;
  const P3<S> f1 = (weight * bn / band) * ((dn - gap) * n) + (weight * bt / band) * slide;
  const P2<S> x(0.5 * (p1.x() + p2.x()), 0.5 * (p1.y() + p2.y()));
  const P2<S> f(f1.x(), f1.y());
  out.f[0] += f.x();
  out.f[1] += f.y();
  out.f[2] += cross<S>(x - c1, f);
  out.f[3] -= f.x();
  out.f[4] -= f.y();
  out.f[5] -= cross<S>(x - c2, f);
}

}  // namespace dsem::equilibrium
