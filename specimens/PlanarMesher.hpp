#pragma once
// The mesher the specimen meshes share (specimens/DiscMesh, specimens/RectangleMesh):
// a polygonal domain filled with random points, triangulated and refined to
// about a target number of cells (docs/design.md section 6). Each specimen
// mesh describes its domain and validates its own inputs; what is done with
// the domain is written once, here. CGAL stays inside PlanarMesher.cpp.
#include "specimens/DiscMesh.hpp"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace dsem {

// A domain as the mesher takes it, in the frame it is meshed in.
struct PlanarDomain {
  // Closed polygons, each a constraint of the triangulation kept as given
  // (their vertices are mesh points): the outline, then each hole's outline.
  // Split at about the nominal cell size, so boundary cells match the others.
  std::vector<std::vector<Eigen::Vector2d>> loops;
  // A point inside each hole: what it reaches without crossing a loop is not meshed.
  std::vector<Eigen::Vector2d> holeSeeds;
  // Darts are drawn uniformly in [-halfExtent.x, halfExtent.x) x [-halfExtent.y,
  // halfExtent.y); admits(p) keeps those inside the domain, clear of its holes.
  Eigen::Vector2d halfExtent = Eigen::Vector2d::Zero();
  std::function<bool(const Eigen::Vector2d&)> admits;
  // m^2: the area the first spacing and the number of darts are reckoned from.
  double area = 0;
};

// Cell size of an area split into `cells` triangles: sqrt(2 A / N), the leg of
// a right isosceles triangle of area A / N (about one edge length).
double nominalCellSize(double area, long cells);

// Pieces a boundary side of `length` is split into at cell size h: the nearest
// count, at least one; the odd variant the nearest odd count, so that the
// side's midpoint falls mid-segment (a gauge there lies on one cell's edge).
int segmentCount(double length, double h);
int oddSegmentCount(double length, double h);

// The closed polygon through `corners`, side k (corners[k] to corners[k + 1])
// split into segments[k] equal pieces.
std::vector<Eigen::Vector2d> splitPolygon(const std::vector<Eigen::Vector2d>& corners,
                                          const std::vector<int>& segments);

// The mesh of `domain` with o.targetCells triangles to within 3 %: darts at
// spacing s from o.seed, a constrained Delaunay triangulation of them and the
// loops, refined by CGAL's Delaunay mesher (smallest angle >= 20.7 deg, edges
// <= 1.6 s), s iterated by secant steps on N ~ 1/s^2; where the count jumps
// over the window, further dart realisations derived from the seed. Numbered
// in o.cellOrder. Deterministic: the seed alone decides the points.
// Throws std::invalid_argument "<owner>: could not reach ..." with `hint` (what
// to change) when no realisation lands within 3 %.
TriangleMesh meshToTargetCount(const PlanarDomain& domain, const DiscMeshOptions& o, const std::string& owner,
                               const std::string& hint);

// The hint where nothing but the count's steps stood in the way.
inline constexpr const char* kCountStepHint =
    "at this size the count moves in steps larger than 3 %: choose another targetCells or seed";

// Every point and the spacing times `factor`: a mesh made at a reference size
// brought to the caller's. A factor of exactly 1 leaves the mesh untouched.
void scaleMesh(TriangleMesh& mesh, double factor);

}  // namespace dsem
