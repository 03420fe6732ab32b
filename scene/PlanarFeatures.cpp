#include "scene/PlanarFeatures.hpp"

#include "scene/Parallel.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>

namespace dsem {

void PlanarFeatures::classify(const Scene& scene) {
  const WorldGeometry& g = scene.geometry;
  const int n = static_cast<int>(g.bodyCount());
  bodyExtruded_.assign(n, 0);
  tolerance_.assign(n, 0.0);
  edgeZ_.assign(g.edge.size(), {0, 0});
  edgeVertical_.assign(g.edge.size(), 0);
  faceZ_.assign(g.normal.size(), {0, 0});
  sideCorners_.assign(g.normal.size(), {0, 0});
  column_.resize(g.vertex.size());
  for (std::size_t v = 0; v < column_.size(); ++v) column_[v] = static_cast<int>(v);
  extrudedBodies_ = 0;
  for (int b = 0; b < n; ++b) {
    // The same tolerance as the Collider's mirror check: far below any feature
    // size, far above the rounding of a world vertex.
    const double tol = 1e-9 * scene.shapes[scene.bodies[b].shape].boundingRadius();
    tolerance_[b] = tol;
    double zLow = INFINITY, zHigh = -INFINITY;
    for (int v = g.vertexBegin[b]; v < g.vertexBegin[b + 1]; ++v) {
      zLow = std::min(zLow, g.vertex[v].z());
      zHigh = std::max(zHigh, g.vertex[v].z());
    }
    bool extruded = zHigh - zLow > tol;
    auto onLevel = [&](double z) { return std::abs(z - zHigh) <= tol || std::abs(z - zLow) <= tol; };
    for (int v = g.vertexBegin[b]; v < g.vertexBegin[b + 1] && extruded; ++v) extruded = onLevel(g.vertex[v].z());
    for (int e = g.edgeBegin[b]; e < g.edgeBegin[b + 1] && extruded; ++e) {
      const Vec3& p = g.vertex[g.edge[e][0]];
      const Vec3& q = g.vertex[g.edge[e][1]];
      edgeZ_[e] = {std::min(p.z(), q.z()), std::max(p.z(), q.z())};
      if (std::abs(p.z() - q.z()) > tol) {
        edgeVertical_[e] = 1;
        extruded = std::hypot(p.x() - q.x(), p.y() - q.y()) <= tol;
      }
    }
    for (int f = g.faceBegin[b]; f < g.faceBegin[b + 1] && extruded; ++f) {
      const int c0 = g.faceCornerBegin[f], c1 = g.faceCornerBegin[f + 1];
      double lo = INFINITY, hi = -INFINITY;
      for (int k = c0; k < c1; ++k) {
        lo = std::min(lo, g.vertex[g.faceCorner[k]].z());
        hi = std::max(hi, g.vertex[g.faceCorner[k]].z());
      }
      faceZ_[f] = {lo, hi};
      const double nz = g.normal[f].z();
      if (hi - lo <= tol) {
        extruded = std::abs(std::abs(nz) - 1.0) <= 1e-9;  // a cap
        continue;
      }
      // A side: a vertical quad, two corners on each level over the same two points.
      extruded = std::abs(nz) <= 1e-9 && c1 - c0 == 4;
      if (!extruded) break;
      int top[2], bottom[2], nt = 0, nb = 0;
      for (int k = c0; k < c1; ++k) {
        const int v = g.faceCorner[k];
        if (std::abs(g.vertex[v].z() - hi) <= tol) {
          if (nt < 2) top[nt] = v;
          ++nt;
        } else {
          if (nb < 2) bottom[nb] = v;
          ++nb;
        }
      }
      extruded = nt == 2 && nb == 2;
      if (!extruded) break;
      auto over = [&](int a, int c) {
        return std::hypot(g.vertex[a].x() - g.vertex[c].x(), g.vertex[a].y() - g.vertex[c].y()) <= tol;
      };
      extruded =
          (over(top[0], bottom[0]) && over(top[1], bottom[1])) || (over(top[0], bottom[1]) && over(top[1], bottom[0]));
      sideCorners_[f] = {top[0], top[1]};
    }
    bodyExtruded_[b] = extruded ? 1 : 0;
    if (extruded)
      for (int e = g.edgeBegin[b]; e < g.edgeBegin[b + 1]; ++e)
        if (edgeVertical_[e]) column_[g.edge[e][0]] = column_[g.edge[e][1]] = std::min(g.edge[e][0], g.edge[e][1]);
    extrudedBodies_ += extruded ? 1 : 0;
  }
}

int PlanarFeatures::mergeTwins(const FeaturePair* pairs, PlanarPair* reduced, int count) const {
  // The problem a reduced pair poses, by columns, segments with their ends in
  // order; caps and General pairs are left alone.
  struct Key {
    PlanarKind kind;
    int c[4];
    bool operator==(const Key&) const = default;
  };
  auto keyOf = [&](const PlanarPair& p, Key& k) {
    auto col = [&](int v) { return column_[v]; };
    auto segment = [&](int* out, int a, int b) {
      out[0] = std::min(col(a), col(b));
      out[1] = std::max(col(a), col(b));
    };
    k = {p.kind, {0, 0, 0, 0}};
    switch (p.kind) {
      case PlanarKind::PointSegment:
        k.c[0] = col(p.v[0]);
        segment(k.c + 1, p.v[1], p.v[2]);
        return true;
      case PlanarKind::SegmentPoint:
        segment(k.c, p.v[0], p.v[1]);
        k.c[2] = col(p.v[2]);
        return true;
      case PlanarKind::PointPoint:
        k.c[0] = col(p.v[0]), k.c[1] = col(p.v[1]);
        return true;
      case PlanarKind::SegmentSegment:
        segment(k.c, p.v[0], p.v[1]);
        segment(k.c + 2, p.v[2], p.v[3]);
        return true;
      default:
        return false;
    }
  };
  for (int k = 0; k < count; ++k) reduced[k].weight = pairs[k].weight;
  // Keys once per pair (a contact has a few dozen pairs: the pairwise search is cheap).
  static thread_local std::vector<Key> keys;
  static thread_local std::vector<char> hasKey;
  keys.resize(count);
  hasKey.resize(count);
  for (int k = 0; k < count; ++k) hasKey[k] = keyOf(reduced[k], keys[k]);
  int twins = 0;
  for (int k = 1; k < count; ++k) {
    if (!hasKey[k]) continue;
    for (int j = 0; j < k; ++j) {
      if (!hasKey[j] || reduced[j].kind == PlanarKind::Twin || !(keys[k] == keys[j])) continue;
      if (reduced[j].weight + reduced[k].weight > 255) continue;
      reduced[j].weight = static_cast<std::uint8_t>(reduced[j].weight + reduced[k].weight);
      reduced[k] = PlanarPair{PlanarKind::Twin, 0, {j, 0, 0, 0}};
      ++twins;
      break;
    }
  }
  return twins;
}

PlanarPair PlanarFeatures::reduce(const WorldGeometry& g, const FeaturePair& pair) const {
  PlanarPair r;
  int b1 = 0, b2 = 0;
  switch (pair.kind) {
    case FeatureKind::VertexFace:
      b1 = g.bodyOfVertex[pair.first], b2 = g.bodyOfFace[pair.second];
      break;
    case FeatureKind::FaceVertex:
      b1 = g.bodyOfFace[pair.first], b2 = g.bodyOfVertex[pair.second];
      break;
    case FeatureKind::EdgeEdge:
      b1 = g.bodyOfEdge[pair.first], b2 = g.bodyOfEdge[pair.second];
      break;
  }
  if (!bodyExtruded_[b1] || !bodyExtruded_[b2]) return r;
  const double tol = std::max(tolerance_[b1], tolerance_[b2]);
  auto within = [&](double z, const Range& range) { return z >= range.low - tol && z <= range.high + tol; };
  auto isCap = [&](int face) { return faceZ_[face].high - faceZ_[face].low <= tol; };
  auto set = [&](PlanarKind kind, int a, int b, int c = 0, int d = 0) {
    r.kind = kind;
    r.v[0] = a, r.v[1] = b, r.v[2] = c, r.v[3] = d;
  };
  switch (pair.kind) {
    case FeatureKind::VertexFace: {
      const int v = pair.first, f = pair.second;
      if (!within(g.vertex[v].z(), faceZ_[f])) break;
      if (isCap(f))
        set(PlanarKind::PointCap, v, f);
      else
        set(PlanarKind::PointSegment, v, sideCorners_[f][0], sideCorners_[f][1]);
      break;
    }
    case FeatureKind::FaceVertex: {
      const int f = pair.first, v = pair.second;
      if (!within(g.vertex[v].z(), faceZ_[f])) break;
      if (isCap(f))
        set(PlanarKind::CapPoint, f, v);
      else
        set(PlanarKind::SegmentPoint, sideCorners_[f][0], sideCorners_[f][1], v);
      break;
    }
    case FeatureKind::EdgeEdge: {
      const int e1 = pair.first, e2 = pair.second;
      const Range& z1 = edgeZ_[e1];
      const Range& z2 = edgeZ_[e2];
      const bool vertical1 = edgeVertical_[e1], vertical2 = edgeVertical_[e2];
      if (vertical1 && vertical2) {
        if (z1.low <= z2.high + tol && z2.low <= z1.high + tol)
          set(PlanarKind::PointPoint, g.edge[e1][0], g.edge[e2][0]);
      } else if (vertical2) {
        if (within(z1.low, z2)) set(PlanarKind::SegmentPoint, g.edge[e1][0], g.edge[e1][1], g.edge[e2][0]);
      } else if (vertical1) {
        if (within(z2.low, z1)) set(PlanarKind::PointSegment, g.edge[e1][0], g.edge[e2][0], g.edge[e2][1]);
      } else if (std::abs(z1.low - z2.low) <= tol) {
        set(PlanarKind::SegmentSegment, g.edge[e1][0], g.edge[e1][1], g.edge[e2][0], g.edge[e2][1]);
      }
      break;
    }
  }
  return r;
}

PlanarReduction reduceContact(const PlanarFeatures& features, const WorldGeometry& g, ContactList& list,
                              const Contact& c, PlanarPair* out, bool mergeTwins) {
  PlanarReduction counts;
  FeaturePair* pairs = list.pairs.data() + c.firstPair;
  for (int k = 0; k < c.pairCount; ++k) {
    out[k] = features.reduce(g, pairs[k]);
    out[k].weight = pairs[k].weight;
    counts.reduced += out[k].kind != PlanarKind::General ? 1 : 0;
  }
  if (!mergeTwins) return counts;
  counts.twins = features.mergeTwins(pairs, out, c.pairCount);
  // The Collider carries a spring over to a pair listed at zero gap; where
  // rounding gave the first of a set a gap and a twin none, the set keeps
  // the twin's spring.
  for (int k = 0; k < c.pairCount; ++k)
    if (out[k].kind == PlanarKind::Twin) {
      Vec3& first = pairs[out[k].v[0]].shear;
      if (first.isZero(0) && !pairs[k].shear.isZero(0)) first = pairs[k].shear;
      list.springOf[c.firstPair + k] = c.firstPair + out[k].v[0];
    }
  return counts;
}

void startReduction(ContactList& list, bool mergeTwins) {
  // The merge reads twins' springs: bring them up to date (a second
  // reduction of one list, by the quasi-static solver after the contact law).
  list.syncSprings();
  // A reduction without merging leaves the map to one with: the contact law
  // merges (and leaves twins' copies behind) or does not, whatever another
  // engine's reduction of the same list did.
  if (!mergeTwins) return;
  list.springOf.assign(list.pairs.size(), -1);
  list.twinRevision = list.revision;
}

void reduceContactList(const PlanarFeatures& features, const WorldGeometry& g, ContactList& list,
                       std::vector<PlanarPair>& out, bool mergeTwins, long& reduced, long& twins) {
  // Contact by contact, each independent of the others: in parallel (after a
  // rebuild the whole list is reduced at once, while every other engine
  // waits). Counts are integers: their sums do not depend on the order.
  startReduction(list, mergeTwins);
  const long nc = static_cast<long>(list.contacts.size());
  out.resize(list.pairs.size());
  long reducedCount = 0, twinCount = 0;
#pragma omp parallel for schedule(static) reduction(+ : reducedCount, twinCount) if (nc >= parallelThresholds.contacts)
  for (long ci = 0; ci < nc; ++ci) {
    const Contact& c = list.contacts[ci];
    const PlanarReduction counts = reduceContact(features, g, list, c, out.data() + c.firstPair, mergeTwins);
    reducedCount += counts.reduced;
    twinCount += counts.twins;
  }
  reduced = reducedCount;
  twins = twinCount;
}

}  // namespace dsem
