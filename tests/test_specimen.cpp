// The CCNBD specimen builder: the disc mesher (specimens/DiscMesh) and the extruded,
// eroded, bonded specimen (specimens/CcnbdSpecimen), checked against expectations
// derived here from the geometry alone: the area of the meshed polygon, Euler's
// formula, separating lines between cells, and closed forms for the eroded prism
// (the incentre homothety of a triangle inset by r, and Steiner's formula).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/Scene.hpp"
#include "specimens/CcnbdSpecimen.hpp"
#include "specimens/DiscMesh.hpp"

namespace {

using dsem::CellOrder;
using dsem::DiscGeometry;
using dsem::DiscMeshOptions;
using dsem::TriangleMesh;
using dsem::Vec3;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = std::numbers::pi;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedArea(const TriangleMesh& m, int t) {
  const auto& tr = m.triangles[t];
  return 0.5 * cross2(m.points[tr[1]] - m.points[tr[0]], m.points[tr[2]] - m.points[tr[0]]);
}

Vec2 centroid(const TriangleMesh& m, int t) {
  const auto& tr = m.triangles[t];
  return (m.points[tr[0]] + m.points[tr[1]] + m.points[tr[2]]) / 3.0;
}

// The notch frame written out here (not taken from the code under test): the
// long axis is +y turned counter-clockwise by beta, the normal is +x turned by beta.
Vec2 notchAxis(double betaDeg) {
  const double b = betaDeg * kPi / 180;
  return {-std::sin(b), std::cos(b)};
}
Vec2 notchNormal(double betaDeg) {
  const double b = betaDeg * kPi / 180;
  return {std::cos(b), std::sin(b)};
}

// Area the mesh must cover: the rim polygon (regular, inscribed) minus the slot.
double polygonDomainArea(const DiscGeometry& g, const TriangleMesh& m, bool notch) {
  const double R = 0.5 * g.diameter;
  const int n = m.rimSegments;
  return 0.5 * n * R * R * std::sin(2 * kPi / n) - (notch ? 2 * g.notchHalfLength * g.notchWidth : 0.0);
}

struct EdgeUse {
  int count = 0;
  std::vector<int> triangles;
  int forward = 0;  // uses as (lo -> hi) in a triangle's counter-clockwise order
};

std::map<std::pair<int, int>, EdgeUse> edgeMap(const TriangleMesh& m) {
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    for (int e = 0; e < 3; ++e) {
      const int p = m.triangles[t][e], q = m.triangles[t][(e + 1) % 3];
      auto& use = edges[{std::min(p, q), std::max(p, q)}];
      ++use.count;
      use.triangles.push_back(t);
      use.forward += p < q ? 1 : 0;
    }
  return edges;
}

// Triangle (counter-clockwise) vs the notch rectangle: true when a separating axis
// exists (the interiors are disjoint; touching along a side is allowed).
bool triangleClearOfSlot(const TriangleMesh& m, int t, const Vec2& axis, const Vec2& normal, double a, double hw,
                         double tol) {
  const auto& tr = m.triangles[t];
  const Vec2 v[3] = {m.points[tr[0]], m.points[tr[1]], m.points[tr[2]]};
  const Vec2 rect[4] = {a * axis + hw * normal, -a * axis + hw * normal, -a * axis - hw * normal,
                        a * axis - hw * normal};
  std::vector<Vec2> axes = {axis, normal};
  for (int e = 0; e < 3; ++e) {
    const Vec2 d = v[(e + 1) % 3] - v[e];
    axes.emplace_back(d.y(), -d.x());
  }
  for (Vec2 ax : axes) {
    ax.normalize();
    double t0 = INFINITY, t1 = -INFINITY, r0 = INFINITY, r1 = -INFINITY;
    for (const auto& p : v) t0 = std::min(t0, p.dot(ax)), t1 = std::max(t1, p.dot(ax));
    for (const auto& p : rect) r0 = std::min(r0, p.dot(ax)), r1 = std::max(r1, p.dot(ax));
    if (t1 <= r0 + tol || r1 <= t0 + tol) return true;
  }
  return false;
}

template <class F>
void expectThrowWith(F&& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument mentioning \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message: " << e.what();
    std::printf("    throws: %s\n", e.what());
  }
}

TriangleMesh mesh(int target, double betaDeg = 0, std::uint64_t seed = 1, bool notch = true) {
  DiscGeometry g;
  g.notchAngleDeg = betaDeg;
  DiscMeshOptions o;
  o.targetCells = target;
  o.seed = seed;
  o.notch = notch;
  return dsem::meshDisc(g, o);
}

// --- DiscMesh ---------------------------------------------------------------

TEST(DiscMesh, AreaIsDiscMinusNotch) {
  const DiscGeometry g;
  const double R = 0.5 * g.diameter;
  for (bool notch : {true, false})
    for (int target : {300, 1000}) {
      const TriangleMesh m = mesh(target, 0, 1, notch);
      double area = 0, minArea = INFINITY;
      for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
        area += signedArea(m, t);
        minArea = std::min(minArea, signedArea(m, t));
      }
      EXPECT_GT(minArea, 0) << "every triangle counter-clockwise, none degenerate";
      // Against the polygon actually meshed: only rounding.
      const double poly = polygonDomainArea(g, m, notch);
      EXPECT_NEAR(area, poly, 1e-12 * poly);
      // Against the exact circle: the inscribed n-gon misses a fraction
      // 1 - sin(x)/x ~ x^2/6 (x = 2 pi / n) of the circle: allow that, + 1 %.
      const double exact = kPi * R * R - (notch ? 2 * g.notchHalfLength * g.notchWidth : 0.0);
      const double x = 2 * kPi / m.rimSegments;
      const double chordLoss = kPi * R * R * (1 - std::sin(x) / x);
      EXPECT_LE(exact - area, 1.01 * chordLoss);
      EXPECT_GE(exact - area, 0.99 * chordLoss);
      std::printf(
          "  notch %d, %4zu cells: area %.9g m^2, polygon %.9g, exact circle %.9g (rel. %.2e, "
          "chord loss x^2/6 = %.2e, %d rim segments)\n",
          notch, m.triangles.size(), area, poly, exact, (exact - area) / exact, chordLoss / exact, m.rimSegments);
      for (const auto& p : m.points) EXPECT_LE(p.norm(), R * (1 + 1e-12)) << "point outside the disc";
    }
}

TEST(DiscMesh, CellCountWithinThreePercentOfTarget) {
  for (int target : {300, 1000, 3164, 10000})
    for (std::uint64_t seed : {1u, 7u}) {
      const auto t0 = std::chrono::steady_clock::now();
      const TriangleMesh m = mesh(target, 0, seed);
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double n = static_cast<double>(m.triangles.size());
      EXPECT_NEAR(n / target, 1.0, 0.03) << "target " << target << ", seed " << seed;
      // CGAL's shape bound 0.125 = sin^2 of the smallest angle: >= 20.7 deg.
      double minAngle = 180;
      for (const auto& tr : m.triangles)
        for (int e = 0; e < 3; ++e) {
          const Vec2 d1 = m.points[tr[(e + 1) % 3]] - m.points[tr[e]], d2 = m.points[tr[(e + 2) % 3]] - m.points[tr[e]];
          minAngle = std::min(minAngle, std::acos(d1.dot(d2) / (d1.norm() * d2.norm())) * 180 / kPi);
        }
      EXPECT_GE(minAngle, std::asin(std::sqrt(0.125)) * 180 / kPi - 1e-9);
      std::printf(
          "  target %5d seed %llu: %5zu cells (%+.2f %%), %5zu points, spacing %.3f mm, smallest angle "
          "%.1f deg, %.0f ms\n",
          target, static_cast<unsigned long long>(seed), m.triangles.size(), 100 * (n / target - 1), m.points.size(),
          1e3 * m.spacing, minAngle, ms);
    }
}

TEST(DiscMesh, NoTriangleInTheNotchNorOutsideTheDisc) {
  for (double beta : {0.0, 30.0, 90.0}) {
    DiscGeometry g;
    g.notchAngleDeg = beta;
    const TriangleMesh m = mesh(1000, beta);
    const Vec2 u = notchAxis(beta), n = notchNormal(beta);
    const double a = g.notchHalfLength, hw = 0.5 * g.notchWidth, R = 0.5 * g.diameter;
    int centroidInside = 0, overlapping = 0, outside = 0;
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
      const Vec2 c = centroid(m, t);
      if (std::abs(c.dot(u)) < a && std::abs(c.dot(n)) < hw) ++centroidInside;
      if (!triangleClearOfSlot(m, t, u, n, a, hw, 1e-12 * R)) ++overlapping;
      for (int v : m.triangles[t]) outside += m.points[v].norm() > R * (1 + 1e-12) ? 1 : 0;
    }
    EXPECT_EQ(centroidInside, 0) << "beta " << beta;
    EXPECT_EQ(overlapping, 0) << "beta " << beta << ": triangles overlapping the slot (separating-axis test)";
    EXPECT_EQ(outside, 0) << "beta " << beta;
    std::printf(
        "  beta %4.0f: %zu triangles, 0 expected / %d centroids in the slot, %d overlapping it, %d "
        "vertices outside the disc\n",
        beta, m.triangles.size(), centroidInside, overlapping, outside);
  }
}

TEST(DiscMesh, EdgesManifoldAndNeighbourPairsConsistent) {
  const DiscGeometry g;
  const TriangleMesh m = mesh(1000);
  const auto edges = edgeMap(m);
  const double R = 0.5 * g.diameter, a = g.notchHalfLength, hw = 0.5 * g.notchWidth;
  const double tol = 1e-12 * R;
  std::set<std::array<int, 2>> expectedPairs;
  int boundary = 0, interior = 0, bad = 0, offBoundary = 0;
  for (const auto& [key, use] : edges) {
    if (use.count == 2) {
      ++interior;
      // Consistently oriented: one triangle runs lo -> hi, the other hi -> lo.
      EXPECT_EQ(use.forward, 1);
      expectedPairs.insert(
          {std::min(use.triangles[0], use.triangles[1]), std::max(use.triangles[0], use.triangles[1])});
    } else if (use.count == 1) {
      ++boundary;
      // A boundary edge lies on the rim polygon or on the slot's outline.
      const Vec2 mid = 0.5 * (m.points[key.first] + m.points[key.second]);
      const bool rim = mid.norm() >= R * std::cos(kPi / m.rimSegments) - tol;
      const bool slot = (std::abs(std::abs(mid.x()) - hw) <= tol && std::abs(mid.y()) <= a + tol) ||
                        (std::abs(std::abs(mid.y()) - a) <= tol && std::abs(mid.x()) <= hw + tol);
      offBoundary += rim || slot ? 0 : 1;
    } else {
      ++bad;
    }
  }
  EXPECT_EQ(bad, 0) << "edges used by more than two triangles";
  EXPECT_EQ(offBoundary, 0) << "edges used once that are not on the domain boundary";
  const std::set<std::array<int, 2>> actual(m.neighbourPairs.begin(), m.neighbourPairs.end());
  EXPECT_EQ(actual.size(), m.neighbourPairs.size()) << "duplicate neighbour pairs";
  EXPECT_EQ(actual, expectedPairs);
  std::printf("  %zu triangles: %d interior edges = %zu neighbour pairs, %d boundary edges, %d non-manifold\n",
              m.triangles.size(), interior, m.neighbourPairs.size(), boundary, bad);
}

TEST(DiscMesh, EulerFormulaCountsTheNotchAsAHole) {
  for (bool notch : {true, false}) {
    const TriangleMesh m = mesh(1000, 0, 3, notch);
    std::vector<int> used(m.points.size(), 0);
    for (const auto& t : m.triangles)
      for (int v : t) used[v] = 1;
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "every point belongs to a triangle";
    const long V = static_cast<long>(m.points.size()), E = static_cast<long>(edgeMap(m).size()),
               F = static_cast<long>(m.triangles.size());
    const long holes = notch ? 1 : 0;
    EXPECT_EQ(V - E + F, 1 - holes);
    std::printf("  notch %d: V %ld - E %ld + F %ld = %ld (expected 1 - holes = %ld)\n", notch, V, E, F, V - E + F,
                1 - holes);
  }
}

TEST(DiscMesh, SameSeedSameMeshOtherSeedOtherMesh) {
  const TriangleMesh a = mesh(1000, 20, 42), b = mesh(1000, 20, 42), c = mesh(1000, 20, 43);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  bool same = true;
  for (std::size_t k = 0; k < a.points.size(); ++k) same = same && a.points[k] == b.points[k];  // bit for bit
  EXPECT_TRUE(same);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.neighbourPairs, b.neighbourPairs);
  // Another seed: another realisation (points differ) of the same density.
  bool differ = a.points.size() != c.points.size();
  for (std::size_t k = 0; !differ && k < a.points.size(); ++k) differ = a.points[k] != c.points[k];
  EXPECT_TRUE(differ);
  EXPECT_NEAR(static_cast<double>(c.triangles.size()) / 1000, 1.0, 0.03);
  std::printf("  seed 42 twice: %zu / %zu cells, identical; seed 43: %zu cells, different points\n", a.triangles.size(),
              b.triangles.size(), c.triangles.size());
}

TEST(DiscMesh, NotchRotationRotatesTheWholeMesh) {
  const DiscGeometry g;
  const double R = 0.5 * g.diameter, a = g.notchHalfLength, hw = 0.5 * g.notchWidth;
  const TriangleMesh m0 = mesh(600, 0), m90 = mesh(600, 90), m30 = mesh(600, 30);
  // The mesh is made in the notch's frame: beta = 90 is the beta = 0 mesh turned
  // by 90 deg, (x, y) -> (-y, x), with the same triangles.
  ASSERT_EQ(m0.points.size(), m90.points.size());
  EXPECT_EQ(m0.triangles, m90.triangles);
  double worst = 0;
  for (std::size_t k = 0; k < m0.points.size(); ++k)
    worst = std::max(worst, (m90.points[k] - Vec2(-m0.points[k].y(), m0.points[k].x())).norm());
  EXPECT_LE(worst, 1e-15 * R);
  // The notch faces lie along the rotated axis: count the points on the slot's
  // long sides (|p.n| = w/2, |p.u| <= a) for each beta; the same number, at least
  // one per cell length along both sides.
  for (const auto& [beta, m] : {std::pair<double, const TriangleMesh*>{0, &m0}, {90, &m90}, {30, &m30}}) {
    const Vec2 u = notchAxis(beta), n = notchNormal(beta);
    int onFaces = 0;
    for (const auto& p : m->points)
      if (std::abs(std::abs(p.dot(n)) - hw) <= 1e-12 * R && std::abs(p.dot(u)) <= a * (1 + 1e-12)) ++onFaces;
    EXPECT_GE(onFaces, 2 * static_cast<int>(2 * a / m->spacing)) << "beta " << beta;
    std::printf("  beta %2.0f: %d points on the notch's long faces along (%.3f, %.3f)\n", beta, onFaces, u.x(), u.y());
  }
  EXPECT_EQ(m30.triangles, m0.triangles);
  std::printf("  beta 90 vs 0: same %zu triangles, points rotated to %.1e m\n", m0.triangles.size(), worst);
}

// The Hilbert numbering (the default) is a renumbering of the mesher's cells
// and nothing more: the same points, the same triangles, the same neighbour
// pairs through the permutation. What it buys: cut the numbering in two equal
// halves, as two threads share the bodies out, and few neighbour pairs cross
// the cut, the seam of two patches of the disc rather than pairs all over it.
TEST(DiscMesh, HilbertOrderRenumbersTheSameCellsAndKeepsNeighboursNear) {
  DiscGeometry g;
  DiscMeshOptions o;
  o.targetCells = 1000;
  o.cellOrder = CellOrder::Hilbert;
  const TriangleMesh h = dsem::meshDisc(g, o);
  o.cellOrder = CellOrder::Mesher;
  const TriangleMesh m = dsem::meshDisc(g, o);
  ASSERT_EQ(h.points.size(), m.points.size());
  bool samePoints = true;
  for (std::size_t k = 0; k < h.points.size(); ++k) samePoints = samePoints && h.points[k] == m.points[k];
  EXPECT_TRUE(samePoints);
  ASSERT_EQ(h.triangles.size(), m.triangles.size());
  std::map<std::array<int, 3>, int> mesherIndex;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) mesherIndex[m.triangles[t]] = static_cast<int>(t);
  std::vector<int> toMesher(h.triangles.size(), -1);
  for (std::size_t t = 0; t < h.triangles.size(); ++t) {
    const auto it = mesherIndex.find(h.triangles[t]);
    ASSERT_NE(it, mesherIndex.end()) << "Hilbert triangle " << t << " is not a mesher triangle";
    toMesher[t] = it->second;
  }
  std::set<int> hit(toMesher.begin(), toMesher.end());
  EXPECT_EQ(hit.size(), m.triangles.size());  // a permutation
  std::vector<std::array<int, 2>> mapped;
  for (const auto& pr : h.neighbourPairs) {
    EXPECT_LT(pr[0], pr[1]);
    mapped.push_back({std::min(toMesher[pr[0]], toMesher[pr[1]]), std::max(toMesher[pr[0]], toMesher[pr[1]])});
  }
  std::sort(mapped.begin(), mapped.end());
  EXPECT_EQ(mapped, m.neighbourPairs);
  EXPECT_TRUE(std::is_sorted(h.neighbourPairs.begin(), h.neighbourPairs.end()));
  auto crossing = [](const TriangleMesh& mesh) {
    const int half = static_cast<int>(mesh.triangles.size()) / 2;
    int n = 0;
    for (const auto& pr : mesh.neighbourPairs) n += (pr[0] < half) != (pr[1] < half) ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(mesh.neighbourPairs.size());
  };
  const double hilbertCross = crossing(h), mesherCross = crossing(m);
  std::printf(
      "[ figures ] %zu cells, %zu neighbour pairs; pairs across the halves of the numbering: "
      "Hilbert %.1f %%, mesher %.1f %%\n",
      h.triangles.size(), h.neighbourPairs.size(), 100 * hilbertCross, 100 * mesherCross);
  // A straight seam across a disc of about sqrt(1000) cells' width: a few per cent.
  EXPECT_LT(hilbertCross, 0.08);
  EXPECT_LT(hilbertCross, 0.5 * mesherCross);
}

TEST(DiscMesh, BadInputsThrowClearMessages) {
  auto run = [](auto edit) {
    return [edit] {
      DiscGeometry g;
      DiscMeshOptions o;
      o.targetCells = 300;
      edit(g, o);
      dsem::meshDisc(g, o);
    };
  };
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchHalfLength = 0.04; }), "does not fit");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchHalfLength = 0.036; }), "does not fit");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchWidth = -0.001; }), "notch width");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchWidth = 0.08; }), "does not fit");
  expectThrowWith(run([](DiscGeometry&, DiscMeshOptions& o) { o.targetCells = 0; }), "targetCells");
  expectThrowWith(run([](DiscGeometry&, DiscMeshOptions& o) { o.targetCells = 300001; }), "targetCells");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.diameter = 0; }), "diameter");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.thickness = -0.01; }), "thickness");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchAngleDeg = NAN; }), "angle");
  expectThrowWith(run([](DiscGeometry& g, DiscMeshOptions&) { g.notchHalfLength = INFINITY; }), "half-length");
  // Without a notch its sizes are not used, so they are not checked.
  EXPECT_NO_THROW(run([](DiscGeometry& g, DiscMeshOptions& o) {
    o.notch = false;
    g.notchHalfLength = 0.04;
  })());
}

// --- CcnbdSpecimen -------------------------------------------------------------

struct Built {
  dsem::Scene scene;
  dsem::Specimen sp;
  dsem::SpecimenOptions opt;
};

std::unique_ptr<Built> build(int target, double beta = 0, double r = 5e-5) {
  auto b = std::make_unique<Built>();
  b->opt.geometry.notchAngleDeg = beta;
  b->opt.mesh.targetCells = target;
  b->opt.sweepRadius = r;
  b->sp = dsem::buildCcnbdSpecimen(b->scene, b->opt);
  return b;
}

// Incentre and inradius of a mesh triangle.
struct Incircle {
  Vec2 centre;
  double radius;
};
Incircle incircle(const TriangleMesh& m, int t) {
  const auto& tr = m.triangles[t];
  const Vec2 A = m.points[tr[0]], B = m.points[tr[1]], C = m.points[tr[2]];
  const double a = (B - C).norm(), b = (C - A).norm(), c = (A - B).norm();
  return {(a * A + b * B + c * C) / (a + b + c), 2 * signedArea(m, t) / (a + b + c)};
}

std::vector<Vec3> worldCore(const dsem::Scene& s, int body) {
  const auto& b = s.bodies[body];
  std::vector<Vec3> w;
  for (const auto& v : s.shapes[b.shape].vertices) w.push_back(b.position + b.orientation * v);
  return w;
}

TEST(CcnbdSpecimen, OneErodedPrismPerTriangleWhereTheCellWas) {
  const auto b = build(600, 30);
  const auto& m = b->sp.mesh;
  const auto& s = b->scene;
  const double r = b->opt.sweepRadius, B = b->opt.geometry.thickness;
  ASSERT_EQ(b->sp.particleBodies.size(), m.triangles.size());
  EXPECT_EQ(s.bodies.size(), m.triangles.size());
  EXPECT_EQ(s.shapes.size(), m.triangles.size());
  // The eroded triangle is the triangle shrunk about its incentre by 1 - r / rho,
  // at z = +-(B/2 - r): each body's world core vertices are those six points.
  double worst = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const Incircle ic = incircle(m, t);
    const double lambda = 1 - r / ic.radius;
    const auto core = worldCore(s, b->sp.particleBodies[t]);
    ASSERT_EQ(core.size(), 6u);
    for (double z : {-0.5 * B + r, 0.5 * B - r})
      for (int v : m.triangles[t]) {
        const Vec2 p = ic.centre + lambda * (m.points[v] - ic.centre);
        double best = INFINITY;
        for (const auto& q : core) best = std::min(best, (q - Vec3(p.x(), p.y(), z)).norm());
        worst = std::max(worst, best);
      }
    const auto& body = s.bodies[b->sp.particleBodies[t]];
    EXPECT_NEAR(body.mass, s.materials[b->sp.material].density * s.shapes[body.shape].volume, 1e-12 * body.mass);
  }
  EXPECT_LE(worst, 1e-12);
  std::printf("  %zu bodies = triangles; core vertices at the inset triangle (incentre homothety) to %.1e m\n",
              s.bodies.size(), worst);
}

TEST(CcnbdSpecimen, VolumeIsDiscMinusNotchLessTheEdgeRounding) {
  const auto b = build(800);
  const auto& m = b->sp.mesh;
  const auto& g = b->opt.geometry;
  const double r = b->opt.sweepRadius, B = g.thickness, H = B - 2 * r;
  // Per cell, Steiner for the core C = T' x [H]: T' the triangle inset by r
  // (area l^2 A, perimeter l P, l = 1 - r / rho), H = B - 2r:
  //   V = A'H + (2A' + P'H) r + (pi H + pi P'/2) r^2 + 4/3 pi r^3,
  // (vertical edges: exterior angles sum to 2 pi; horizontal edges: pi/2 each).
  // The prism A B loses (K - pi) H r^2 + (2 - pi/2) P' r^2 + (2K - 4/3 pi) r^3,
  // K = sum of cot(alpha/2): the sharp edges and corners the rounding replaces.
  double sumShapes = 0, sumExpected = 0, sumPrisms = 0, sumLoss = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const auto& tr = m.triangles[t];
    const Incircle ic = incircle(m, t);
    const double A = signedArea(m, t);
    double P = 0, K = 0;
    for (int e = 0; e < 3; ++e) {
      P += (m.points[tr[(e + 1) % 3]] - m.points[tr[e]]).norm();
      const Vec2 d1 = m.points[tr[(e + 1) % 3]] - m.points[tr[e]], d2 = m.points[tr[(e + 2) % 3]] - m.points[tr[e]];
      const double alpha = std::acos(d1.dot(d2) / (d1.norm() * d2.norm()));
      K += 1 / std::tan(0.5 * alpha);
    }
    const double l = 1 - r / ic.radius, A1 = l * l * A, P1 = l * P;
    const double V = A1 * H + (2 * A1 + P1 * H) * r + (kPi * H + 0.5 * kPi * P1) * r * r + 4.0 / 3 * kPi * r * r * r;
    const double loss = (K - kPi) * H * r * r + (2 - 0.5 * kPi) * P1 * r * r + (2 * K - 4.0 / 3 * kPi) * r * r * r;
    EXPECT_NEAR(A * B - loss, V, 1e-12 * V) << "the two closed forms disagree";
    sumExpected += V;
    sumPrisms += A * B;
    sumLoss += loss;
    sumShapes += b->scene.shapes[b->scene.bodies[b->sp.particleBodies[t]].shape].volume;
  }
  EXPECT_NEAR(sumShapes, sumExpected, 1e-9 * sumExpected);
  EXPECT_NEAR(b->sp.volume, sumShapes, 1e-12 * sumShapes);
  const double polygonVolume = polygonDomainArea(g, m, true) * B;
  EXPECT_NEAR(sumPrisms, polygonVolume, 1e-12 * polygonVolume);
  const double R = 0.5 * g.diameter;
  const double exactVolume = (kPi * R * R - 2 * g.notchHalfLength * g.notchWidth) * B;
  // The rounding loss is about B r^2 (K - pi) per cell: K - pi ~ 2 for good
  // triangles, so ~ 2 B r^2 N = 0.4 % of the disc here; allow up to 1 %.
  EXPECT_GT(sumLoss / polygonVolume, 0);
  EXPECT_LT(sumLoss / polygonVolume, 0.01);
  std::printf(
      "  %zu cells: sum of sphero-prism volumes %.9g m^3, Steiner expectation %.9g (rel. %.1e); "
      "polygon volume %.9g, rounding loss %.3f %%; exact disc minus notch %.9g (%.3f %% more)\n",
      m.triangles.size(), sumShapes, sumExpected, std::abs(sumShapes / sumExpected - 1), polygonVolume,
      100 * sumLoss / polygonVolume, exactVolume, 100 * (exactVolume / sumShapes - 1));
}

TEST(CcnbdSpecimen, OneBondPerInteriorEdgeWithTheDerivedGeometry) {
  const auto b = build(600, 30);
  const auto& m = b->sp.mesh;
  const auto& s = b->scene;
  const double r = b->opt.sweepRadius, B = b->opt.geometry.thickness;
  const auto edges = edgeMap(m);
  std::map<std::pair<int, int>, std::pair<int, int>> edgeOfPair;  // triangle pair -> edge
  for (const auto& [key, use] : edges)
    if (use.count == 2)
      edgeOfPair[{std::min(use.triangles[0], use.triangles[1]), std::max(use.triangles[0], use.triangles[1])}] = key;
  EXPECT_EQ(b->sp.bondCount, static_cast<int>(edgeOfPair.size()));
  EXPECT_EQ(static_cast<int>(s.bonds.bonds.size()), b->sp.firstBond + b->sp.bondCount);
  std::vector<int> triangleOfBody(s.bodies.size(), -1);
  for (std::size_t t = 0; t < b->sp.particleBodies.size(); ++t)
    triangleOfBody[b->sp.particleBodies[t]] = static_cast<int>(t);

  double worstL0 = 0, worstArea = 0, worstNormal = 0, worstPoint = 0, worstGap = 0;
  std::set<std::pair<int, int>> seen;
  for (int k = b->sp.firstBond; k < b->sp.firstBond + b->sp.bondCount; ++k) {
    const dsem::Bond& bond = s.bonds.bonds[k];
    const int t1 = triangleOfBody[bond.body1], t2 = triangleOfBody[bond.body2];
    const auto key = std::make_pair(std::min(t1, t2), std::max(t1, t2));
    ASSERT_TRUE(edgeOfPair.count(key)) << "bond between triangles that share no edge";
    EXPECT_TRUE(seen.insert(key).second) << "two bonds on one edge";
    const auto [p, q] = edgeOfPair.at(key);
    const Vec2 P = m.points[p], Q = m.points[q];
    const double len = (Q - P).norm();
    const Incircle i1 = incircle(m, t1), i2 = incircle(m, t2);
    // Outward normal of the shared face seen from triangle 1.
    Vec2 n(Q.y() - P.y(), P.x() - Q.x());
    n.normalize();
    if (n.dot(0.5 * (P + Q) - i1.centre) < 0) n = -n;
    const Vec3 n3(n.x(), n.y(), 0);
    // Core face of a triangle on this edge: the edge shrunk about the incentre by
    // l = 1 - r / rho, length len * l, height B - 2r; centroid at z = 0.
    const double l1 = 1 - r / i1.radius, l2 = 1 - r / i2.radius;
    const Vec2 M = 0.5 * (P + Q);
    const Vec2 c1 = i1.centre + l1 * (M - i1.centre), c2 = i2.centre + l2 * (M - i2.centre);
    const double area = 0.5 * (len * l1 + len * l2) * (B - 2 * r);
    worstL0 = std::max(worstL0, std::abs(bond.length / (2 * r) - 1));
    worstArea = std::max(worstArea, std::abs(bond.area / area - 1));
    const auto& b1 = s.bodies[bond.body1];
    const auto& b2 = s.bodies[bond.body2];
    worstNormal = std::max(worstNormal, (b1.orientation * bond.normal1 - n3).norm());
    worstNormal = std::max(worstNormal, (b2.orientation * bond.normal2 + n3).norm());
    // Bond point V = (c1 + c2)/2 on the shared face; the anchors sit on either
    // core face (BondFactory: V -+ (L0/2) n), so at rest D = p2 - p1 = L0 n.
    const Vec3 V(0.5 * (c1 + c2).x(), 0.5 * (c1 + c2).y(), 0);
    const Vec3 p1 = b1.position + b1.orientation * bond.anchor1, p2 = b2.position + b2.orientation * bond.anchor2;
    worstPoint = std::max(worstPoint, (0.5 * (p1 + p2) - V).norm());
    worstPoint = std::max(worstPoint, (p2 - p1 - 2 * r * n3).norm());
    // Zero overlap: face 2's core vertices lie on the plane 2r beyond face 1's.
    const auto& s1 = s.shapes[b1.shape];
    const auto& s2 = s.shapes[b2.shape];
    const Vec3 onFace1 = b1.position + b1.orientation * s1.vertices[s1.faces[bond.face1].vertices[0]];
    for (int v : s2.faces[bond.face2].vertices) {
      const Vec3 w = b2.position + b2.orientation * s2.vertices[v];
      worstGap = std::max(worstGap, std::abs(n3.dot(w - onFace1) - 2 * r));
    }
  }
  EXPECT_LE(worstL0, 1e-9);
  EXPECT_LE(worstArea, 1e-9);
  EXPECT_LE(worstNormal, 1e-12);
  EXPECT_LE(worstPoint, 1e-12);
  EXPECT_LE(worstGap, 1e-9 * r);
  std::printf(
      "  %d bonds = %zu interior edges; worst: |L0/2r - 1| %.1e, |A/A_exp - 1| %.1e "
      "(A = len (1 - r(1/rho1 + 1/rho2)/2)(B - 2r)), normals %.1e, bond points %.1e m, "
      "face-plane gap - 2r %.1e m\n",
      b->sp.bondCount, edgeOfPair.size(), worstL0, worstArea, worstNormal, worstPoint, worstGap);
}

TEST(CcnbdSpecimen, CellsTouchAcrossSharedFacesAndOverlapNowhere) {
  // Between any two cores a separating line exists among the six triangle edge
  // lines; the gap along it bounds the core distance from below. Bonded pairs must
  // reach exactly 2r (touching sphero-prisms), all other pairs at least 2r.
  const auto b = build(500, 45);
  const auto& m = b->sp.mesh;
  const auto& s = b->scene;
  const double r = b->opt.sweepRadius;
  const int n = static_cast<int>(m.triangles.size());
  std::vector<std::vector<Vec3>> cores(n);
  for (int t = 0; t < n; ++t) cores[t] = worldCore(s, b->sp.particleBodies[t]);
  std::set<std::pair<int, int>> bonded;
  for (const auto& p : m.neighbourPairs) bonded.insert({p[0], p[1]});
  double worstBonded = 0, minOther = INFINITY;
  int pairs = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec2 ci = centroid(m, i), cj = centroid(m, j);
      if ((ci - cj).norm() > 4 * m.spacing) continue;  // far apart: nothing to check
      ++pairs;
      double gap = -INFINITY;
      for (int side = 0; side < 2; ++side) {
        const int t = side == 0 ? i : j;
        for (int e = 0; e < 3; ++e) {
          const Vec2 P = m.points[m.triangles[t][e]], Q = m.points[m.triangles[t][(e + 1) % 3]];
          const Vec2 nrm = Vec2(Q.y() - P.y(), P.x() - Q.x()).normalized();  // outward of t (counter-clockwise)
          const Vec3 n3(nrm.x(), nrm.y(), 0);
          double inMax = -INFINITY, outMin = INFINITY;
          for (const auto& v : cores[t]) inMax = std::max(inMax, n3.dot(v) - nrm.dot(P));
          for (const auto& v : cores[side == 0 ? j : i]) outMin = std::min(outMin, n3.dot(v) - nrm.dot(P));
          gap = std::max(gap, outMin - inMax);
        }
      }
      if (bonded.count({i, j}))
        worstBonded = std::max(worstBonded, std::abs(gap - 2 * r));
      else
        minOther = std::min(minOther, gap);
    }
  EXPECT_LE(worstBonded, 1e-9 * r);
  EXPECT_GE(minOther, 2 * r * (1 - 1e-9));
  std::printf("  %d nearby pairs: bonded pairs separated by 2r to %.1e m; other pairs >= %.4g mm (2r = %.4g mm)\n",
              pairs, worstBonded, 1e3 * minOther, 2e3 * r);
}

// The gauges hang on the same cells in either cell order: ties (a rim point
// is a corner of two or three cells) are broken by the mesher's index, not by
// the numbering. Same cell: the same body position, bit for bit.
TEST(CcnbdSpecimen, GaugeCellsAreTheSameInEitherCellOrder) {
  for (const bool notch : {true, false}) {
    std::array<std::array<Vec3, 2>, 2> gauge{};  // [order][side]: the gauge body's position
    std::array<std::array<Vec3, 2>, 2> point{};
    for (int order = 0; order < 2; ++order) {
      Built b;
      b.opt.mesh.targetCells = 600;
      b.opt.mesh.notch = notch;
      b.opt.mesh.cellOrder = order == 0 ? CellOrder::Hilbert : CellOrder::Mesher;
      b.sp = dsem::buildCcnbdSpecimen(b.scene, b.opt);
      for (int k = 0; k < 2; ++k) {
        const int body = notch ? b.sp.notchBodies[k] : b.sp.lateralBodies[k];
        ASSERT_GE(body, 0);
        gauge[order][k] = b.scene.bodies[body].position;
        point[order][k] = notch ? b.sp.notchPoints[k] : b.sp.lateralPoints[k];
      }
    }
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(gauge[0][k], gauge[1][k]) << (notch ? "notch" : "lateral") << " gauge " << k;
      EXPECT_EQ(point[0][k], point[1][k]) << (notch ? "notch" : "lateral") << " gauge point " << k;
    }
  }
}

TEST(CcnbdSpecimen, NotchGaugeBodiesFaceTheNotchCentre) {
  for (double beta : {0.0, 70.0}) {
    const auto b = build(600, beta);
    const auto& m = b->sp.mesh;
    const Vec2 u = notchAxis(beta), n = notchNormal(beta);
    const double hw = 0.5 * b->opt.geometry.notchWidth, tol = 1e-12;
    for (int k = 0; k < 2; ++k) {
      const double side = k == 0 ? 1 : -1;
      const int body = b->sp.notchBodies[k];
      ASSERT_GE(body, 0);
      const Vec3 expected(side * hw * n.x(), side * hw * n.y(), 0);
      EXPECT_LE((b->sp.notchPoints[k] - expected).norm(), tol);
      const int t = static_cast<int>(std::find(b->sp.particleBodies.begin(), b->sp.particleBodies.end(), body) -
                                     b->sp.particleBodies.begin());
      EXPECT_GT(side * centroid(m, t).dot(n), hw) << "gauge body on the wrong side";
      // The centre point lies on one of that triangle's edges.
      double best = INFINITY;
      for (int e = 0; e < 3; ++e) {
        const Vec2 P = m.points[m.triangles[t][e]], Q = m.points[m.triangles[t][(e + 1) % 3]];
        const Vec2 c = side * hw * n;
        const double s = std::clamp((c - P).dot(Q - P) / (Q - P).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (P + s * (Q - P) - c).norm());
      }
      EXPECT_LE(best, tol);
      std::printf("  beta %2.0f side %+.0f: body %d, centroid %.3f mm off the notch axis, %.3f mm along it\n", beta,
                  side, body, 1e3 * centroid(m, t).dot(n), 1e3 * centroid(m, t).dot(u));
    }
  }
}

TEST(CcnbdSpecimen, BadInputsThrowAndLeaveTheSceneUnchanged) {
  auto attempt = [](auto edit) {
    return [edit] {
      dsem::Scene scene;
      dsem::SpecimenOptions o;
      o.mesh.targetCells = 300;
      edit(o);
      try {
        dsem::buildCcnbdSpecimen(scene, o);
      } catch (...) {
        EXPECT_TRUE(scene.bodies.empty() && scene.shapes.empty() && scene.materials.empty() &&
                    scene.bonds.bonds.empty() && scene.force.empty())
            << "a failed build must leave the scene as it was";
        throw;
      }
    };
  };
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) { o.sweepRadius = 0; }), "sweep radius");
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) { o.sweepRadius = -1e-5; }), "sweep radius");
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) { o.sweepRadius = 1e-3; }), "half the smallest cell inradius");
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) {
                    o.geometry.thickness = 1e-4;
                    o.sweepRadius = 3e-5;
                  }),
                  "quarter of the thickness");
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) { o.geometry.notchHalfLength = 0.05; }), "does not fit");
  expectThrowWith(attempt([](dsem::SpecimenOptions& o) { o.material.density = 0; }), "density");
}

TEST(CcnbdSpecimen, FullSizeSpecimenBuildTime) {
  // The paper's specimen: 3,164 cells, D = 75 mm, B = 30 mm, a/R = 0.65.
  const auto t0 = std::chrono::steady_clock::now();
  const auto b = build(3164, 0);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& m = b->sp.mesh;
  EXPECT_NEAR(m.triangles.size() / 3164.0, 1.0, 0.03);
  EXPECT_EQ(b->scene.bodies.size(), m.triangles.size());
  EXPECT_EQ(b->sp.bondCount, static_cast<int>(m.neighbourPairs.size()));
  EXPECT_GT(b->sp.minInradius, 2 * b->opt.sweepRadius);
  // What the default r = 0.05 mm costs at this size: the volume lost to the
  // rounding, and the bonded face area A against the cell face len * B.
  const double B = b->opt.geometry.thickness;
  const double polygonVolume = polygonDomainArea(b->opt.geometry, m, true) * B;
  double fraction = 0, minFraction = 1;
  const auto edges = edgeMap(m);
  std::map<std::pair<int, int>, double> lengthOfPair;
  for (const auto& [key, use] : edges)
    if (use.count == 2)
      lengthOfPair[{std::min(use.triangles[0], use.triangles[1]), std::max(use.triangles[0], use.triangles[1])}] =
          (m.points[key.first] - m.points[key.second]).norm();
  for (int k = 0; k < b->sp.bondCount; ++k) {
    const auto& pair = m.neighbourPairs[k];  // bonds follow the neighbour pairs
    const double f = b->scene.bonds.bonds[b->sp.firstBond + k].area / (lengthOfPair.at({pair[0], pair[1]}) * B);
    fraction += f / b->sp.bondCount;
    minFraction = std::min(minFraction, f);
  }
  EXPECT_GT(minFraction, 0.4);
  std::printf(
      "  %zu bodies, %d bonds, smallest inradius %.3f mm (r = %.3f mm), built in %.2f s;\n"
      "  volume lost to the rounding %.3f %%, bond area / (len B): mean %.3f, smallest %.3f\n",
      b->scene.bodies.size(), b->sp.bondCount, 1e3 * b->sp.minInradius, 1e3 * b->opt.sweepRadius, sec,
      100 * (1 - b->sp.volume / polygonVolume), fraction, minFraction);
}

}  // namespace
