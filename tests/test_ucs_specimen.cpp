// The UCS specimen: the rectangle mesher (specimens/RectangleMesh) and the
// extruded, bonded rectangle with its platen rows and gauges
// (specimens/UcsSpecimen), checked against what the geometry alone says: the
// rectangle's area, the cell size h = sqrt(2 A / N) a disc of the matching count
// has, the mesh's interior edges, and point-in-triangle tests for the gauges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scene/Engine.hpp"
#include "scene/Scene.hpp"
#include "specimens/DiscMesh.hpp"
#include "specimens/RectangleMesh.hpp"
#include "specimens/UcsSpecimen.hpp"

namespace {

using dsem::DiscMeshOptions;
using dsem::RectangleGeometry;
using dsem::TriangleMesh;
using dsem::Vec3;
using Vec2 = Eigen::Vector2d;

double triangleArea(const TriangleMesh& m, int t) {
  const auto& tr = m.triangles[t];
  const Vec2 u = m.points[tr[1]] - m.points[tr[0]], v = m.points[tr[2]] - m.points[tr[0]];
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

double meshArea(const TriangleMesh& m) {
  double area = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) area += triangleArea(m, t);
  return area;
}

// The smallest interior angle of any triangle, deg.
double smallestAngleDeg(const TriangleMesh& m) {
  double least = 180;
  for (const auto& tr : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec2 a = m.points[tr[(e + 1) % 3]] - m.points[tr[e]], b = m.points[tr[(e + 2) % 3]] - m.points[tr[e]];
      least = std::min(least, std::acos(a.dot(b) / (a.norm() * b.norm())) * 180 / std::numbers::pi);
    }
  return least;
}

// Edges used by two triangles, each as the pair of those triangles (lower first).
std::vector<std::array<int, 2>> interiorEdges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, std::vector<int>> users;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    for (int e = 0; e < 3; ++e) {
      const int p = m.triangles[t][e], q = m.triangles[t][(e + 1) % 3];
      users[{std::min(p, q), std::max(p, q)}].push_back(t);
    }
  std::vector<std::array<int, 2>> pairs;
  for (const auto& [edge, ts] : users)
    if (ts.size() == 2) pairs.push_back({std::min(ts[0], ts[1]), std::max(ts[0], ts[1])});
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// p in triangle t, written out here: every edge's cross product with p on its left.
bool insideTriangle(const TriangleMesh& m, int t, const Vec2& p, double tol) {
  for (int e = 0; e < 3; ++e) {
    const Vec2 a = m.points[m.triangles[t][e]], b = m.points[m.triangles[t][(e + 1) % 3]];
    const Vec2 d = b - a, r = p - a;
    if (d.x() * r.y() - d.y() * r.x() < -tol * d.norm()) return false;
  }
  return true;
}

TriangleMesh rectangle(int target, std::uint64_t seed = 1, const RectangleGeometry& g = {}) {
  DiscMeshOptions o;
  o.targetCells = target;
  o.seed = seed;
  return dsem::meshRectangle(g, o);
}

// --- RectangleMesh ------------------------------------------------------------

TEST(UcsMesh, AreaIsWidthTimesHeight) {
  for (const RectangleGeometry g : {RectangleGeometry{}, RectangleGeometry{0.054, 0.135, 0.054}})
    for (int target : {300, 1500}) {
      const TriangleMesh m = rectangle(target, 1, g);
      double minArea = INFINITY;
      for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) minArea = std::min(minArea, triangleArea(m, t));
      EXPECT_GT(minArea, 0) << "every triangle counter-clockwise, none degenerate";
      const double exact = g.width * g.height;
      EXPECT_NEAR(meshArea(m), exact, 1e-12 * exact);
      const double tol = 1e-12 * g.height;
      for (const auto& p : m.points) {
        EXPECT_LE(std::abs(p.x()), 0.5 * g.width + tol);
        EXPECT_LE(std::abs(p.y()), 0.5 * g.height + tol);
      }
      EXPECT_EQ(m.rimSegments, 0);
      std::printf("  %g x %g mm, %4zu cells: area %.12g m^2, W H %.12g (rel. %.1e)\n", 1e3 * g.width, 1e3 * g.height,
                  m.triangles.size(), meshArea(m), exact, std::abs(meshArea(m) / exact - 1));
    }
}

TEST(UcsMesh, CellCountWithinThreePercentAndAnglesAtLeast20Deg) {
  for (int target : {100, 500, 1640, 6000})
    for (std::uint64_t seed : {1u, 7u}) {
      const TriangleMesh m = rectangle(target, seed);
      const double n = static_cast<double>(m.triangles.size());
      EXPECT_NEAR(n / target, 1.0, 0.03) << "target " << target << ", seed " << seed;
      const double angle = smallestAngleDeg(m);
      EXPECT_GE(angle, 20.0);
      std::printf("  target %4d seed %llu: %4zu cells (%+.2f %%), spacing %.3f mm, smallest angle %.1f deg\n", target,
                  static_cast<unsigned long long>(seed), m.triangles.size(), 100 * (n / target - 1), 1e3 * m.spacing,
                  angle);
    }
}

TEST(UcsMesh, SameSeedSameMeshOtherSeedOtherMesh) {
  const TriangleMesh a = rectangle(800, 42), b = rectangle(800, 42), c = rectangle(800, 43);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_TRUE(std::equal(a.points.begin(), a.points.end(), b.points.begin()));  // bit for bit
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.neighbourPairs, b.neighbourPairs);
  EXPECT_EQ(a.mesherIndex, b.mesherIndex);
  const bool differ =
      a.points.size() != c.points.size() || !std::equal(a.points.begin(), a.points.end(), c.points.begin());
  EXPECT_TRUE(differ);
  EXPECT_NEAR(static_cast<double>(c.triangles.size()) / 800, 1.0, 0.03);
}

// A rectangle meshed with the count rectangleCellsForDiscCellSize gives has the
// disc's cell size, sqrt(2 A / N) over the areas actually meshed.
TEST(UcsMesh, CellSizeMatchesTheDiscs) {
  for (const bool notch : {true, false}) {
    const dsem::DiscGeometry disc;
    DiscMeshOptions discMesh;
    discMesh.targetCells = 1500;
    discMesh.notch = notch;
    const TriangleMesh d = dsem::meshDisc(disc, discMesh);
    const RectangleGeometry g;
    const long cells = dsem::rectangleCellsForDiscCellSize(g, disc, discMesh);
    const double areaRatio = g.width * g.height / dsem::discArea(disc, notch);
    EXPECT_EQ(cells, std::lround(1500 * areaRatio));
    const TriangleMesh r = rectangle(static_cast<int>(cells));
    const double hDisc = std::sqrt(2 * meshArea(d) / static_cast<double>(d.triangles.size()));
    const double hRect = std::sqrt(2 * meshArea(r) / static_cast<double>(r.triangles.size()));
    EXPECT_NEAR(hRect / hDisc, 1.0, 0.10);
    std::printf("  notch %d: disc %zu cells, h %.4f mm; rectangle target %ld, %zu cells, h %.4f mm (%+.2f %%)\n", notch,
                d.triangles.size(), 1e3 * hDisc, cells, r.triangles.size(), 1e3 * hRect, 100 * (hRect / hDisc - 1));
  }
}

// Each bad input is refused as a ParameterError whose field and message name it.
TEST(UcsMesh, BadInputsThrowParameterErrorNamingTheField) {
  struct Case {
    const char* field;
    RectangleGeometry g;
    int cells;
  };
  const Case cases[] = {
      {"width", {0, 0.075, 0.030}, 500},
      {"width", {NAN, 0.075, 0.030}, 500},
      {"height", {0.030, -0.075, 0.030}, 500},
      {"thickness", {0.030, 0.075, 0}, 500},
      {"thickness", {0.030, 0.075, INFINITY}, 500},
      {"height", {0.030, 0.045, 0.030}, 500},
      {"height", {0.030, 0.100, 0.030}, 500},
      {"particles", {}, 10},
      {"particles", {}, 300001},
  };
  for (const Case& c : cases) {
    DiscMeshOptions o;
    o.targetCells = c.cells;
    try {
      dsem::meshRectangle(c.g, o);
      ADD_FAILURE() << "expected a ParameterError for " << c.field;
    } catch (const dsem::ParameterError& e) {
      EXPECT_EQ(e.field, c.field) << e.what();
      const std::string named = std::string(c.field) == "particles" ? "targetCells" : c.field;
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
      std::printf("    throws: %s\n", e.what());
    }
  }
  // The ISRM range's ends are accepted.
  for (double height : {0.060, 0.090})
    EXPECT_NO_THROW(dsem::validateRectangleInputs({0.030, height, 0.030}, DiscMeshOptions{}));
}

// --- UcsSpecimen --------------------------------------------------------------

struct Built {
  dsem::Scene scene;
  dsem::UcsSpecimen sp;
  dsem::UcsSpecimenOptions opt;
};

std::unique_ptr<Built> build(int target, dsem::CellOrder order = dsem::CellOrder::Hilbert) {
  auto b = std::make_unique<Built>();
  b->opt.mesh.targetCells = target;
  b->opt.mesh.cellOrder = order;
  b->sp = dsem::buildUcsSpecimen(b->scene, b->opt);
  return b;
}

int triangleOf(const dsem::UcsSpecimen& sp, int body) {
  const auto it = std::find(sp.particleBodies.begin(), sp.particleBodies.end(), body);
  return it == sp.particleBodies.end() ? -1 : static_cast<int>(it - sp.particleBodies.begin());
}

TEST(UcsSpecimen, OneBodyPerCellAndABondOnEveryInteriorEdge) {
  const auto b = build(600);
  const auto& m = b->sp.mesh;
  EXPECT_EQ(b->scene.bodies.size(), m.triangles.size());
  EXPECT_EQ(b->sp.particleBodies.size(), m.triangles.size());
  const auto edges = interiorEdges(m);
  EXPECT_EQ(edges, m.neighbourPairs);
  EXPECT_EQ(b->sp.bondCount, static_cast<int>(edges.size()));
  EXPECT_EQ(static_cast<int>(b->scene.bonds.bonds.size()), b->sp.firstBond + b->sp.bondCount);
  // Each bond joins the two bodies of its neighbour pair, in the pairs' order.
  int mismatched = 0;
  for (int k = 0; k < b->sp.bondCount; ++k) {
    const auto& bond = b->scene.bonds.bonds[b->sp.firstBond + k];
    const auto& pair = m.neighbourPairs[k];
    mismatched += bond.body1 == b->sp.particleBodies[pair[0]] && bond.body2 == b->sp.particleBodies[pair[1]] ? 0 : 1;
  }
  EXPECT_EQ(mismatched, 0);
  // Each prism is W H B less its rounding: the volume falls short by well under 1 %.
  const auto& g = b->opt.geometry;
  const double box = g.width * g.height * g.thickness;
  EXPECT_LT(b->sp.volume, box);
  EXPECT_GT(b->sp.volume, 0.99 * box);
  std::printf("  %zu bodies, %d bonds = %zu interior edges, volume %.4f %% of W H B\n", b->scene.bodies.size(),
              b->sp.bondCount, edges.size(), 100 * b->sp.volume / box);
}

TEST(UcsSpecimen, PlatenRowsAreTheCellsWithAnEdgeOnTheirFace) {
  const auto b = build(600);
  const auto& m = b->sp.mesh;
  const auto& g = b->opt.geometry;
  const double tol = 1e-12 * g.height;
  for (const auto& [bodies, level] :
       {std::pair{&b->sp.topBodies, 0.5 * g.height}, {&b->sp.bottomBodies, -0.5 * g.height}}) {
    ASSERT_FALSE(bodies->empty());
    // The row's edges on the face cover the whole width, once.
    double covered = 0;
    for (int body : *bodies) {
      const int t = triangleOf(b->sp, body);
      ASSERT_GE(t, 0);
      for (int e = 0; e < 3; ++e) {
        const Vec2 p = m.points[m.triangles[t][e]], q = m.points[m.triangles[t][(e + 1) % 3]];
        if (std::abs(p.y() - level) <= tol && std::abs(q.y() - level) <= tol) covered += (q - p).norm();
      }
    }
    EXPECT_NEAR(covered, g.width, 1e-12);
    std::printf("  face y = %+.4f m: %zu bodies, their edges cover %.9f m of W = %.3f m\n", level, bodies->size(),
                covered, g.width);
  }
}

TEST(UcsSpecimen, GaugePointsLieInTheirBodiesCells) {
  const auto b = build(600);
  const auto& sp = b->sp;
  const auto& g = b->opt.geometry;
  const Vec3 axial[2] = {{0, -0.25 * g.height, 0}, {0, 0.25 * g.height, 0}};
  const Vec3 lateral[2] = {{-0.5 * g.width, 0, 0}, {0.5 * g.width, 0, 0}};
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(sp.axialPoints[k], axial[k]);
    EXPECT_EQ(sp.lateralPoints[k], lateral[k]);
    for (const auto& [body, point] : {std::pair{sp.axialBodies[k], axial[k]}, {sp.lateralBodies[k], lateral[k]}}) {
      const int t = triangleOf(sp, body);
      ASSERT_GE(t, 0) << "gauge body " << body << " is not a particle";
      EXPECT_TRUE(insideTriangle(sp.mesh, t, point.head<2>(), 1e-12)) << "gauge point outside its body's cell";
    }
  }
  // The lateral points are on the side faces: their cells are boundary cells
  // of the matching side, the axial ones interior to the rectangle.
  EXPECT_LT(b->scene.bodies[sp.lateralBodies[0]].position.x(), 0);
  EXPECT_GT(b->scene.bodies[sp.lateralBodies[1]].position.x(), 0);
  EXPECT_NE(sp.axialBodies[0], sp.axialBodies[1]);
}

// The gauges and rows hang on the same cells in either cell order.
TEST(UcsSpecimen, GaugeCellsAreTheSameInEitherCellOrder) {
  const auto h = build(500, dsem::CellOrder::Hilbert), m = build(500, dsem::CellOrder::Mesher);
  auto position = [](const Built& b, int body) { return b.scene.bodies[body].position; };
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(position(*h, h->sp.axialBodies[k]), position(*m, m->sp.axialBodies[k]));
    EXPECT_EQ(position(*h, h->sp.lateralBodies[k]), position(*m, m->sp.lateralBodies[k]));
  }
  EXPECT_EQ(h->sp.topBodies.size(), m->sp.topBodies.size());
  EXPECT_EQ(h->sp.bottomBodies.size(), m->sp.bottomBodies.size());
}

TEST(UcsSpecimen, BadInputsThrowAndLeaveTheSceneUnchanged) {
  auto attempt = [](auto edit, const std::string& text) {
    dsem::Scene scene;
    dsem::UcsSpecimenOptions o;
    o.mesh.targetCells = 300;
    edit(o);
    try {
      dsem::buildUcsSpecimen(scene, o);
      ADD_FAILURE() << "expected std::invalid_argument mentioning \"" << text << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message: " << e.what();
      std::printf("    throws: %s\n", e.what());
    }
    EXPECT_TRUE(scene.bodies.empty() && scene.shapes.empty() && scene.materials.empty() && scene.bonds.bonds.empty() &&
                scene.force.empty())
        << "a failed build must leave the scene as it was";
  };
  attempt([](dsem::UcsSpecimenOptions& o) { o.sweepRadius = 0; }, "UCS specimen: sweep-radius");
  attempt([](dsem::UcsSpecimenOptions& o) { o.sweepRadius = 1e-3; }, "half the smallest cell inradius");
  attempt(
      [](dsem::UcsSpecimenOptions& o) {
        o.geometry.thickness = 1e-4;
        o.sweepRadius = 3e-5;
      },
      "quarter of the thickness");
  attempt([](dsem::UcsSpecimenOptions& o) { o.geometry.width = -1; }, "width");
  attempt([](dsem::UcsSpecimenOptions& o) { o.material.density = 0; }, "density");
}

}  // namespace
