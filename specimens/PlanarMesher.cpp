#include "specimens/PlanarMesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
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

constexpr double kCountTolerance = 0.03;  // the result is within +-3 % of the target
// CGAL's shape bound B = sin^2 of the smallest angle: 0.125 is its default and
// guarantees termination; smallest angle asin(sqrt(0.125)) = 20.7 deg.
constexpr double kShapeBound = 0.125;
// Edge size bound relative to the dart spacing s. Saturated dart throwing leaves
// Delaunay edges shorter than 2 s; 1.6 s refines the larger holes and the badly
// shaped cells only: at 3,164 cells about two thirds of the points are darts.
constexpr double kSizeFactor = 1.6;

// Uniform in [0, 1) from the 53 high bits: mt19937_64's sequence is fixed by the
// standard, std::uniform_real_distribution's mapping is not, so this keeps the
// mesh the same on every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Bucket grid for minimum-distance queries among points in the box
// [-half.x, half.x] x [-half.y, half.y].
class PointGrid {
 public:
  PointGrid(const Vec2& half, double cell)
      : half_(half), cell_(cell), nx_(cellsAlong(half.x())), ny_(cellsAlong(half.y())) {
    buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
  }
  void add(const Vec2& p) {
    bucket(index(p.x(), half_.x(), nx_), index(p.y(), half_.y(), ny_)).push_back(static_cast<int>(pts_.size()));
    pts_.push_back(p);
  }
  // True when no stored point is closer than d.
  bool clear(const Vec2& p, double d) const {
    const int ix = index(p.x(), half_.x(), nx_), iy = index(p.y(), half_.y(), ny_);
    const int reach = static_cast<int>(std::ceil(d / cell_));
    for (int j = std::max(0, iy - reach); j <= std::min(ny_ - 1, iy + reach); ++j)
      for (int i = std::max(0, ix - reach); i <= std::min(nx_ - 1, ix + reach); ++i)
        for (int k : buckets_[static_cast<std::size_t>(j) * nx_ + i])
          if ((pts_[k] - p).squaredNorm() < d * d) return false;
    return true;
  }

 private:
  int cellsAlong(double half) const { return std::max(1, static_cast<int>(std::ceil(2 * half / cell_))); }
  int index(double x, double half, int n) const {
    return std::clamp(static_cast<int>(std::floor((x + half) / cell_)), 0, n - 1);
  }
  std::vector<int>& bucket(int i, int j) { return buckets_[static_cast<std::size_t>(j) * nx_ + i]; }
  Vec2 half_;
  double cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> buckets_;
  std::vector<Vec2> pts_;
};

struct Attempt {
  TriangleMesh mesh;
  int cells = 0;
};

// Random interior points with minimum spacing s (dart throwing), kept s away
// from the boundary vertices too. Variant 0 draws from mt19937_64(seed),
// variant k > 0 from seed_seq{seed, k}: the same seed, spacing and variant give
// the same points.
std::vector<CgalPoint> throwDarts(const PlanarDomain& d, std::uint64_t seed, double s, int variant) {
  PointGrid grid(d.halfExtent, s / std::sqrt(2.0));
  for (const auto& loop : d.loops)
    for (const auto& p : loop) grid.add(p);
  std::mt19937_64 rng(seed);
  if (variant > 0) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(variant)};
    rng.seed(seq);
  }
  const double hx = d.halfExtent.x(), hy = d.halfExtent.y();
  const long attempts = static_cast<long>(std::ceil(40.0 * d.area / (s * s)));
  std::vector<CgalPoint> darts;
  for (long k = 0; k < attempts; ++k) {
    const Vec2 p(hx * (2 * unit(rng) - 1), hy * (2 * unit(rng) - 1));
    if (!d.admits(p) || !grid.clear(p, s)) continue;
    grid.add(p);
    darts.emplace_back(p.x(), p.y());
  }
  return darts;
}

// The triangulation's faces in the domain, numbered in its order, and the
// pairs of them sharing an edge.
TriangleMesh collectFaces(const Cdt& cdt) {
  TriangleMesh mesh;
  std::map<Cdt::Vertex_handle, int> vid;
  std::map<Cdt::Face_handle, int> fid;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      const auto v = f->vertex(i);
      auto it = vid.find(v);
      if (it == vid.end()) {
        it = vid.emplace(v, static_cast<int>(mesh.points.size())).first;
        mesh.points.emplace_back(v->point().x(), v->point().y());
      }
      tri[i] = it->second;
    }
    fid.emplace(f, static_cast<int>(mesh.triangles.size()));
    mesh.triangles.push_back(tri);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    const int t = fid.at(f);
    for (int i = 0; i < 3; ++i) {
      const auto nb = f->neighbor(i);
      if (cdt.is_infinite(nb) || !nb->is_in_domain()) continue;
      const int u = fid.at(nb);
      if (t < u) mesh.neighbourPairs.push_back({t, u});
    }
  }
  std::sort(mesh.neighbourPairs.begin(), mesh.neighbourPairs.end());
  return mesh;
}

// One mesh at dart spacing s.
Attempt meshAtSpacing(const PlanarDomain& d, std::uint64_t seed, double s, int variant) {
  const std::vector<CgalPoint> darts = throwDarts(d, seed, s, variant);
  Cdt cdt;
  for (const auto& loop : d.loops) {
    std::vector<Cdt::Vertex_handle> vh;
    for (const auto& p : loop) vh.push_back(cdt.insert(CgalPoint(p.x(), p.y())));
    for (std::size_t k = 0; k < vh.size(); ++k) cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
  }
  cdt.insert(darts.begin(), darts.end());
  // mark = false: the faces reachable from the seeds without crossing a
  // constraint are left out of the domain and not refined.
  std::vector<CgalPoint> holeSeeds;
  for (const auto& p : d.holeSeeds) holeSeeds.emplace_back(p.x(), p.y());
  CGAL::refine_Delaunay_mesh_2(cdt, holeSeeds.begin(), holeSeeds.end(), Criteria(kShapeBound, kSizeFactor * s), false);
  Attempt out;
  out.mesh = collectFaces(cdt);
  out.mesh.spacing = s;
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
// that cells near each other in the domain are near each other in memory
// (CellOrder). The curve is laid in the frame the domain was meshed in.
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

struct Closest {
  Attempt attempt;
  double error = INFINITY;  // |cells / target - 1|
};

// Secant steps on log N against log s for one dart realisation, kept inside
// the bracket found so far (N falls as s grows); `best` keeps the closest yet.
void searchSpacing(const PlanarDomain& d, const DiscMeshOptions& o, int variant, Closest& best) {
  const double target = o.targetCells;
  // Saturated dart throwing at spacing s gives about 0.7 / s^2 points per area
  // and twice as many triangles: start there.
  double s = std::sqrt(1.4 * d.area / target), sLo = 0, sHi = INFINITY;  // N(sLo) > target > N(sHi)
  for (int iter = 0; iter < 12; ++iter) {
    Attempt at = meshAtSpacing(d, o.seed, s, variant);
    const double err = at.cells / target - 1;
    if (std::abs(err) < best.error) best = {std::move(at), std::abs(err)};
    if (std::abs(err) <= 0.25 * kCountTolerance) return;
    if (err > 0)
      sLo = std::max(sLo, s);
    else
      sHi = std::min(sHi, s);
    if (sHi < sLo * (1 + 1e-6)) return;  // the bracket closed on a step
    double next = s * std::sqrt(1 + err);
    if (sLo > 0 && std::isfinite(sHi) && !(next > sLo && next < sHi)) next = std::sqrt(sLo * sHi);
    s = next;
  }
}

}  // namespace

double nominalCellSize(double area, long cells) { return std::sqrt(2 * area / cells); }

int segmentCount(double length, double h) { return std::max(1, static_cast<int>(std::lround(length / h))); }

int oddSegmentCount(double length, double h) {
  return 2 * static_cast<int>(std::max(0L, std::lround(0.5 * (length / h - 1)))) + 1;
}

std::vector<Vec2> splitPolygon(const std::vector<Vec2>& corners, const std::vector<int>& segments) {
  std::vector<Vec2> loop;
  for (std::size_t side = 0; side < corners.size(); ++side) {
    const Vec2& p = corners[side];
    const Vec2& q = corners[(side + 1) % corners.size()];
    const int n = segments[side];
    for (int k = 0; k < n; ++k) loop.push_back(p + (q - p) * (static_cast<double>(k) / n));
  }
  return loop;
}

TriangleMesh meshToTargetCount(const PlanarDomain& d, const DiscMeshOptions& o, const std::string& owner,
                               const std::string& hint) {
  Closest best;
  // The count is a step function of s (one dart more or less); on small meshes a
  // step can jump over the whole +-3 % window. Then, and only then, further
  // dart realisations are tried, each from (seed, variant).
  for (int variant = 0; variant < 8 && best.error > kCountTolerance; ++variant) searchSpacing(d, o, variant, best);
  if (best.error > kCountTolerance)
    throw std::invalid_argument(owner + ": could not reach " + std::to_string(o.targetCells) +
                                " cells within 3 % (closest: " + std::to_string(best.attempt.cells) + "); " + hint);
  if (o.cellOrder == CellOrder::Hilbert) orderAlongHilbertCurve(best.attempt.mesh);
  return std::move(best.attempt.mesh);
}

void scaleMesh(TriangleMesh& mesh, double factor) {
  if (factor == 1.0) return;
  for (auto& p : mesh.points) p *= factor;
  mesh.spacing *= factor;
}

}  // namespace dsem
