#pragma once
// Cohesive bonds across shared faces (docs/design.md section 4). A bond joins face
// `face1` of body1 and face `face2` of body2, which at creation are parallel,
// opposite and r1 + r2 apart. Everything a bond needs later is stored in the two
// bodies' own frames, so it follows the bodies exactly.
#include <Eigen/Core>
#include <cstdint>
#include <vector>
#include "scene/Types.hpp"

namespace dsem {

enum class BreakMode : std::uint8_t { ModeI = 1, ModeII = 2 };  // tensile, shear

struct Bond {
  int body1 = -1, body2 = -1;
  int face1 = -1, face2 = -1;  // face indices in each body's shape
  // Material points on the two faces, in their bodies' frames: the bond point V
  // (midpoint of the face centroids at creation) projected onto each face,
  // V -/+ (L0/2) n, so that D = p2 - p1 = L0 n and both strains start at zero
  // (as MechSys does). The bond force acts at (p1 + p2) / 2.
  Vec3 anchor1 = Vec3::Zero();
  Vec3 anchor2 = Vec3::Zero();
  Vec3 normal1 = Vec3::Zero();  // outward normal of face1, body1 frame
  Vec3 normal2 = Vec3::Zero();  // outward normal of face2, body2 frame
  double area = 0;              // A = (A1 + A2) / 2, m^2
  double length = 0;            // L0 = n1 . (c2 - c1), m
  // State, refreshed by BondStrainUpdater each step.
  double strainNormal = 0;      // eps_n, tension positive
  double strainTangential = 0;  // eps_t >= 0
  bool broken = false;
};

struct BondBreak {
  long step = 0;
  double time = 0;
  int bond = -1;
  Vec3 position = Vec3::Zero();  // world bond point at the break
  double strainNormal = 0, strainTangential = 0;
  BreakMode mode = BreakMode::ModeI;
};

struct BondList {
  std::vector<Bond> bonds;
  std::vector<BondBreak> breaks;  // in the order they happened
  long intactCount() const {
    long n = 0;
    for (const auto& b : bonds) n += b.broken ? 0 : 1;
    return n;
  }
};

}  // namespace dsem
