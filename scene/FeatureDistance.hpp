#pragma once
// Closest points of one feature pair, read from the world geometry cache.
// onFirst lies on body1's feature, onSecond on body2's. Vertex-face pairs read
// the face's world normal: under a planar ContactLaw, between rebuilds, only
// the bodies of pairs that keep the 3D kernels have theirs turned each step
// (WorldGeometry::normalsEachStep; refreshNormals or updatePositions first).
#include "scene/Contact.hpp"
#include "scene/Distance.hpp"
#include "scene/WorldGeometry.hpp"

#include <cmath>
#include <utility>

namespace dsem {

inline ClosestPoints vertexFaceClosest(const WorldGeometry& g, int vertex, int face) {
  const int c0 = g.faceCornerBegin[face];
  const int count = g.faceCornerBegin[face + 1] - c0;
  const int* corner = g.faceCorner.data() + c0;
  return vertexFace(
      g.vertex[vertex], [&](int k) -> const Vec3& { return g.vertex[corner[k]]; }, count, g.normal[face]);
}

// Cheap lower bounds of the feature distance: false means "cannot be closer than
// reach", so the full kernel can be skipped. Vertex–face: distance to the face's
// plane; edge–edge: distance of the midpoints less both half lengths.
inline bool featuresMayTouch(const WorldGeometry& g, FeatureKind kind, int first, int second, double reach) {
  switch (kind) {
    case FeatureKind::VertexFace:
      return std::abs((g.vertex[first] - g.vertex[g.faceCorner[g.faceCornerBegin[second]]]).dot(g.normal[second])) <
             reach;
    case FeatureKind::FaceVertex:
      return std::abs((g.vertex[second] - g.vertex[g.faceCorner[g.faceCornerBegin[first]]]).dot(g.normal[first])) <
             reach;
    case FeatureKind::EdgeEdge:
    default: {
      const auto& a = g.edge[first];
      const auto& b = g.edge[second];
      const Vec3 gap = (g.vertex[a[0]] + g.vertex[a[1]]) - (g.vertex[b[0]] + g.vertex[b[1]]);
      const double limit = reach + g.edgeHalfLength[first] + g.edgeHalfLength[second];
      return 0.25 * gap.squaredNorm() < limit * limit;
    }
  }
}

inline ClosestPoints featureClosestPoints(const WorldGeometry& g, FeatureKind kind, int first, int second) {
  switch (kind) {
    case FeatureKind::VertexFace:
      return vertexFaceClosest(g, first, second);
    case FeatureKind::FaceVertex: {
      ClosestPoints c = vertexFaceClosest(g, second, first);
      std::swap(c.onFirst, c.onSecond);
      return c;
    }
    case FeatureKind::EdgeEdge:
    default: {
      const auto& a = g.edge[first];
      const auto& b = g.edge[second];
      return segmentSegment(g.vertex[a[0]], g.vertex[a[1]], g.vertex[b[0]], g.vertex[b[1]]);
    }
  }
}

}  // namespace dsem
