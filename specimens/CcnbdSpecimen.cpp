#include "specimens/CcnbdSpecimen.hpp"

#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsem {
namespace {

using Vec2 = Eigen::Vector2d;

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// CMOD gauge: the triangle edge on the notch face `side` (+1: +normal, -1:
// -normal) nearest the notch centre.
void findNotchGauge(const DiscGeometry& g, Specimen& sp) {
  const NotchFrame f = notchFrame(g);
  const double hw = 0.5 * g.notchWidth, a = g.notchHalfLength;
  const double tol = 1e-9 * g.diameter;
  const TriangleMesh& m = sp.mesh;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    const Vec2 centre = side * hw * f.normal;
    auto onFace = [&](const Vec2& p) {
      return std::abs(p.dot(f.normal) - side * hw) <= tol && std::abs(p.dot(f.axis)) <= a + tol;
    };
    double best = std::numeric_limits<double>::infinity();
    int bestTriangle = -1;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      for (int e = 0; e < 3; ++e) {
        const Vec2& p = m.points[m.triangles[t][e]];
        const Vec2& q = m.points[m.triangles[t][(e + 1) % 3]];
        if (!onFace(p) || !onFace(q)) continue;
        const double d = distanceToSegment(centre, p, q);
        // Ties keep the lower index in the mesher's order, whatever the cell order.
        if (d < best ||
            (d == best && bestTriangle >= 0 && m.mesherIndexOf(static_cast<int>(t)) < m.mesherIndexOf(bestTriangle))) {
          best = d;
          bestTriangle = static_cast<int>(t);
          sp.notchBodies[k] = sp.particleBodies[t];
        }
      }
    if (sp.notchBodies[k] < 0) throw std::logic_error("CCNBD specimen: no mesh edge on a notch face");
    sp.notchPoints[k] = Vec3(centre.x(), centre.y(), 0.0);
  }
}

// The rim points furthest along -x and +x, and a triangle holding each (on
// ties, the lowest index in the mesher's order: the same cell in either cell
// order, though a rim point is a corner of two or three).
void findLateralGauge(Specimen& sp) {
  const TriangleMesh& m = sp.mesh;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    double best = -std::numeric_limits<double>::infinity();
    int bestTriangle = -1;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      for (int v : m.triangles[t]) {
        const double x = side * m.points[v].x();
        if (x > best ||
            (x == best && bestTriangle >= 0 && m.mesherIndexOf(static_cast<int>(t)) < m.mesherIndexOf(bestTriangle))) {
          best = x;
          bestTriangle = static_cast<int>(t);
          sp.lateralBodies[k] = sp.particleBodies[t];
          sp.lateralPoints[k] = Vec3(m.points[v].x(), m.points[v].y(), 0.0);
        }
      }
  }
}

}  // namespace

Specimen buildCcnbdSpecimen(Scene& scene, const SpecimenOptions& o) {
  checkSweepRadius(o.sweepRadius);  // before the mesh: a bad r is refused without meshing
  Specimen sp;
  sp.mesh = meshDisc(o.geometry, o.mesh);  // validates geometry and mesh options
  SceneRollback rollback(scene);
  BondedExtrusion& common = sp;
  common = buildBondedExtrusion(scene, sp.mesh, o.geometry.thickness, o.sweepRadius, o.material);
  if (o.mesh.notch)
    findNotchGauge(o.geometry, sp);
  else
    findLateralGauge(sp);
  rollback.commit();
  return sp;
}

}  // namespace dsem
