#pragma once
// A sphero-polyhedron: the Minkowski sum of a convex polyhedron (the core) and a
// sphere of radius `sweepRadius`. Geometry is stored in the body frame, whose
// origin is the centroid of the whole sphero-polyhedron and whose axes are its
// principal axes of inertia, so a body's inertia tensor is diagonal.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>
#include "scene/Types.hpp"

namespace dsem {

struct Face {
  std::vector<int> vertices;  // counter-clockwise seen from outside
  Vec3 normal;                // outward unit normal, body frame
};

// Mass properties per unit density.
struct UnitMassProperties {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 secondMoment = Mat3::Zero();  // integral of x x^T dV about the centroid
  Mat3 inertiaTensor() const;        // (tr(S) I - S) per unit density
};

struct Shape {
  std::vector<Vec3> vertices;             // core vertices, body frame
  std::vector<std::array<int, 2>> edges;  // each once
  std::vector<Face> faces;
  double sweepRadius = 0;

  // Filled by finalize(): volume and principal inertia per unit density, and the
  // largest distance of a core vertex from the body origin.
  double volume = 0;
  Vec3 unitInertia = Vec3::Zero();
  double coreRadius = 0;

  double boundingRadius() const { return coreRadius + sweepRadius; }
  // Faces' outward normals and edges from the face lists; sanity checks.
  void rebuildTopology();
};

// Geometric quantities of the core: surface area and integral of mean curvature
// M = sum over edges of length * exterior dihedral angle / 2 (Steiner formula).
struct CoreMeasures {
  double volume = 0, area = 0, meanCurvatureIntegral = 0;
};
CoreMeasures coreMeasures(const Shape& s);

// Steiner: V = V_P + S_P r + M_P r^2 + 4/3 pi r^3.
double steinerVolume(const Shape& s);

// Mass properties of the sphero-polyhedron by decomposition into core, face
// slabs, edge wedges (all in closed form) and vertex sectors (ball sectors over
// each vertex's normal cone: solid angle exact, moments by quadrature to ~1e-11),
// in the frame the shape is currently stored in.
UnitMassProperties spheroMassProperties(const Shape& s);

// Mass properties of the core polyhedron alone (divergence theorem, exact).
UnitMassProperties polyhedronMassProperties(const std::vector<Vec3>& vertices, const std::vector<Face>& faces);

// Moves the shape into its principal frame (origin at the centroid, axes along the
// principal axes) and fills volume, unitInertia, coreRadius. Returns the rigid
// transform that was applied: x_principal = R^T (x_input - c), so a body placed at
// c with orientation R reproduces the input placement.
struct PrincipalFrame {
  Vec3 centroid;
  Mat3 rotation;
};
PrincipalFrame finalizeShape(Shape& s);

// Per body axis (x, y, z of the shape's frame), the largest distance of a core
// vertex from that axis through the origin: the radii turnChord's axis-wise
// bound (scene/Body.hpp) needs. Each is at most coreRadius.
Vec3 coreAxisRadii(const Shape& s);
// What turnChord's bound reads of a shape: its coreAxisRadii and core radius.
struct TurnRadii {
  Vec3 axis = Vec3::Zero();
  double core = 0;
};
// TurnRadii of every shape, in order: the per-shape table the engines keep,
// 32 bytes a shape read in body order, where a Shape's core radius sits on a
// cache line of its own (sizeof(Shape) is 120 bytes).
std::vector<TurnRadii> turnRadii(const std::vector<Shape>& shapes);

}  // namespace dsem
