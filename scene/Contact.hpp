#pragma once
// Contact interactions as contiguous arrays. A Contact is a pair of bodies close
// enough to touch; its feature pairs (vertex–face, face–vertex, edge–edge) are a
// contiguous slice of `pairs`. Indices are global: vertices, faces and edges are
// numbered across the whole scene by WorldGeometry.
#include <Eigen/Core>
#include <cstdint>
#include <tuple>
#include <vector>

namespace dsem {

using Vec3 = Eigen::Vector3d;

enum class FeatureKind : std::uint8_t {
  VertexFace = 0,  // vertex of body1, face of body2
  FaceVertex = 1,  // face of body1, vertex of body2
  EdgeEdge = 2,    // edge of body1, edge of body2
};

struct FeaturePair {
  FeatureKind kind;
  int first;   // feature of body1
  int second;  // feature of body2
  Vec3 shear = Vec3::Zero();  // tangential spring elongation, world frame (m)

  auto key() const { return std::tuple(static_cast<int>(kind), first, second); }
};

struct Contact {
  int body1, body2;  // body1 < body2
  int firstPair, pairCount;
};

struct ContactList {
  std::vector<Contact> contacts;  // sorted by (body1, body2)
  std::vector<FeaturePair> pairs;
};

}  // namespace dsem
