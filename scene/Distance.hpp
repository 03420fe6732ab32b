#pragma once
// Closest points between the features of two polyhedral cores: vertex–face and
// edge–edge. Used by the collider's narrow phase and the contact law on every
// listed feature pair, so everything here is inline and allocation-free.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include "scene/Types.hpp"

namespace dsem {

struct ClosestPoints {
  Vec3 onFirst;   // closest point on the first feature
  Vec3 onSecond;  // closest point on the second feature
  double distance;
};

// Closest point of segment [a, b] to p; parameter t in [0, 1].
inline double closestParameterOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0) return 0;
  return std::clamp((p - a).dot(d) / dd, 0.0, 1.0);
}

// Closest points of segments [p0, p1] and [q0, q1]. Parallel and zero-length
// segments are handled: for parallel overlapping segments the midpoint of the
// overlap is returned (the distance is the same anywhere along it).
inline ClosestPoints segmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, w = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(w);
  double s, t;
  if (a <= 0 && e <= 0) {
    s = t = 0;
  } else if (a <= 0) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(w);
    if (e <= 0) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      // Parallel only below ~3e-8 rad: the general branch is accurate down to
      // about eps/theta, while treating a nearly parallel pair as parallel would
      // misplace the closest points by up to L sin(theta) / 2.
      if (denom <= 1e-15 * a * e) {
        // Parallel: project q0, q1 onto p's line and take the middle of the overlap.
        const double s0 = -c / a, s1 = (b - c) / a;
        const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
        const bool overlap = lo <= hi;
        s = overlap ? 0.5 * (lo + hi) : (std::min(s0, s1) > 1.0 ? 1.0 : 0.0);
        t = std::clamp((b * s + f) / e, 0.0, 1.0);
        if (!overlap) s = std::clamp((b * t - c) / a, 0.0, 1.0);
      } else {
        s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
        t = (b * s + f) / e;
        if (t < 0) {
          t = 0;
          s = std::clamp(-c / a, 0.0, 1.0);
        } else if (t > 1) {
          t = 1;
          s = std::clamp((b - c) / a, 0.0, 1.0);
        }
      }
    }
  }
  ClosestPoints r;
  r.onFirst = p0 + s * d1;
  r.onSecond = q0 + t * d2;
  r.distance = (r.onSecond - r.onFirst).norm();
  return r;
}

// Closest point to p on a convex planar polygon (vertices counter-clockwise about
// the unit normal n, given as `count` indices into `verts`). If the projection of
// p falls inside the polygon it is the answer; otherwise the nearest boundary point.
template <class VertexAt>
inline ClosestPoints vertexFace(const Vec3& p, const VertexAt& vertexAt, int count, const Vec3& n,
                                bool* projectionInside = nullptr) {
  const Vec3 v0 = vertexAt(0);
  const Vec3 proj = p - (p - v0).dot(n) * n;
  // Edges k -> k + 1, wrapping without an integer division (this runs for every
  // vertex-face pair each step).
  bool inside = true;
  for (int k = 0; k < count && inside; ++k) {
    const Vec3 a = vertexAt(k), b = vertexAt(k + 1 == count ? 0 : k + 1);
    inside = (b - a).cross(proj - a).dot(n) >= 0;
  }
  ClosestPoints r;
  r.onFirst = p;
  if (inside) {
    r.onSecond = proj;
  } else {
    double best = INFINITY;
    for (int k = 0; k < count; ++k) {
      const Vec3 a = vertexAt(k), b = vertexAt(k + 1 == count ? 0 : k + 1);
      const Vec3 q = a + closestParameterOnSegment(p, a, b) * (b - a);
      const double d2 = (q - p).squaredNorm();
      if (d2 < best) best = d2, r.onSecond = q;
    }
  }
  if (projectionInside) *projectionInside = inside;
  r.distance = (r.onSecond - p).norm();
  return r;
}

}  // namespace dsem
