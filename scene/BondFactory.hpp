#pragma once
// Creating cohesive bonds across shared faces (docs/design.md section 4).
#include "scene/Body.hpp"
#include "scene/Shape.hpp"

namespace dsem {

class Scene;

// Area and area centroid of one face of a shape's core, in the shape's (body) frame.
struct FaceArea {
  double area = 0;
  Vec3 centroid = Vec3::Zero();
};
FaceArea faceAreaCentroid(const Shape& shape, int face);

// Bonds body1 to body2 across the one face pair that, in the bodies' present
// placement, is parallel and opposite (|n1 . n2 + 1| <= tolerance), whose core
// planes are r1 + r2 apart (|L0 - (r1 + r2)| <= tolerance * size, size = the
// smaller bounding radius of the two bodies) and whose polygons overlap (the
// overlap of face 2 projected on face 1's plane is larger than tolerance times the
// smaller face area). Where several pairs qualify, the largest overlap wins.
// Appends the Bond to scene.bonds.bonds, invalidates the scene (the stable time
// step depends on the bonds) and returns the bond index; throws
// std::invalid_argument, saying which test failed nearest, when no pair qualifies.
//
// Anchors: the bond point V = (c1 + c2) / 2 sits halfway across the gap, so one
// material point of either body cannot serve as both ends (D = p2 - p1 would be
// zero at rest, eps_n = -1). As MechSys does (BInteracton: the bond point is
// projected onto each face), anchor1 is V moved back onto face 1's side and
// anchor2 onto face 2's side: p1 = V - (L0/2) n, p2 = V + (L0/2) n with
// n = (n1 - n2) / |n1 - n2|, so D = L0 n and both strains are zero at creation,
// and (p1 + p2) / 2 = V is where the bond force acts.
int bondSharedFaces(Scene& scene, int body1, int body2, double tolerance = 1e-6);

}  // namespace dsem
