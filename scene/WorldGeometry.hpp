#pragma once
// World-frame copies of every body's core vertices and face normals, refreshed
// once per step so feature-pair kernels read contiguous memory and never
// transform the same vertex twice. Topology is flattened with global indices.
// The Collider keeps it current for every body that has listed feature pairs;
// other bodies' entries are as of the last rebuild (call updatePositions to
// refresh them all). Under a planar ContactLaw most normals are as of the last
// rebuild too (normalsEachStep below): whoever reads whole normals between
// rebuilds (the 3D kernels of FeatureDistance.hpp) refreshes them first.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>
#include "scene/Types.hpp"

namespace dsem {

class Scene;

struct WorldGeometry {
  // Per body (size bodies + 1): ranges into the global arrays below.
  std::vector<int> vertexBegin, faceBegin, edgeBegin;
  std::vector<Vec3> vertex;  // world positions of core vertices
  std::vector<Vec3> normal;  // world outward face normals
  // The same in the bodies' own frames, copied from the shapes at
  // buildTopology: the per-step update reads two contiguous arrays instead of
  // each shape's vertex vector and face objects scattered over the heap.
  std::vector<Vec3> bodyFrameVertex, bodyFrameNormal;
  std::vector<int> faceCornerBegin;      // per face (size faces + 1), into faceCorner
  std::vector<int> faceCorner;           // global vertex index, counter-clockwise
  std::vector<std::array<int, 2>> edge;  // global vertex indices
  std::vector<double> edgeHalfLength;
  std::vector<int> bodyOfVertex, bodyOfFace, bodyOfEdge;
  // Per body: the pose its world vertices were computed from, for whoever
  // bounds how far they have moved between two reads (ContactLaw's quiet pairs).
  std::vector<Vec3> posedPosition;
  std::vector<Quat> posedOrientation;

  // Whether the refresh of chosen bodies (updatePositions(scene, bodies), the
  // Collider's between rebuilds) turns their face normals too. A planar
  // ContactLaw turns it off: in planar motion what its kernels read of a
  // normal between rebuilds is the sign of a level face's z, which planar
  // motion keeps, and it refreshes the normals of the few bodies whose pairs
  // keep the 3D kernels itself (refreshNormals). The refresh of every body
  // turns every normal.
  bool normalsEachStep = true;

  std::size_t bodyCount() const { return vertexBegin.empty() ? 0 : vertexBegin.size() - 1; }
  void buildTopology(const Scene& scene);
  void updatePositions(const Scene& scene);                                  // every body, parallel over bodies
  void updatePositions(const Scene& scene, const std::vector<int>& bodies);  // only these
  void updateBody(const Scene& scene, int body, bool normals = true);
  // A body's normals turned by the orientation its vertices were computed
  // from (posedOrientation): the same bits as updateBody's. Without a body,
  // every body's.
  void refreshNormals(int body);
  void refreshNormals();
  // Sets normalsEachStep; switching it on first turns the normals it left
  // behind (refreshNormals()).
  void setNormalsEachStep(bool on);
};

}  // namespace dsem
