#pragma once
// Closest points of features seen from above, for planar runs of extruded bodies
// (scene/PlanarFeatures.hpp says when a feature pair reduces to one of these).
// They follow the three-dimensional kernels of scene/Distance.hpp step for step,
// branch for branch, with the z components dropped, so a reduced pair gives the
// same closest points and distance as its 3D kernel up to rounding; the tests
// compare the two.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dsem {

using Vec2 = Eigen::Vector2d;

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// std::clamp(v, 0.0, 1.0), which libstdc++ defines as min(max(v, 0), 1),
// without a branch: g++ 12 compiled the max as a compare and jump, and which
// way it goes (the closest point past an end of a segment or not) is as good
// as random from pair to pair. SSE2's maxsd(0, v) is 0 > v ? 0 : v and
// minsd(1, x) is 1 < x ? 1 : x, the same as std::max(v, 0.0) and
// std::min(x, 1.0) for every input, NaN and -0 included.
inline double clampToUnit(double v) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(1.0), _mm_max_sd(_mm_setzero_pd(), _mm_set_sd(v))));
#else
  return std::clamp(v, 0.0, 1.0);
#endif
}

struct ClosestPoints2 {
  Vec2 onFirst, onSecond;
  double squaredDistance;
};

// Point p against segment [a, b] (closestParameterOnSegment in 2D).
inline Vec2 closestOnSegment2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0) return a;
  return a + clampToUnit((p - a).dot(d) / dd) * d;
}

// segmentSegment of scene/Distance.hpp for two segments in one plane.
inline ClosestPoints2 segmentSegment2(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const Vec2 d1 = p1 - p0, d2 = q1 - q0, w = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(w);
  double s, t;
  if (a <= 0 && e <= 0) {
    s = t = 0;
  } else if (a <= 0) {
    s = 0;
    t = clampToUnit(f / e);
  } else {
    const double c = d1.dot(w);
    if (e <= 0) {
      t = 0;
      s = clampToUnit(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      if (denom <= 1e-15 * a * e) {
        const double s0 = -c / a, s1 = (b - c) / a;
        const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
        const bool overlap = lo <= hi;
        s = overlap ? 0.5 * (lo + hi) : (std::min(s0, s1) > 1.0 ? 1.0 : 0.0);
        t = clampToUnit((b * s + f) / e);
        if (!overlap) s = clampToUnit((b * t - c) / a);
      } else {
        s = clampToUnit((b * f - c * e) / denom);
        t = (b * s + f) / e;
        if (t < 0) {
          t = 0;
          s = clampToUnit(-c / a);
        } else if (t > 1) {
          t = 1;
          s = clampToUnit((b - c) / a);
        }
      }
    }
  }
  ClosestPoints2 r;
  r.onFirst = p0 + s * d1;
  r.onSecond = q0 + t * d2;
  r.squaredDistance = (r.onSecond - r.onFirst).squaredNorm();
  return r;
}

// A lower bound on the distance of two segments that is accurate to rounding,
// where segmentSegment2 of nearly parallel segments is not: its closest points
// come from a near-cancelling division, and a distance from them can be too
// long by about the angle times the segment length (1e-10 m for a prism's edge
// at 1e-7 rad). The bound: the distance of one segment from the other's line
// when it lies wholly on one side of that line, the larger of the two ways
// round (0 when each crosses the other's line).
inline double segmentSegmentLowerBound2(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  auto offLine = [](const Vec2& a, const Vec2& b, const Vec2& x, const Vec2& y) {
    const Vec2 d = b - a;
    const double length = d.norm();
    if (!(length > 0)) return 0.0;
    const double hx = cross2(d, x - a) / length, hy = cross2(d, y - a) / length;
    return (hx > 0 && hy > 0) || (hx < 0 && hy < 0) ? std::min(std::abs(hx), std::abs(hy)) : 0.0;
  };
  return std::max(offLine(p0, p1, q0, q1), offLine(q0, q1, p0, p1));
}

// A point against the boundary of a level face (vertexFace of scene/Distance.hpp
// when the point lies in the face's plane). `orientation` is the sign of the face
// normal's z: +1 when the corners run counter-clockwise seen from +z. A point
// inside the face is at distance zero (the 3D kernel gives the out-of-plane
// distance, zero for a point in the plane).
//
// One pass over the edges finds both whether the point is inside and the
// nearest point of the boundary: a point in contact is outside, and then every
// edge is measured anyway. A first pass that stopped at the first edge the
// point is outside of cost a mispredicted branch a call (where it stops is as
// good as random) and the corners read twice. The nearest point is the same
// as such a two-pass search's: the edges in the same order, the same
// arithmetic, the first of equal distances kept.
template <class CornerAt>
inline ClosestPoints2 pointOnLevelFace2(const Vec2& p, const CornerAt& cornerAt, int count, double orientation) {
  ClosestPoints2 r;
  r.onFirst = p;
  r.onSecond = p;
  r.squaredDistance = 0;
  if (count <= 0) return r;  // no edge: inside, as the two-pass search said
  bool inside = true;
  double best = INFINITY;
  Vec2 nearest = p;
  Vec2 a = cornerAt(0);
  for (int k = 0; k < count; ++k) {
    const Vec2 b = cornerAt(k + 1 == count ? 0 : k + 1);
    inside &= orientation * cross2(b - a, p - a) >= 0;  // & not &&: no branch
    const Vec2 q = closestOnSegment2(p, a, b);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best) best = d2, nearest = q;
    a = b;
  }
  if (inside) return r;
  r.onSecond = nearest;
  r.squaredDistance = best;
  return r;
}

}  // namespace dsem
