#pragma once
// A 2D mesh made into a bonded specimen (docs/design.md section 6): each
// triangle extruded over z in [-B/2, B/2] and eroded by the sweep radius r (one
// body, one shape per triangle), and a bond across every shared face. Adds
// bodies, shapes, one material and bonds to the scene; no engines, no platens.
// The CCNBD disc (specimens/CcnbdSpecimen) and the UCS rectangle
// (specimens/UcsSpecimen) are both built so, and hold this as their common part.
#include "scene/Body.hpp"
#include "specimens/DiscMesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace dsem {

class Scene;

struct BondedExtrusion {
  std::vector<int> particleBodies;  // body of triangle i (one shape each, same index order)
  int material = -1;
  int firstBond = 0;       // the specimen's bonds are scene.bonds.bonds[firstBond, firstBond + bondCount)
  int bondCount = 0;       // one per interior mesh edge, in the order of mesh.neighbourPairs
  double minInradius = 0;  // smallest triangle inradius of the mesh, m
  double volume = 0;       // sum of the particles' volumes, m^3
};

// The sweep radius r > 0 (ParameterError, field "sweep-radius"); owner names the
// specimen in the message. The build also checks it against the mesh and the thickness.
void checkSweepRadius(double r, const std::string& owner = "CCNBD specimen");

// Extrudes `mesh` by `thickness` into prisms eroded by `sweepRadius`, adds
// `material` and bonds every neighbour pair. r must be at most half the
// smallest cell inradius (the erosion keeps at least half of every bonded
// face's length) and a quarter of the thickness (half its height). Throws
// std::invalid_argument, message starting with `owner`, for a bad r or
// material; the scene is unchanged when it throws.
BondedExtrusion buildBondedExtrusion(Scene& scene, const TriangleMesh& mesh, double thickness, double sweepRadius,
                                     const Material& material, const std::string& owner = "CCNBD specimen");

// Undoes, unless committed, everything added to the scene's shapes, materials,
// bodies and bonds since it was made, so that a build that throws leaves the
// scene as it was.
class SceneRollback {
 public:
  explicit SceneRollback(Scene& scene);
  SceneRollback(const SceneRollback&) = delete;
  SceneRollback& operator=(const SceneRollback&) = delete;
  ~SceneRollback();
  void commit() { committed_ = true; }

 private:
  Scene& scene_;
  std::size_t shapes_, materials_, bodies_, bonds_;
  bool committed_ = false;
};

}  // namespace dsem
