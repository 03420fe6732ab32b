#pragma once
// Ways to make a Shape. All return shapes already moved to their principal frame;
// `frame` (optional) receives the placement that puts the shape back where the
// input geometry was (body position = frame.centroid, orientation = frame.rotation).
#include "scene/Shape.hpp"

namespace dsem {

// Core = convex hull of the points (CGAL), coplanar hull triangles merged into
// polygonal faces; then dilated by sweepRadius.
Shape convexHullShape(const std::vector<Vec3>& points, double sweepRadius, PrincipalFrame* frame = nullptr);

// A convex cell (given by its vertices) eroded by sweepRadius: every face plane
// moves inwards by r, the core is the intersection of the moved half-spaces, and
// dilating it by r gives back the cell with rounded edges. Neighbouring cells then
// touch along their shared faces at zero overlap.
Shape erodedCellShape(const std::vector<Vec3>& cellVertices, double sweepRadius, PrincipalFrame* frame = nullptr);

// Box whose core has the given half extents (the sphero-box is larger by r).
Shape boxShape(const Vec3& coreHalfExtents, double sweepRadius);

// Extruded triangle: a prism with the triangle (z = 0) as base and height h along +z.
Shape triangularPrismShape(const Vec3& a, const Vec3& b, const Vec3& c, double height, double sweepRadius,
                           PrincipalFrame* frame = nullptr);

}  // namespace dsem
