// The collider's contact set equals an all-pairs brute-force search, exactly,
// over hundreds of steps of a moving packing (Verlet skin and carried springs).
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/Distance.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

namespace dsem {
namespace {

using Key = std::tuple<int, int, int, int, int>;  // body1, body2, kind, first, second

// Every feature pair of every body pair whose cores are closer than r1 + r2, from
// the body geometry directly (world points recomputed here, not read from the cache).
std::set<Key> bruteForceContacts(const Scene& s) {
  std::set<Key> out;
  const int n = static_cast<int>(s.bodies.size());
  std::vector<std::vector<Vec3>> world(n);
  for (int i = 0; i < n; ++i)
    for (const auto& v : s.shapes[s.bodies[i].shape].vertices)
      world[i].push_back(s.bodies[i].position + s.bodies[i].orientation * v);
  const auto& g = s.geometry;  // only for global numbering of features
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Shape& a = s.shapes[s.bodies[i].shape];
      const Shape& b = s.shapes[s.bodies[j].shape];
      const double reach = a.sweepRadius + b.sweepRadius;
      // No core point is farther than coreRadius from its centre: a cheap exact skip.
      if ((s.bodies[i].position - s.bodies[j].position).norm() > a.coreRadius + b.coreRadius + reach) continue;
      auto vf = [&](int bv, const Shape& sv, int bf, const Shape& sf, int kind) {
        for (std::size_t v = 0; v < sv.vertices.size(); ++v)
          for (std::size_t f = 0; f < sf.faces.size(); ++f) {
            const auto& corners = sf.faces[f].vertices;
            const Vec3 n = s.bodies[bf].orientation * sf.faces[f].normal;
            const double d = vertexFace(
                                 world[bv][v], [&](int k) -> const Vec3& { return world[bf][corners[k]]; },
                                 static_cast<int>(corners.size()), n)
                                 .distance;
            if (d < reach && d > 0) {
              const int gv = g.vertexBegin[bv] + static_cast<int>(v), gf = g.faceBegin[bf] + static_cast<int>(f);
              out.insert(kind == 0 ? Key{i, j, 0, gv, gf} : Key{i, j, 1, gf, gv});
            }
          }
      };
      vf(i, a, j, b, 0);
      vf(j, b, i, a, 1);
      for (std::size_t e = 0; e < a.edges.size(); ++e)
        for (std::size_t f = 0; f < b.edges.size(); ++f) {
          const double d = segmentSegment(world[i][a.edges[e][0]], world[i][a.edges[e][1]], world[j][b.edges[f][0]],
                                          world[j][b.edges[f][1]])
                               .distance;
          if (d < reach && d > 0)
            out.insert(Key{i, j, 2, g.edgeBegin[i] + static_cast<int>(e), g.edgeBegin[j] + static_cast<int>(f)});
        }
    }
  return out;
}

std::set<Key> colliderContacts(const Scene& s) {
  std::set<Key> out;
  for (const auto& c : s.contacts.contacts) {
    const double reach = s.shapes[s.bodies[c.body1].shape].sweepRadius + s.shapes[s.bodies[c.body2].shape].sweepRadius;
    for (int k = c.firstPair; k < c.firstPair + c.pairCount; ++k) {
      const auto& p = s.contacts.pairs[k];
      // Recompute from the bodies, so a stale geometry cache would show up as a mismatch.
      const auto& g = s.geometry;
      const Body& b1 = s.bodies[c.body1];
      const Body& b2 = s.bodies[c.body2];
      auto w1 = [&](int gv) -> Vec3 {
        return b1.position + b1.orientation * s.shapes[b1.shape].vertices[gv - g.vertexBegin[c.body1]];
      };
      auto w2 = [&](int gv) -> Vec3 {
        return b2.position + b2.orientation * s.shapes[b2.shape].vertices[gv - g.vertexBegin[c.body2]];
      };
      double d = 0;
      if (p.kind == FeatureKind::EdgeEdge) {
        d = segmentSegment(w1(g.edge[p.first][0]), w1(g.edge[p.first][1]), w2(g.edge[p.second][0]),
                           w2(g.edge[p.second][1]))
                .distance;
      } else {
        const bool vfKind = p.kind == FeatureKind::VertexFace;
        const int face = vfKind ? p.second : p.first, vert = vfKind ? p.first : p.second;
        const Body& bf = vfKind ? b2 : b1;
        const int c0 = g.faceCornerBegin[face], cnt = g.faceCornerBegin[face + 1] - c0;
        auto corner = [&](int k) -> Vec3 { return vfKind ? w2(g.faceCorner[c0 + k]) : w1(g.faceCorner[c0 + k]); };
        const Vec3 n = bf.orientation * s.shapes[bf.shape].faces[face - g.faceBegin[vfKind ? c.body2 : c.body1]].normal;
        d = vertexFace(vfKind ? w1(vert) : w2(vert), corner, cnt, n).distance;
      }
      if (d < reach && d > 0) out.insert(Key{c.body1, c.body2, static_cast<int>(p.kind), p.first, p.second});
    }
  }
  return out;
}

struct BruteForceChecks {
  std::size_t maxContacts = 0;  // most touching feature pairs seen
  long staleChecks = 0;         // comparisons made when the list was stalest
};

// Steps the scene steps + 1 times. Before each step, at the configuration the
// contact law sees (after the Collider ran), the listed touching pairs must
// equal brute force: every `every` steps, and once per rebuild interval when
// the list is most stale (bodies have used up 90 % of the half skin the
// rebuild rule allows). afterStep() runs after each step.
template <class AfterStep>
void stepComparingWithBruteForce(Scene& scene, Collider& collider, int steps, int every, BruteForceChecks& checks,
                                 AfterStep afterStep) {
  long seenRebuilds = collider.rebuildCount();
  bool staleCheckedThisInterval = false;
  for (int s = 0; s <= steps; ++s) {
    scene.engines[0]->run(scene);
    collider.run(scene);
    if (collider.rebuildCount() != seenRebuilds)
      seenRebuilds = collider.rebuildCount(), staleCheckedThisInterval = false;
    const bool stale =
        !staleCheckedThisInterval && collider.maxDisplacementSinceRebuild(scene) > 0.45 * collider.skin();
    if (s % every == 0 || stale) {
      if (stale) staleCheckedThisInterval = true, ++checks.staleChecks;
      const auto expected = bruteForceContacts(scene);
      const auto listed = colliderContacts(scene);
      ASSERT_EQ(listed, expected) << "at step " << s;
      checks.maxContacts = std::max(checks.maxContacts, expected.size());
    }
    scene.step();
    afterStep();
  }
}

TEST(Collider, ContactSetEqualsBruteForceOverAMovingPacking) {
  Scene scene;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  const int mat = scene.addMaterial(Material{2650, 1e6, 1e6, 0.5, 0.3});
  const double size = 0.01, r = 0.001;
  const int side = 7;  // 7 x 7 x 7 = 343 bodies
  for (int ix = 0; ix < side; ++ix)
    for (int iy = 0; iy < side; ++iy)
      for (int iz = 0; iz < side; ++iz) {
        std::vector<Vec3> pts;
        while (pts.size() < 8) {
          const Vec3 p(u(rng), u(rng), u(rng));
          if (p.norm() < 1 && p.norm() > 0.6) pts.push_back((0.5 * size - r) * p);
        }
        const int sh = scene.addShape(convexHullShape(pts, r));
        const int b =
            scene.addBody(sh, mat, Vec3(ix, iy, iz) * 1.0 * size, Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
        // Converge on the centre and spin: plenty of making and breaking contacts.
        scene.bodies[b].velocity =
            -0.5 * (scene.bodies[b].position - Vec3::Constant(3 * size)) / 0.004 + 0.05 * Vec3(u(rng), u(rng), u(rng));
        scene.bodies[b].angularVelocity = 20 * Vec3(u(rng), u(rng), u(rng));
      }
  scene.addEngine<ForceResetter>();
  auto& collider = scene.addEngine<Collider>();
  scene.addEngine<ContactLaw>();
  scene.addEngine<NewtonIntegrator>();
  scene.prepare();
  // 3.6 ms of simulated time, compared with brute force 30 times at regular
  // intervals and once per rebuild interval when the list is most stale.
  const int steps = static_cast<int>(3.6e-3 / scene.clock.dt), every = steps / 30;
  BruteForceChecks checks;
  stepComparingWithBruteForce(scene, collider, steps, every, checks, [] {});
  if (HasFatalFailure()) return;
  const std::size_t maxContacts = checks.maxContacts;
  const long staleChecks = checks.staleChecks;
  EXPECT_GT(maxContacts, 200u);                         // the packing really is in contact
  EXPECT_GT(collider.rebuildCount(), 3);                // the Verlet list was rebuilt
  EXPECT_GT(staleChecks, collider.rebuildCount() / 2);  // and checked when stalest
  EXPECT_LT(collider.rebuildCount(), steps / 2);        // ...but not every step
  std::cout << "[ figures  ] " << steps << " steps, " << staleChecks << " checks at >= 90 % of the skin budget, dt "
            << scene.clock.dt << ", max touching feature pairs " << maxContacts << ", rebuilds "
            << collider.rebuildCount() << "\n";
}

// The turn bounds the Collider's skin and slack and the contact law's quiet
// pairs rest on (turnChord, scene/Body.hpp), against the true motion of every
// core vertex (rotated here, vertex by vertex): the axis-wise bound is never
// below it, for any turn; it is the exact largest chord for a turn about a body
// axis; and for a CCNBD-like prism (30 mm long, about 1.5 mm across) turning
// about its long axis it is its width's chord, not its length's.
TEST(Collider, AxisWiseTurnBoundHoldsForEveryCoreVertexAndIsExactAboutABodyAxis) {
  PrincipalFrame frame;
  const Shape prism =
      triangularPrismShape(Vec3(0, 0, 0), Vec3(1.6e-3, 0.2e-3, 0), Vec3(0.5e-3, 1.4e-3, 0), 0.03, 5e-5, &frame);
  const Shape box = boxShape(Vec3(0.003, 0.001, 0.0005), 1e-4);
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  auto randomUnit = [&]() {
    Vec3 v;
    do v = Vec3(u(rng), u(rng), u(rng));
    while (v.norm() < 0.1 || v.norm() > 1);
    return v.normalized();
  };
  auto trueChord = [](const Shape& s, const Quat& q, const Quat& q0) {
    double worst = 0;
    for (const Vec3& p : s.vertices) worst = std::max(worst, (q * p - q0 * p).norm());
    return worst;
  };
  long checks = 0;
  double tightestGeneral = INFINITY;
  for (const Shape* s : {&prism, &box}) {
    const Vec3 radii = coreAxisRadii(*s);
    for (int i = 0; i < 3; ++i) EXPECT_LE(radii[i], s->coreRadius * (1 + 1e-15));
    for (int trial = 0; trial < 20000; ++trial) {
      const Quat q0(Eigen::AngleAxisd(std::numbers::pi * u(rng), randomUnit()));
      // Any turn: up to 1e-6 rad, or up to half a revolution either way.
      const double angle = trial % 2 ? 1e-6 * u(rng) : std::numbers::pi * u(rng);
      const Quat turn(Eigen::AngleAxisd(angle, randomUnit()));
      const Quat q = turn * q0;
      const double exact = trueChord(*s, q, q0);
      const double bound = turnChord(q, q0, radii, s->coreRadius);
      // The true chord of a hair's turn is a difference of nearly equal points: its own rounding.
      const double rounding = 1e-15 * s->coreRadius;
      ASSERT_GE(bound, exact * (1 - 1e-12) - rounding) << "trial " << trial;
      EXPECT_LE(bound, turnChord(q, q0, s->coreRadius) * (1 + 1e-12) + rounding);  // never looser than the plain chord
      if (exact > 0) tightestGeneral = std::min(tightestGeneral, bound / exact);
      // A turn about body axis k (the body frame's e_k, seen in the world at q0).
      const int k = trial % 3;
      const Quat aboutAxis(Eigen::AngleAxisd(angle, q0 * Vec3::Unit(k)));
      const Quat qa = aboutAxis * q0;
      const double exactAxis = trueChord(*s, qa, q0);
      EXPECT_NEAR(turnChord(qa, q0, radii, s->coreRadius), exactAxis, 1e-9 * exactAxis + rounding) << "trial " << trial;
      checks += 2;
    }
  }
  // The prism's long axis is one of its principal axes (z in the input frame).
  const Vec3 longAxis = frame.rotation.transpose() * Vec3::UnitZ();
  int k;
  longAxis.cwiseAbs().maxCoeff(&k);
  const Vec3 radii = coreAxisRadii(prism);
  EXPECT_LT(radii[k], 2e-3);             // about its width: the triangle's circumradius at most
  EXPECT_GT(prism.coreRadius, 0.015);    // half its length, and more
  const Quat q0 = Quat::Identity();
  const Quat q(Eigen::AngleAxisd(1e-4, Vec3::Unit(k)));
  EXPECT_LT(turnChord(q, q0, radii, prism.coreRadius), turnChord(q, q0, prism.coreRadius) / 7.5);
  std::cout << "[ figures  ] " << checks << " turns checked; prism radii about its axes " << radii.transpose()
            << " m, core radius " << prism.coreRadius << " m; smallest bound / true chord for a general turn "
            << tightestGeneral << "\n";
}

// Long prisms in a planar run, spinning fast about their long axes (z) while
// they converge: the case the axis-wise turn bound is 15 times tighter for,
// so the list is rebuilt far less often. Whatever the bound lets the
// Collider and the contact law leave out must be what brute force leaves
// out: the listed touching pairs equal brute force at regular intervals and
// whenever the list is stalest, and the same run with the per-pair skipping
// off (every listed pair measured every step) ends with the same bits.
TEST(Collider, SpinningPrismsInThePlaneAreListedLikeBruteForceAndSkippedExactly) {
  auto build = [](Scene& scene, bool skipDistantPairs) {
    std::mt19937_64 rng(2027);
    std::uniform_real_distribution<double> u(-1, 1);
    const int mat = scene.addMaterial(Material{2650, 1e6, 1e6, 0.5, 0.3});
    const double spacing = 1.8e-3, r = 1e-4, height = 0.03;
    const int side = 8;  // 64 prisms
    for (int ix = 0; ix < side; ++ix)
      for (int iy = 0; iy < side; ++iy) {
        Vec3 corner[3];
        for (int k = 0; k < 3; ++k) {
          const double angle = 2.0943951023931953 * k + 0.5 * u(rng);
          corner[k] = (0.9e-3 - r) * Vec3(std::cos(angle), std::sin(angle), 0);
        }
        PrincipalFrame frame;
        const int sh = scene.addShape(triangularPrismShape(corner[0], corner[1], corner[2], height, r, &frame));
        const Vec3 centre = Vec3(ix * spacing, iy * spacing, -0.5 * height) + frame.centroid;
        const int b = scene.addBody(sh, mat, centre, Quat(frame.rotation));
        Body& body = scene.bodies[b];
        body.velocity = -0.5 * (Vec3(body.position.x(), body.position.y(), 0) - Vec3::Constant(3.5 * spacing)) / 0.004 +
                        0.02 * Vec3(u(rng), u(rng), 0);
        body.velocity.z() = 0;
        body.angularVelocity = Vec3(0, 0, 300 * u(rng));
      }
    scene.addEngine<ForceResetter>();
    auto& collider = scene.addEngine<Collider>();
    collider.skipDistantPairs = skipDistantPairs;
    scene.addEngine<ContactLaw>().planar = true;
    scene.addEngine<NewtonIntegrator>().planar = true;
    scene.prepare();
    return &collider;
  };
  Scene scene, reference;
  Collider& collider = *build(scene, true);
  build(reference, false);
  const Shape& shape0 = scene.shapes[0];
  ASSERT_LT(coreAxisRadii(shape0).minCoeff(), shape0.coreRadius / 10);  // long and thin, as meant
  const int steps = static_cast<int>(4e-3 / scene.clock.dt), every = std::max(1, steps / 25);
  BruteForceChecks checks;
  // The reference steps alongside; the checked scene runs its Collider twice a
  // step (once to compare, once in step()), which changes nothing: nothing has moved.
  stepComparingWithBruteForce(scene, collider, steps, every, checks, [&] { reference.step(); });
  if (HasFatalFailure()) return;
  const std::size_t maxContacts = checks.maxContacts;
  const long staleChecks = checks.staleChecks;
  EXPECT_GT(maxContacts, 100u);          // in contact
  EXPECT_GT(collider.rebuildCount(), 2);  // rebuilt, and checked when stalest
  EXPECT_GT(staleChecks, collider.rebuildCount() / 2);
  ASSERT_EQ(scene.bodies.size(), reference.bodies.size());
  long differing = 0;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& x = scene.bodies[b];
    const Body& y = reference.bodies[b];
    differing += std::memcmp(x.position.data(), y.position.data(), sizeof(double) * 3) != 0 ||
                 std::memcmp(x.velocity.data(), y.velocity.data(), sizeof(double) * 3) != 0 ||
                 std::memcmp(x.angularVelocity.data(), y.angularVelocity.data(), sizeof(double) * 3) != 0 ||
                 std::memcmp(x.orientation.coeffs().data(), y.orientation.coeffs().data(), sizeof(double) * 4) != 0;
  }
  EXPECT_EQ(differing, 0) << "bodies whose state differs with the skipping off";
  std::cout << "[ figures  ] " << steps << " steps, dt " << scene.clock.dt << ", max touching feature pairs "
            << maxContacts << ", rebuilds " << collider.rebuildCount() << ", checks when stalest " << staleChecks
            << "\n";
}

// The broad phase's other paths: a large plate (tested against every body by its
// box and face planes), a body thrown far beyond 2^21 cells (clamped into the
// last cell), bodies at negative coordinates, and hulls raining onto the plate.
TEST(Collider, LargeFarAndNegativeBodiesAreFoundLikeBruteForce) {
  Scene scene;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1, 1);
  const int mat = scene.addMaterial(Material{2650, 1e6, 1e6, 0.5, 0.3});
  const double size = 0.01, r = 0.001;
  const int plate = scene.addBody(scene.addShape(boxShape(Vec3(0.2, 0.2, 0.005), r)), mat, Vec3(-0.05, -0.05, -0.01));
  scene.bodies[plate].fixedDofs = kDofAll;
  auto hull = [&](const Vec3& at, const Vec3& velocity) {
    std::vector<Vec3> pts;
    while (pts.size() < 8) {
      const Vec3 p(u(rng), u(rng), u(rng));
      if (p.norm() < 1 && p.norm() > 0.6) pts.push_back((0.5 * size - r) * p);
    }
    const int b = scene.addBody(scene.addShape(convexHullShape(pts, r)), mat, at,
                                Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
    scene.bodies[b].velocity = velocity;
    scene.bodies[b].angularVelocity = 30 * Vec3(u(rng), u(rng), u(rng));
  };
  for (int ix = -4; ix < 4; ++ix)
    for (int iy = -4; iy < 4; ++iy)
      hull(Vec3(ix * 1.1 * size, iy * 1.1 * size, 0.002 + 0.004 * (u(rng) + 1)),
           Vec3(0.2 * u(rng), 0.2 * u(rng), -1.0 - u(rng)));
  hull(Vec3(1e5, 0, 0), Vec3(-1, 0, 0));                          // past the last cell along x
  hull(Vec3(1e5 + 0.5 * size, 0.3 * size, 0), Vec3(-1.5, 0, 0));  // and a neighbour there, to meet it
  scene.addEngine<ForceResetter>();
  auto& collider = scene.addEngine<Collider>();
  scene.addEngine<ContactLaw>();
  scene.addEngine<NewtonIntegrator>();
  scene.prepare();
  std::size_t withPlate = 0, farAway = 0, compared = 0;
  const int steps = static_cast<int>(6e-3 / scene.clock.dt), every = std::max(1, steps / 400);
  for (int s = 0; s <= steps; ++s) {
    scene.engines[0]->run(scene);
    collider.run(scene);
    if (s % every == 0) {
      const auto expected = bruteForceContacts(scene);
      ASSERT_EQ(colliderContacts(scene), expected) << "at step " << s;
      for (const auto& k : expected) {
        withPlate += std::get<0>(k) == plate;
        farAway += std::get<0>(k) == static_cast<int>(scene.bodies.size()) - 2;
      }
      ++compared;
    }
    for (std::size_t e = 2; e < scene.engines.size(); ++e) scene.engines[e]->run(scene);
    ++scene.clock.step;
    scene.clock.time += scene.clock.dt;
  }
  std::cout << "[ figures  ] " << compared << " comparisons, touching feature pairs with the plate " << withPlate
            << ", between the two far bodies " << farAway << ", rebuilds " << collider.rebuildCount() << "\n";
  EXPECT_GT(withPlate, 20u);  // the hulls reached the plate
  EXPECT_GT(farAway, 0u);     // the far pair met, beyond the last cell
}

}  // namespace
}  // namespace dsem
