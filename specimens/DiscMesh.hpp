#pragma once
// 2D mesh of a notched Brazilian disc (docs/design.md section 6): a constrained
// Delaunay triangulation of the disc minus a straight through notch, refined to
// about a target number of cells. The CCNBD specimen builder extrudes each
// triangle into a prism. The mesher itself is specimens/PlanarMesher (shared
// with specimens/RectangleMesh); CGAL stays inside its .cpp: this header is light.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace dsem {

// Frame: origin at the disc centre, y = loading axis, z = thickness (the 2D mesh
// lies in the x-y plane). SI units.
struct DiscGeometry {
  double diameter = 0.075;   // D, m
  double thickness = 0.030;  // B, m (used by the specimen builder, validated here)
  // The notch is a rectangular slot (flat ends, no rounding) of width w and
  // length 2a centred at the origin: area 2 a w exactly.
  double notchWidth = 0.0015;                 // w, m
  double notchHalfLength = 0.65 * 0.075 / 2;  // a, m (a/R = 0.65, the ISRM face length)
  // beta: angle from the loading axis (+y) to the notch's long axis, counter-
  // clockwise about +z. beta = 0: notch parallel to the load (pure mode I).
  double notchAngleDeg = 0;
};

// The range of targetCells (--particles) of the commands and the benchmarks
// alike: the size table runs up to 300,000 cells (about a minute to mesh and
// 3 GB with the scene).
inline constexpr long kMinTargetCells = 50, kMaxTargetCells = 300000;

// How the cells are numbered. The numbering is the order of every per-body
// array and of the interaction lists, so it sets both the memory layout and
// the order floating-point sums are taken in:
//   Hilbert  along a Hilbert curve through the cells' centroids: neighbours
//            near in memory, so a thread's share of the bodies is one patch of
//            the disc and two threads hardly share a cache line (issue 14:
//            two threads ran a step 1.8x faster than in the mesher's order);
//   Mesher   the order CGAL's triangulation lists its faces in, scattered over
//            the disc: the order of every run before issue 14, kept so those
//            results can be reproduced to the bit (`--cell-order mesher`).
// The two give the same specimen, cells and bonds; results differ at rounding.
enum class CellOrder : std::uint8_t { Hilbert, Mesher };
inline const char* cellOrderName(CellOrder o) { return o == CellOrder::Hilbert ? "hilbert" : "mesher"; }

struct DiscMeshOptions {
  int targetCells = 3164;  // triangles; the result lands within +-3 % (the paper has 3,164)
  // Seeds the random interior points (see meshDisc): the same seed gives the same
  // mesh bit for bit, another seed another realisation of the same density.
  std::uint64_t seed = 1;
  bool notch = true;  // false: the plain disc (a Brazilian disc)
  // The largest targetCells accepted; a test may lower it.
  long maxTargetCells = kMaxTargetCells;
  CellOrder cellOrder = CellOrder::Hilbert;
};

struct TriangleMesh {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<int, 3>> triangles;       // counter-clockwise
  std::vector<std::array<int, 2>> neighbourPairs;  // triangle indices sharing an edge, first < second
  // Per triangle, its index in the mesher's order (CellOrder); empty when the
  // triangles are in that order. Choices that break ties by index (the gauge
  // cells) use it, so that both orders choose the same cell.
  std::vector<int> mesherIndex;
  int mesherIndexOf(int t) const { return mesherIndex.empty() ? t : mesherIndex[t]; }
  // The domain that was meshed: the rim is the regular polygon of this many
  // segments inscribed in the circle of diameter D (one vertex at polar angle
  // 90 deg + beta), so the meshed area is (n/2) R^2 sin(2 pi / n) - 2 a w.
  // 0 for a mesh that is not a disc's.
  int rimSegments = 0;
  double spacing = 0;  // m: the point spacing the target count led to (about one cell edge)
};

// Unit vectors of the notch: `axis` along its length, `normal` across it (the
// CMOD direction), normal = axis rotated by -90 deg, so beta = 0 gives axis = +y,
// normal = +x.
struct NotchFrame {
  Eigen::Vector2d axis, normal;
};
NotchFrame notchFrame(const DiscGeometry& g);

// The area the disc's cell size is reckoned from, h = sqrt(2 A / N): pi R^2,
// less the slot 2 a w when notched. The rim polygon meshed falls short of it
// by its chord loss, about (2 pi / n)^2 / 6 of the circle (n rim segments).
double discArea(const DiscGeometry& g, bool notch);

// The rules of the disc's inputs, each written once: ParameterError (a
// std::invalid_argument) names the input as dsem ccnbd's flag does
// ("notch-width", "particles", "beta") and says the rule.
// maxCells: the largest target accepted (DiscMeshOptions::maxTargetCells);
// owner: who refuses it in the message ("disc mesh", "rectangle mesh").
void checkTargetCells(long cells, long maxCells = kMaxTargetCells, const std::string& owner = "disc mesh");
// The notch angle from the loading axis, deg: in [-90, 180].
void checkNotchAngle(double degrees);
// All of them, and that the notch fits inside the disc.
void validateDiscInputs(const DiscGeometry& g, const DiscMeshOptions& o);

// The mesh. Method: random points (dart throwing, minimum spacing s, drawn from
// `seed`) inside the domain, whose rim polygon and notch sides are split at the
// nominal cell size h = sqrt(2 A / N); a constrained Delaunay triangulation of
// all of them (CGAL), refined by CGAL's Delaunay mesher with the shape bound
// 0.125 (smallest angle >= 20.7 deg) and the edge size bound 1.6 s, the slot
// marked as a hole by a seed point at its centre. s is iterated (secant on
// N ~ 1/s^2) until the triangle count is within 3 % of the target; on small
// meshes, where the count moves in steps, further dart realisations derived from
// the seed are tried. Deterministic: the seed alone decides the points. The mesh
// is built in the notch's own frame and rotated by beta at the end, so meshes
// that differ only in beta are rotations of each other (same triangles, same
// bonds): comparing angles compares the same realisation. Likewise for size: the
// mesh is built for the disc scaled to the reference diameter 0.075 m (every
// length of g times 0.075 / D; the default D, where the factor is exactly 1) and
// its points and spacing are multiplied by D / 0.075 at the end, so discs that
// differ only in size (same shape, seed and target) get the same triangles, with
// points scaled to rounding. Validation reads g as given, in the caller's units.
TriangleMesh meshDisc(const DiscGeometry& g, const DiscMeshOptions& o);

}  // namespace dsem
