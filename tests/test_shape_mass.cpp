// Mass properties of sphero-polyhedra (scene/Shape, scene/ShapeBuilder) against
// references derived here: closed forms for boxes, tetrahedra (affine map of the
// unit simplex), right prisms and rounded boxes (piecewise: core, slabs, quarter
// cylinders, ball octants), and a brute-force integration of the indicator
// "distance to the core <= r" with a point-to-polyhedron distance written here.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "scene/Shape.hpp"
#include "scene/ShapeBuilder.hpp"

namespace {

using dsem::Mat3;
using dsem::PrincipalFrame;
using dsem::Shape;
using dsem::Vec3;

constexpr double kPi = std::numbers::pi;

// Closed-form or brute-force mass properties per unit density, about the centroid.
struct Reference {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // (tr S) I - S with S the second moment about the centroid
};

Mat3 inertiaFromSecondMoment(const Mat3& S) { return S.trace() * Mat3::Identity() - S; }

Vec3 sortedEigenvalues(const Mat3& m) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  return eig.eigenvalues();  // ascending
}

Vec3 sorted(Vec3 v) {
  std::sort(v.data(), v.data() + 3);
  return v;
}

// The inertia tensor of a finalized shape expressed in the input frame.
Mat3 inputFrameInertia(const Shape& s, const PrincipalFrame& f) {
  return f.rotation * s.unitInertia.asDiagonal() * f.rotation.transpose();
}

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(a[i], b[i], tol) << "component " << i << ": " << a.transpose() << " vs " << b.transpose();
}

void expectMatNear(const Mat3& a, const Mat3& b, double tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a(i, j), b(i, j), tol) << "(" << i << "," << j << ")\n" << a << "\nvs\n" << b;
}

// Every expected point is matched by one of the actual points, and the counts agree.
void expectSamePointSet(const std::vector<Vec3>& actual, const std::vector<Vec3>& expected, double tol) {
  ASSERT_EQ(actual.size(), expected.size());
  for (const auto& e : expected) {
    double best = INFINITY;
    for (const auto& a : actual) best = std::min(best, (a - e).norm());
    EXPECT_LE(best, tol) << "expected vertex " << e.transpose() << " not found";
  }
}

std::vector<Vec3> worldVertices(const Shape& s, const PrincipalFrame& f) {
  std::vector<Vec3> w;
  for (const auto& v : s.vertices) w.push_back(f.centroid + f.rotation * v);
  return w;
}

// --- closed forms -----------------------------------------------------------

// Tetrahedron x = v0 + A xi over the unit simplex, using the simplex moments
// int 1 = 1/6, int xi_i = 1/24, int xi_i xi_j = (1 + delta_ij) / 120.
Reference tetrahedronReference(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& v3) {
  Mat3 A;
  A << v1 - v0, v2 - v0, v3 - v0;
  const double J = std::abs(A.determinant());
  const Vec3 a1 = A * Vec3::Ones();
  const Mat3 M = (Mat3::Identity() + Mat3::Ones()) / 120.0;
  Reference r;
  r.volume = J / 6.0;
  const Vec3 first = J * (v0 / 6.0 + a1 / 24.0);
  const Mat3 second =
      J * (v0 * v0.transpose() / 6.0 + (v0 * a1.transpose() + a1 * v0.transpose()) / 24.0 + A * M * A.transpose());
  r.centroid = first / r.volume;
  r.inertia = inertiaFromSecondMoment(second - r.volume * r.centroid * r.centroid.transpose());
  return r;
}

// Right prism over the triangle (a, b, c) in z = 0, height h: the triangle's
// in-plane moments (x = a + B xi over the unit triangle: int 1 = 1/2,
// int xi_i = 1/6, int xi_i xi_j = (1 + delta_ij) / 24) times h, and the z
// direction as a uniform segment of length h.
Reference prismReference(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double h) {
  Eigen::Matrix2d B;
  B << b - a, c - a;
  const double J = std::abs(B.determinant());
  const Eigen::Vector2d b1 = B * Eigen::Vector2d::Ones();
  const double area = J / 2;
  const Eigen::Vector2d first = J * (a / 2.0 + b1 / 6.0);
  const Eigen::Matrix2d second =
      J * (a * a.transpose() / 2.0 + (a * b1.transpose() + b1 * a.transpose()) / 6.0 +
           B * ((Eigen::Matrix2d::Identity() + Eigen::Matrix2d::Ones()) / 24.0) * B.transpose());
  const Eigen::Vector2d c2 = first / area;
  const Eigen::Matrix2d S2 = second - area * c2 * c2.transpose();
  Reference r;
  r.volume = area * h;
  r.centroid = Vec3(c2.x(), c2.y(), h / 2);
  Mat3 S = Mat3::Zero();
  S.topLeftCorner<2, 2>() = h * S2;
  S(2, 2) = area * h * h * h / 12.0;
  r.inertia = inertiaFromSecondMoment(S);
  return r;
}

// Sphero-box: core [-h, h] (half extents h), sweep r, centred at the origin.
// Pieces: core box, 6 face slabs, 12 quarter cylinders along the edges, 8 ball
// octants at the corners; each piece's int x_i^2 dV by elementary integration
// (a quarter disc of radius r at offset c > 0 outwards: int (c + rho cos)^2 =
// c^2 pi r^2 / 4 + 2 c r^3 / 3 + pi r^4 / 16; a ball octant at offset c:
// c^2 pi r^3 / 6 + 2 c (pi / 4) r^4 / 4 + (pi / 6) r^5 / 5).
Reference roundedBoxReference(const Vec3& h, double r) {
  const Vec3 L = 2 * h;
  Reference ref;
  ref.volume = L.prod() + 2 * r * (L[0] * L[1] + L[1] * L[2] + L[0] * L[2]) + kPi * r * r * L.sum() +
               4.0 / 3.0 * kPi * r * r * r;
  Vec3 S;
  for (int i = 0; i < 3; ++i) {
    double s = L.prod() * h[i] * h[i] / 3;  // core
    for (int j = 0; j < 3; ++j) {
      const double crossSection = L.prod() / L[j];  // the slab's face area
      s += j == i ? 2 * crossSection * (std::pow(h[i] + r, 3) - std::pow(h[i], 3)) / 3
                  : 2 * r * crossSection * h[i] * h[i] / 3;
    }
    for (int k = 0; k < 3; ++k)  // 4 quarter cylinders along axis k
      s += k == i ? 4 * (kPi * r * r / 4) * std::pow(L[k], 3) / 12
                  : 4 * L[k] * (h[i] * h[i] * kPi * r * r / 4 + 2 * h[i] * r * r * r / 3 + kPi * std::pow(r, 4) / 16);
    s += 8 * (h[i] * h[i] * kPi * r * r * r / 6 + h[i] * kPi * std::pow(r, 4) / 8 + kPi * std::pow(r, 5) / 30);
    S[i] = s;
  }
  ref.inertia = Vec3(S[1] + S[2], S[0] + S[2], S[0] + S[1]).asDiagonal();
  return ref;
}

double spheroCubeVolume(double a, double r) {
  return a * a * a + 6 * a * a * r + 3 * kPi * a * r * r + 4.0 / 3.0 * kPi * r * r * r;
}

// --- brute force ------------------------------------------------------------

// A convex polyhedron given by outward triangles, built by the test from its
// known vertices (no use of the library's hull or topology).
struct TestPolyhedron {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> tri;  // counter-clockwise seen from outside
  std::vector<Vec3> n;
  std::vector<double> d;

  void finish() {
    Vec3 inner = Vec3::Zero();
    for (const auto& p : v) inner += p;
    inner /= static_cast<double>(v.size());
    for (auto& t : tri) {
      Vec3 nn = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
      if (nn.dot(v[t[0]] - inner) < 0) std::swap(t[1], t[2]), nn = -nn;
      n.push_back(nn.normalized());
      d.push_back(n.back().dot(v[t[0]]));
    }
  }
};

double pointSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + t * e - p).norm();
}

// Point-triangle distance: the plane distance if the projection lies inside
// (all three edge tests), otherwise the nearest of the three edges.
double pointTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  const Vec3 q = p - (p - a).dot(n) * n;
  const bool inside =
      (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 && (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs((p - a).dot(n));
  return std::min({pointSegment(p, a, b), pointSegment(p, b, c), pointSegment(p, c, a)});
}

double distanceToPolyhedron(const TestPolyhedron& P, const Vec3& x) {
  bool inside = true;
  for (std::size_t k = 0; k < P.tri.size() && inside; ++k) inside = P.n[k].dot(x) <= P.d[k];
  if (inside) return 0;
  double best = INFINITY;
  for (std::size_t k = 0; k < P.tri.size(); ++k)
    best = std::min(best, pointTriangle(x, P.v[P.tri[k][0]], P.v[P.tri[k][1]], P.v[P.tri[k][2]], P.n[k]));
  return best;
}

// Integrates 1, x, x x^T over {x : dist(x, P) <= r}. Midpoint rule on an n x n
// grid of vertical columns; along each column the set is an interval (the set is
// convex) whose ends are found by bisection from an inner point (found by a
// golden-section search on the convex distance), and the z integrals over the
// interval are done exactly.
Reference bruteForceSphero(const TestPolyhedron& P, double r, int n) {
  Vec3 lo = P.v.front(), hi = P.v.front();
  for (const auto& p : P.v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo.array() -= r * 1.001;
  hi.array() += r * 1.001;
  const double hx = (hi.x() - lo.x()) / n, hy = (hi.y() - lo.y()) / n, dA = hx * hy;
  double m0 = 0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = lo.x() + (i + 0.5) * hx, y = lo.y() + (j + 0.5) * hy;
      auto f = [&](double z) { return distanceToPolyhedron(P, Vec3(x, y, z)); };
      // Golden-section search for a point of the column inside the set (any
      // such point will do as the inner end of both bisections).
      const double g = (std::sqrt(5.0) - 1) / 2;
      double a = lo.z(), b = hi.z();
      double z1 = b - g * (b - a), z2 = a + g * (b - a), f1 = f(z1), f2 = f(z2);
      while (f1 > r && f2 > r && b - a > 1e-9) {
        if (f1 < f2)
          b = z2, z2 = z1, f2 = f1, z1 = b - g * (b - a), f1 = f(z1);
        else
          a = z1, z1 = z2, f1 = f2, z2 = a + g * (b - a), f2 = f(z2);
      }
      if (std::min(f1, f2) > r) continue;
      const double zm = f1 < f2 ? z1 : z2;
      auto crossing = [&](double in, double out) {  // f(in) <= r < f(out)
        for (int k = 0; k < 48; ++k) {
          const double mid = 0.5 * (in + out);
          (f(mid) <= r ? in : out) = mid;
        }
        return 0.5 * (in + out);
      };
      const double za = crossing(zm, lo.z()), zb = crossing(zm, hi.z());
      const double len = zb - za, iz = (zb * zb - za * za) / 2, izz = (zb * zb * zb - za * za * za) / 3;
      m0 += dA * len;
      m1 += dA * Vec3(x * len, y * len, iz);
      Mat3 s;
      s << x * x * len, x * y * len, x * iz, x * y * len, y * y * len, y * iz, x * iz, y * iz, izz;
      m2 += dA * s;
    }
  Reference ref;
  ref.volume = m0;
  ref.centroid = m1 / m0;
  ref.inertia = inertiaFromSecondMoment(m2 - m0 * ref.centroid * ref.centroid.transpose());
  return ref;
}

TestPolyhedron testBox(const Vec3& h, const Mat3& R = Mat3::Identity(), const Vec3& c = Vec3::Zero()) {
  TestPolyhedron P;
  for (int i = 0; i < 8; ++i)
    P.v.push_back(c + R * Vec3((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z()));
  // Each face (fixed coordinate k = +-1) as two triangles; orientation fixed by finish().
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {
      std::vector<int> q;
      for (int i = 0; i < 8; ++i)
        if (((i >> k) & 1) == side) q.push_back(i);
      // q holds the 4 corners ordered by the other two bits: 0,1,3,2 goes around.
      P.tri.push_back({q[0], q[1], q[3]});
      P.tri.push_back({q[0], q[3], q[2]});
    }
  P.finish();
  return P;
}

TestPolyhedron testTetrahedron(const std::vector<Vec3>& v) {
  TestPolyhedron P;
  P.v = v;
  P.tri = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  P.finish();
  return P;
}

// --- 1. Polyhedra (sweep radius 0) against closed forms -------------------------

TEST(ShapeMass, CubeAndBoxClosedForm) {
  for (const Vec3& h : {Vec3(0.5, 0.5, 0.5), Vec3(0.3, 0.7, 1.1)}) {
    const Shape s = dsem::boxShape(h, 0.0);
    const double V = 8 * h.prod();
    const Vec3 I(V * (h.y() * h.y() + h.z() * h.z()) / 3, V * (h.x() * h.x() + h.z() * h.z()) / 3,
                 V * (h.x() * h.x() + h.y() * h.y()) / 3);
    EXPECT_NEAR(s.volume, V, 1e-14 * V);
    expectVecNear(sorted(s.unitInertia), sorted(I), 1e-13 * I.maxCoeff());
    // The box is already centred: the body-frame vertices are the corners +-h (up to axis order).
    Vec3 c = Vec3::Zero();
    for (const auto& v : s.vertices) c += v / 8.0;
    expectVecNear(c, Vec3::Zero(), 1e-14);
    for (const auto& v : s.vertices) expectVecNear(sorted(v.cwiseAbs()), sorted(h), 1e-14);
    EXPECT_NEAR(s.coreRadius, h.norm(), 1e-14);
    EXPECT_EQ(s.vertices.size(), 8u);
    EXPECT_EQ(s.faces.size(), 6u);
    EXPECT_EQ(s.edges.size(), 12u);
  }
}

TEST(ShapeMass, BoxFromConvexHullOffCentreAndRotated) {
  // The same box through the hull builder, rotated and translated: the frame must
  // bring it back and the principal moments are the closed-form ones.
  const Vec3 h(0.3, 0.7, 1.1), c(1.5, -2.0, 0.25);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const TestPolyhedron P = testBox(h, R, c);
  PrincipalFrame f;
  const Shape s = dsem::convexHullShape(P.v, 0.0, &f);
  const double V = 8 * h.prod();
  const Vec3 I(V * (h.y() * h.y() + h.z() * h.z()) / 3, V * (h.x() * h.x() + h.z() * h.z()) / 3,
               V * (h.x() * h.x() + h.y() * h.y()) / 3);
  EXPECT_NEAR(s.volume, V, 1e-13 * V);
  expectVecNear(f.centroid, c, 1e-13);
  expectVecNear(sorted(s.unitInertia), sorted(I), 1e-12 * I.maxCoeff());
  expectMatNear(inputFrameInertia(s, f), R * I.asDiagonal() * R.transpose(), 1e-12 * I.maxCoeff());
  expectSamePointSet(worldVertices(s, f), P.v, 1e-12);
  EXPECT_EQ(s.faces.size(), 6u);  // coplanar hull triangles merged into quads
  EXPECT_NEAR((f.rotation.transpose() * f.rotation - Mat3::Identity()).norm(), 0, 1e-13);
  EXPECT_NEAR(f.rotation.determinant(), 1, 1e-13);
}

TEST(ShapeMass, RegularTetrahedronClosedForm) {
  // Edge L: V = L^3 / (6 sqrt 2), and every axis through the centroid has
  // moment V L^2 / 20 (per unit density).
  const double L = 1.3;
  const std::vector<Vec3> pts = {L / std::sqrt(8.0) * Vec3(1, 1, 1), L / std::sqrt(8.0) * Vec3(1, -1, -1),
                                 L / std::sqrt(8.0) * Vec3(-1, 1, -1), L / std::sqrt(8.0) * Vec3(-1, -1, 1)};
  const Vec3 shift(0.2, 0.3, -0.4);
  std::vector<Vec3> shifted;
  for (const auto& p : pts) shifted.push_back(p + shift);
  PrincipalFrame f;
  const Shape s = dsem::convexHullShape(shifted, 0.0, &f);
  const double V = L * L * L / (6 * std::sqrt(2.0));
  EXPECT_NEAR(s.volume, V, 1e-14);
  expectVecNear(f.centroid, shift, 1e-14);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.unitInertia[i], V * L * L / 20, 1e-14);
  expectSamePointSet(worldVertices(s, f), shifted, 1e-13);
}

TEST(ShapeMass, GeneralTetrahedronClosedForm) {
  const std::vector<std::vector<Vec3>> cases = {
      {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}, {0.3, 0.4, 0.8}},
      {{1.2, -0.3, 0.5}, {2.9, 0.1, 0.2}, {1.7, 1.4, -0.6}, {2.2, 0.3, 1.9}},
      {{0, 0, 0}, {3, 0, 0}, {0, 0.2, 0}, {0.1, 0.1, 0.05}},  // flat and elongated
  };
  for (const auto& pts : cases) {
    PrincipalFrame f;
    const Shape s = dsem::convexHullShape(pts, 0.0, &f);
    const Reference ref = tetrahedronReference(pts[0], pts[1], pts[2], pts[3]);
    const double scale = ref.inertia.trace();
    EXPECT_NEAR(s.volume, ref.volume, 1e-13 * ref.volume);
    expectVecNear(f.centroid, ref.centroid, 1e-13);
    expectVecNear(sorted(s.unitInertia), sortedEigenvalues(ref.inertia), 1e-12 * scale);
    expectMatNear(inputFrameInertia(s, f), ref.inertia, 1e-12 * scale);
    expectSamePointSet(worldVertices(s, f), pts, 1e-12);
    // Body frame: origin at the centroid and the vertices reproduce the input.
    Vec3 mean = Vec3::Zero();
    for (const auto& v : s.vertices) mean += v / 4.0;
    expectVecNear(mean, Vec3::Zero(), 1e-13);
  }
}

TEST(ShapeMass, TriangularPrismClosedForm) {
  struct Case {
    Eigen::Vector2d a, b, c;
    double h;
  };
  const Case cases[] = {
      {{0, 0}, {1, 0}, {0, 1}, 0.5},
      {{0.3, -0.2}, {1.9, 0.4}, {0.6, 1.3}, 2.2},
      {{-1, -1}, {0.5, -0.8}, {-0.2, 0.1}, 0.1},
  };
  for (const auto& c : cases) {
    PrincipalFrame f;
    const Vec3 a(c.a.x(), c.a.y(), 0), b(c.b.x(), c.b.y(), 0), cc(c.c.x(), c.c.y(), 0);
    const Shape s = dsem::triangularPrismShape(a, b, cc, c.h, 0.0, &f);
    const Reference ref = prismReference(c.a, c.b, c.c, c.h);
    const double scale = ref.inertia.trace();
    EXPECT_NEAR(s.volume, ref.volume, 1e-13 * ref.volume);
    expectVecNear(f.centroid, ref.centroid, 1e-13);
    expectVecNear(sorted(s.unitInertia), sortedEigenvalues(ref.inertia), 1e-12 * scale);
    expectMatNear(inputFrameInertia(s, f), ref.inertia, 1e-12 * scale);
    const Vec3 up(0, 0, c.h);
    expectSamePointSet(worldVertices(s, f), {a, b, cc, a + up, b + up, cc + up}, 1e-12);
    EXPECT_EQ(s.faces.size(), 5u);
    EXPECT_EQ(s.edges.size(), 9u);
  }
}

// --- 2. Steiner volume --------------------------------------------------------

TEST(SteinerVolume, SpheroCube) {
  for (const double a : {1.0, 0.37}) {
    for (const double r : {0.0, 0.01, 0.1, 0.5, 2.0}) {
      const Shape s = dsem::boxShape(Vec3::Constant(a / 2), r);
      const double V = spheroCubeVolume(a, r);
      SCOPED_TRACE(testing::Message() << "a " << a << " r " << r);
      EXPECT_NEAR(dsem::steinerVolume(s), V, 1e-12 * V);
      EXPECT_NEAR(s.volume, V, 1e-12 * V);
      EXPECT_NEAR(dsem::spheroMassProperties(s).volume, V, 1e-12 * V);
      const dsem::CoreMeasures m = dsem::coreMeasures(s);
      EXPECT_NEAR(m.volume, a * a * a, 1e-14);
      EXPECT_NEAR(m.area, 6 * a * a, 1e-14);
      EXPECT_NEAR(m.meanCurvatureIntegral, 12 * a * (kPi / 2) / 2, 1e-13);
      EXPECT_NEAR(s.boundingRadius(), a / 2 * std::sqrt(3.0) + r, 1e-14);
    }
  }
}

TEST(SteinerVolume, SpheroTetrahedronAndPrismMatchExactDecomposition) {
  // Steiner's formula and the piecewise decomposition are two independent routes
  // to the same volume; for the regular tetrahedron the Steiner coefficients are
  // also known in closed form: S = sqrt(3) L^2, M = 6 L (pi - acos(1/3)) / 2.
  const double L = 1.0;
  const std::vector<Vec3> pts = {L / std::sqrt(8.0) * Vec3(1, 1, 1), L / std::sqrt(8.0) * Vec3(1, -1, -1),
                                 L / std::sqrt(8.0) * Vec3(-1, 1, -1), L / std::sqrt(8.0) * Vec3(-1, -1, 1)};
  for (const double r : {0.05, 0.3, 1.0}) {
    const Shape s = dsem::convexHullShape(pts, r);
    const double V = L * L * L / (6 * std::sqrt(2.0)) + std::sqrt(3.0) * L * L * r +
                     3 * L * (kPi - std::acos(1.0 / 3.0)) * r * r + 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_NEAR(dsem::steinerVolume(s), V, 1e-12 * V);
    EXPECT_NEAR(s.volume, V, 1e-9 * V);
  }
  // A general tetrahedron: the Steiner coefficients from the test's own face
  // normals (exterior angle of an edge = angle between its two face normals).
  {
    const std::vector<Vec3> g = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}, {0.3, 0.4, 0.8}};
    const TestPolyhedron P = testTetrahedron(g);
    const double VP = std::abs((g[1] - g[0]).dot((g[2] - g[0]).cross(g[3] - g[0]))) / 6;
    double A = 0, M = 0;
    for (const auto& t : P.tri) A += 0.5 * (g[t[1]] - g[t[0]]).cross(g[t[2]] - g[t[0]]).norm();
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        std::vector<Vec3> normals;  // the two faces containing edge (i, j)
        for (std::size_t k = 0; k < P.tri.size(); ++k) {
          const auto& t = P.tri[k];
          if (std::count(t.begin(), t.end(), i) && std::count(t.begin(), t.end(), j)) normals.push_back(P.n[k]);
        }
        ASSERT_EQ(normals.size(), 2u);
        M += 0.5 * (g[i] - g[j]).norm() * std::acos(normals[0].dot(normals[1]));
      }
    for (const double r : {0.05, 0.3, 1.0}) {
      const Shape s = dsem::convexHullShape(g, r);
      const double V = VP + A * r + M * r * r + 4.0 / 3.0 * kPi * r * r * r;
      EXPECT_NEAR(dsem::steinerVolume(s), V, 1e-12 * V);
      EXPECT_NEAR(s.volume, V, 1e-9 * V);
    }
  }
  // Prism over a right triangle with legs 1, 1 and height h: S = 1 + (2 + sqrt 2) h,
  // M = sum length * exterior angle / 2 over the 9 edges.
  const double h = 0.7;
  const double M = 0.5 * (2 * (1 * kPi / 2 + 1 * kPi / 2 + std::sqrt(2.0) * kPi / 2) +
                          h * (kPi / 2 + kPi - kPi / 4 + kPi - kPi / 4));
  for (const double r : {0.05, 0.4}) {
    const Shape s = dsem::triangularPrismShape({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, h, r);
    const double V = 0.5 * h + (1 + (2 + std::sqrt(2.0)) * h) * r + M * r * r + 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_NEAR(dsem::steinerVolume(s), V, 1e-12 * V);
    EXPECT_NEAR(s.volume, V, 1e-9 * V);
  }
}

// --- 3. Sphero-polyhedra (r > 0): inertia -------------------------------------

TEST(ShapeSpheroMass, SpheroBoxClosedForm) {
  for (const Vec3& h : {Vec3(0.5, 0.5, 0.5), Vec3(0.3, 0.7, 1.1)}) {
    for (const double r : {0.05, 0.25, 1.0}) {
      const Shape s = dsem::boxShape(h, r);
      const Reference ref = roundedBoxReference(h, r);
      SCOPED_TRACE(testing::Message() << "h " << h.transpose() << " r " << r);
      EXPECT_NEAR(s.volume, ref.volume, 1e-12 * ref.volume);
      expectVecNear(sorted(s.unitInertia), sortedEigenvalues(ref.inertia), 1e-9 * ref.inertia.trace());
      const dsem::UnitMassProperties p = dsem::spheroMassProperties(s);
      expectVecNear(p.centroid, Vec3::Zero(), 1e-12);
      expectMatNear(p.inertiaTensor(), ref.inertia, 1e-9 * ref.inertia.trace());
    }
  }
}

TEST(ShapeSpheroMass, BruteForceReproducesSpheroCubeClosedForm) {
  // Validates the brute-force integrator itself against the closed form, so its
  // tolerance below is backed by evidence.
  const Vec3 h = Vec3::Constant(0.5);
  const double r = 0.3;
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(0.3, -1, 0.5).normalized()).toRotationMatrix();
  const Vec3 c(0.1, 0.2, -0.3);
  // Measured: relative errors ~2.5e-5 (volume, inertia) at n = 100, falling as n^-2.
  const Reference bf = bruteForceSphero(testBox(h, R, c), r, 100);
  const Reference ref = roundedBoxReference(h, r);
  EXPECT_NEAR(bf.volume, ref.volume, 2e-4 * ref.volume);
  expectVecNear(bf.centroid, c, 2e-4);
  expectMatNear(bf.inertia, R * ref.inertia * R.transpose(), 2e-4 * ref.inertia.trace());
}

TEST(ShapeSpheroMass, SpheroTetrahedronAgainstBruteForce) {
  const std::vector<std::vector<Vec3>> cases = {
      {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}, {0.3, 0.4, 0.8}},
      {{0, 0, 0}, {1.6, 0, 0}, {0.1, 0.3, 0}, {0.2, 0.1, 0.25}},  // flat, sharp edges
  };
  for (const auto& pts : cases) {
    for (const double r : {0.15, 0.5}) {
      SCOPED_TRACE(testing::Message() << "r " << r);
      PrincipalFrame f;
      const Shape s = dsem::convexHullShape(pts, r, &f);
      // Measured brute-force errors at n = 120: ~2e-4 relative, converging to the
      // library's values as ~n^-1.6 (1.3e-5 at n = 480); the midpoint rule on the
      // concave chord length overestimates, so the bias is one-signed.
      const Reference bf = bruteForceSphero(testTetrahedron(pts), r, 120);
      const double size = std::cbrt(bf.volume);
      EXPECT_NEAR(s.volume, bf.volume, 1e-3 * bf.volume);
      expectVecNear(f.centroid, bf.centroid, 1e-3 * size);
      expectVecNear(sorted(s.unitInertia), sortedEigenvalues(bf.inertia), 1e-3 * bf.inertia.trace());
      expectMatNear(inputFrameInertia(s, f), bf.inertia, 1e-3 * bf.inertia.trace());
    }
  }
}

TEST(ShapeSpheroMass, SpheroRotatedBoxAgainstClosedForm) {
  // A rotated, translated box through the hull builder, r > 0: the sphero-box
  // closed form, rotated.
  const Vec3 h(0.3, 0.7, 1.1), c(-0.5, 0.25, 2.0);
  const Mat3 R = Eigen::AngleAxisd(1.1, Vec3(-2, 1, 0.5).normalized()).toRotationMatrix();
  const double r = 0.4;
  PrincipalFrame f;
  const Shape s = dsem::convexHullShape(testBox(h, R, c).v, r, &f);
  const Reference ref = roundedBoxReference(h, r);
  EXPECT_NEAR(s.volume, ref.volume, 1e-12 * ref.volume);
  expectVecNear(f.centroid, c, 1e-12);
  expectMatNear(inputFrameInertia(s, f), R * ref.inertia * R.transpose(), 1e-9 * ref.inertia.trace());
}

// --- 4. Erosion -------------------------------------------------------------------

TEST(ErodeCell, CubeErodesToSmallerCube) {
  const double a = 1.0;
  const Vec3 c(0.3, -0.2, 0.5);
  for (const double r : {0.01, 0.1, 0.3, 0.49}) {
    SCOPED_TRACE(testing::Message() << "r " << r);
    const TestPolyhedron cell = testBox(Vec3::Constant(a / 2), Mat3::Identity(), c);
    PrincipalFrame f;
    const Shape s = dsem::erodedCellShape(cell.v, r, &f);
    std::vector<Vec3> expected;
    for (const auto& v : cell.v) expected.push_back(c + (v - c) * (a - 2 * r) / a);
    expectSamePointSet(worldVertices(s, f), expected, 1e-12);
    expectVecNear(f.centroid, c, 1e-12);
    EXPECT_DOUBLE_EQ(s.sweepRadius, r);
    EXPECT_NEAR(s.volume, spheroCubeVolume(a - 2 * r, r), 1e-12);
    EXPECT_NEAR(dsem::steinerVolume(s), spheroCubeVolume(a - 2 * r, r), 1e-12);
    EXPECT_LE(s.volume, a * a * a);  // the rounded cell fits in the cell
  }
}

TEST(ErodeCell, TetrahedronErodesByHomothetyAboutIncentre) {
  // Moving every face plane of a tetrahedron inward by r gives the tetrahedron
  // scaled by (1 - r / rho) about the incentre, rho = 3 V / (total area), the
  // incentre being the face-area weighted mean of the opposite vertices.
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}, {0.3, 0.4, 0.8}};
  std::array<double, 4> area;
  for (int i = 0; i < 4; ++i) {
    std::vector<Vec3> o;
    for (int j = 0; j < 4; ++j)
      if (j != i) o.push_back(v[j]);
    area[i] = 0.5 * (o[1] - o[0]).cross(o[2] - o[0]).norm();
  }
  const double totalArea = area[0] + area[1] + area[2] + area[3];
  const double volume = std::abs((v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0]))) / 6;
  const double rho = 3 * volume / totalArea;
  Vec3 incentre = Vec3::Zero();
  for (int i = 0; i < 4; ++i) incentre += area[i] / totalArea * v[i];
  for (const double frac : {0.1, 0.5, 0.9}) {
    const double r = frac * rho;
    PrincipalFrame f;
    const Shape s = dsem::erodedCellShape(v, r, &f);
    const double k = 1 - r / rho;
    std::vector<Vec3> expected;
    for (const auto& p : v) expected.push_back(incentre + k * (p - incentre));
    expectSamePointSet(worldVertices(s, f), expected, 1e-12);
    // Steiner: the eroded core has volume k^3 V, area k^2 A.
    EXPECT_NEAR(dsem::coreMeasures(s).volume, k * k * k * volume, 1e-13);
    EXPECT_NEAR(dsem::coreMeasures(s).area, k * k * totalArea, 1e-13);
  }
  EXPECT_THROW(dsem::erodedCellShape(v, 1.01 * rho, nullptr), std::invalid_argument);
  EXPECT_THROW(dsem::erodedCellShape(v, 2 * rho, nullptr), std::invalid_argument);
}

TEST(ErodeCell, OctahedronWithFourFacesPerVertex) {
  // |x| + |y| + |z| <= 1: eroded by r it is |x| + |y| + |z| <= 1 - r sqrt(3)
  // (four planes meet at each vertex, so plane triples repeat vertices).
  std::vector<Vec3> cell;
  for (int k = 0; k < 3; ++k)
    for (const double sgn : {-1.0, 1.0}) cell.push_back(sgn * Vec3::Unit(k));
  for (const double r : {0.05, 0.3, 0.55}) {
    PrincipalFrame f;
    const Shape s = dsem::erodedCellShape(cell, r, &f);
    std::vector<Vec3> expected;
    for (const auto& p : cell) expected.push_back((1 - r * std::sqrt(3.0)) * p);
    expectSamePointSet(worldVertices(s, f), expected, 1e-12);
    EXPECT_EQ(s.faces.size(), 8u);
  }
  EXPECT_THROW(dsem::erodedCellShape(cell, 0.6, nullptr), std::invalid_argument);  // > 1/sqrt(3)
}

TEST(ErodeCell, SmallFaceDisappearsUnderErosion) {
  // Unit cube [-1/2, 1/2]^3 with the corner cut by x + y + z <= 1.4. Eroded by r
  // the cut plane is x + y + z <= 1.4 - r sqrt(3); it still cuts the eroded cube's
  // corner (1/2 - r)(1, 1, 1) iff 0.1 > (3 - sqrt 3) r, i.e. r < 0.0789.
  const double cut = 1.4;
  std::vector<Vec3> cell;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p((i & 1 ? 0.5 : -0.5), (i & 2 ? 0.5 : -0.5), (i & 4 ? 0.5 : -0.5));
    if (p.sum() < cut) cell.push_back(p);
  }
  const double u = cut - 1.0;  // the cut meets the cube edges at coordinate u
  cell.push_back({u, 0.5, 0.5});
  cell.push_back({0.5, u, 0.5});
  cell.push_back({0.5, 0.5, u});
  {
    const double r = 0.05, e = 0.5 - r, w = cut - r * std::sqrt(3.0) - 2 * e;
    PrincipalFrame f;
    const Shape s = dsem::erodedCellShape(cell, r, &f);
    std::vector<Vec3> expected;
    for (int i = 0; i < 7; ++i) expected.push_back(Vec3((i & 1 ? e : -e), (i & 2 ? e : -e), (i & 4 ? e : -e)));
    expected.push_back({w, e, e});
    expected.push_back({e, w, e});
    expected.push_back({e, e, w});
    expectSamePointSet(worldVertices(s, f), expected, 1e-12);
    EXPECT_EQ(s.faces.size(), 7u);
  }
  {
    const double r = 0.15, e = 0.5 - r;
    PrincipalFrame f;
    const Shape s = dsem::erodedCellShape(cell, r, &f);
    std::vector<Vec3> expected;
    for (int i = 0; i < 8; ++i) expected.push_back(Vec3((i & 1 ? e : -e), (i & 2 ? e : -e), (i & 4 ? e : -e)));
    expectSamePointSet(worldVertices(s, f), expected, 1e-12);
    EXPECT_EQ(s.faces.size(), 6u);
    EXPECT_NEAR(s.volume, spheroCubeVolume(2 * e, r), 1e-12);
  }
}

TEST(ErodeCell, TooMuchErosionThrows) {
  const std::vector<Vec3> cube = testBox(Vec3::Constant(0.5)).v;
  EXPECT_THROW(dsem::erodedCellShape(cube, 0.5, nullptr), std::invalid_argument);  // erodes to a point
  EXPECT_THROW(dsem::erodedCellShape(cube, 0.6, nullptr), std::invalid_argument);
  EXPECT_THROW(dsem::erodedCellShape(cube, 10.0, nullptr), std::invalid_argument);
  // A flat box: erodes to nothing along its thin direction first.
  const std::vector<Vec3> slab = testBox(Vec3(1, 1, 0.05)).v;
  EXPECT_THROW(dsem::erodedCellShape(slab, 0.06, nullptr), std::invalid_argument);
  EXPECT_NO_THROW(dsem::erodedCellShape(slab, 0.04, nullptr));
}

// --- 5. Bad input -----------------------------------------------------------------

TEST(ShapeBadInput, DegenerateHullsThrow) {
  using V = std::vector<Vec3>;
  EXPECT_THROW(dsem::convexHullShape(V{}, 0.0), std::invalid_argument);
  EXPECT_THROW(dsem::convexHullShape(V{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 0.1), std::invalid_argument);
  EXPECT_THROW(dsem::convexHullShape(V{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, 0.1), std::invalid_argument);
  EXPECT_THROW(dsem::convexHullShape(V{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}}, 0.0), std::invalid_argument);
  EXPECT_THROW(dsem::convexHullShape(V{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {0.5, 0.5, 0.5}}, 0.1),
               std::invalid_argument);                                                   // collinear
  EXPECT_THROW(dsem::convexHullShape(V(6, Vec3(1, 2, 3)), 0.1), std::invalid_argument);  // one point
  // Many points in a tilted plane.
  const Mat3 R = Eigen::AngleAxisd(0.9, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  V plane;
  for (int i = 0; i < 12; ++i) plane.push_back(R * Vec3(std::cos(i * 0.5), std::sin(i * 0.7) * 2, 0));
  EXPECT_THROW(dsem::convexHullShape(plane, 0.1), std::invalid_argument);
  // A prism of zero height is flat.
  EXPECT_THROW(dsem::triangularPrismShape({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.0, 0.1), std::invalid_argument);
  // A box with a zero extent.
  EXPECT_THROW(dsem::boxShape(Vec3(1, 0, 1), 0.1), std::invalid_argument);
}

TEST(ShapeBadInput, NegativeSweepRadiusThrows) {
  const std::vector<Vec3> tet = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double r : {-0.1, -1e-12, nan}) {
    EXPECT_THROW(dsem::convexHullShape(tet, r), std::invalid_argument);
    EXPECT_THROW(dsem::boxShape(Vec3(1, 1, 1), r), std::invalid_argument);
    EXPECT_THROW(dsem::triangularPrismShape({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, r), std::invalid_argument);
    EXPECT_THROW(dsem::erodedCellShape(tet, r), std::invalid_argument);
    Shape s = dsem::convexHullShape(tet, 0.1);
    s.sweepRadius = r;
    EXPECT_THROW(dsem::finalizeShape(s), std::invalid_argument);
  }
  // A valid shape for comparison: the same calls with r >= 0 do not throw.
  EXPECT_NO_THROW(dsem::convexHullShape(tet, 0.0));
  EXPECT_NO_THROW(dsem::boxShape(Vec3(1, 1, 1), 0.0));
}

}  // namespace
