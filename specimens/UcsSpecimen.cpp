#include "specimens/UcsSpecimen.hpp"

#include "scene/Scene.hpp"
#include "scene/PlanarDistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsem {
namespace {

constexpr const char* kSpecimenOwner = "UCS specimen";

// The least barycentric coordinate of p in triangle t: >= 0 when p is inside
// or on it, the more negative the further outside.
double leastBarycentric(const TriangleMesh& m, int t, const Vec2& p) {
  const auto& tri = m.triangles[t];
  const Vec2 &a = m.points[tri[0]], &b = m.points[tri[1]], &c = m.points[tri[2]];
  const double area = cross2(b - a, c - a);
  return std::min({cross2(b - p, c - p), cross2(c - p, a - p), cross2(a - p, b - p)}) / area;
}

// The cell p is deepest inside. A point on a shared edge is as deep in both
// cells: the lower index in the mesher's order wins, the same cell in either
// cell order.
int cellHolding(const TriangleMesh& m, const Vec2& p) {
  double best = -std::numeric_limits<double>::infinity();
  int bestTriangle = -1;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const double depth = leastBarycentric(m, t, p);
    if (depth > best || (depth == best && bestTriangle >= 0 && m.mesherIndexOf(t) < m.mesherIndexOf(bestTriangle))) {
      best = depth;
      bestTriangle = t;
    }
  }
  if (!(best >= -1e-9)) throw std::logic_error("UCS specimen: no cell holds a gauge point");
  return bestTriangle;
}

// A pair of gauge points, each a material point of the body whose cell holds it.
void placeGauge(const UcsSpecimen& sp, const std::array<Vec2, 2>& points, std::array<int, 2>& bodies,
                std::array<Vec3, 2>& worldPoints) {
  for (int k = 0; k < 2; ++k) {
    bodies[k] = sp.particleBodies[cellHolding(sp.mesh, points[k])];
    worldPoints[k] = Vec3(points[k].x(), points[k].y(), 0.0);
  }
}

// The bodies whose cell has an edge on the line y = level.
std::vector<int> bodiesOnFace(const UcsSpecimen& sp, double level, double tolerance) {
  const TriangleMesh& m = sp.mesh;
  auto on = [&](int v) { return std::abs(m.points[v].y() - level) <= tolerance; };
  std::vector<int> bodies;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const int corners = static_cast<int>(on(tri[0])) + on(tri[1]) + on(tri[2]);
    if (corners >= 2) bodies.push_back(sp.particleBodies[t]);
  }
  std::sort(bodies.begin(), bodies.end());
  return bodies;
}

}  // namespace

UcsSpecimen buildUcsSpecimen(Scene& scene, const UcsSpecimenOptions& o) {
  const RectangleGeometry& g = o.geometry;
  checkSweepRadius(o.sweepRadius, kSpecimenOwner);  // before the mesh: a bad r is refused without meshing
  UcsSpecimen sp;
  sp.mesh = meshRectangle(g, o.mesh);  // validates geometry and mesh options
  SceneRollback rollback(scene);
  BondedExtrusion& common = sp;
  common = buildBondedExtrusion(scene, sp.mesh, g.thickness, o.sweepRadius, o.material, kSpecimenOwner);
  const double hw = 0.5 * g.width, hh = 0.5 * g.height;
  // The mesh is scaled from its reference size: the faces are where they are to rounding.
  const double tolerance = 1e-9 * g.height;
  sp.topBodies = bodiesOnFace(sp, hh, tolerance);
  sp.bottomBodies = bodiesOnFace(sp, -hh, tolerance);
  placeGauge(sp, {Vec2(0, -0.5 * hh), Vec2(0, 0.5 * hh)}, sp.axialBodies, sp.axialPoints);
  placeGauge(sp, {Vec2(-hw, 0), Vec2(hw, 0)}, sp.lateralBodies, sp.lateralPoints);
  rollback.commit();
  return sp;
}

}  // namespace dsem
