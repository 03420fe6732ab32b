// Distance kernels (scene/Distance.hpp) against brute-force references computed
// here: golden-section / grid search over the segment parameters, dense area
// sampling of polygons, an independent (ray-crossing) point-in-polygon test, and
// closed forms for the degenerate configurations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "scene/Distance.hpp"

namespace {

using dsem::ClosestPoints;
using dsem::Vec3;
using Mat3 = Eigen::Matrix3d;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = std::numbers::pi;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 randomPoint(std::mt19937_64& rng, double half) {
  return {uniform(rng, -half, half), uniform(rng, -half, half), uniform(rng, -half, half)};
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v;
  do v = Vec3(g(rng), g(rng), g(rng));
  while (v.norm() < 1e-3);
  return v.normalized();
}

Mat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// Golden-section minimisation of a convex function of one variable on [lo, hi].
template <class F>
double goldenMin(const F& f, double lo, double hi, int iterations = 90) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(lo), f(hi)});
}

// Brute force: |P(s) - Q(t)| is jointly convex, so min_t is convex in s; nested
// golden-section searches give an upper bound on the true minimum that is tight
// to rounding level. Endpoints are evaluated too (golden search never hits them).
double bruteSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  auto inner = [&](double s) {
    const Vec3 x = p0 + s * (p1 - p0);
    return goldenMin([&](double t) { return (x - (q0 + t * (q1 - q0))).norm(); }, 0.0, 1.0);
  };
  return goldenMin(inner, 0.0, 1.0);
}

// Dense 200 x 200 grid over (s, t), then a local 21 x 21 refinement around the
// best sample, repeated with shrinking windows.
double gridSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  auto dist = [&](double s, double t) { return ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm(); };
  constexpr int n = 200;
  double best = INFINITY, bs = 0, bt = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double s = double(i) / n, t = double(j) / n, d = dist(s, t);
      if (d < best) best = d, bs = s, bt = t;
    }
  double h = 1.0 / n;
  for (int level = 0; level < 12; ++level) {
    const double cs = bs, ct = bt;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double s = std::clamp(cs + i * h / 10, 0.0, 1.0), t = std::clamp(ct + j * h / 10, 0.0, 1.0);
        const double d = dist(s, t);
        if (d < best) best = d, bs = s, bt = t;
      }
    h /= 5;
  }
  return best;
}

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_LE((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

// x lies on the segment [a, b]: its parameter is in [0, 1] and its offset from
// the supporting line is below tol.
void expectOnSegment(const Vec3& x, const Vec3& a, const Vec3& b, double tol) {
  const Vec3 d = b - a;
  if (d.squaredNorm() == 0) {
    EXPECT_LE((x - a).norm(), tol);
    return;
  }
  const double s = (x - a).dot(d) / d.squaredNorm();
  EXPECT_GE(s, -tol / d.norm());
  EXPECT_LE(s, 1 + tol / d.norm());
  EXPECT_LE((a + s * d - x).norm(), tol);
}

// The checks every segment-segment answer must pass: both points on their
// segments and the distance consistent with them (so distance >= true minimum),
// and the distance no larger than a brute-force upper bound `reference`.
void checkSegmentAnswer(const ClosestPoints& r, const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                        double reference, double tol) {
  expectOnSegment(r.onFirst, p0, p1, tol);
  expectOnSegment(r.onSecond, q0, q1, tol);
  EXPECT_NEAR(r.distance, (r.onSecond - r.onFirst).norm(), 1e-15 + 1e-14 * r.distance);
  EXPECT_LE(r.distance, reference + tol);
  EXPECT_GE(r.distance, reference - tol);
}

TEST(DistanceSegmentSegment, RandomAgainstGoldenSectionSearch) {
  std::mt19937_64 rng(20240601);
  for (int it = 0; it < 4000; ++it) {
    const double scale = it % 4 == 0 ? 1e-3 : (it % 4 == 1 ? 1e3 : 1.0);
    const Vec3 p0 = scale * randomPoint(rng, 1), p1 = scale * randomPoint(rng, 1);
    const Vec3 q0 = scale * randomPoint(rng, 1), q1 = scale * randomPoint(rng, 1);
    const ClosestPoints r = dsem::segmentSegment(p0, p1, q0, q1);
    const double ref = bruteSegmentDistance(p0, p1, q0, q1);
    SCOPED_TRACE(it);
    checkSegmentAnswer(r, p0, p1, q0, q1, ref, 1e-12 * scale);
    // Swapping the arguments swaps the points and keeps the distance.
    const ClosestPoints rs = dsem::segmentSegment(q0, q1, p0, p1);
    EXPECT_NEAR(rs.distance, r.distance, 1e-12 * scale);
  }
}

TEST(DistanceSegmentSegment, RandomAgainstDenseGrid) {
  std::mt19937_64 rng(7);
  for (int it = 0; it < 300; ++it) {
    const Vec3 p0 = randomPoint(rng, 1), p1 = randomPoint(rng, 1);
    const Vec3 q0 = randomPoint(rng, 1), q1 = randomPoint(rng, 1);
    const ClosestPoints r = dsem::segmentSegment(p0, p1, q0, q1);
    const double grid = gridSegmentDistance(p0, p1, q0, q1);
    SCOPED_TRACE(it);
    // The grid minimum is an upper bound of the true minimum; the reported points
    // lying on the segments make the kernel's distance a lower bound.
    EXPECT_LE(r.distance, grid + 1e-12);
    EXPECT_GE(r.distance, grid - 1e-9);
    expectOnSegment(r.onFirst, p0, p1, 1e-12);
    expectOnSegment(r.onSecond, q0, q1, 1e-12);
  }
}

TEST(DistanceSegmentSegment, CrossingSegmentsHaveZeroDistance) {
  std::mt19937_64 rng(11);
  for (int it = 0; it < 2000; ++it) {
    // Two segments through a common point X at random parameters.
    const Vec3 x = randomPoint(rng, 1);
    const Vec3 u = randomUnit(rng), v = randomUnit(rng);
    const double a0 = uniform(rng, 0.05, 1), a1 = uniform(rng, 0.05, 1);
    const double b0 = uniform(rng, 0.05, 1), b1 = uniform(rng, 0.05, 1);
    const Vec3 p0 = x - a0 * u, p1 = x + a1 * u, q0 = x - b0 * v, q1 = x + b1 * v;
    const ClosestPoints r = dsem::segmentSegment(p0, p1, q0, q1);
    SCOPED_TRACE(it);
    // Rounding of the constructed endpoints only: the common point is exact to ~1e-16.
    if (std::abs(u.dot(v)) < 0.999) {
      EXPECT_LE(r.distance, 1e-14);
    }
    checkSegmentAnswer(r, p0, p1, q0, q1, 0.0, 1e-13);
    EXPECT_LE((r.onFirst - x).norm(), 1e-12 / std::sqrt(1 - std::min(0.999, u.dot(v) * u.dot(v))));
  }
}

TEST(DistanceSegmentSegment, TouchingEndpoints) {
  std::mt19937_64 rng(12);
  for (int it = 0; it < 1000; ++it) {
    const Vec3 a = randomPoint(rng, 1), b = randomPoint(rng, 1), c = randomPoint(rng, 1);
    // Shared endpoint b, in all four orientations.
    const Vec3 ends[4][4] = {{a, b, b, c}, {b, a, b, c}, {a, b, c, b}, {b, a, c, b}};
    for (const auto& e : ends) {
      const ClosestPoints r = dsem::segmentSegment(e[0], e[1], e[2], e[3]);
      EXPECT_LE(r.distance, 1e-13);
      EXPECT_LE((r.onFirst - b).norm(),
                1e-12 / std::max(1e-3, (a - b).normalized().cross((c - b).normalized()).norm()));
    }
    // An endpoint of one segment in the interior of the other (a "T").
    const double s = uniform(rng, 0.1, 0.9);
    const Vec3 m = a + s * (b - a);
    const ClosestPoints t = dsem::segmentSegment(a, b, m, c);
    EXPECT_LE(t.distance, 1e-14);
    checkSegmentAnswer(t, a, b, m, c, 0.0, 1e-13);
  }
}

TEST(DistanceSegmentSegment, ParallelSegmentsClosedForm) {
  std::mt19937_64 rng(13);
  int overlapping = 0, disjoint = 0;
  for (int it = 0; it < 3000; ++it) {
    const Vec3 p0 = randomPoint(rng, 1);
    const Vec3 d = uniform(rng, 0.1, 2) * randomUnit(rng);
    // Q on a parallel line at offset `off` (perpendicular to d), spanning the
    // parameter interval [s0, s1] of P's line, either orientation.
    Vec3 off = randomUnit(rng).cross(d).normalized() * uniform(rng, 0, 1);
    if (it % 5 == 0) off.setZero();  // collinear
    double s0 = uniform(rng, -2, 3), s1 = uniform(rng, -2, 3);
    const Vec3 q0 = p0 + s0 * d + off, q1 = p0 + s1 * d + off;
    const Vec3 p1 = p0 + d;
    const double lo = std::min(s0, s1), hi = std::max(s0, s1);
    const double gap = std::max({0.0, lo - 1, -hi}) * d.norm();
    const double expected = std::hypot(off.norm(), gap);
    (gap > 0 ? disjoint : overlapping)++;
    const ClosestPoints r = dsem::segmentSegment(p0, p1, q0, q1);
    SCOPED_TRACE(it);
    checkSegmentAnswer(r, p0, p1, q0, q1, expected, 1e-12);
    EXPECT_NEAR(bruteSegmentDistance(p0, p1, q0, q1), expected, 1e-12);  // the reference itself
    if (gap == 0) {
      // Documented: for overlapping parallel segments, the middle of the overlap.
      const Vec3 mid = p0 + 0.5 * (std::max(0.0, lo) + std::min(1.0, hi)) * d;
      expectVecNear(r.onFirst, mid, 1e-12);
      expectVecNear(r.onSecond, mid + off, 1e-12);
      const ClosestPoints rs = dsem::segmentSegment(q0, q1, p0, p1);
      expectVecNear(rs.onFirst, mid + off, 1e-12);
      expectVecNear(rs.onSecond, mid, 1e-12);
    }
  }
  EXPECT_GT(overlapping, 300);
  EXPECT_GT(disjoint, 300);
}

TEST(DistanceSegmentSegment, ExplicitParallelCases) {
  const Vec3 p0(0, 0, 0), p1(2, 0, 0);
  struct Case {
    Vec3 q0, q1;
    double expected;
  };
  const Case cases[] = {
      {{0.5, 0, 0}, {1.5, 0, 0}, 0.0},                     // collinear, Q inside P
      {{1.5, 0, 0}, {3, 0, 0}, 0.0},                       // collinear, partial overlap
      {{3, 0, 0}, {4, 0, 0}, 1.0},                         // collinear, disjoint (beyond p1)
      {{-4, 0, 0}, {-1, 0, 0}, 1.0},                       // collinear, disjoint (before p0)
      {{4, 0, 0}, {3, 0, 0}, 1.0},                         // reversed orientation
      {{2, 0, 0}, {5, 0, 0}, 0.0},                         // collinear, touching ends
      {{-1, 0.5, 0}, {3, 0.5, 0}, 0.5},                    // parallel offset, Q covers P
      {{1, 0, 0.3}, {0.2, 0, 0.3}, 0.3},                   // parallel offset, reversed, inside
      {{3, 0.3, 0.4}, {5, 0.3, 0.4}, std::sqrt(1.25)},     // parallel offset, disjoint
      {{-3, -0.6, 0.8}, {-1, -0.6, 0.8}, std::sqrt(2.0)},  // parallel offset, disjoint, other side
  };
  for (const auto& c : cases) {
    const ClosestPoints r = dsem::segmentSegment(p0, p1, c.q0, c.q1);
    SCOPED_TRACE(c.q0.transpose());
    checkSegmentAnswer(r, p0, p1, c.q0, c.q1, c.expected, 1e-14);
    const ClosestPoints rs = dsem::segmentSegment(c.q0, c.q1, p0, p1);
    checkSegmentAnswer(rs, c.q0, c.q1, p0, p1, c.expected, 1e-14);
    // Overlapping (in projection on the common direction x): the middle of the overlap.
    const double lo = std::max(0.0, std::min(c.q0.x(), c.q1.x())), hi = std::min(2.0, std::max(c.q0.x(), c.q1.x()));
    if (lo <= hi) {
      EXPECT_NEAR(r.onFirst.x(), 0.5 * (lo + hi), 1e-14);
      EXPECT_NEAR(rs.onFirst.x(), 0.5 * (lo + hi), 1e-14);
    }
  }
}

TEST(DistanceSegmentSegment, ZeroLengthSegments) {
  std::mt19937_64 rng(14);
  for (int it = 0; it < 2000; ++it) {
    const Vec3 x = randomPoint(rng, 1), a = randomPoint(rng, 1), b = randomPoint(rng, 1);
    // Closed form of the point-segment distance, by the foot of the perpendicular.
    const Vec3 d = b - a;
    const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double expected = (a + t * d - x).norm();
    SCOPED_TRACE(it);
    checkSegmentAnswer(dsem::segmentSegment(x, x, a, b), x, x, a, b, expected, 1e-13);
    checkSegmentAnswer(dsem::segmentSegment(a, b, x, x), a, b, x, x, expected, 1e-13);
    checkSegmentAnswer(dsem::segmentSegment(x, x, a, a), x, x, a, a, (x - a).norm(), 1e-14);
    const ClosestPoints same = dsem::segmentSegment(x, x, x, x);
    EXPECT_EQ(same.distance, 0.0);
  }
}

// Nearly parallel segments that touch (or cross) have distance 0. The kernel
// treats |sin angle| < 1e-6 as parallel and returns the middle of the overlap.
// The true minimum is 0, and a kernel should be accurate to far better than
// 1e-8 of the segment length (the non-parallel branch reaches ~1e-10 here).
TEST(DistanceSegmentSegment, NearlyParallelTouchingSegments) {
  std::mt19937_64 rng(15);
  for (double angle : {9e-7, 5e-7, 2e-7}) {
    double worstVee = 0, worstX = 0;
    for (int it = 0; it < 20; ++it) {
      const Mat3 R = randomRotation(rng);
      const Vec3 o = randomPoint(rng, 1);
      const Vec3 u = R * Vec3(1, 0, 0), v = R * Vec3(std::cos(angle), std::sin(angle), 0);
      // Sharing an endpoint (a narrow "V").
      const ClosestPoints vee = dsem::segmentSegment(o, o + u, o, o + v);
      worstVee = std::max(worstVee, vee.distance);
      // Crossing at o, with the overlap's middle away from the crossing (a narrow "X").
      const ClosestPoints ex = dsem::segmentSegment(o - 0.2 * u, o + u, o - 0.2 * v, o + v);
      worstX = std::max(worstX, ex.distance);
      expectOnSegment(ex.onFirst, o - 0.2 * u, o + u, 1e-12);
      expectOnSegment(ex.onSecond, o - 0.2 * v, o + v, 1e-12);
    }
    EXPECT_LE(worstVee, 1e-8) << "angle " << angle << ": V-shaped segments touching at an end";
    EXPECT_LE(worstX, 1e-8) << "angle " << angle << ": X-shaped segments crossing";
  }
}

// --- vertexFace --------------------------------------------------------------

struct Polygon {
  std::vector<Vec2> local;  // counter-clockwise in the local (x, y) plane
  Mat3 R;                   // local -> world rotation; the normal is R e_z
  Vec3 origin;
  Vec2 center;
  double radius = 0;
  std::vector<Vec3> world;
  Vec3 normal() const { return R.col(2); }
  Vec3 toWorld(const Vec3& l) const { return origin + R * l; }
  Vec3 toLocal(const Vec3& w) const { return R.transpose() * (w - origin); }
};

Polygon randomPolygon(std::mt19937_64& rng, int count) {
  Polygon poly;
  const double radius = poly.radius = uniform(rng, 0.2, 2);
  std::vector<double> angles;
  // Distinct angles (at least 0.05 rad apart) so no two vertices coincide.
  while (static_cast<int>(angles.size()) < count) {
    const double a = uniform(rng, 0, 2 * kPi);
    bool ok = true;
    for (double b : angles) {
      const double diff = std::abs(a - b);
      ok = ok && std::min(diff, 2 * kPi - diff) > 0.05;
    }
    if (ok) angles.push_back(a);
  }
  std::sort(angles.begin(), angles.end());
  const Vec2 center = poly.center = Vec2(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
  for (double a : angles) poly.local.push_back(center + radius * Vec2(std::cos(a), std::sin(a)));
  poly.R = randomRotation(rng);
  poly.origin = randomPoint(rng, 2);
  for (const auto& l : poly.local) poly.world.push_back(poly.toWorld(Vec3(l.x(), l.y(), 0)));
  return poly;
}

// Even-odd ray casting along +x: independent of the orientation and of the
// cross-product test the kernel uses.
bool insidePolygon(const std::vector<Vec2>& v, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

double distanceToBoundary2D(const std::vector<Vec2>& v, const Vec2& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[k], b = v[(k + 1) % v.size()];
    best = std::min(best, goldenMin([&](double t) { return (a + t * (b - a) - p).norm(); }, 0.0, 1.0));
  }
  return best;
}

// Dense sampling of the polygon's area (barycentric grids over a fan of
// triangles, n points per side): an upper bound on the true distance.
double sampledPolygonDistance(const Polygon& poly, const Vec3& pLocal, int n) {
  double best = INFINITY;
  const auto& v = poly.local;
  for (std::size_t k = 1; k + 1 < v.size(); ++k)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double b1 = double(i) / n, b2 = double(j) / n;
        const Vec2 x = (1 - b1 - b2) * v[0] + b1 * v[k] + b2 * v[k + 1];
        best = std::min(best, (Vec3(x.x(), x.y(), 0) - pLocal).norm());
      }
  return best;
}

ClosestPoints callVertexFace(const Polygon& poly, const Vec3& p, bool* inside) {
  return dsem::vertexFace(
      p, [&](int k) -> const Vec3& { return poly.world[k]; }, static_cast<int>(poly.world.size()), poly.normal(),
      inside);
}

TEST(DistanceVertexFace, RandomPolygonsAgainstBruteForce) {
  std::mt19937_64 rng(99);
  int insideCount = 0, outsideCount = 0;
  for (int it = 0; it < 3000; ++it) {
    const int count = 3 + it % 8;
    const Polygon poly = randomPolygon(rng, count);
    const double extent = 1.5 * poly.radius;
    const Vec3 pl(poly.center.x() + uniform(rng, -extent, extent), poly.center.y() + uniform(rng, -extent, extent),
                  uniform(rng, -1, 1));
    const Vec3 p = poly.toWorld(pl);
    bool flag = false;
    const ClosestPoints r = callVertexFace(poly, p, &flag);
    SCOPED_TRACE(it);

    const Vec2 p2(pl.x(), pl.y());
    const bool in = insidePolygon(poly.local, p2);
    const double edgeDist = distanceToBoundary2D(poly.local, p2);
    (in ? insideCount : outsideCount)++;
    // Exact reference: the plane distance if the projection is inside, otherwise
    // the hypotenuse with the in-plane distance to the boundary.
    const double expected = in ? std::abs(pl.z()) : std::hypot(pl.z(), edgeDist);
    if (edgeDist > 1e-9) {
      EXPECT_EQ(flag, in);
    }
    EXPECT_NEAR(r.distance, expected, 1e-12);
    EXPECT_NEAR(r.distance, (r.onSecond - r.onFirst).norm(), 1e-14);
    EXPECT_LE((r.onFirst - p).norm(), 1e-15);
    // The reported point lies on the polygon (its plane, and inside or on the boundary).
    const Vec3 ql = poly.toLocal(r.onSecond);
    EXPECT_LE(std::abs(ql.z()), 1e-12);
    const Vec2 q2(ql.x(), ql.y());
    EXPECT_TRUE(insidePolygon(poly.local, q2) || distanceToBoundary2D(poly.local, q2) < 1e-12);
    // Area sampling is an upper bound, and close to the truth at this density.
    if (it % 10 == 0) {
      const double sampled = sampledPolygonDistance(poly, pl, 120);
      EXPECT_LE(r.distance, sampled + 1e-12);
      EXPECT_GE(r.distance, sampled - 0.05);
    }
  }
  EXPECT_GT(insideCount, 500);
  EXPECT_GT(outsideCount, 500);
}

TEST(DistanceVertexFace, PointsOnTheFaceTouch) {
  std::mt19937_64 rng(100);
  for (int it = 0; it < 1000; ++it) {
    const Polygon poly = randomPolygon(rng, 3 + it % 6);
    const auto& v = poly.local;
    // A random convex combination of the vertices lies on the face.
    std::vector<double> w(v.size());
    double sum = 0;
    for (auto& x : w) sum += (x = uniform(rng, 0, 1));
    Vec2 c = Vec2::Zero();
    for (std::size_t k = 0; k < v.size(); ++k) c += w[k] / sum * v[k];
    bool flag = false;
    const ClosestPoints r = callVertexFace(poly, poly.toWorld(Vec3(c.x(), c.y(), 0)), &flag);
    EXPECT_LE(r.distance, 1e-14);
    EXPECT_TRUE(flag);
    // Straight above that point at height h: distance h, projection inside.
    const double h = uniform(rng, -1, 1);
    const ClosestPoints above = callVertexFace(poly, poly.toWorld(Vec3(c.x(), c.y(), h)), &flag);
    EXPECT_NEAR(above.distance, std::abs(h), 1e-13);
    EXPECT_TRUE(flag);
    EXPECT_LE((above.onSecond - poly.toWorld(Vec3(c.x(), c.y(), 0))).norm(), 1e-13);
    // A vertex itself and an edge midpoint: distance 0.
    const ClosestPoints atVertex = callVertexFace(poly, poly.world[0], nullptr);
    EXPECT_LE(atVertex.distance, 1e-14);
    const ClosestPoints atEdge = callVertexFace(poly, 0.5 * (poly.world[0] + poly.world[1]), nullptr);
    EXPECT_LE(atEdge.distance, 1e-14);
  }
}

TEST(DistanceVertexFace, OutsideClosestToVertexOrEdge) {
  std::mt19937_64 rng(101);
  for (int it = 0; it < 1000; ++it) {
    const Polygon poly = randomPolygon(rng, 3 + it % 6);
    const auto& v = poly.local;
    const std::size_t k = it % v.size();
    const Vec2 a = v[k], b = v[(k + 1) % v.size()], prev = v[(k + v.size() - 1) % v.size()];
    // Outward edge normal (counter-clockwise polygon: rotate the edge by -90 deg).
    const Vec2 e = (b - a).normalized(), out(e.y(), -e.x());
    const double h = uniform(rng, -1, 1), off = uniform(rng, 0.01, 1);
    bool flag = true;
    // Beyond the middle of edge k: closest point is on the edge, distance hypot(off, h).
    const Vec2 mid = 0.5 * (a + b) + off * out;
    const ClosestPoints re = callVertexFace(poly, poly.toWorld(Vec3(mid.x(), mid.y(), h)), &flag);
    // (For a convex polygon the outward normal at an edge point is its normal cone.)
    EXPECT_NEAR(re.distance, std::hypot(off, h), 1e-12);
    EXPECT_LE((re.onSecond - poly.toWorld(Vec3(0.5 * (a + b).x(), 0.5 * (a + b).y(), 0))).norm(), 1e-12);
    EXPECT_FALSE(flag);
    // In the vertex's normal cone (between the outward normals of the two edges at a):
    const Vec2 ep = (a - prev).normalized(), outPrev(ep.y(), -ep.x());
    const Vec2 dir = (out + outPrev).normalized();
    const Vec2 x = a + off * dir;
    const ClosestPoints rv = callVertexFace(poly, poly.toWorld(Vec3(x.x(), x.y(), h)), &flag);
    EXPECT_NEAR(rv.distance, std::hypot(off, h), 1e-12);
    EXPECT_LE((rv.onSecond - poly.world[k]).norm(), 1e-12);
    EXPECT_FALSE(flag);
  }
}

}  // namespace
