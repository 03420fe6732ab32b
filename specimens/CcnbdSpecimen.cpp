#include "specimens/CcnbdSpecimen.hpp"

#include "scene/BondFactory.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dsem {
namespace {

using Vec2 = Eigen::Vector2d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double inradius(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec2 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
  const double area = 0.5 * cross2(b - a, c - a);
  return 2 * area / ((b - a).norm() + (c - b).norm() + (a - c).norm());
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Undoes everything buildCcnbdSpecimen added, so a failed build leaves the scene
// as it was.
struct SceneRollback {
  Scene& scene;
  std::size_t shapes, materials, bodies, bonds;
  explicit SceneRollback(Scene& s)
      : scene(s),
        shapes(s.shapes.size()),
        materials(s.materials.size()),
        bodies(s.bodies.size()),
        bonds(s.bonds.bonds.size()) {}
  void undo() {
    scene.shapes.resize(shapes);
    scene.materials.resize(materials);
    scene.bodies.resize(bodies);
    scene.force.resize(bodies);
    scene.torque.resize(bodies);
    scene.stiffness.resize(bodies);
    scene.bonds.bonds.resize(bonds);
    scene.invalidate();
  }
};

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

void checkSweepRadius(double r) { ParameterRules("CCNBD specimen").positive("sweep-radius", r, "m; sweep radius r"); }

Specimen buildCcnbdSpecimen(Scene& scene, const SpecimenOptions& o) {
  const DiscGeometry& g = o.geometry;
  const double r = o.sweepRadius;
  checkSweepRadius(r);
  Specimen sp;
  sp.mesh = meshDisc(g, o.mesh);  // validates geometry and mesh options
  const TriangleMesh& m = sp.mesh;

  sp.minInradius = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) sp.minInradius = std::min(sp.minInradius, inradius(m, t));
  // The eroded triangle is the inradius-rho triangle shrunk about its incentre by
  // (1 - r / rho): r <= rho / 2 keeps at least half of every bonded face's length,
  // r <= B / 4 at least half its height.
  if (!(r <= 0.5 * sp.minInradius))
    throw std::invalid_argument("CCNBD specimen: sweep radius r = " + formatNumber(r) +
                                " m is too large for this mesh: it must be at most half the smallest cell "
                                "inradius (" +
                                formatNumber(sp.minInradius) + " m); lower r or targetCells");
  if (!(r <= 0.25 * g.thickness))
    throw std::invalid_argument("CCNBD specimen: sweep radius r = " + formatNumber(r) +
                                " m must be at most a quarter of the thickness B = " + formatNumber(g.thickness) +
                                " m");

  SceneRollback rollback(scene);
  try {
    sp.material = scene.addMaterial(o.material);
    const double zLo = -0.5 * g.thickness, zHi = 0.5 * g.thickness;
    sp.particleBodies.reserve(m.triangles.size());
    sp.volume = 0;
    for (const auto& t : m.triangles) {
      std::vector<Vec3> cell;
      for (double z : {zLo, zHi})
        for (int v : t) cell.emplace_back(m.points[v].x(), m.points[v].y(), z);
      PrincipalFrame frame;
      Shape shape = erodedCellShape(cell, r, &frame);
      sp.volume += shape.volume;
      const int s = scene.addShape(std::move(shape));
      // The shape is stored in its principal frame; this placement puts it back
      // exactly where the cell was.
      sp.particleBodies.push_back(scene.addBody(s, sp.material, frame.centroid, Quat(frame.rotation)));
    }
    sp.firstBond = static_cast<int>(scene.bonds.bonds.size());
    for (const auto& pair : m.neighbourPairs)
      bondSharedFaces(scene, sp.particleBodies[pair[0]], sp.particleBodies[pair[1]]);
    sp.bondCount = static_cast<int>(scene.bonds.bonds.size()) - sp.firstBond;
    if (o.mesh.notch)
      findNotchGauge(g, sp);
    else
      findLateralGauge(sp);
  } catch (...) {
    rollback.undo();
    throw;
  }
  return sp;
}

}  // namespace dsem
