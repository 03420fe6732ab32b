#pragma once
// Contact interactions as contiguous arrays. A Contact is a pair of bodies close
// enough to touch; its feature pairs (vertex–face, face–vertex, edge–edge) are a
// contiguous slice of `pairs`. Indices are global: vertices, faces and edges are
// numbered across the whole scene by WorldGeometry.
#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <tuple>
#include <vector>
#include "scene/Types.hpp"

namespace dsem {

enum class FeatureKind : std::uint8_t {
  VertexFace = 0,  // vertex of body1, face of body2
  FaceVertex = 1,  // face of body1, vertex of body2
  EdgeEdge = 2,    // edge of body1, edge of body2
};

struct FeaturePair {
  FeatureKind kind;
  // How many feature pairs this one stands for: 1, or 2 when the Collider's
  // planar-mirror mode lists one pair of a mirror pair (z -> -z) for both.
  std::uint8_t weight = 1;
  // Core distance minus r1 + r2 when the list was built, rounded down (0 when
  // touching then): the pair cannot touch before its bodies have moved this
  // much relative to each other, so the contact law skips it until then.
  float gap = 0;
  int first;                  // feature of body1
  int second;                 // feature of body2
  Vec3 shear = Vec3::Zero();  // tangential spring elongation, world frame (m)

  auto key() const { return std::tuple(static_cast<int>(kind), first, second); }
};

struct Contact {
  int body1, body2;  // body1 < body2
  int firstPair, pairCount;
};

struct ContactList {
  std::vector<Contact> contacts;  // sorted by (body1, body2)
  std::vector<FeaturePair> pairs;
  // Per contact (empty: unknown, every pair is evaluated): an upper bound on how
  // much any of its feature-pair distances can have shrunk since the list was
  // built. The Collider sets it every step; a pair with gap > slack cannot touch.
  std::vector<double> slack;
  // Counts the lists' rebuilds in this run (not saved): whoever derives data from
  // `pairs` (the contact law's planar reduction) knows when to derive it again.
  std::uint64_t revision = 0;
  // The rule for every code that writes springs, other than the contact law
  // itself and the Collider's rebuild (which bumps `revision`): bump this
  // after writing (today: the quasi-static solver's commit; not saved). The
  // contact law walks only pairs it may have given a spring (ContactLaw.hpp)
  // and walks every pair again when this changes.
  std::uint64_t springEdits = 0;
  // Twins (scene/PlanarFeatures.hpp) share the spring of the first pair of
  // their set: per listed pair, the index of the pair whose spring it holds a
  // copy of, or -1; set by reduceContactList (or startReduction and
  // reduceContact, as the contact law reduces) for list revision `twinRevision`
  // (not saved). The contact law loads only the first of a set and leaves
  // the twins' copies behind (copying them every step cost 8 % of its time at
  // 100,000 cells), marking the list stale.
  std::vector<int> springOf;
  std::uint64_t twinRevision = ~std::uint64_t{0};
  bool twinSpringsStale = false;
  // Springs held outside `pairs`: in planar mode the contact law keeps the
  // in-plane springs of the pairs it walks in slots of its own order, beside
  // the rest of what it reads per pair, so that a step streams those and not
  // the listed records (ContactLaw.hpp, "held springs"). Per slot (as many as
  // listed pairs): the spring (x, y; z is zero for every pair the law has
  // walked) and the listed pair it belongs to, or -1; for list revision
  // `heldRevision` (not saved).
  std::vector<Eigen::Vector2d> heldSpring;
  std::vector<int> heldPair;
  std::uint64_t heldRevision = ~std::uint64_t{0};
  bool heldSpringsStale = false;
  // The rule for every code that reads or writes springs in `pairs` (the
  // Collider's carry-over, the scene file, the quasi-static solver, a test):
  // call this first. It writes the held springs back and gives twins the
  // spring of their set, which is what `pairs` would hold had the law written
  // every listed pair at every step. A refresh of copies, not a change of
  // state. Whoever then writes springs bumps springEdits after, and the law
  // takes them up again (it refuses to if the held ones were still stale).
  void syncSprings() {
    if (heldSpringsStale) {
      if (heldRevision != revision || heldPair.size() != pairs.size() || heldSpring.size() != pairs.size())
        throw std::logic_error("ContactList: held springs are stale but belong to another list");
      for (std::size_t s = 0; s < heldPair.size(); ++s)
        if (heldPair[s] >= 0) pairs[heldPair[s]].shear = Vec3(heldSpring[s].x(), heldSpring[s].y(), 0.0);
      heldSpringsStale = false;
    }
    if (!twinSpringsStale) return;
    if (twinRevision != revision || springOf.size() != pairs.size())
      throw std::logic_error("ContactList: twins' springs are stale but their map belongs to another list");
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (springOf[k] >= 0 && pairs[k].shear != pairs[springOf[k]].shear) pairs[k].shear = pairs[springOf[k]].shear;
    twinSpringsStale = false;
  }
};

}  // namespace dsem
