#pragma once
// 2D mesh of the rectangle a uniaxial compression (UCS) specimen is extruded
// from: the disc's mesher (specimens/PlanarMesher) on a rectangle, so that a
// UCS specimen and a CCNBD disc of the same cell size are the same material.
#include "specimens/DiscMesh.hpp"

namespace dsem {

// Frame: origin at the centre, y the loading axis (the height), z the thickness
// (the 2D mesh lies in the x-y plane). SI units. The defaults are 2.5 : 1, inside
// the ISRM's range for the height to the width.
struct RectangleGeometry {
  double width = 0.030;      // m, along x
  double height = 0.075;     // m, along y
  double thickness = 0.030;  // m, along z (used by the specimen builder, validated here)
};

// ParameterError naming the input ("width", "height", "thickness", "particles")
// and its rule: each size > 0, height / width in [2, 3] (the ISRM's slenderness,
// reported under "height"), the target count in range.
void validateRectangleInputs(const RectangleGeometry& g, const DiscMeshOptions& o);

// The mesh, made as meshDisc makes the disc's (o.notch is ignored: a rectangle
// has none): darts from o.seed, the four sides split at the nominal cell size
// h = sqrt(2 W H / N), each vertical side into an odd number of pieces so that
// its midpoint (the lateral gauge) is mid-edge of one cell; the same refinement,
// count tolerance (3 %) and cell order. Deterministic from the seed. Built for
// the rectangle scaled to the reference width 0.030 m (the default, where the
// factor is exactly 1) and scaled back, so rectangles that differ only in size
// get the same triangles. rimSegments is 0.
TriangleMesh meshRectangle(const RectangleGeometry& g, const DiscMeshOptions& o);

// The target count that gives the rectangle the nominal cell size of a disc
// meshed with `disc` (targetCells and notch read): h = sqrt(2 A / N) alike, so
// N_rect = N_disc A_rect / A_disc with A_disc = discArea(). Rounded to the
// nearest; not range-checked (meshRectangle checks it).
long rectangleCellsForDiscCellSize(const RectangleGeometry& rectangle, const DiscGeometry& discGeometry,
                                   const DiscMeshOptions& disc);

}  // namespace dsem
