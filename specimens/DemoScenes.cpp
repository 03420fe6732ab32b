#include "specimens/DemoScenes.hpp"

#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/ShapeBuilder.hpp"

#include <cmath>
#include <random>

namespace dsem {
namespace {

Quat randomOrientation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

void standardEngines(Scene& scene, const Vec3& gravity) {
  scene.addEngine<ForceResetter>();
  scene.addEngine<Collider>();
  scene.addEngine<ContactLaw>();
  auto& newton = scene.addEngine<NewtonIntegrator>();
  newton.gravity = gravity;
}

}  // namespace

int buildDropScene(Scene& scene, const DropSceneOptions& o) {
  if (o.bodies < 1) throw std::invalid_argument("demo needs at least one body");
  if (!(o.sweepRadius > 0 && o.sweepRadius < 0.25 * o.particleSize))
    throw std::invalid_argument("demo sweep radius must be in (0, particle size / 4)");
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pointCount(6, 12);
  const int mat = scene.addMaterial(o.material);
  const double core = 0.5 * o.particleSize - o.sweepRadius;
  const int side = static_cast<int>(std::ceil(std::sqrt(o.bodies / 6.0)));
  const double spacing = 1.3 * o.particleSize;
  const double plateTop = 0;
  for (int k = 0; k < o.bodies; ++k) {
    std::vector<Vec3> pts;
    const int np = pointCount(rng);
    while (static_cast<int>(pts.size()) < np) {
      const Vec3 p(u(rng), u(rng), u(rng));
      if (p.norm() <= 1 && p.norm() > 0.5) pts.push_back(core * p);
    }
    const int shape = scene.addShape(convexHullShape(pts, o.sweepRadius));
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const Vec3 pos((ix - 0.5 * (side - 1)) * spacing + 0.1 * spacing * u(rng),
                   (iy - 0.5 * (side - 1)) * spacing + 0.1 * spacing * u(rng), plateTop + (iz + 1.0) * spacing);
    scene.addBody(shape, mat, pos, randomOrientation(rng));
  }
  // A bin: the plate and four low walls, all fixed, so nothing rolls off.
  const double half = 0.5 * side * spacing + 2 * o.particleSize;
  const double thick = 0.005;
  const int layers = (o.bodies + side * side - 1) / (side * side);
  const double wallHalfHeight = 0.5 * (layers + 1) * spacing;
  const int plateShape = scene.addShape(boxShape(Vec3(half + 2 * thick, half + 2 * thick, thick), o.sweepRadius));
  const int plate = scene.addBody(plateShape, mat, Vec3(0, 0, plateTop - thick - o.sweepRadius));
  scene.bodies[plate].fixedDofs = kDofAll;
  const int wallX = scene.addShape(boxShape(Vec3(thick, half, wallHalfHeight), o.sweepRadius));
  const int wallY = scene.addShape(boxShape(Vec3(half, thick, wallHalfHeight), o.sweepRadius));
  const double offset = half + thick + o.sweepRadius;
  for (int sgn : {-1, 1}) {
    scene.addBody(wallX, mat, Vec3(sgn * offset, 0, plateTop + wallHalfHeight));
    scene.addBody(wallY, mat, Vec3(0, sgn * offset, plateTop + wallHalfHeight));
  }
  for (std::size_t i = plate; i < scene.bodies.size(); ++i) scene.bodies[i].fixedDofs = kDofAll;
  standardEngines(scene, Vec3(0, 0, -9.81));
  return plate;
}

void buildDensePacking(Scene& scene, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double r = 0.0005, half = 0.0045;        // sphero-cube of 10 mm
  const double spacing = 2 * (half + r) - 1e-7;  // 0.1 um overlap: in contact, near rest
  const int mat = scene.addMaterial(Material{2650, 1e7, 1e7, 0.2, 0.3});
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  const int shape = scene.addShape(boxShape(Vec3::Constant(half), r));
  for (int k = 0; k < n; ++k) {
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const Vec3 tilt(u(rng), u(rng), u(rng));
    const Quat q(Eigen::AngleAxisd(1e-6, tilt.normalized()));  // breaks exact alignment, overlap stays ~0.1 um
    scene.addBody(shape, mat, Vec3(ix, iy, iz) * spacing, q);
  }
  standardEngines(scene, Vec3::Zero());
}

}  // namespace dsem
