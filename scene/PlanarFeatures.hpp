#pragma once
// Feature pairs of extruded bodies in planar motion, reduced to two dimensions.
//
// An extruded body (a CCNBD prism, a platen) has every core vertex on one of two
// z levels; its edges are vertical (both ends over one point of the plane) or
// level, its faces vertical sides or level caps. Motion in x, y and about z keeps
// all of that, so a feature pair whose features share a z (a vertex and a side
// face it faces, a vertex on a cap's level, two level edges on one level, a
// vertical edge and anything it spans) has its closest points over the same
// points of the plane at every step: the distance is that of the features seen
// from above. In order of how often a CCNBD disc lists them:
//
//   level edge - level edge on one level      segment - segment
//   vertex - side face, vertical - level edge point - segment (either way round)
//   vertex - cap on its level                 point - boundary of the cap
//   vertical edge - vertical edge             point - point
//
// Anything else (bodies that are not extruded, features on different levels) is
// `General` and keeps its 3D kernel. One difference is left on purpose: a vertex
// inside a cap on its own level (two bodies interpenetrating through their
// caps) is at distance zero here and does not touch, where the 3D kernel finds
// a few ulps and counts it; side-face pairs of such bodies are deep enough to
// stop the run by then (ContactLaw's interpenetration guard). The classification is made once per
// contact list; the contact law's planar mode (ContactLaw::planar) uses it.
#include "scene/Contact.hpp"
#include "scene/PlanarDistance.hpp"
#include "scene/WorldGeometry.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace dsem {

class Scene;

enum class PlanarKind : std::uint8_t {
  General = 0,     // the 3D kernel
  PointSegment,    // vertex v[0] of body1, segment v[1]-v[2] of body2
  SegmentPoint,    // segment v[0]-v[1] of body1, vertex v[2] of body2
  PointPoint,      // v[0] of body1, v[1] of body2
  SegmentSegment,  // v[0]-v[1] of body1, v[2]-v[3] of body2
  PointCap,        // vertex v[0] of body1, the boundary of level face v[1] of body2
  CapPoint,        // the boundary of level face v[0] of body1, vertex v[1] of body2
  Twin,            // the same problem in the plane as pair v[0] of its contact (see below)
};

// Twins: a vertex against a side face and the vertical edge through that vertex
// against a level edge of the side are one problem in the plane, a point of the
// same column against the same segment, so the same closest points, force and
// spring. The contact law measures and loads the first of such a set once, with
// the weight of all, and gives the others its spring (PlanarFeatures::mergeTwins).
struct PlanarPair {
  PlanarKind kind = PlanarKind::General;
  std::uint8_t weight = 1;  // the feature pairs this one stands for, twins and mirror images included
  int v[4] = {0, 0, 0, 0};  // global vertex indices (a face index where said above)
};

// Which features of which bodies are extruded, from the world geometry.
class PlanarFeatures {
 public:
  // Classifies every body from scene.geometry as it stands (current positions).
  void classify(const Scene& scene);
  // The reduction of one listed feature pair (General when there is none).
  PlanarPair reduce(const WorldGeometry& g, const FeaturePair& pair) const;
  // Marks the twins among the reduced pairs of one contact (`pairs` and
  // `reduced` of equal length): the first of a set keeps its kind and takes the
  // weight of all, the others become Twin with v[0] its index in the contact.
  // Returns how many became twins.
  int mergeTwins(const FeaturePair* pairs, PlanarPair* reduced, int count) const;
  // How many bodies are extruded; the rest keep the 3D kernels.
  int extrudedBodies() const { return extrudedBodies_; }
  std::size_t classifiedBodies() const { return bodyExtruded_.size(); }

 private:
  struct Range {
    double low, high;
  };
  std::vector<char> bodyExtruded_;
  std::vector<Range> edgeZ_;                     // per edge: z range
  std::vector<char> edgeVertical_;               // per edge
  std::vector<Range> faceZ_;                     // per face: z range
  std::vector<std::array<int, 2>> sideCorners_;  // per side face: its two top corners, in face order
  std::vector<double> tolerance_;                // per body
  std::vector<int> column_;                      // per vertex: the lower vertex index of its vertical edge, else itself
  int extrudedBodies_ = 0;
};

// The reduction of a whole contact list, one PlanarPair per listed pair, with
// the listed weights and, when mergeTwins, the twins marked (each set keeps
// the spring the Collider carried over to one of them). `reduced` and
// `twins` return how many pairs reduced to the plane and how many are twins.
// The quasi-static solver reads the list through it; the contact law reduces
// contact by contact (below).
void reduceContactList(const PlanarFeatures& features, const WorldGeometry& g, ContactList& list,
                       std::vector<PlanarPair>& out, bool mergeTwins, long& reduced, long& twins);
// The same in parts, for a reduction that keeps no list of its own (the
// contact law's planar slots): startReduction once, then reduceContact for
// each contact, which writes its pairCount reduced pairs to `out` and
// returns how many reduced to the plane and how many are twins.
struct PlanarReduction {
  int reduced = 0, twins = 0;
};
void startReduction(ContactList& list, bool mergeTwins);
PlanarReduction reduceContact(const PlanarFeatures& features, const WorldGeometry& g, ContactList& list,
                              const Contact& c, PlanarPair* out, bool mergeTwins);

// Closest points (in the plane) of a reduced pair of kind `kind` on vertices
// (or faces) `v` (PlanarPair::v); not for General pairs, nor for the contact
// law's cap slots, whose `v` is writeCapSlot's (capSlotClosestPoints, below).
[[gnu::always_inline]] inline ClosestPoints2 planarClosestPoints(const WorldGeometry& g, PlanarKind kind,
                                                                 const int* v) {
  auto xy = [&](int i) -> Vec2 { return g.vertex[i].head<2>(); };
  ClosestPoints2 cp;
  switch (kind) {
    case PlanarKind::PointSegment: {
      const Vec2 p = xy(v[0]);
      cp = {p, closestOnSegment2(p, xy(v[1]), xy(v[2])), 0};
      break;
    }
    case PlanarKind::SegmentPoint: {
      const Vec2 p = xy(v[2]);
      cp = {closestOnSegment2(p, xy(v[0]), xy(v[1])), p, 0};
      break;
    }
    case PlanarKind::PointPoint:
      cp = {xy(v[0]), xy(v[1]), 0};
      break;
    case PlanarKind::SegmentSegment:
      return segmentSegment2(xy(v[0]), xy(v[1]), xy(v[2]), xy(v[3]));
    case PlanarKind::PointCap:
    case PlanarKind::CapPoint:
    default: {  // General and Twin pairs never come here (the contact law sorts them out)
      const bool capFirst = kind == PlanarKind::CapPoint;
      const int face = capFirst ? v[0] : v[1];
      const int* corner = g.faceCorner.data() + g.faceCornerBegin[face];
      const int corners = g.faceCornerBegin[face + 1] - g.faceCornerBegin[face];
      cp = pointOnLevelFace2(
          xy(capFirst ? v[1] : v[0]), [&](int c) -> Vec2 { return xy(corner[c]); }, corners,
          g.normal[face].z() > 0 ? 1.0 : -1.0);
      if (capFirst) std::swap(cp.onFirst, cp.onSecond);
      return cp;
    }
  }
  cp.squaredDistance = (cp.onSecond - cp.onFirst).squaredNorm();
  return cp;
}

[[gnu::always_inline]] inline ClosestPoints2 planarClosestPoints(const WorldGeometry& g, const PlanarPair& pl) {
  return planarClosestPoints(g, pl.kind, pl.v);
}

// A cap pair (PointCap, CapPoint) in a form with no indirection, for the
// contact law's slots (ContactLaw.hpp, PlanarSlot): `v` gets the point's
// vertex, then a triangular face's three corners in face order, the first
// bitwise negated (~) when the face looks down (normal z <= 0); a face of
// any other corner count keeps its index, followed by -1. The cap kernel
// finds a face's corners through its corner list, three reads one after
// the other, and its orientation from the normal at every step; the
// orientation is taken once here: in planar motion a level face turns about
// z only, and its normal's z keeps its sign.
inline void writeCapSlot(const WorldGeometry& g, const PlanarPair& pl, int* v) {
  const bool capFirst = pl.kind == PlanarKind::CapPoint;
  const int face = capFirst ? pl.v[0] : pl.v[1], point = capFirst ? pl.v[1] : pl.v[0];
  const int begin = g.faceCornerBegin[face], corners = g.faceCornerBegin[face + 1] - begin;
  if (corners == 3) {
    const int* corner = g.faceCorner.data() + begin;
    const bool up = g.normal[face].z() > 0;
    v[0] = point, v[1] = up ? corner[0] : ~corner[0], v[2] = corner[1], v[3] = corner[2];
  } else {
    v[0] = point, v[1] = face, v[2] = -1, v[3] = 0;
  }
}

// planarClosestPoints of a cap pair from writeCapSlot's `v`: the same
// corners in the same order with the same orientation, so the same bits
// (tested).
[[gnu::always_inline]] inline ClosestPoints2 capSlotClosestPoints(const WorldGeometry& g, PlanarKind kind,
                                                                  const int* v) {
  auto xy = [&](int i) -> Vec2 { return g.vertex[i].head<2>(); };
  ClosestPoints2 cp;
  if (v[2] >= 0) {
    const int corner[3] = {v[1] >= 0 ? v[1] : ~v[1], v[2], v[3]};
    cp = pointOnLevelFace2(
        xy(v[0]), [&](int c) -> Vec2 { return xy(corner[c]); }, 3, v[1] >= 0 ? 1.0 : -1.0);
  } else {
    const int face = v[1];
    const int* corner = g.faceCorner.data() + g.faceCornerBegin[face];
    cp = pointOnLevelFace2(
        xy(v[0]), [&](int c) -> Vec2 { return xy(corner[c]); }, g.faceCornerBegin[face + 1] - g.faceCornerBegin[face],
        g.normal[face].z() > 0 ? 1.0 : -1.0);
  }
  if (kind == PlanarKind::CapPoint) std::swap(cp.onFirst, cp.onSecond);
  return cp;
}

}  // namespace dsem
