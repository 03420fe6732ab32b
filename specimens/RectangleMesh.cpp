#include "specimens/RectangleMesh.hpp"

#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"
#include "specimens/PlanarMesher.hpp"

#include <cmath>
#include <string>

namespace dsem {
namespace {

using Vec2 = Eigen::Vector2d;

// meshRectangle meshes the rectangle scaled to this width (m), the default, and
// scales the result back, so the mesh does not depend on the unit of length.
constexpr double kReferenceWidth = 0.030;
// The ISRM's suggested slenderness, height over width (diameter).
constexpr double kMinSlenderness = 2, kMaxSlenderness = 3;

// The rectangle, counter-clockwise from the bottom-left corner; the boundary
// split at the nominal cell size, as the disc's rim.
PlanarDomain rectangleDomain(const RectangleGeometry& g, const DiscMeshOptions& o) {
  const double hw = 0.5 * g.width, hh = 0.5 * g.height;
  PlanarDomain d;
  d.area = g.width * g.height;
  const double h = nominalCellSize(d.area, o.targetCells);
  const int across = segmentCount(g.width, h), along = oddSegmentCount(g.height, h);
  d.loops.push_back(splitPolygon({{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}}, {across, along, across, along}));
  d.halfExtent = Vec2(hw, hh);
  d.admits = [=](const Vec2& p) { return std::abs(p.x()) < hw && std::abs(p.y()) < hh; };
  return d;
}

}  // namespace

void validateRectangleInputs(const RectangleGeometry& g, const DiscMeshOptions& o) {
  const ParameterRules rules("rectangle");
  rules.positive("width", g.width, "m; width W");
  rules.positive("height", g.height, "m; height H, along the load");
  rules.positive("thickness", g.thickness, "m; thickness B");
  const double slenderness = g.height / g.width;
  if (!(slenderness >= kMinSlenderness && slenderness <= kMaxSlenderness)) {
    const std::string rule = "must be in [" + formatNumber(kMinSlenderness) + ", " + formatNumber(kMaxSlenderness) +
                             "] times the width (the ISRM's height to width)";
    rules.fail("height",
               "height = " + formatNumber(g.height) + " m is " + formatNumber(slenderness) + " times the width " +
                   formatNumber(g.width) + " m: it " + rule,
               formatNumber(g.height), rule);
  }
  checkTargetCells(o.targetCells, o.maxTargetCells, "rectangle mesh");
}

TriangleMesh meshRectangle(const RectangleGeometry& user, const DiscMeshOptions& o) {
  validateRectangleInputs(user, o);  // in the user's units, so the messages quote them
  RectangleGeometry g = user;
  g.width = kReferenceWidth;  // exactly, whatever W * (W_ref / W) rounds to
  g.height = user.height * (kReferenceWidth / user.width);
  TriangleMesh mesh = meshToTargetCount(rectangleDomain(g, o), o, "rectangle mesh", kCountStepHint);
  scaleMesh(mesh, user.width / kReferenceWidth);
  return mesh;
}

long rectangleCellsForDiscCellSize(const RectangleGeometry& rectangle, const DiscGeometry& discGeometry,
                                   const DiscMeshOptions& disc) {
  const double ratio = rectangle.width * rectangle.height / discArea(discGeometry, disc.notch);
  return std::lround(disc.targetCells * ratio);
}

}  // namespace dsem
