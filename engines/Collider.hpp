#pragma once
// Contact detection in two phases, rebuilt only when some body has moved far
// enough to matter (a Verlet skin):
//  - broad phase: a cell list over world bounding boxes, O(N log N); bodies much
//    larger than the rest along some axis (plates, platens) are tested against
//    every body by their boxes and the planes of their faces, O(N) per large body;
//  - narrow phase: for each candidate body pair, the feature pairs (vertex–face
//    both ways, edge–edge) whose cores are within r1 + r2 + skin.
// Between rebuilds a feature pair's distance changes by at most the sum of the two
// bodies' largest point displacements, so rebuilding when any body has moved more
// than skin/2 keeps every touching pair listed. Tangential springs of pairs that
// stay listed are carried over a rebuild.
//
// Planar mirror mode (planarMirror, for planar runs of specimens symmetric about
// z = 0, such as extruded prisms): the motion keeps the mirror symmetry z -> -z,
// so a feature pair above the mid-plane and its mirror image below it carry the
// same in-plane force and the same torque about z (their z forces and x, y
// torques cancel). Only one of each mirror pair is listed, with weight 2; pairs
// that are their own mirror (vertical edge on vertical edge) keep weight 1. This
// halves the feature pairs of a CCNBD disc. prepare() checks the symmetry and
// refuses a scene without it.
#include "scene/Body.hpp"
#include "scene/Contact.hpp"
#include "scene/Engine.hpp"
#include "scene/Shape.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace dsem {

class Collider : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("skin", skin_)("automatic_skin", autoSkin_)("planar_mirror", planarMirror)("skip_distant_pairs",
                                                                                 skipDistantPairs);
    f("rebuilds", rebuilds_)("reference_positions", refPosition_)("reference_orientations", refOrientation_);
    f.since(2, "skip_bonded_pairs", skipBondedPairs).since(2, "breaks_seen", breaksSeen_);
  }

  // skin 0: half the smallest sweep radius (or 5 % of the smallest body when
  // no body is rounded).
  explicit Collider(double skin = 0) : skin_(skin) {}
  std::string name() const override { return "Collider"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  bool planarMirror = false;
  // Per-pair Verlet test: each step, every contact gets the bound of how far its
  // two bodies have moved relative to each other since the rebuild
  // (ContactList::slack), and the contact law skips pairs whose gap at the
  // rebuild is larger. Exact: a skipped pair would have come out apart, with its
  // spring zero. Off: every listed pair is evaluated every step.
  bool skipDistantPairs = true;
  // Body pairs joined by an intact bond are not listed: under the rock bond
  // law (engines/RockBondLaw.hpp) the bond carries compression as well, and
  // its faces become a contact when it breaks. A step that finds new breaks
  // rebuilds the list, so a broken face is listed before it is next loaded.
  bool skipBondedPairs = false;

  double skin() const { return skin_; }
  long rebuildCount() const { return rebuilds_; }
  // Body pairs that passed the broad phase at the last rebuild.
  const std::vector<std::pair<int, int>>& candidates() const { return candidates_; }
  void rebuild(Scene& scene);
  // Largest core-point displacement of any body since the last rebuild.
  double maxDisplacementSinceRebuild(const Scene& scene) const;

 private:
  void broadPhase(const Scene& scene);
  void updateSlack(Scene& scene) const;
  // Largest core-point displacement since the rebuild; fills each body's
  // displacement and turn chord (turnChord, axis by axis: a prism turning
  // about its long axis moves its core points by its width, not its length).
  struct BodyMotion {
    Vec3 moved;   // position - reference position
    double turn;  // turn chord since the rebuild
  };
  double measureMotion(const Scene& scene, std::vector<BodyMotion>& motion) const;
  std::vector<BodyMotion> motion_;  // per body, this step
  // Per shape: turnRadii, for the turn bounds. Filled by prepare() (and by
  // measureMotion when shapes were added since, which is const).
  mutable std::vector<TurnRadii> shapeRadii_;
  // The bodies of the listed contacts, sorted: those whose geometry the steps read.
  void collectBodiesInContact(const Scene& scene);

  double skin_;
  bool autoSkin_ = false;
  long rebuilds_ = 0;
  long breaksSeen_ = 0;                            // scene.bonds.breaks.size() at the last rebuild
  std::vector<std::pair<int, int>> bondedPairs_;  // intact bonds' body pairs, sorted (skipBondedPairs)
  void collectBondedPairs(const Scene& scene);
  std::vector<Vec3> refPosition_;
  std::vector<Quat> refOrientation_;
  std::vector<std::pair<int, int>> candidates_;
  // Cell list buffers, kept between rebuilds to avoid reallocation.
  std::vector<int> bodiesInContact_;
  std::vector<Vec3> boxLow_, boxHigh_;  // per body, at the last rebuild
  std::vector<char> isLarge_;           // per body: tested against every body
  std::vector<double> sorted_;
  std::vector<std::vector<FeaturePair>> pairsOf_;
  std::vector<std::vector<Contact>> contactsOf_;
  ContactList fresh_;                                     // geometry refreshed every step for these only
  std::vector<std::pair<std::int64_t, int>> cellOfBody_;  // (cell key, body), sorted
  std::vector<std::int64_t> cellKeys_;                    // occupied cells, sorted
  std::vector<int> cellStart_, smallBodies_, largeBodies_;
  // Planar mirror mode: side of the mid-plane of each vertex, edge and face
  // (+1 above, -1 below, 0 across it).
  std::vector<signed char> vertexSide_, edgeSide_, faceSide_;
  void classifyMirrorSides(const Scene& scene);
};

}  // namespace dsem
