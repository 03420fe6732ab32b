#pragma once
// The uniaxial compression (UCS) specimen: the rectangle's mesh
// (specimens/RectangleMesh) extruded by B into bonded sphero-prisms, as the
// CCNBD disc is (specimens/BondedExtrusion), with the bodies the platens load
// and the material points of two strain gauges. Adds bodies, shapes, one
// material and bonds to the scene; no engines, no platens: the caller adds those.
#include "scene/Body.hpp"
#include "specimens/BondedExtrusion.hpp"
#include "specimens/RectangleMesh.hpp"

#include <array>
#include <vector>

namespace dsem {

class Scene;

struct UcsSpecimenOptions {
  RectangleGeometry geometry;
  // Its notch flag is ignored. rectangleCellsForDiscCellSize() gives the count
  // whose cells are the size of a disc's.
  DiscMeshOptions mesh;
  double sweepRadius = 5e-5;  // r, m: as SpecimenOptions::sweepRadius, with the same checks
  Material material;
};

// particleBodies, material, bonds, minInradius and volume: BondedExtrusion.
struct UcsSpecimen : BondedExtrusion {
  TriangleMesh mesh;  // the 2D mesh the particles come from, specimen frame
  // The bodies with a cell edge on the top face (y = +H/2) and on the bottom
  // face (y = -H/2), in body order: those a flat platen touches at zero overlap
  // (a cell with only a corner there is eroded away from the face).
  std::vector<int> topBodies, bottomBodies;
  // Axial gauge: the material points (0, -H/4, 0) (index 0) and (0, +H/4, 0)
  // (index 1) on the centre line, each with the body whose cell holds it (on a
  // shared edge, the lower index in the mesher's order). Their separation change
  // over H/2 is the axial strain.
  std::array<int, 2> axialBodies{-1, -1};
  std::array<Vec3, 2> axialPoints{Vec3::Zero(), Vec3::Zero()};
  // Lateral gauge: the points (-W/2, 0, 0) (index 0) and (+W/2, 0, 0) (index 1)
  // of the side faces, each mid-edge of one boundary cell, and that cell's body.
  // Their separation change over W is the lateral strain.
  std::array<int, 2> lateralBodies{-1, -1};
  std::array<Vec3, 2> lateralPoints{Vec3::Zero(), Vec3::Zero()};
};

// Throws std::invalid_argument (a ParameterError naming the input where one
// input is at fault) for bad geometry, mesh options, sweep radius or material;
// the scene is unchanged when it throws.
UcsSpecimen buildUcsSpecimen(Scene& scene, const UcsSpecimenOptions& options);

}  // namespace dsem
