#include "scene/WorldGeometry.hpp"

#include "scene/Parallel.hpp"
#include "scene/Scene.hpp"

namespace dsem {

void WorldGeometry::buildTopology(const Scene& scene) {
  const std::size_t n = scene.bodies.size();
  vertexBegin.assign(1, 0);
  faceBegin.assign(1, 0);
  edgeBegin.assign(1, 0);
  faceCornerBegin.assign(1, 0);
  faceCorner.clear();
  edge.clear();
  edgeHalfLength.clear();
  bodyOfVertex.clear();
  bodyOfFace.clear();
  bodyOfEdge.clear();
  bodyFrameVertex.clear();
  bodyFrameNormal.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Shape& s = scene.shapes[scene.bodies[i].shape];
    const int v0 = vertexBegin.back();
    for (const auto& f : s.faces) {
      for (int v : f.vertices) faceCorner.push_back(v0 + v);
      faceCornerBegin.push_back(static_cast<int>(faceCorner.size()));
      bodyOfFace.push_back(static_cast<int>(i));
      bodyFrameNormal.push_back(f.normal);
    }
    for (const auto& e : s.edges) {
      edge.push_back({v0 + e[0], v0 + e[1]});
      edgeHalfLength.push_back(0.5 * (s.vertices[e[0]] - s.vertices[e[1]]).norm());
      bodyOfEdge.push_back(static_cast<int>(i));
    }
    bodyFrameVertex.insert(bodyFrameVertex.end(), s.vertices.begin(), s.vertices.end());
    bodyOfVertex.insert(bodyOfVertex.end(), s.vertices.size(), static_cast<int>(i));
    vertexBegin.push_back(v0 + static_cast<int>(s.vertices.size()));
    faceBegin.push_back(faceBegin.back() + static_cast<int>(s.faces.size()));
    edgeBegin.push_back(edgeBegin.back() + static_cast<int>(s.edges.size()));
  }
  normalsEachStep = true;  // until a planar ContactLaw is prepared on it
  vertex.assign(vertexBegin.back(), Vec3::Zero());
  normal.assign(faceBegin.back(), Vec3::Zero());
  posedPosition.assign(n, Vec3::Zero());
  posedOrientation.assign(n, Quat::Identity());
}

void WorldGeometry::updateBody(const Scene& scene, int i, bool normals) {
  const Body& b = scene.bodies[i];
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  posedPosition[i] = b.position;
  posedOrientation[i] = b.orientation;
  for (int k = vertexBegin[i]; k < vertexBegin[i + 1]; ++k) vertex[k] = b.position + R * bodyFrameVertex[k];
  if (normals)
    for (int k = faceBegin[i]; k < faceBegin[i + 1]; ++k) normal[k] = R * bodyFrameNormal[k];
}

void WorldGeometry::refreshNormals(int i) {
  const Eigen::Matrix3d R = posedOrientation[i].toRotationMatrix();
  for (int k = faceBegin[i]; k < faceBegin[i + 1]; ++k) normal[k] = R * bodyFrameNormal[k];
}

void WorldGeometry::refreshNormals() {
  for (std::size_t i = 0; i < bodyCount(); ++i) refreshNormals(static_cast<int>(i));
}

void WorldGeometry::setNormalsEachStep(bool on) {
  if (on && !normalsEachStep) refreshNormals();
  normalsEachStep = on;
}

void WorldGeometry::updatePositions(const Scene& scene) {
  const long n = static_cast<long>(bodyCount());
#pragma omp parallel for schedule(static) if (n >= parallelThresholds.bodies)
  for (long i = 0; i < n; ++i) updateBody(scene, static_cast<int>(i));
}

void WorldGeometry::updatePositions(const Scene& scene, const std::vector<int>& bodies) {
  const long n = static_cast<long>(bodies.size());
  const bool normals = normalsEachStep;
#pragma omp parallel for schedule(static) if (n >= parallelThresholds.bodies)
  for (long k = 0; k < n; ++k) updateBody(scene, bodies[k], normals);
}

}  // namespace dsem
