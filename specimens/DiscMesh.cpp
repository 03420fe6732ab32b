#include "specimens/DiscMesh.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dsem {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using CgalPoint = Cdt::Point;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = std::numbers::pi;
constexpr double kCountTolerance = 0.03;  // the result is within +-3 % of the target
// meshDisc meshes the disc scaled to this diameter (m), the default D, and scales
// the result back, so the mesh does not depend on the unit of length.
constexpr double kReferenceDiameter = 0.075;
// CGAL's shape bound B = sin^2 of the smallest angle: 0.125 is its default and
// guarantees termination; smallest angle asin(sqrt(0.125)) = 20.7 deg.
constexpr double kShapeBound = 0.125;
// Edge size bound relative to the dart spacing s. Saturated dart throwing leaves
// Delaunay edges shorter than 2 s; 1.6 s refines the larger holes and the badly
// shaped cells only: at 3,164 cells about two thirds of the points are darts.
constexpr double kSizeFactor = 1.6;

double domainArea(const DiscGeometry& g, bool notch) {
  const double R = 0.5 * g.diameter;
  return kPi * R * R - (notch ? 2 * g.notchHalfLength * g.notchWidth : 0.0);
}

// Cell size of an area split into `cells` triangles: sqrt(2 A / N), the leg of a
// right isosceles triangle of area A / N (about one edge length).
double nominalCellSize(const DiscGeometry& g, const DiscMeshOptions& o) {
  return std::sqrt(2 * domainArea(g, o.notch) / o.targetCells);
}

// Uniform in [0, 1) from the 53 high bits: mt19937_64's sequence is fixed by the
// standard, std::uniform_real_distribution's mapping is not, so this keeps the
// mesh the same on every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Bucket grid for minimum-distance queries among points in [-R, R]^2.
class PointGrid {
 public:
  PointGrid(double R, double cell) : R_(R), cell_(cell), n_(std::max(1, static_cast<int>(std::ceil(2 * R / cell)))) {
    buckets_.resize(static_cast<std::size_t>(n_) * n_);
  }
  void add(const Vec2& p) {
    bucket(index(p.x()), index(p.y())).push_back(static_cast<int>(pts_.size()));
    pts_.push_back(p);
  }
  // True when no stored point is closer than d.
  bool clear(const Vec2& p, double d) const {
    const int ix = index(p.x()), iy = index(p.y());
    const int reach = static_cast<int>(std::ceil(d / cell_));
    for (int j = std::max(0, iy - reach); j <= std::min(n_ - 1, iy + reach); ++j)
      for (int i = std::max(0, ix - reach); i <= std::min(n_ - 1, ix + reach); ++i)
        for (int k : buckets_[static_cast<std::size_t>(j) * n_ + i])
          if ((pts_[k] - p).squaredNorm() < d * d) return false;
    return true;
  }

 private:
  int index(double x) const { return std::clamp(static_cast<int>(std::floor((x + R_) / cell_)), 0, n_ - 1); }
  std::vector<int>& bucket(int i, int j) { return buckets_[static_cast<std::size_t>(j) * n_ + i]; }
  double R_, cell_;
  int n_;
  std::vector<std::vector<int>> buckets_;
  std::vector<Vec2> pts_;
};

struct Attempt {
  TriangleMesh mesh;  // in the notch frame (notch along +y)
  int cells = 0;
};

// One mesh at dart spacing s, in the notch frame (axis +y, normal +x). Variant 0
// draws the darts from mt19937_64(seed), variant k > 0 from seed_seq{seed, k}.
Attempt meshAtSpacing(const DiscGeometry& g, const DiscMeshOptions& o, double s, int variant) {
  const double R = 0.5 * g.diameter;
  const double a = g.notchHalfLength, hw = 0.5 * g.notchWidth;

  // Boundary: the rim polygon and the notch rectangle, both split at about the
  // nominal cell size h so boundary cells match the interior ones (the rim's chord
  // error is h^2 / 8R). h comes from the target, not from s: were the boundary
  // to follow s, each change of a segment count would make the cell count jump
  // by a few per cent and the search for the target could stall on the jump.
  const double h = nominalCellSize(g, o);
  const int nRim = std::max(12, static_cast<int>(std::ceil(2 * kPi * R / h)));
  std::vector<std::vector<Vec2>> loops;
  {
    std::vector<Vec2> rim;
    for (int k = 0; k < nRim; ++k) {
      const double t = 0.5 * kPi + 2 * kPi * k / nRim;
      rim.emplace_back(R * std::cos(t), R * std::sin(t));
    }
    loops.push_back(std::move(rim));
  }
  if (o.notch) {
    // Counter-clockwise corners; the long sides are split into nLong pieces, an
    // odd number so the notch centre (the CMOD gauge) is mid-edge, not a vertex.
    const Vec2 corners[4] = {{-hw, -a}, {hw, -a}, {hw, a}, {-hw, a}};
    const int nLong = 2 * static_cast<int>(std::max(0L, std::lround(0.5 * (2 * a / h - 1)))) + 1;
    const int nShort = std::max(1, static_cast<int>(std::lround(2 * hw / h)));
    std::vector<Vec2> slot;
    for (int side = 0; side < 4; ++side) {
      const Vec2& p = corners[side];
      const Vec2& q = corners[(side + 1) % 4];
      const int n = side % 2 == 0 ? nShort : nLong;
      for (int k = 0; k < n; ++k) slot.push_back(p + (q - p) * (static_cast<double>(k) / n));
    }
    loops.push_back(std::move(slot));
  }

  // Random interior points with minimum spacing s (dart throwing), kept s away
  // from the boundary vertices too. Darts come from the seed alone, so the same
  // seed and spacing give the same points.
  PointGrid grid(R, s / std::sqrt(2.0));
  for (const auto& loop : loops)
    for (const auto& p : loop) grid.add(p);
  std::mt19937_64 rng(o.seed);
  if (variant > 0) {
    std::seed_seq seq{static_cast<std::uint32_t>(o.seed), static_cast<std::uint32_t>(o.seed >> 32),
                      static_cast<std::uint32_t>(variant)};
    rng.seed(seq);
  }
  const double rimInradius = R * std::cos(kPi / nRim);
  const long attempts = static_cast<long>(std::ceil(40.0 * domainArea(g, o.notch) / (s * s)));
  std::vector<CgalPoint> darts;
  for (long k = 0; k < attempts; ++k) {
    const Vec2 p(R * (2 * unit(rng) - 1), R * (2 * unit(rng) - 1));
    if (p.norm() >= rimInradius) continue;
    if (o.notch && std::abs(p.x()) <= hw && std::abs(p.y()) <= a) continue;
    if (!grid.clear(p, s)) continue;
    grid.add(p);
    darts.emplace_back(p.x(), p.y());
  }

  Cdt cdt;
  for (const auto& loop : loops) {
    std::vector<Cdt::Vertex_handle> vh;
    for (const auto& p : loop) vh.push_back(cdt.insert(CgalPoint(p.x(), p.y())));
    for (std::size_t k = 0; k < vh.size(); ++k) cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
  }
  cdt.insert(darts.begin(), darts.end());

  // A seed point inside the slot marks it as a hole (mark = false: the faces
  // reachable from the seeds without crossing a constraint are not meshed).
  std::vector<CgalPoint> holeSeeds;
  if (o.notch) holeSeeds.emplace_back(0.0, 0.0);
  CGAL::refine_Delaunay_mesh_2(cdt, holeSeeds.begin(), holeSeeds.end(), Criteria(kShapeBound, kSizeFactor * s), false);

  Attempt out;
  out.mesh.rimSegments = nRim;
  out.mesh.spacing = s;
  std::map<Cdt::Vertex_handle, int> vid;
  std::map<Cdt::Face_handle, int> fid;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      const auto v = f->vertex(i);
      auto it = vid.find(v);
      if (it == vid.end()) {
        it = vid.emplace(v, static_cast<int>(out.mesh.points.size())).first;
        out.mesh.points.emplace_back(v->point().x(), v->point().y());
      }
      tri[i] = it->second;
    }
    fid.emplace(f, static_cast<int>(out.mesh.triangles.size()));
    out.mesh.triangles.push_back(tri);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    const int t = fid.at(f);
    for (int i = 0; i < 3; ++i) {
      const auto nb = f->neighbor(i);
      if (cdt.is_infinite(nb) || !nb->is_in_domain()) continue;
      const int u = fid.at(nb);
      if (t < u) out.mesh.neighbourPairs.push_back({t, u});
    }
  }
  std::sort(out.mesh.neighbourPairs.begin(), out.mesh.neighbourPairs.end());
  out.cells = static_cast<int>(out.mesh.triangles.size());
  return out;
}

// Index of (x, y) in [0, 2^bits)^2 along a Hilbert curve.
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << (bits - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// Renumbers the triangles along a Hilbert curve through their centroids, so
// that cells near each other in the disc are near each other in memory
// (CellOrder). The curve is laid in the notch frame, before the turn to the
// notch angle, so every angle numbers its cells alike.
void orderAlongHilbertCurve(TriangleMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Eigen::Vector2d> centre(n);
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    centre[t] = (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]) / 3.0;
    lo = lo.cwiseMin(centre[t]);
    hi = hi.cwiseMax(centre[t]);
  }
  constexpr int bits = 16;
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  std::vector<std::pair<std::uint64_t, int>> key(n);
  for (std::size_t t = 0; t < n; ++t) {
    const Eigen::Vector2d u = (centre[t] - lo) / extent * ((1u << bits) - 1);
    key[t] = {hilbertIndex(static_cast<std::uint32_t>(u.x()), static_cast<std::uint32_t>(u.y()), bits),
              static_cast<int>(t)};
  }
  std::sort(key.begin(), key.end());
  std::vector<int> newIndex(n);
  std::vector<std::array<int, 3>> triangles(n);
  mesh.mesherIndex.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    newIndex[key[k].second] = static_cast<int>(k);
    triangles[k] = mesh.triangles[key[k].second];
    mesh.mesherIndex[k] = key[k].second;
  }
  mesh.triangles = std::move(triangles);
  for (auto& pr : mesh.neighbourPairs) {
    pr = {newIndex[pr[0]], newIndex[pr[1]]};
    if (pr[0] > pr[1]) std::swap(pr[0], pr[1]);
  }
  std::sort(mesh.neighbourPairs.begin(), mesh.neighbourPairs.end());
}

}  // namespace

NotchFrame notchFrame(const DiscGeometry& g) {
  const double b = g.notchAngleDeg * kPi / 180;
  return {Vec2(-std::sin(b), std::cos(b)), Vec2(std::cos(b), std::sin(b))};
}

void checkTargetCells(long cells, long maxCells) {
  if (cells < kMinTargetCells || cells > maxCells)
    ParameterRules("disc mesh")
        .fail("particles",
              "targetCells must be in [" + std::to_string(kMinTargetCells) + ", " + std::to_string(maxCells) +
                  "] (got " + std::to_string(cells) + ")",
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
  const double cell = nominalCellSize(g, o);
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
  const double target = o.targetCells;
  // Saturated dart throwing at spacing s gives about 0.7 / s^2 points per area and
  // twice as many triangles: start there, then secant steps on log N vs log s,
  // kept inside the bracket found so far (N falls as s grows).
  const double s0 = std::sqrt(1.4 * domainArea(g, o.notch) / target);
  Attempt best;
  double bestError = INFINITY;
  // The count is a step function of s (one dart more or less); on small meshes a
  // step can jump over the whole +-3 % window. Then, and only then, further
  // dart realisations are tried, each from (seed, variant).
  for (int variant = 0; variant < 8 && bestError > kCountTolerance; ++variant) {
    double s = s0, sLo = 0, sHi = INFINITY;  // N(sLo) > target > N(sHi)
    for (int iter = 0; iter < 12; ++iter) {
      Attempt at = meshAtSpacing(g, o, s, variant);
      const double err = at.cells / target - 1;
      if (std::abs(err) < bestError) {
        bestError = std::abs(err);
        best = std::move(at);
      }
      if (std::abs(err) <= 0.25 * kCountTolerance) break;
      if (err > 0)
        sLo = std::max(sLo, s);
      else
        sHi = std::min(sHi, s);
      if (sHi < sLo * (1 + 1e-6)) break;  // the bracket closed on a step
      double next = s * std::sqrt(1 + err);
      if (sLo > 0 && std::isfinite(sHi) && !(next > sLo && next < sHi)) next = std::sqrt(sLo * sHi);
      s = next;
    }
  }
  if (bestError > kCountTolerance) {
    const bool thinNotch = o.notch && g.notchWidth < 0.5 * nominalCellSize(g, o);
    throw std::invalid_argument(
        "disc mesh: could not reach " + std::to_string(o.targetCells) +
        " cells within 3 % (closest: " + std::to_string(best.cells) + "); " +
        (thinNotch ? "a notch much narrower than the cells forces extra small cells near it: raise targetCells or "
                     "widen the notch"
                   : "at this size the count moves in steps larger than 3 %: choose another targetCells or seed"));
  }

  if (o.cellOrder == CellOrder::Hilbert) orderAlongHilbertCurve(best.mesh);
  // Rotate from the notch frame (axis +y) to the disc frame (axis at beta), and
  // scale from the reference diameter to the user's.
  TriangleMesh mesh = std::move(best.mesh);
  const NotchFrame f = notchFrame(g);
  for (auto& p : mesh.points) p = p.x() * f.normal + p.y() * f.axis;
  const double fromReference = user.diameter / kReferenceDiameter;
  if (fromReference != 1.0) {
    for (auto& p : mesh.points) p *= fromReference;
    mesh.spacing *= fromReference;
  }
  return mesh;
}

}  // namespace dsem
