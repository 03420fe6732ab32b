#pragma once
// The CCNBD specimen (docs/design.md section 6): the disc mesh extruded by B, each
// prism eroded by the sweep radius r (one body, one shape per triangle), and a
// bond across every shared face (specimens/BondedExtrusion). Adds bodies, shapes,
// one material and bonds to the scene; no engines, no platens: the caller adds those.
#include "scene/Body.hpp"
#include "specimens/BondedExtrusion.hpp"
#include "specimens/DiscMesh.hpp"

#include <array>
#include <vector>

namespace dsem {

class Scene;

struct SpecimenOptions {
  DiscGeometry geometry;
  DiscMeshOptions mesh;
  // r, m. 0.05 mm: about 3 % of the cell edge at 3,164 cells (1.6 mm) and 1/6 of
  // the smallest cell inradius there (about 0.31 mm), so the rounded edges cost
  // about 0.46 % of the volume and each bonded face keeps 85-90 % of its area
  // (the eroded face is len (1 - r / rho) by B - 2r).
  // It must be at most half the smallest inradius of the mesh and a quarter of B
  // (checked): past that the erosion takes more than half of some bonded face.
  // Note that r is not only geometry: the bond length is L0 = 2r, so the bond
  // stiffness Bn A / L0 scales with 1 / r.
  double sweepRadius = 5e-5;
  Material material;
};

// particleBodies, material, bonds, minInradius and volume: BondedExtrusion.
struct Specimen : BondedExtrusion {
  TriangleMesh mesh;  // the 2D mesh the particles come from, disc frame
  // CMOD gauge (notched specimens): on each notch face (index 0: the +normal side,
  // 1: the -normal side, normal from notchFrame()), the body whose notch-side edge
  // is nearest the notch centre, and the point of that face at the centre
  // (+-w/2 along the notch normal, z = 0) in world coordinates at build time.
  // The point is a material point of that body; CMOD = (u0 - u1) . normal.
  std::array<int, 2> notchBodies{-1, -1};
  std::array<Vec3, 2> notchPoints{Vec3::Zero(), Vec3::Zero()};
  // Lateral gauge (plain Brazilian discs): the bodies holding the mesh points
  // furthest along -x (index 0) and +x (index 1), the ends of the diameter
  // across the load, and those rim points (z = 0). Their separation change is
  // the lateral extension, from which the disc's Young's modulus follows
  // (specimens/BrazilianDisc.hpp).
  std::array<int, 2> lateralBodies{-1, -1};
  std::array<Vec3, 2> lateralPoints{Vec3::Zero(), Vec3::Zero()};
};

// Throws std::invalid_argument (message naming the input) for bad geometry, mesh
// options, sweep radius or material; the scene is unchanged when it throws.
Specimen buildCcnbdSpecimen(Scene& scene, const SpecimenOptions& options);

}  // namespace dsem
