#include "specimens/DiscMesh.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "specimens/PlanarMesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dsem {
namespace {

using Vec2 = Eigen::Vector2d;

// meshDisc meshes the disc scaled to this diameter (m), the default D, and scales
// the result back, so the mesh does not depend on the unit of length.
constexpr double kReferenceDiameter = 0.075;

double discCellSize(const DiscGeometry& g, const DiscMeshOptions& o) {
  return nominalCellSize(discArea(g, o.notch), o.targetCells);
}

// The disc in the notch frame (axis +y, normal +x). The rim polygon and the
// notch rectangle are both split at about the nominal cell size h (the rim's
// chord error is h^2 / 8R). h comes from the target, not from the spacing: were
// the boundary to follow it, each change of a segment count would make the cell
// count jump by a few per cent and the search for the target could stall on the jump.
PlanarDomain discDomain(const DiscGeometry& g, const DiscMeshOptions& o) {
  const double R = 0.5 * g.diameter;
  const double a = g.notchHalfLength, hw = 0.5 * g.notchWidth;
  const double h = discCellSize(g, o);
  const int nRim = std::max(12, static_cast<int>(std::ceil(2 * std::numbers::pi * R / h)));
  PlanarDomain d;
  {
    std::vector<Vec2> rim;
    for (int k = 0; k < nRim; ++k) {
      const double t = 0.5 * std::numbers::pi + 2 * std::numbers::pi * k / nRim;
      rim.emplace_back(R * std::cos(t), R * std::sin(t));
    }
    d.loops.push_back(std::move(rim));
  }
  if (o.notch) {
    // Counter-clockwise corners; the long sides split into an odd number of
    // pieces, so the notch centre (the CMOD gauge) is mid-edge, not a vertex.
    const int nLong = oddSegmentCount(2 * a, h), nShort = segmentCount(2 * hw, h);
    d.loops.push_back(splitPolygon({{-hw, -a}, {hw, -a}, {hw, a}, {-hw, a}}, {nShort, nLong, nShort, nLong}));
    d.holeSeeds.emplace_back(0.0, 0.0);
  }
  // Darts inside the rim polygon's incircle, outside the slot.
  const double rimInradius = R * std::cos(std::numbers::pi / nRim);
  const bool notch = o.notch;
  d.admits = [=](const Vec2& p) {
    return p.norm() < rimInradius && !(notch && std::abs(p.x()) <= hw && std::abs(p.y()) <= a);
  };
  d.halfExtent = Vec2(R, R);
  d.area = discArea(g, o.notch);
  return d;
}

}  // namespace

double discArea(const DiscGeometry& g, bool notch) {
  const double R = 0.5 * g.diameter;
  return std::numbers::pi * R * R - (notch ? 2 * g.notchHalfLength * g.notchWidth : 0.0);
}

NotchFrame notchFrame(const DiscGeometry& g) {
  const double b = g.notchAngleDeg * std::numbers::pi / 180;
  return {Vec2(-std::sin(b), std::cos(b)), Vec2(std::cos(b), std::sin(b))};
}

void checkTargetCells(long cells, long maxCells, const std::string& owner) {
  if (cells < kMinTargetCells || cells > maxCells)
    ParameterRules(owner).fail(
        "particles",
        "targetCells must be in [" + std::to_string(kMinTargetCells) + ", " + std::to_string(maxCells) + "] (got " +
            std::to_string(cells) + ")",
        std::to_string(cells),
        "must be in [" + std::to_string(kMinTargetCells) + ", " + std::to_string(maxCells) + "]");
}

void checkNotchAngle(double degrees) {
  ParameterRules("disc").inInterval("beta", degrees, -90, false, 180, false, "deg; notch angle");
}

void validateDiscInputs(const DiscGeometry& g, const DiscMeshOptions& o) {
  // The fields are named as the flags of dsem ccnbd, which words them so.
  const ParameterRules rules("disc");
  rules.positive("diameter", g.diameter, "m; diameter D");
  rules.positive("thickness", g.thickness, "m; thickness B");
  checkTargetCells(o.targetCells, o.maxTargetCells);
  if (!o.notch) return;
  rules.positive("notch-width", g.notchWidth, "m; notch width w");
  rules.positive("notch-half-length", g.notchHalfLength, "m; notch half-length a");
  checkNotchAngle(g.notchAngleDeg);
  // The slot's corners must stay at least one cell inside the rim, so the
  // ligament between notch tip and rim is meshed, not pinched to a sliver.
  const double R = 0.5 * g.diameter;
  const double corner = std::hypot(g.notchHalfLength, 0.5 * g.notchWidth);
  const double cell = discCellSize(g, o);
  if (!(corner <= R - cell))
    throw std::invalid_argument("disc: the notch (half-length a = " + formatNumber(g.notchHalfLength) +
                                " m, width w = " + formatNumber(g.notchWidth) + " m; its corners " +
                                formatNumber(corner) + " m from the centre) does not fit inside the disc of radius " +
                                formatNumber(R) + " m with one cell (" + formatNumber(cell) +
                                " m) to spare: shorten or narrow the notch, "
                                "or raise targetCells");
}

TriangleMesh meshDisc(const DiscGeometry& user, const DiscMeshOptions& o) {
  validateDiscInputs(user, o);  // in the user's units, so the messages quote them
  // The mesh is built for the disc scaled to the reference diameter, then scaled
  // back: discs that differ only in size get the same mesh, scaled (every length
  // and tolerance below acts in the reference frame). At D = kReferenceDiameter
  // both factors are exactly 1.
  const double toReference = kReferenceDiameter / user.diameter;
  DiscGeometry g = user;
  g.diameter = kReferenceDiameter;  // exactly, whatever D * (D_ref / D) rounds to
  g.thickness = user.thickness * toReference;
  g.notchWidth = user.notchWidth * toReference;
  g.notchHalfLength = user.notchHalfLength * toReference;
  const PlanarDomain domain = discDomain(g, o);
  const bool thinNotch = o.notch && g.notchWidth < 0.5 * discCellSize(g, o);
  TriangleMesh mesh = meshToTargetCount(
      domain, o, "disc mesh",
      thinNotch ? "a notch much narrower than the cells forces extra small cells near it: raise targetCells or "
                  "widen the notch"
                : kCountStepHint);
  mesh.rimSegments = static_cast<int>(domain.loops.front().size());
  // Rotate from the notch frame (axis +y) to the disc frame (axis at beta), and
  // scale from the reference diameter to the user's.
  const NotchFrame f = notchFrame(g);
  for (auto& p : mesh.points) p = p.x() * f.normal + p.y() * f.axis;
  scaleMesh(mesh, user.diameter / kReferenceDiameter);
  return mesh;
}

}  // namespace dsem
