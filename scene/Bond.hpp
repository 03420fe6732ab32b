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

// How a bond of the rock law (engines/RockBondLaw.hpp) came to break, from
// its mechanism rather than its strains: the envelope it first reached and
// the share of its fracture energy spent in opening. None for the paper's law.
enum class BreakMechanism : std::uint8_t { None = 0, Tension = 1, Shear = 2, Mixed = 3 };
inline const char* mechanismName(BreakMechanism m) {
  switch (m) {
    case BreakMechanism::Tension: return "tension";
    case BreakMechanism::Shear: return "shear";
    case BreakMechanism::Mixed: return "mixed";
    default: return "none";
  }
}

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
  BreakMode mode = BreakMode::ModeI;  // the paper's rule: the larger strain
  BreakMechanism mechanism = BreakMechanism::None;
};

// The state a bond of the rock law carries beyond the strains (one per bond,
// BondList::rock, empty under the paper's law). The law reads the face at
// four points (engines/RockBondLaw.hpp): centre +/- spread[0] +/- spread[1],
// which hold the face's area moments, so the bond resists the relative
// rotation of its two cells as the whole face would.
struct RockBondState {
  static constexpr int kPoints = 4;
  // h: the normal distance between the two cells' centroids at creation, the
  // width of the band a crack through this face runs in (m); stiffness and
  // softening are per unit of it, so they do not depend on the cell size.
  double band = 0;
  // The face's principal half-spreads sqrt(I_k / A) e_k (m), in body 1's and
  // in body 2's frame.
  Vec3 spread1[2] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 spread2[2] = {Vec3::Zero(), Vec3::Zero()};
  double damage[kPoints] = {0, 0, 0, 0};  // per point, 0 intact .. 1 softened through; never decreasing
  // Energy dissipated so far over the face (J), by the share of the released
  // energy in opening and in sliding at each increment of damage.
  double dissipatedOpening = 0, dissipatedSliding = 0;
  // The envelope the face first reached: Tension (the cut-off) or Shear (Mohr-Coulomb).
  BreakMechanism onset = BreakMechanism::None;
  double meanDamage() const { return 0.25 * (damage[0] + damage[1] + damage[2] + damage[3]); }
};

struct BondList {
  std::vector<Bond> bonds;
  std::vector<BondBreak> breaks;  // in the order they happened
  std::vector<RockBondState> rock;  // per bond under the rock law, else empty
  long intactCount() const {
    long n = 0;
    for (const auto& b : bonds) n += b.broken ? 0 : 1;
    return n;
  }
};

}  // namespace dsem
