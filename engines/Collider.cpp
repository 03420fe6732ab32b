#include "engines/Collider.hpp"

#include "scene/FeatureDistance.hpp"
#include "scene/Parallel.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dsem {
namespace {

// Narrow phase of one body pair: appends every feature pair whose core distance
// is at most `cutoff`, in (kind, first, second) order.
// Weight of a feature pair whose features lie on sides a and b of the mid-plane
// (planar mirror mode): its mirror lies on sides -a, -b. Of the two, the one with
// the lexicographically larger sides stands for both; a pair that is its own
// mirror (0, 0) stands for itself.
int mirrorWeight(int a, int b) {
  if (a == 0 && b == 0) return 1;
  return (a > -a || (a == -a && b > -b)) ? 2 : 0;
}

// Bodies b1 and b2 have centres c1, c2 and core radii R1, R2.
void listFeaturePairs(const WorldGeometry& g, int b1, int b2, const Vec3& c1, double R1, const Vec3& c2, double R2,
                      double reach, double cutoff, const signed char* vertexSide, const signed char* edgeSide,
                      const signed char* faceSide, std::vector<FeaturePair>& out) {
  // The same cheap bounds and kernels as the contact law, with the listing cutoff.
  auto consider = [&](FeatureKind kind, int first, int second) {
    int weight = 1;
    if (vertexSide) {
      switch (kind) {
        case FeatureKind::VertexFace:
          weight = mirrorWeight(vertexSide[first], faceSide[second]);
          break;
        case FeatureKind::FaceVertex:
          weight = mirrorWeight(faceSide[first], vertexSide[second]);
          break;
        case FeatureKind::EdgeEdge:
          weight = mirrorWeight(edgeSide[first], edgeSide[second]);
          break;
      }
      if (weight == 0) return;
    }
    if (!featuresMayTouch(g, kind, first, second, cutoff)) return;
    const double distance = featureClosestPoints(g, kind, first, second).distance;
    if (distance > cutoff) return;
    // Rounded down so that the float never claims more room than there is.
    float gap = static_cast<float>(std::max(0.0, distance - reach));
    if (static_cast<double>(gap) > distance - reach) gap = std::nextafter(gap, 0.0f);
    out.push_back({kind, static_cast<std::uint8_t>(weight), gap, first, second});
  };
  // A feature farther from the other body's centre than that body's core radius
  // plus the cutoff cannot come within the cutoff of its core: it is skipped
  // whole (in a disc most features of a neighbour face the other way).
  const double reach1 = R1 + cutoff, reach2 = R2 + cutoff;
  auto vertexNear = [&](int v, const Vec3& c, double within) {
    return (g.vertex[v] - c).squaredNorm() <= within * within;
  };
  auto edgeNear = [&](int e, const Vec3& c, double within) {
    const Vec3 middle = 0.5 * (g.vertex[g.edge[e][0]] + g.vertex[g.edge[e][1]]);
    const double bound = within + g.edgeHalfLength[e];
    return (middle - c).squaredNorm() <= bound * bound;
  };
  // Each kind in (kind, first, second) order, as the spring carry-over merge needs.
  for (int v = g.vertexBegin[b1]; v < g.vertexBegin[b1 + 1]; ++v)
    if (vertexNear(v, c2, reach2))
      for (int f = g.faceBegin[b2]; f < g.faceBegin[b2 + 1]; ++f) consider(FeatureKind::VertexFace, v, f);
  for (int f = g.faceBegin[b1]; f < g.faceBegin[b1 + 1]; ++f)
    for (int v = g.vertexBegin[b2]; v < g.vertexBegin[b2 + 1]; ++v)
      if (vertexNear(v, c1, reach1)) consider(FeatureKind::FaceVertex, f, v);
  static thread_local std::vector<char> near2;
  const int e2Begin = g.edgeBegin[b2], e2Count = g.edgeBegin[b2 + 1] - e2Begin;
  near2.resize(std::max<std::size_t>(near2.size(), static_cast<std::size_t>(e2Count)));
  for (int k = 0; k < e2Count; ++k) near2[k] = edgeNear(e2Begin + k, c1, reach1) ? 1 : 0;
  for (int e1 = g.edgeBegin[b1]; e1 < g.edgeBegin[b1 + 1]; ++e1)
    if (edgeNear(e1, c2, reach2))
      for (int k = 0; k < e2Count; ++k)
        if (near2[k]) consider(FeatureKind::EdgeEdge, e1, e2Begin + k);
}

}  // namespace

void Collider::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  rules.nonNegative("skin", skin_, "m; 0: automatic");
  if (!scene || !restored) return;
  if (!refPosition_.empty() &&
      (refPosition_.size() != scene->bodies.size() || refOrientation_.size() != refPosition_.size()))
    rules.fail("reference_positions",
               "its reference positions do not match the " + std::to_string(scene->bodies.size()) + " bodies");
  for (const Vec3& p : refPosition_) rules.finite("reference_positions", p, "a reference position");
  for (const Quat& q : refOrientation_)
    if (!q.coeffs().allFinite()) rules.fail("reference_orientations", "a reference orientation is not finite");
}

void Collider::prepare(Scene& scene) {
  checkParameters(&scene);
  shapeRadii_ = turnRadii(scene.shapes);  // before anything measures motion, a restored scene included
  if (skin_ <= 0 || autoSkin_) {
    autoSkin_ = true;
    double minSweep = std::numeric_limits<double>::infinity(), minSize = minSweep;
    for (const auto& b : scene.bodies) {
      const Shape& s = scene.shapes[b.shape];
      if (s.sweepRadius > 0) minSweep = std::min(minSweep, s.sweepRadius);
      minSize = std::min(minSize, s.boundingRadius());
    }
    skin_ = std::isfinite(minSweep) ? 0.5 * minSweep : (std::isfinite(minSize) ? 0.05 * minSize : 1e-3);
  }
  if (planarMirror) {
    scene.geometry.updatePositions(scene);
    classifyMirrorSides(scene);
  }
  if (restored && refPosition_.size() == scene.bodies.size()) {
    // The lists and reference positions came from a checkpoint: rebuilding now
    // would change when the next rebuild comes, and with it the listing.
    collectBodiesInContact(scene);
    return;
  }
  rebuild(scene);
}

void Collider::collectBodiesInContact(const Scene& scene) {
  bodiesInContact_.clear();
  for (const Contact& c : scene.contacts.contacts) {
    bodiesInContact_.push_back(c.body1);
    bodiesInContact_.push_back(c.body2);
  }
  std::sort(bodiesInContact_.begin(), bodiesInContact_.end());
  bodiesInContact_.erase(std::unique(bodiesInContact_.begin(), bodiesInContact_.end()), bodiesInContact_.end());
}

void Collider::classifyMirrorSides(const Scene& scene) {
  const WorldGeometry& g = scene.geometry;
  const int n = static_cast<int>(scene.bodies.size());
  vertexSide_.assign(g.vertex.size(), 0);
  edgeSide_.assign(g.edge.size(), 0);
  faceSide_.assign(g.normal.size(), 0);
  for (int b = 0; b < n; ++b) {
    const Body& body = scene.bodies[b];
    const double scale = scene.shapes[body.shape].boundingRadius();
    const double tol = 1e-9 * scale;
    auto refuse = [&](const std::string& why) {
      throw std::invalid_argument("Collider.planarMirror: body " + std::to_string(b) + " " + why +
                                  "; the scene is not symmetric about z = 0, turn planarMirror off");
    };
    if (std::abs(body.position.z()) > tol) refuse("is not centred on z = 0");
    // Every vertex has its mirror image in the same body.
    for (int v = g.vertexBegin[b]; v < g.vertexBegin[b + 1]; ++v) {
      const Vec3 mirror(g.vertex[v].x(), g.vertex[v].y(), -g.vertex[v].z());
      bool found = false;
      for (int u = g.vertexBegin[b]; u < g.vertexBegin[b + 1] && !found; ++u)
        found = (g.vertex[u] - mirror).norm() <= tol;
      if (!found) refuse("has a vertex without a mirror image");
      vertexSide_[v] = g.vertex[v].z() > tol ? 1 : (g.vertex[v].z() < -tol ? -1 : 0);
    }
    for (int e = g.edgeBegin[b]; e < g.edgeBegin[b + 1]; ++e) {
      const int s0 = vertexSide_[g.edge[e][0]], s1 = vertexSide_[g.edge[e][1]];
      edgeSide_[e] = static_cast<signed char>(s0 == s1 ? s0 : (s0 + s1 > 0 ? 1 : (s0 + s1 < 0 ? -1 : 0)));
    }
    for (int f = g.faceBegin[b]; f < g.faceBegin[b + 1]; ++f) {
      bool above = true, below = true;
      for (int k = g.faceCornerBegin[f]; k < g.faceCornerBegin[f + 1]; ++k) {
        above = above && vertexSide_[g.faceCorner[k]] > 0;
        below = below && vertexSide_[g.faceCorner[k]] < 0;
      }
      faceSide_[f] = static_cast<signed char>(above ? 1 : (below ? -1 : 0));
    }
  }
}

double Collider::measureMotion(const Scene& scene, std::vector<BodyMotion>& motion) const {
  const long n = static_cast<long>(scene.bodies.size());
  motion.resize(n);
  // prepare() fills them; a shape added since without prepare() is read here first.
  if (shapeRadii_.size() != scene.shapes.size()) shapeRadii_ = turnRadii(scene.shapes);
  double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= parallelThresholds.bodies)
  for (long i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    const TurnRadii& radii = shapeRadii_[b.shape];
    BodyMotion& m = motion[i];
    m.turn = turnChord(b.orientation, refOrientation_[i], radii.axis, radii.core);
    m.moved = b.position - refPosition_[i];
    const double d = m.moved.norm() + m.turn;
    worst = std::max(worst, d);
  }
  return worst;
}

double Collider::maxDisplacementSinceRebuild(const Scene& scene) const {
  std::vector<BodyMotion> motion;
  return measureMotion(scene, motion);
}

void Collider::run(Scene& scene) {
  // One pass over the bodies gives the rebuild test and, per body, the
  // displacement and turn the slack bounds need (computed once per body, not
  // once per contact).
  const bool newBreaks = skipBondedPairs && static_cast<long>(scene.bonds.breaks.size()) != breaksSeen_;
  if (2.0 * measureMotion(scene, motion_) > skin_ || newBreaks) {
    rebuild(scene);
    measureMotion(scene, motion_);  // against the new reference
  } else {
    // Only bodies with listed feature pairs are read before the next rebuild.
    scene.geometry.updatePositions(scene, bodiesInContact_);
  }
  updateSlack(scene);
}

void Collider::updateSlack(Scene& scene) const {
  ContactList& list = scene.contacts;
  const long nc = static_cast<long>(list.contacts.size());
  if (!skipDistantPairs) {
    list.slack.clear();
    return;
  }
  list.slack.resize(nc);
  // A feature pair's distance shrinks by at most the relative displacement of
  // its two points: |dx1 - dx2| plus the two bodies' turn chords (turnChord).
  // The small margin covers the rounding of the distance kernels. The second
  // body is anywhere in memory: one 32-byte record of it, where its position,
  // reference position and turn were three lines past the caches.
  const double margin = 1e-9 * skin_;
#pragma omp parallel for schedule(static) if (nc >= parallelThresholds.contacts)
  for (long c = 0; c < nc; ++c) {
    const BodyMotion &mi = motion_[list.contacts[c].body1], &mj = motion_[list.contacts[c].body2];
    const Vec3 relative = mi.moved - mj.moved;
    list.slack[c] = relative.norm() + mi.turn + mj.turn + margin;
  }
}

// A hot kernel, over 100 lines: the cell list, the large bodies' box tests and
// the candidate pairs share one pass over the bodies, kept whole so that the
// per-body data is read once (docs/performance.md, the profile).
void Collider::broadPhase(const Scene& scene) {
  const int n = static_cast<int>(scene.bodies.size());
  candidates_.clear();
  smallBodies_.clear();
  largeBodies_.clear();
  if (n < 2) return;
  // World bounding boxes of the cores, grown by the sweep radius and half the
  // skin: two bodies whose boxes are apart along some axis are farther apart
  // than r1 + r2 + skin. Boxes, not spheres: a CCNBD prism is 30 mm long in z and
  // 1.5 mm across, and its bounding sphere would meet those of most of the disc.
  const WorldGeometry& g = scene.geometry;
  boxLow_.resize(n);
  boxHigh_.resize(n);
  for (int i = 0; i < n; ++i) {
    Vec3 lo = g.vertex[g.vertexBegin[i]], hi = lo;
    for (int v = g.vertexBegin[i] + 1; v < g.vertexBegin[i + 1]; ++v) {
      lo = lo.cwiseMin(g.vertex[v]);
      hi = hi.cwiseMax(g.vertex[v]);
    }
    const double grow = scene.shapes[scene.bodies[i].shape].sweepRadius + 0.5 * skin_;
    boxLow_[i] = lo.array() - grow;
    boxHigh_[i] = hi.array() + grow;
  }
  auto boxesMeet = [&](int i, int j) {
    return (boxLow_[i].array() <= boxHigh_[j].array()).all() && (boxLow_[j].array() <= boxHigh_[i].array()).all();
  };
  // Bodies much larger than the rest along some axis (plates, walls, platens)
  // would set the cell size: they are tested against every body instead.
  Vec3 median;
  sorted_.resize(n);
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < n; ++i) sorted_[i] = boxHigh_[i][k] - boxLow_[i][k];
    std::nth_element(sorted_.begin(), sorted_.begin() + n / 2, sorted_.end());
    median[k] = sorted_[n / 2];
  }
  isLarge_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    isLarge_[i] = ((boxHigh_[i] - boxLow_[i]).array() > 8.0 * median.array()).any() ? 1 : 0;
    (isLarge_[i] ? largeBodies_ : smallBodies_).push_back(i);
  }

  // Cell list over the small bodies: per axis, cells as long as the longest box,
  // so two boxes that meet have their centres in neighbouring cells. Cells are
  // keyed by their integer coordinates and found by binary search among the
  // occupied ones, so a body thrown far from the rest (a fragment after
  // failure) costs nothing: a dense grid over the bounding box would have to
  // coarsen until each cell held much of the specimen.
  if (!smallBodies_.empty()) {
    Vec3 cell = Vec3::Zero(), lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    for (int i : smallBodies_) {
      cell = cell.cwiseMax(boxHigh_[i] - boxLow_[i]);
      lo = lo.cwiseMin(0.5 * (boxLow_[i] + boxHigh_[i]));
    }
    cell *= 1.0 + 1e-12;  // so that rounding cannot put two touching widest boxes two cells apart
    // 21 bits per axis; a body beyond 2^21 cells shares the last cell (slower, still right).
    constexpr std::int64_t axisCells = std::int64_t{1} << 21;
    auto coordinate = [&](int i, int k) {
      const double c = std::floor((0.5 * (boxLow_[i][k] + boxHigh_[i][k]) - lo[k]) / cell[k]);
      return static_cast<std::int64_t>(std::clamp(c, 0.0, static_cast<double>(axisCells - 1)));
    };
    auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) { return (z * axisCells + y) * axisCells + x; };
    cellOfBody_.clear();
    for (int i : smallBodies_) cellOfBody_.push_back({key(coordinate(i, 0), coordinate(i, 1), coordinate(i, 2)), i});
    std::sort(cellOfBody_.begin(), cellOfBody_.end());
    cellKeys_.clear();
    cellStart_.clear();
    for (std::size_t k = 0; k < cellOfBody_.size(); ++k)
      if (k == 0 || cellOfBody_[k].first != cellOfBody_[k - 1].first) {
        cellKeys_.push_back(cellOfBody_[k].first);
        cellStart_.push_back(static_cast<int>(k));
      }
    cellStart_.push_back(static_cast<int>(cellOfBody_.size()));

    for (int i : smallBodies_) {
      const std::int64_t cx = coordinate(i, 0), cy = coordinate(i, 1), cz = coordinate(i, 2);
      for (std::int64_t z = std::max<std::int64_t>(0, cz - 1); z <= std::min(axisCells - 1, cz + 1); ++z)
        for (std::int64_t y = std::max<std::int64_t>(0, cy - 1); y <= std::min(axisCells - 1, cy + 1); ++y) {
          // The three cells x - 1 .. x + 1 are consecutive keys.
          const std::int64_t first = key(std::max<std::int64_t>(0, cx - 1), y, z);
          const std::int64_t last = key(std::min(axisCells - 1, cx + 1), y, z);
          for (auto it = std::lower_bound(cellKeys_.begin(), cellKeys_.end(), first);
               it != cellKeys_.end() && *it <= last; ++it) {
            const std::size_t c = static_cast<std::size_t>(it - cellKeys_.begin());
            for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
              const int j = cellOfBody_[k].second;
              if (j <= i || (scene.bodies[i].isFixed(kDofAll) && scene.bodies[j].isFixed(kDofAll))) continue;
              if (boxesMeet(i, j)) candidates_.emplace_back(i, j);
            }
          }
        }
    }
  }
  // Large bodies: their boxes must meet, and the largest signed distance to the
  // core's face planes (a lower bound of the distance to the core) must be small.
  for (int L : largeBodies_) {
    const Shape& sl = scene.shapes[scene.bodies[L].shape];
    for (int j = 0; j < n; ++j) {
      // Two bodies that both move only as prescribed exert forces nobody integrates.
      if (j == L || (scene.bodies[L].isFixed(kDofAll) && scene.bodies[j].isFixed(kDofAll))) continue;
      if (j < L && isLarge_[j]) continue;  // a large-large pair, seen from j
      if (!boxesMeet(L, j)) continue;
      const Vec3& p = scene.bodies[j].position;
      double planeDistance = -std::numeric_limits<double>::infinity();
      for (int f = g.faceBegin[L]; f < g.faceBegin[L + 1]; ++f)
        planeDistance = std::max(planeDistance, (p - g.vertex[g.faceCorner[g.faceCornerBegin[f]]]).dot(g.normal[f]));
      const Shape& sj = scene.shapes[scene.bodies[j].shape];
      if (planeDistance <= sj.coreRadius + sj.sweepRadius + sl.sweepRadius + skin_)
        candidates_.emplace_back(std::min(L, j), std::max(L, j));
    }
  }
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
  if (skipBondedPairs) {
    collectBondedPairs(scene);
    std::erase_if(candidates_, [&](const std::pair<int, int>& c) {
      return std::binary_search(bondedPairs_.begin(), bondedPairs_.end(), c);
    });
  }
}

void Collider::collectBondedPairs(const Scene& scene) {
  bondedPairs_.clear();
  for (const Bond& b : scene.bonds.bonds)
    if (!b.broken) bondedPairs_.emplace_back(std::min(b.body1, b.body2), std::max(b.body1, b.body2));
  std::sort(bondedPairs_.begin(), bondedPairs_.end());
}

void Collider::rebuild(Scene& scene) {
  ++rebuilds_;
  breaksSeen_ = static_cast<long>(scene.bonds.breaks.size());
  scene.geometry.updatePositions(scene);
  broadPhase(scene);
  const WorldGeometry& g = scene.geometry;

  // Narrow phase, each thread on a contiguous block of candidates so that the
  // concatenated result is in candidate order whatever the thread count.
  const int threads = omp_get_max_threads();
  // Per-thread buffers are members: they keep their capacity across rebuilds.
  pairsOf_.resize(threads);
  contactsOf_.resize(threads);
  for (auto& v : pairsOf_) v.clear();
  for (auto& v : contactsOf_) v.clear();
  auto& pairsOf = pairsOf_;
  auto& contactsOf = contactsOf_;
  const long m = static_cast<long>(candidates_.size());
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const auto [begin, end] = threadShare(m, t, nt);
    auto& pairs = pairsOf[t];
    auto& cs = contactsOf[t];
    for (long c = begin; c < end; ++c) {
      const auto [i, j] = candidates_[c];
      const double reach =
          scene.shapes[scene.bodies[i].shape].sweepRadius + scene.shapes[scene.bodies[j].shape].sweepRadius;
      const double cutoff = reach + skin_;
      const int before = static_cast<int>(pairs.size());
      const Body& bi = scene.bodies[i];
      const Body& bj = scene.bodies[j];
      const double ri = scene.shapes[bi.shape].coreRadius, rj = scene.shapes[bj.shape].coreRadius;
      if (planarMirror)
        listFeaturePairs(g, i, j, bi.position, ri, bj.position, rj, reach, cutoff, vertexSide_.data(), edgeSide_.data(),
                         faceSide_.data(), pairs);
      else
        listFeaturePairs(g, i, j, bi.position, ri, bj.position, rj, reach, cutoff, nullptr, nullptr, nullptr, pairs);
      const int count = static_cast<int>(pairs.size()) - before;
      if (count > 0) cs.push_back({i, j, before, count});
    }
  }
  ContactList& fresh = fresh_;
  fresh.contacts.clear();
  fresh.pairs.clear();
  for (int t = 0; t < threads; ++t) {
    const int offset = static_cast<int>(fresh.pairs.size());
    for (auto c : contactsOf[t]) {
      c.firstPair += offset;
      fresh.contacts.push_back(c);
    }
    fresh.pairs.insert(fresh.pairs.end(), pairsOf[t].begin(), pairsOf[t].end());
  }

  // Carry tangential springs over: both lists are sorted by body pair, and each
  // contact's pairs by key. Twins carry theirs too, so bring them up to date.
  scene.contacts.syncSprings();
  const ContactList& old = scene.contacts;
  std::size_t o = 0;
  for (const Contact& c : fresh.contacts) {
    while (o < old.contacts.size() &&
           std::pair(old.contacts[o].body1, old.contacts[o].body2) < std::pair(c.body1, c.body2))
      ++o;
    if (o == old.contacts.size()) break;
    const Contact& oc = old.contacts[o];
    if (oc.body1 != c.body1 || oc.body2 != c.body2) continue;
    int k = oc.firstPair;
    const int kEnd = oc.firstPair + oc.pairCount;
    for (int p = c.firstPair; p < c.firstPair + c.pairCount; ++p) {
      while (k < kEnd && old.pairs[k].key() < fresh.pairs[p].key()) ++k;
      // A pair apart now is not touching: the contact law would zero its spring
      // at this very step, and it may skip the pair from now on.
      if (k < kEnd && old.pairs[k].key() == fresh.pairs[p].key() && fresh.pairs[p].gap == 0)
        fresh.pairs[p].shear = old.pairs[k].shear;
    }
  }
  fresh.revision = scene.contacts.revision + 1;
  fresh.twinSpringsStale = false;    // every spring is its own until the list is reduced
  fresh.heldSpringsStale = false;    // and in `pairs` until the contact law takes them up
  std::swap(scene.contacts, fresh);  // fresh_ keeps the old lists' capacity for next time
  scene.contacts.slack.clear();      // the bounds belonged to the old list; run() sets new ones
  collectBodiesInContact(scene);

  refPosition_.resize(scene.bodies.size());
  refOrientation_.resize(scene.bodies.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    refPosition_[i] = scene.bodies[i].position;
    refOrientation_[i] = scene.bodies[i].orientation;
  }
}

}  // namespace dsem
