#include "specimens/BondedExtrusion.hpp"

#include "scene/BondFactory.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "scene/PlanarDistance.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace dsem {
namespace {

double inradius(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec2 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
  const double area = 0.5 * cross2(b - a, c - a);
  return 2 * area / ((b - a).norm() + (c - b).norm() + (a - c).norm());
}

// The eroded triangle is the inradius-rho triangle shrunk about its incentre by
// (1 - r / rho): r <= rho / 2 keeps at least half of every bonded face's length,
// r <= B / 4 at least half its height.
void checkSweepRadiusFits(double r, double minInradius, double thickness, const std::string& owner) {
  if (!(r <= 0.5 * minInradius))
    throw std::invalid_argument(owner + ": sweep radius r = " + formatNumber(r) +
                                " m is too large for this mesh: it must be at most half the smallest cell "
                                "inradius (" +
                                formatNumber(minInradius) + " m); lower r or targetCells");
  if (!(r <= 0.25 * thickness))
    throw std::invalid_argument(owner + ": sweep radius r = " + formatNumber(r) +
                                " m must be at most a quarter of the thickness B = " + formatNumber(thickness) + " m");
}

// One eroded prism per triangle, in the triangles' order.
void addPrisms(Scene& scene, const TriangleMesh& m, double thickness, double r, BondedExtrusion& out) {
  const double zLo = -0.5 * thickness, zHi = 0.5 * thickness;
  out.particleBodies.reserve(m.triangles.size());
  out.volume = 0;
  for (const auto& t : m.triangles) {
    std::vector<Vec3> cell;
    for (double z : {zLo, zHi})
      for (int v : t) cell.emplace_back(m.points[v].x(), m.points[v].y(), z);
    PrincipalFrame frame;
    Shape shape = erodedCellShape(cell, r, &frame);
    out.volume += shape.volume;
    const int s = scene.addShape(std::move(shape));
    // The shape is stored in its principal frame; this placement puts it back
    // exactly where the cell was.
    out.particleBodies.push_back(scene.addBody(s, out.material, frame.centroid, Quat(frame.rotation)));
  }
}

}  // namespace

void checkSweepRadius(double r, const std::string& owner) {
  ParameterRules(owner).positive("sweep-radius", r, "m; sweep radius r");
}

BondedExtrusion buildBondedExtrusion(Scene& scene, const TriangleMesh& m, double thickness, double r,
                                     const Material& material, const std::string& owner) {
  checkSweepRadius(r, owner);
  BondedExtrusion out;
  out.minInradius = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) out.minInradius = std::min(out.minInradius, inradius(m, t));
  checkSweepRadiusFits(r, out.minInradius, thickness, owner);

  SceneRollback rollback(scene);
  out.material = scene.addMaterial(material);
  addPrisms(scene, m, thickness, r, out);
  out.firstBond = static_cast<int>(scene.bonds.bonds.size());
  for (const auto& pair : m.neighbourPairs)
    bondSharedFaces(scene, out.particleBodies[pair[0]], out.particleBodies[pair[1]]);
  out.bondCount = static_cast<int>(scene.bonds.bonds.size()) - out.firstBond;
  rollback.commit();
  return out;
}

SceneRollback::SceneRollback(Scene& s)
    : scene_(s),
      shapes_(s.shapes.size()),
      materials_(s.materials.size()),
      bodies_(s.bodies.size()),
      bonds_(s.bonds.bonds.size()) {}

SceneRollback::~SceneRollback() {
  if (committed_) return;
  scene_.shapes.resize(shapes_);
  scene_.materials.resize(materials_);
  scene_.bodies.resize(bodies_);
  scene_.force.resize(bodies_);
  scene_.torque.resize(bodies_);
  scene_.stiffness.resize(bodies_);
  scene_.bonds.bonds.resize(bonds_);
  scene_.invalidate();
}

}  // namespace dsem
