// The contact law's planar mode (scene/PlanarFeatures, ContactLaw::planar): feature
// pairs of extruded bodies measured in the plane must be the 3D kernels' answer.
//  - every listed pair of a disc shaken out of its lattice reduces, and gives the
//    3D kernel's distance and closest points;
//  - bodies that are not extruded, and features on different levels, keep the
//    3D kernel;
//  - the forces on a squeezed disc equal those of the 3D kernels; a loaded run
//    follows the 3D run; 1 and 2 threads give the same bits;
//  - planar mode without planar motion is refused.
#include "TestThreads.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/SceneArchive.hpp"
#include "scene/FeatureDistance.hpp"
#include "scene/Parallel.hpp"
#include "scene/PlanarFeatures.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace dsem;

CcnbdSceneOptions smallDisc(int cells = 150) {
  CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = cells;
  o.strainRate = 4;
  return o;
}

// Compares the planar answer of every reduced listed pair with its 3D kernel;
// returns how many pairs reduced.
long compareReducedPairs(const Scene& scene, const PlanarFeatures& planar, double tolerance, long* general = nullptr,
                         long* perKind = nullptr) {
  const WorldGeometry& g = scene.geometry;
  long reduced = 0, kept = 0;
  for (const FeaturePair& fp : scene.contacts.pairs) {
    const PlanarPair pl = planar.reduce(g, fp);
    if (perKind) ++perKind[static_cast<int>(pl.kind)];
    if (pl.kind == PlanarKind::General) {
      ++kept;
      continue;
    }
    ++reduced;
    const ClosestPoints c3 = featureClosestPoints(g, fp.kind, fp.first, fp.second);
    const ClosestPoints2 c2 = planarClosestPoints(g, pl);
    const double d2 = std::sqrt(c2.squaredDistance);
    EXPECT_NEAR(d2, c3.distance, tolerance)
        << "kind " << static_cast<int>(pl.kind) << " pair " << fp.first << "-" << fp.second;
    if (c3.distance > 1e3 * tolerance) {  // closest points are unique away from zero distance
      EXPECT_NEAR(c2.onFirst.x(), c3.onFirst.x(), tolerance);
      EXPECT_NEAR(c2.onFirst.y(), c3.onFirst.y(), tolerance);
      EXPECT_NEAR(c2.onSecond.x(), c3.onSecond.x(), tolerance);
      EXPECT_NEAR(c2.onSecond.y(), c3.onSecond.y(), tolerance);
    }
  }
  if (general) *general = kept;
  return reduced;
}

TEST(PlanarFeatures, EveryPairOfAShakenDiscReducesToThe3DAnswer) {
  Scene scene;
  CcnbdSceneOptions o = smallDisc();
  const CcnbdScene t = buildCcnbdScene(scene, o);
  scene.prepare();
  const double r = o.specimen.sweepRadius;
  // Shake every particle in the plane by up to 0.4 r and turn it by up to 0.3 r
  // over its size, so pairs overlap, part, and slide past corners; then list again.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int b : t.specimen.particleBodies) {
    Body& body = scene.bodies[b];
    body.position += Vec3(0.4 * r * u(rng), 0.4 * r * u(rng), 0);
    const double turn = 0.3 * r / scene.shapes[body.shape].coreRadius * u(rng);
    body.orientation = (Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ())) * body.orientation).normalized();
  }
  scene.findEngine<Collider>()->rebuild(scene);
  PlanarFeatures planar;
  planar.classify(scene);
  EXPECT_EQ(planar.extrudedBodies(), static_cast<int>(scene.bodies.size()));  // prisms and both platens
  long general = 0, perKind[7] = {};
  const long reduced = compareReducedPairs(scene, planar, 1e-9 * r, &general, perKind);
  // Every reduction occurs, so each kernel was compared.
  for (int k = 1; k < 7; ++k) EXPECT_GT(perKind[k], 0) << "planar kind " << k;
  std::printf(
      "[ figures ] point-segment %ld, segment-point %ld, point-point %ld, segment-segment %ld, "
      "point-cap %ld, cap-point %ld\n",
      perKind[1], perKind[2], perKind[3], perKind[4], perKind[5], perKind[6]);
  long touching = 0;
  for (const FeaturePair& fp : scene.contacts.pairs)
    touching += featureClosestPoints(scene.geometry, fp.kind, fp.first, fp.second).distance < 2 * r;
  std::printf("[ figures ] %ld listed pairs, %ld reduced, %ld kept 3D, %ld touching\n",
              static_cast<long>(scene.contacts.pairs.size()), reduced, general, touching);
  EXPECT_EQ(general, 0);
  EXPECT_EQ(reduced, static_cast<long>(scene.contacts.pairs.size()));
  EXPECT_GT(touching, reduced / 10);  // the comparison covers overlapping pairs
}

// segmentSegmentLowerBound2 never exceeds the distance of two segments, found by
// brute force over both, and is close to it for the nearly parallel segments of
// bonded faces, where segmentSegment2's distance can come out too long.
TEST(PlanarDistance, SegmentLowerBoundIsBelowTheDistanceAndTightWhenNearlyParallel) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  auto bruteForce = [](const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
    // The distance is convex along each segment: the smallest point-segment
    // distance over a fine sampling of one, refined, with the ends of both.
    double best = INFINITY;
    for (int i = 0; i <= 2000; ++i) {
      const Vec2 p = p0 + (i / 2000.0) * (p1 - p0), q = q0 + (i / 2000.0) * (q1 - q0);
      best = std::min({best, (closestOnSegment2(p, q0, q1) - p).norm(), (closestOnSegment2(q, p0, p1) - q).norm()});
    }
    return best;
  };
  double worstTooHigh = 0, worstLoose = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double length = 1.5e-3, offset = 1e-4 * (1 + u(rng));
    const bool nearlyParallel = trial % 2 == 0;
    const double angle = nearlyParallel ? 1e-6 * u(rng) : 0.5 * u(rng);
    const Vec2 p0(0.0375 * u(rng), 0.0375 * u(rng));
    const Vec2 dir(std::cos(3 * u(rng)), std::sin(3 * u(rng)));
    const Vec2 d = dir.normalized(), nrm(-d.y(), d.x());
    const Vec2 p1 = p0 + length * d;
    const Vec2 d2 = Eigen::Rotation2Dd(angle) * d;
    const Vec2 q0 = p0 + offset * nrm + length * u(rng) * 0.5 * d, q1 = q0 + length * (1 + 0.2 * u(rng)) * d2;
    const double bound = segmentSegmentLowerBound2(p0, p1, q0, q1);
    const double exact = bruteForce(p0, p1, q0, q1);
    worstTooHigh = std::max(worstTooHigh, bound - exact);
    if (nearlyParallel) worstLoose = std::max(worstLoose, (exact - bound) / exact);
  }
  std::printf(
      "[ figures ] lower bound above the brute-force distance by at most %.3g m; nearly parallel, at most %.3g "
      "below it (relative)\n",
      worstTooHigh, worstLoose);
  EXPECT_LE(worstTooHigh, 1e-16);  // rounding at coordinates of 0.04 m; the quiet margin is 1e-13 m
  EXPECT_LT(worstLoose, 1e-3);
}

// clampToUnit is std::clamp(v, 0.0, 1.0) without a branch: the same bits for
// every input, the signs of zero, infinities, NaN and the neighbours of 0 and
// 1 included (std::clamp is the reference, compared bit for bit).
TEST(PlanarDistance, BranchFreeClampHasTheBitsOfStdClamp) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.5,
                                inf,
                                -inf,
                                nan,
                                -nan,
                                tiny,
                                -tiny,
                                std::nextafter(1.0, 2.0),
                                std::nextafter(1.0, 0.0),
                                2.0,
                                -1e-300,
                                1e300};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int i = 0; i < 10000; ++i) values.push_back(u(rng));
  int differing = 0, clamped = 0;
  for (const double v : values) {
    const double expected = std::clamp(v, 0.0, 1.0), got = clampToUnit(v);
    differing += std::memcmp(&expected, &got, sizeof(double)) != 0;
    clamped += !(v >= 0.0 && v <= 1.0);
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(clamped, 2500);  // both ends are reached, not only the pass-through
}

// pointOnLevelFace2 searches the edges once; the reference is the search it
// replaced: an inside test that stops at the first edge the point is outside
// of, then every edge for the nearest point. Points around random convex
// polygons, many straight out from a corner, where the corner's two edges give
// the same point up to rounding and the first of equal distances must win
// (with <= instead of < for the nearest, 17 of these differ), and the edge
// cases: no corners, a repeated corner (an edge of length zero), a NaN point.
// The same closest point and distance, bit for bit.
TEST(PlanarDistance, OnePassCapSearchEqualsTheTwoPassSearch) {
  auto twoPass = [](const Vec2& p, const std::vector<Vec2>& c, double orientation) {
    const int count = static_cast<int>(c.size());
    bool inside = true;
    for (int k = 0; k < count && inside; ++k) {
      const Vec2 a = c[k], b = c[k + 1 == count ? 0 : k + 1];
      inside = orientation * cross2(b - a, p - a) >= 0;
    }
    ClosestPoints2 r{p, p, 0};
    if (inside) return r;
    double best = INFINITY;
    for (int k = 0; k < count; ++k) {
      const Vec2 a = c[k], b = c[k + 1 == count ? 0 : k + 1];
      const Vec2 q = closestOnSegment2(p, a, b);
      const double d2 = (q - p).squaredNorm();
      if (d2 < best) best = d2, r.onSecond = q;
    }
    r.squaredDistance = best;
    return r;
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0, differing = 0, inside = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int count = 3 + trial % 6;
    std::vector<double> angles(count);
    for (double& a : angles) a = 2 * std::numbers::pi * u(rng);
    std::sort(angles.begin(), angles.end());
    const Vec2 centre(0.0375 * (2 * u(rng) - 1), 0.0375 * (2 * u(rng) - 1));
    const double radius = 1e-3 * (0.5 + u(rng));
    const bool clockwise = trial % 2 == 1;
    std::vector<Vec2> corners;
    for (int k = 0; k < count; ++k) {
      const double a = clockwise ? -angles[k] : angles[k];
      corners.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
    }
    const double orientation = clockwise ? -1.0 : 1.0;
    for (int probe = 0; probe < 8; ++probe) {
      Vec2 p;
      if (probe < 3) {  // straight out from a corner: nearest to it, a tie of its two edges
        const Vec2& c = corners[probe % count];
        p = c + 1e-4 * u(rng) * (c - centre).normalized();
      } else if (probe == 3) {
        p = centre + 0.3 * radius * Vec2(u(rng) - 0.5, u(rng) - 0.5);  // inside
      } else {
        const double a = 2 * std::numbers::pi * u(rng);
        p = centre + radius * (0.2 + 1.5 * u(rng)) * Vec2(std::cos(a), std::sin(a));
      }
      const ClosestPoints2 expected = twoPass(p, corners, orientation);
      const ClosestPoints2 got = pointOnLevelFace2(
          p, [&](int k) -> Vec2 { return corners[k]; }, count, orientation);
      const double e[5] = {expected.onFirst.x(), expected.onFirst.y(), expected.onSecond.x(), expected.onSecond.y(),
                           expected.squaredDistance};
      const double g[5] = {got.onFirst.x(), got.onFirst.y(), got.onSecond.x(), got.onSecond.y(), got.squaredDistance};
      differing += std::memcmp(e, g, sizeof e) != 0;
      inside += expected.squaredDistance == 0;
      ++compared;
    }
  }
  // The edge cases, against the same reference.
  const std::vector<Vec2> square = {{0, 0}, {1e-3, 0}, {1e-3, 0}, {1e-3, 1e-3}, {0, 1e-3}};  // a repeated corner
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2& p : {Vec2(2e-3, 5e-4), Vec2(1.5e-3, -1e-4), Vec2(5e-4, 5e-4), Vec2(nan, 0.0), Vec2(nan, nan)}) {
    for (const int count : {0, 1, 2, 5}) {
      const std::vector<Vec2> corners(square.begin(), square.begin() + count);
      const ClosestPoints2 expected = twoPass(p, corners, 1.0);
      const ClosestPoints2 got = pointOnLevelFace2(
          p, [&](int k) -> Vec2 { return corners[k]; }, count, 1.0);
      const double e[5] = {expected.onFirst.x(), expected.onFirst.y(), expected.onSecond.x(), expected.onSecond.y(),
                           expected.squaredDistance};
      const double g[5] = {got.onFirst.x(), got.onFirst.y(), got.onSecond.x(), got.onSecond.y(), got.squaredDistance};
      differing += std::memcmp(e, g, sizeof e) != 0;
      ++compared;
    }
  }
  EXPECT_EQ(differing, 0) << "of " << compared;
  EXPECT_GT(inside, 4000);  // the inside case is covered (probe 3 and some of the rest)
}

// The contact law's slots hold a triangular cap's corners and orientation
// (writeCapSlot), written when the list is built; the cap kernel from them
// must give planarClosestPoints's bits then and after the bodies have moved
// and turned in the plane, for both kinds, caps looking up and down, and
// faces of other corner counts (the platens' caps).
TEST(PlanarFeatures, CapSlotsGiveTheBitsOfTheCapKernel) {
  Scene scene;
  CcnbdSceneOptions o = smallDisc();
  const CcnbdScene t = buildCcnbdScene(scene, o);
  scene.findEngine<Collider>()->planarMirror = false;  // both caps listed: the lower ones look down
  scene.prepare();
  const double r = o.specimen.sweepRadius;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  auto shake = [&](double by) {
    for (int b : t.specimen.particleBodies) {
      Body& body = scene.bodies[b];
      body.position += Vec3(by * r * u(rng), by * r * u(rng), 0);
      const double turn = by * r / scene.shapes[body.shape].coreRadius * u(rng);
      body.orientation = (Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ())) * body.orientation).normalized();
    }
  };
  shake(0.4);
  scene.findEngine<Collider>()->rebuild(scene);
  PlanarFeatures planar;
  planar.classify(scene);
  const WorldGeometry& g = scene.geometry;
  struct Cap {
    PlanarPair pair;
    int v[4];
  };
  std::vector<Cap> caps;
  long triangles = 0, others = 0, down = 0, kinds[2] = {0, 0};
  for (const FeaturePair& fp : scene.contacts.pairs) {
    const PlanarPair pl = planar.reduce(g, fp);
    if (pl.kind != PlanarKind::PointCap && pl.kind != PlanarKind::CapPoint) continue;
    Cap c{pl, {}};
    writeCapSlot(g, pl, c.v);
    const int face = pl.kind == PlanarKind::CapPoint ? pl.v[0] : pl.v[1];
    const int corners = g.faceCornerBegin[face + 1] - g.faceCornerBegin[face];
    (corners == 3 ? triangles : others) += 1;
    down += g.normal[face].z() < 0;
    ++kinds[pl.kind == PlanarKind::CapPoint];
    caps.push_back(c);
  }
  long differing = 0, compared = 0, touching = 0, inside = 0;
  auto same = [&](const WorldGeometry& at, const Cap& c) {
    const ClosestPoints2 expected = planarClosestPoints(at, c.pair), got = capSlotClosestPoints(at, c.pair.kind, c.v);
    const double e[5] = {expected.onFirst.x(), expected.onFirst.y(), expected.onSecond.x(), expected.onSecond.y(),
                         expected.squaredDistance};
    const double a[5] = {got.onFirst.x(), got.onFirst.y(), got.onSecond.x(), got.onSecond.y(), got.squaredDistance};
    differing += std::memcmp(e, a, sizeof e) != 0;
    ++compared;
    return expected.squaredDistance;
  };
  WorldGeometry probe;  // the point moved to the middle of the cap: inside, where the orientation decides
  auto compare = [&]() {
    probe = g;
    for (const Cap& c : caps) {
      const double d2 = same(g, c);
      touching += d2 > 0 && d2 < 4 * r * r;
      const int face = c.pair.kind == PlanarKind::CapPoint ? c.pair.v[0] : c.pair.v[1];
      const int point = c.pair.kind == PlanarKind::CapPoint ? c.pair.v[1] : c.pair.v[0];
      Vec3 middle = Vec3::Zero();
      for (int k = g.faceCornerBegin[face]; k < g.faceCornerBegin[face + 1]; ++k) middle += g.vertex[g.faceCorner[k]];
      middle /= g.faceCornerBegin[face + 1] - g.faceCornerBegin[face];
      const Vec3 kept = probe.vertex[point];
      probe.vertex[point] = Vec3(middle.x(), middle.y(), kept.z());
      inside += same(probe, c) == 0;
      probe.vertex[point] = kept;
    }
  };
  compare();
  for (int round = 0; round < 3; ++round) {  // the slots as written, the bodies moved on
    shake(0.2);
    scene.geometry.updatePositions(scene);
    compare();
  }
  std::printf(
      "[ figures ] %ld cap pairs (%ld point-cap, %ld cap-point; %ld triangles, %ld other faces, %ld caps "
      "looking down), %ld comparisons, %ld touching, %ld inside, %ld differing\n",
      static_cast<long>(caps.size()), kinds[0], kinds[1], triangles, others, down, compared, touching, inside,
      differing);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(triangles, 0);
  EXPECT_GT(others, 0);
  EXPECT_GT(down, 0);
  EXPECT_GT(touching, compared / 20);
  EXPECT_EQ(inside, compared / 2);  // every probe at a cap's middle is inside it
}

// A prism of core thickness 2 h - 2 r, one thinner by r beside it (its levels
// half a sweep radius inside the first one's), and a box tilted about x
// beside the other side (bodies 0, 1, 2), of material m; returns the sweep
// radius r.
double addPrismsAndTiltedBox(Scene& scene, const Material& m) {
  const double r = 1e-4, h = 0.01;
  const int mat = scene.addMaterial(m);
  PrincipalFrame f1, f2;
  const int thick =
      scene.addShape(triangularPrismShape(Vec3(0, 0, -h), Vec3(0.01, 0, -h), Vec3(0, 0.01, -h), 2 * h - 2 * r, r, &f1));
  const int thin =
      scene.addShape(triangularPrismShape(Vec3(0.0102, 0, -h + 0.5 * r), Vec3(0.0002, 0.0102, -h + 0.5 * r),
                                          Vec3(0.0102, 0.0102, -h + 0.5 * r), 2 * h - 3 * r, r, &f2));
  const int box = scene.addShape(boxShape(Vec3(0.003, 0.003, 0.003), r));
  scene.addBody(thick, mat, f1.centroid, Quat(f1.rotation));
  scene.addBody(thin, mat, f2.centroid, Quat(f2.rotation));
  scene.addBody(box, mat, Vec3(-0.003 - 1.5 * r, 0.005, 0), Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX())));
  return r;
}

TEST(PlanarFeatures, OtherShapesAndOtherLevelsKeepThe3DKernel) {
  // A prism of core thickness 2 h - 2 r, one thinner by r beside it (its levels
  // half a sweep radius inside the first one's), and a box
  // tilted about x beside the other side: the tilted box is not extruded along
  // z; the thick prism's vertices lie outside the thin one's levels.
  Scene scene;
  const double r = addPrismsAndTiltedBox(scene, Material{});
  scene.addEngine<Collider>(2 * r);
  scene.addEngine<ContactLaw>();
  scene.addEngine<NewtonIntegrator>().planar = true;
  scene.prepare();
  ASSERT_GE(scene.contacts.contacts.size(), 2u);
  PlanarFeatures planar;
  planar.classify(scene);
  EXPECT_EQ(planar.extrudedBodies(), 2);  // the prisms, not the tilted box
  long general = 0;
  const long reduced = compareReducedPairs(scene, planar, 1e-12, &general);
  // Pairs with the box are all 3D; between the prisms, those across levels too.
  long boxPairs = 0, crossLevel = 0;
  const WorldGeometry& g = scene.geometry;
  for (const Contact& c : scene.contacts.contacts)
    for (int k = c.firstPair; k < c.firstPair + c.pairCount; ++k) {
      const FeaturePair& fp = scene.contacts.pairs[k];
      const bool withBox = c.body1 == 2 || c.body2 == 2;
      const PlanarPair pl = planar.reduce(g, fp);
      if (withBox) {
        ++boxPairs;
        EXPECT_EQ(pl.kind, PlanarKind::General);
      } else if (fp.kind == FeatureKind::VertexFace && c.body1 == 0) {
        // A vertex of the thick prism lies outside the thin prism's levels.
        EXPECT_EQ(pl.kind, PlanarKind::General);
        ++crossLevel;
      } else if (fp.kind == FeatureKind::EdgeEdge && c.body1 == 0) {
        // A level edge of the thick prism is outside the thin one's levels too,
        // against its level edges and its vertical ones alike.
        const bool level1 = g.vertex[g.edge[fp.first][0]].z() == g.vertex[g.edge[fp.first][1]].z();
        if (level1) {
          EXPECT_EQ(pl.kind, PlanarKind::General);
          ++crossLevel;
        }
      }
    }
  std::printf("[ figures ] %ld reduced, %ld kept 3D (%ld with the tilted box, %ld across levels)\n", reduced, general,
              boxPairs, crossLevel);
  EXPECT_GT(boxPairs, 0);
  EXPECT_GT(crossLevel, 0);
  EXPECT_GT(reduced, 0);  // the thin prism's vertices against the thick prism's side face
}

// The engines of `scene` up to and including the contact law, once.
void contactForcesOnly(Scene& scene) {
  for (auto& e : scene.engines) {
    e->run(scene);
    if (e->name() == "ContactLaw") break;
  }
}

TEST(PlanarContactLaw, ForcesOnASqueezedDiscEqualThe3DKernels) {
  Scene loaded;
  CcnbdSceneOptions o = smallDisc();
  o.strainRate = 40;
  buildCcnbdScene(loaded, o);
  loaded.run(1500);
  const std::string bytes = sceneToBytes(loaded, SceneFormat::Binary);
  // 0: the 3D kernels; 1: planar, each pair measured; 2: planar, twins merged.
  std::vector<Vec3> force[3], torque[3];
  long active[3] = {0, 0, 0};
  for (int mode : {0, 1, 2}) {
    auto scene = sceneFromBytes(bytes, SceneFormat::Binary, "loaded");
    ContactLaw& law = *scene->findEngine<ContactLaw>();
    law.planar = mode > 0;
    law.mergeTwins = mode == 2;
    scene->prepare();
    contactForcesOnly(*scene);
    force[mode] = scene->force;
    torque[mode] = scene->torque;
    active[mode] = law.activePairs();
    if (mode > 0) {
      EXPECT_EQ(law.planarPairs(), static_cast<long>(scene->contacts.pairs.size()));
    }
    if (mode == 2) {
      EXPECT_GT(law.twinPairs(), static_cast<long>(scene->contacts.pairs.size() / 20));
    }
  }
  double scaleF = 0, scaleT = 0;
  for (std::size_t i = 0; i < force[0].size(); ++i) {
    scaleF = std::max(scaleF, force[0][i].head<2>().norm());
    scaleT = std::max(scaleT, std::abs(torque[0][i].z()));
  }
  EXPECT_GT(scaleF, 1.0);  // really squeezed
  for (int mode : {1, 2}) {
    double worstF = 0, worstT = 0;
    for (std::size_t i = 0; i < force[0].size(); ++i) {
      worstF = std::max(worstF, (force[mode][i] - force[0][i]).head<2>().norm());
      worstT = std::max(worstT, std::abs(torque[mode][i].z() - torque[0][i].z()));
    }
    std::printf(
        "[ figures ] %s: %ld vs %ld touching pairs; largest in-plane force %.4g N, worst difference %.3g of it; "
        "torque about z %.3g of the largest\n",
        mode == 1 ? "planar" : "planar, twins merged", active[mode], active[0], scaleF, worstF / scaleF,
        worstT / scaleT);
    EXPECT_EQ(active[mode], active[0]);
    EXPECT_LT(worstF, 1e-9 * scaleF);
    EXPECT_LT(worstT, 1e-9 * scaleT);
  }
}

TEST(PlanarContactLaw, ALoadedRunFollowsThe3DRunAndIsThreadCountIndependent) {
  double load[2] = {0, 0}, cmod[2] = {0, 0};
  std::vector<double> state[2];
  for (int planar : {0, 1}) {
    dsem::testing::ScopedThreads one(1);
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    o.compressionCountsTowardFailure = false;  // no breaks: a smooth comparison
    o.planarContactKernels = planar == 1;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.run(3000);
    load[planar] = t.loader->load();
    cmod[planar] = t.cmod->cmod();
  }
  std::printf("[ figures ] after 3,000 steps: load %.9g (planar) vs %.9g N (3D), CMOD %.9g vs %.9g m\n", load[1],
              load[0], cmod[1], cmod[0]);
  EXPECT_GT(load[0], 20.0);
  EXPECT_NEAR(load[1], load[0], 2e-5 * load[0]);
  EXPECT_NEAR(cmod[1], cmod[0], 2e-5 * std::abs(cmod[0]));

  // 1 and 2 threads, every parallel loop split: the same bits.
  dsem::testing::ScopedForceParallel split;
  for (int threads : {1, 2}) {
    dsem::testing::ScopedThreads n(threads);
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    o.strainRate = 60;  // breaks and rebuilds within the steps
    buildCcnbdScene(scene, o);
    scene.run(1500);
    EXPECT_GT(scene.findEngine<ContactLaw>()->planarPairs(), 0);
    for (const Body& b : scene.bodies)
      for (int k = 0; k < 3; ++k)
        state[threads - 1].push_back(b.position[k]), state[threads - 1].push_back(b.velocity[k]);
  }
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

// Twins (PlanarFeatures::mergeTwins): pairs merged into an earlier pair of their
// contact pose that pair's problem in the plane, and measuring and loading them
// once with the weight of all gives the run of measuring each.
// With mirror listing (one level lists for both) and without (the two levels'
// copies of a problem are twins too).
TEST(PlanarFeatures, TwinsAreTheSameProblemInThePlane) {
  for (bool mirror : {true, false}) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.findEngine<Collider>()->planarMirror = mirror;
    scene.prepare();
    const double r = o.specimen.sweepRadius;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int b : t.specimen.particleBodies) {  // out of the lattice, as above
      Body& body = scene.bodies[b];
      body.position += Vec3(0.4 * r * u(rng), 0.4 * r * u(rng), 0);
      const double turn = 0.3 * r / scene.shapes[body.shape].coreRadius * u(rng);
      body.orientation = (Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ())) * body.orientation).normalized();
    }
    scene.findEngine<Collider>()->rebuild(scene);
    PlanarFeatures planar;
    planar.classify(scene);
    const WorldGeometry& g = scene.geometry;
    long twins = 0, weightBefore = 0, weightAfter = 0;
    for (const Contact& c : scene.contacts.contacts) {
      const FeaturePair* pairs = scene.contacts.pairs.data() + c.firstPair;
      std::vector<PlanarPair> own(c.pairCount), merged(c.pairCount);
      for (int k = 0; k < c.pairCount; ++k) own[k] = merged[k] = planar.reduce(g, pairs[k]);
      twins += planar.mergeTwins(pairs, merged.data(), c.pairCount);
      for (int k = 0; k < c.pairCount; ++k) {
        weightBefore += pairs[k].weight;
        weightAfter += merged[k].kind == PlanarKind::Twin ? 0 : merged[k].weight;
        if (merged[k].kind != PlanarKind::Twin) continue;
        const int first = merged[k].v[0];
        ASSERT_LT(first, k);
        ASSERT_NE(merged[first].kind, PlanarKind::Twin);
        // The twin's own problem has the first one's closest points, and both the 3D distance.
        const ClosestPoints2 a = planarClosestPoints(g, own[k]), b = planarClosestPoints(g, own[first]);
        EXPECT_NEAR(std::sqrt(a.squaredDistance), std::sqrt(b.squaredDistance), 1e-12 * r);
        EXPECT_NEAR((a.onFirst - b.onFirst).norm(), 0.0, 1e-12 * r);
        EXPECT_NEAR((a.onSecond - b.onSecond).norm(), 0.0, 1e-12 * r);
        const double d3 = featureClosestPoints(g, pairs[k].kind, pairs[k].first, pairs[k].second).distance;
        EXPECT_NEAR(d3, std::sqrt(b.squaredDistance), 1e-9 * r);
      }
    }
    std::printf("[ figures ] %s: %ld of %zu listed pairs are twins of another; weight %ld before and after merging\n",
                mirror ? "mirror listing" : "both levels listed", twins, scene.contacts.pairs.size(), weightAfter);
    EXPECT_GT(twins, static_cast<long>(scene.contacts.pairs.size() / (mirror ? 20 : 3)));
    EXPECT_EQ(weightAfter, weightBefore);  // every feature pair still counts once
  }
}

TEST(PlanarContactLaw, MergingTwinsKeepsTheRunAndTheirSprings) {
  // A smooth loaded run (no breaks), twins merged and measured one by one. The
  // bound is that of the planar-3D comparison, for the same reason: bonded faces
  // start at exactly zero overlap, where rounding decides whether a pair touches,
  // and with it its contact's damping share.
  double load[2] = {0, 0}, cmod[2] = {0, 0};
  long active[2] = {0, 0};
  for (int merge : {0, 1}) {
    dsem::testing::ScopedThreads one(1);
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    o.compressionCountsTowardFailure = false;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.findEngine<ContactLaw>()->mergeTwins = merge == 1;
    scene.run(3000);
    const ContactLaw& law = *scene.findEngine<ContactLaw>();
    load[merge] = t.loader->load();
    cmod[merge] = t.cmod->cmod();
    active[merge] = law.activePairs();
    if (merge) {
      EXPECT_GT(law.twinPairs(), 0);
    } else {
      EXPECT_EQ(law.twinPairs(), 0);
    }
  }
  std::printf(
      "[ figures ] after 3,000 steps: load %.12g (twins merged) vs %.12g N, CMOD %.12g vs %.12g m, "
      "touching %ld vs %ld\n",
      load[1], load[0], cmod[1], cmod[0], active[1], active[0]);
  EXPECT_GT(load[0], 20.0);
  EXPECT_NEAR(load[1], load[0], 2e-5 * load[0]);
  EXPECT_NEAR(cmod[1], cmod[0], 2e-5 * std::abs(cmod[0]));

  // Through breaks and rebuilds, each twin carries the spring of the pair it
  // merged into, so a pair keeps the right spring whichever of a set is first
  // after the next rebuild, and a scene saved from a planar run is complete.
  Scene scene;
  CcnbdSceneOptions o = smallDisc();
  o.strainRate = 60;
  buildCcnbdScene(scene, o);
  scene.run(1500);
  EXPECT_GE(scene.findEngine<Collider>()->rebuildCount(), 2);
  EXPECT_FALSE(scene.bonds.breaks.empty());
  // The law leaves the twins' copies behind; whoever reads them (a scene
  // file, the Collider's carry-over) brings them up to date first.
  EXPECT_TRUE(scene.contacts.twinSpringsStale);
  scene.contacts.syncSprings();
  PlanarFeatures planar;
  planar.classify(scene);
  long twins = 0, sprung = 0;
  for (const Contact& c : scene.contacts.contacts) {
    const FeaturePair* pairs = scene.contacts.pairs.data() + c.firstPair;
    std::vector<PlanarPair> merged(c.pairCount);
    for (int k = 0; k < c.pairCount; ++k) merged[k] = planar.reduce(scene.geometry, pairs[k]);
    planar.mergeTwins(pairs, merged.data(), c.pairCount);
    for (int k = 0; k < c.pairCount; ++k) {
      if (merged[k].kind != PlanarKind::Twin) continue;
      ++twins;
      EXPECT_EQ(pairs[k].shear, pairs[merged[k].v[0]].shear);
      sprung += pairs[k].shear.norm() > 0;
    }
  }
  std::printf("[ figures ] after 1,500 fast steps: %ld twins, %ld of them with a spring\n", twins, sprung);
  EXPECT_GT(sprung, 0);
}

// The contact law loads touching planar pairs two at a time, one per lane of
// an SSE2 register, lane by lane the operations of loadPlanarPair. The same
// fast run (bonds breaking, pairs sliding, the list rebuilt) with it on and
// off: every body's state and every spring the same to the bit. (A lane too
// deep stops the run, so that branch is not reached here.)
// Every body's state and every spring, for a bit-for-bit comparison of two runs.
std::vector<double> everyStateNumber(const Scene& scene) {
  std::vector<double> state;
  for (const Body& b : scene.bodies) {
    state.insert(state.end(), b.position.data(), b.position.data() + 3);
    state.insert(state.end(), b.velocity.data(), b.velocity.data() + 3);
    state.insert(state.end(), b.angularVelocity.data(), b.angularVelocity.data() + 3);
    state.insert(state.end(), b.orientation.coeffs().data(), b.orientation.coeffs().data() + 4);
  }
  // The springs the contact law holds, into the listed pairs (a refresh of copies).
  const_cast<ContactList&>(scene.contacts).syncSprings();
  for (const FeaturePair& p : scene.contacts.pairs) state.insert(state.end(), p.shear.data(), p.shear.data() + 3);
  return state;
}

// The fast 150-cell disc of the bit tests below (60 /s: bonds break and the
// list is rebuilt within 1,500 steps); returns its contact law.
ContactLaw& buildFastSmallDisc(Scene& scene) {
  CcnbdSceneOptions o = smallDisc();
  o.strainRate = 60;
  buildCcnbdScene(scene, o);
  return *scene.findEngine<ContactLaw>();
}

TEST(PlanarContactLaw, TwoPairsPerRegisterGiveTheBitsOfOneAtATime) {
  std::vector<double> state[2];
  long breaks[2] = {0, 0}, rebuilds[2] = {0, 0};
  long paired1[2] = {0, 0};  // with the option on: pair loads made two at a time, and of them sliding
  for (int paired : {0, 1}) {
    Scene scene;
    ContactLaw& law = buildFastSmallDisc(scene);
    law.twoPairsPerRegister = paired == 1;
    // The baseline code's two per SSE2 register; the AVX2 code's four per
    // register are compared with it in AvxCodeGivesTheBitsOfTheBaselineCode.
    law.wideInstructions = false;
    ASSERT_TRUE(law.planar && !law.segmentMeanForcePoint);  // the paths the option pairs
    long pairedLoads = 0, pairedSliding = 0;
    for (int step = 0; step < 1500; ++step) {
      scene.step();
      pairedLoads += law.pairedLoads();
      pairedSliding += law.pairedSliding();
    }
    if (paired) {
      paired1[0] = pairedLoads;
      paired1[1] = pairedSliding;
    } else {
      EXPECT_EQ(pairedLoads, 0);
    }
    state[paired] = everyStateNumber(scene);
    breaks[paired] = static_cast<long>(scene.bonds.breaks.size());
    rebuilds[paired] = scene.findEngine<Collider>()->rebuildCount();
  }
  std::printf(
      "[ figures ] 1,500 fast steps: %zu numbers, %ld breaks, %ld rebuilds; %ld pair loads two at a time, %ld of them "
      "sliding\n",
      state[1].size(), breaks[1], rebuilds[1], paired1[0], paired1[1]);
  EXPECT_GT(paired1[0], 0);  // the paired code ran
  EXPECT_GT(paired1[1], 0);  // and some of its lanes slid
  EXPECT_GT(breaks[1], 0);
  EXPECT_GE(rebuilds[1], 2);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

// The per-contact code compiled for AVX2 (ContactLaw::wideInstructions) and
// for x86-64's baseline give the same bits, through breaks, rebuilds and
// sliding pairs. Where the processor has no AVX2 both runs take the
// baseline code and the test says so.
TEST(PlanarContactLaw, AvxCodeGivesTheBitsOfTheBaselineCode) {
  std::vector<double> state[2];
  long breaks = 0, rebuilds = 0;
  bool used[2] = {false, false};
  for (int wide : {0, 1}) {
    Scene scene;
    ContactLaw& law = buildFastSmallDisc(scene);
    law.wideInstructions = wide == 1;
    for (int step = 0; step < 1500; ++step) scene.step();
    used[wide] = law.wideInstructionsUsed();
    state[wide] = everyStateNumber(scene);
    breaks = static_cast<long>(scene.bonds.breaks.size());
    rebuilds = scene.findEngine<Collider>()->rebuildCount();
  }
  std::printf("[ figures ] 1,500 fast steps, AVX2 code %s: %zu numbers, %ld breaks, %ld rebuilds\n",
              used[1] ? "used" : "not available on this processor (both runs baseline)", state[1].size(), breaks,
              rebuilds);
  EXPECT_FALSE(used[0]);
  EXPECT_EQ(used[1], processorHasAvx2());
  EXPECT_GT(breaks, 0);
  EXPECT_GE(rebuilds, 2);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

// Prefetching reads nothing the law uses: on (from any size) and off, the
// same bits, through breaks and rebuilds (so through first walks and walks
// selected again), on two threads where the shares' seams are prefetched
// across.
TEST(PlanarContactLaw, PrefetchingChangesNoBit) {
  std::vector<double> state[2];
  long breaks = 0, rebuilds = 0;
  for (int on : {0, 1}) {
    Scene scene;
    ContactLaw& law = buildFastSmallDisc(scene);
    law.prefetchFromPairs = on ? 0 : std::numeric_limits<long>::max();
    dsem::testing::ScopedThreads two(2);
    dsem::testing::ScopedForceParallel split;  // a small disc: else its loops run on one thread
    for (int step = 0; step < 1500; ++step) scene.step();
    EXPECT_EQ(law.prefetched(), on == 1);
    state[on] = everyStateNumber(scene);
    breaks = static_cast<long>(scene.bonds.breaks.size());
    rebuilds = scene.findEngine<Collider>()->rebuildCount();
  }
  std::printf("[ figures ] 1,500 fast steps with and without prefetching: %zu numbers, %ld breaks, %ld rebuilds\n",
              state[1].size(), breaks, rebuilds);
  EXPECT_GT(breaks, 0);
  EXPECT_GE(rebuilds, 2);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

// The contact law leaves twins' copies of their first twin's spring behind
// (ContactList::syncSprings), and the Collider brings them up to date
// before it carries springs over to a new list. Through breaks and rebuilds,
// a run left stale and one brought up to date after every step (what the
// law did before) agree to the bit, springs included.
TEST(PlanarContactLaw, TwinsCopiedWhenReadMatchTwinsCopiedEveryStep) {
  std::vector<double> state[2];
  long rebuilds = 0, staleSteps = 0, twins = 0;
  for (int everyStep : {0, 1}) {
    Scene scene;
    const ContactLaw& law = buildFastSmallDisc(scene);
    for (int step = 0; step < 1500; ++step) {
      scene.step();
      if (everyStep)
        scene.contacts.syncSprings();
      else
        staleSteps += scene.contacts.twinSpringsStale ? 1 : 0;
    }
    scene.contacts.syncSprings();
    state[everyStep] = everyStateNumber(scene);
    rebuilds = scene.findEngine<Collider>()->rebuildCount();
    twins = law.twinPairs();
  }
  std::printf("[ figures ] 1,500 fast steps: %ld twins, stale after %ld steps, %ld rebuilds, %zu numbers\n", twins,
              staleSteps, rebuilds, state[0].size());
  EXPECT_GT(twins, 0);
  EXPECT_EQ(staleSteps, 1500);
  EXPECT_GE(rebuilds, 2);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

// The law holds the springs of the pairs it walks in slots of its own, in
// the order it visits them (ContactLaw.hpp, "held springs"), and writes them
// back into the listed pairs when anyone reads them. A run whose springs are
// written back and taken up again after every step (ContactList::springEdits,
// as after the quasi-static solver's commit: every contact's slots back in
// visit order and every pair walked once more) agrees to the bit with a run
// left alone, through breaks and rebuilds.
TEST(PlanarContactLaw, HeldSpringsWrittenBackAndTakenUpEveryStepChangeNoBit) {
  std::vector<double> state[2];
  long rebuilds[2] = {0, 0}, staleSteps = 0, sprung = 0, outOfPlane = 0;
  for (int roundTrip : {0, 1}) {
    Scene scene;
    buildFastSmallDisc(scene);
    for (int step = 0; step < 1500; ++step) {
      scene.step();
      if (!roundTrip) continue;
      staleSteps += scene.contacts.heldSpringsStale ? 1 : 0;
      scene.contacts.syncSprings();
      ++scene.contacts.springEdits;
    }
    state[roundTrip] = everyStateNumber(scene);
    rebuilds[roundTrip] = scene.findEngine<Collider>()->rebuildCount();
    for (const FeaturePair& p : scene.contacts.pairs) {
      sprung += roundTrip && p.shear.norm() > 0;
      outOfPlane += p.shear.z() != 0;
    }
    EXPECT_FALSE(scene.bonds.breaks.empty());
  }
  std::printf("[ figures ] 1,500 fast steps: held springs stale after %ld steps, %ld rebuilds, %ld springs set\n",
              staleSteps, rebuilds[1], sprung);
  EXPECT_EQ(staleSteps, 1500);
  EXPECT_GE(rebuilds[0], 2);
  EXPECT_EQ(rebuilds[0], rebuilds[1]);
  EXPECT_GT(sprung, 0);
  EXPECT_EQ(outOfPlane, 0);
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)), 0);
}

TEST(PlanarContactLaw, PlanarModeWithoutPlanarMotionIsRefused) {
  Scene scene;
  CcnbdSceneOptions o = smallDisc(60);
  buildCcnbdScene(scene, o);
  scene.findEngine<NewtonIntegrator>()->planar = false;
  scene.findEngine<Collider>()->planarMirror = false;
  try {
    scene.prepare();
    FAIL() << "prepared";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ContactLaw.planar needs a planar NewtonIntegrator"), std::string::npos)
        << e.what();
  }
  // A platen driven out of the plane would carry its levels away.
  Scene driven;
  const CcnbdScene t = buildCcnbdScene(driven, o);
  driven.bodies[t.topPlaten].prescribedVelocity.z() = 1e-3;
  try {
    driven.prepare();
    FAIL() << "prepared";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("prescribed motion out of the plane"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// A planar run turns the normals of only the bodies whose pairs keep the 3D
// kernels (WorldGeometry::normalsEachStep): its bits against a run that turns
// every body's normals at every step, as before, and whether most normals
// were indeed left as of the last rebuild.
struct NormalsRun {
  std::vector<double> state;
  long staleNormals = 0;  // normals that differ from their body's pose at the end
  long rebuilds = 0, breaks = 0;
  double largestForceOnBox = 0;
  long generalPairs = 0;  // the box's listed pairs on the 3D kernels, after the first step
};

long staleNormalsOf(const Scene& scene) {
  const WorldGeometry& g = scene.geometry;
  long stale = 0;
  for (std::size_t b = 0; b < g.bodyCount(); ++b) {
    const Eigen::Matrix3d R = g.posedOrientation[b].toRotationMatrix();
    for (int f = g.faceBegin[b]; f < g.faceBegin[b + 1]; ++f) stale += (R * g.bodyFrameNormal[f] != g.normal[f]);
  }
  return stale;
}

}  // namespace

TEST(PlanarContactLaw, NormalsTurnedOnlyWhereReadChangeNoBit) {
  // The fast disc: breaks and rebuilds, every pair in the plane.
  NormalsRun disc[2];
  for (int everyStep : {0, 1}) {
    Scene scene;
    ContactLaw& law = buildFastSmallDisc(scene);
    dsem::testing::ScopedThreads two(2);
    dsem::testing::ScopedForceParallel split;  // a small disc: else its loops run on one thread
    scene.step();                              // prepared: the planar law has turned the per-step normals off
    EXPECT_FALSE(scene.geometry.normalsEachStep);
    scene.geometry.setNormalsEachStep(everyStep == 1);
    for (int step = 1; step < 1500; ++step) scene.step();
    disc[everyStep].staleNormals = staleNormalsOf(scene);
    // The 3D kernels from here on, switched without prepare(): the law turns
    // every normal first (in the run that left most of them behind).
    law.planar = false;
    for (int step = 0; step < 100; ++step) scene.step();
    EXPECT_TRUE(scene.geometry.normalsEachStep);
    EXPECT_EQ(staleNormalsOf(scene), 0);
    disc[everyStep].state = everyStateNumber(scene);
    disc[everyStep].rebuilds = scene.findEngine<Collider>()->rebuildCount();
    disc[everyStep].breaks = static_cast<long>(scene.bonds.breaks.size());
  }
  // Two prisms and a box tilted about x, pushed together and turning: the
  // box's pairs keep the 3D kernels, which read its normals and the prisms'.
  NormalsRun mixed[2];
  for (int everyStep : {0, 1}) {
    Scene scene;
    Material m;
    m.normalStiffness = m.tangentialStiffness = 1e6;
    const double r = addPrismsAndTiltedBox(scene, m);
    const int b = 2;  // the box
    scene.bodies[b].velocity = Vec3(0.05, 0.01, 0);
    scene.bodies[b].angularVelocity = Vec3(0, 0, 3);
    scene.bodies[1].velocity = Vec3(-0.02, 0, 0);
    scene.addEngine<ForceResetter>();
    scene.addEngine<Collider>(2 * r);
    scene.addEngine<ContactLaw>().planar = true;
    scene.addEngine<NewtonIntegrator>().planar = true;
    scene.clock.dt = 1e-6;
    scene.step();
    // The box's pairs are the 3D kernels' (OtherShapesAndOtherLevelsKeepThe3DKernel).
    PlanarFeatures planar;
    planar.classify(scene);
    for (const Contact& c : scene.contacts.contacts)
      for (int k = c.firstPair; k < c.firstPair + c.pairCount && (c.body1 == b || c.body2 == b); ++k)
        mixed[everyStep].generalPairs +=
            planar.reduce(scene.geometry, scene.contacts.pairs[k]).kind == PlanarKind::General;
    scene.geometry.setNormalsEachStep(everyStep == 1);
    for (int step = 1; step < 3000; ++step) {
      scene.step();
      mixed[everyStep].largestForceOnBox = std::max(mixed[everyStep].largestForceOnBox, scene.force[b].norm());
    }
    mixed[everyStep].state = everyStateNumber(scene);
    mixed[everyStep].staleNormals = staleNormalsOf(scene);
    mixed[everyStep].rebuilds = scene.findEngine<Collider>()->rebuildCount();
  }
  std::printf(
      "[ figures ] fast disc: %zu numbers, %ld breaks, %ld rebuilds, %ld normals left as of the last rebuild; "
      "prisms and a tilted box: %ld rebuilds, %ld of the box's pairs on the 3D kernels, largest force on the box "
      "%.3g N, %ld normals left\n",
      disc[0].state.size(), disc[0].breaks, disc[0].rebuilds, disc[0].staleNormals, mixed[0].rebuilds,
      mixed[0].generalPairs, mixed[0].largestForceOnBox, mixed[0].staleNormals);
  for (const NormalsRun* run : {disc, mixed}) {
    ASSERT_EQ(run[0].state.size(), run[1].state.size());
    EXPECT_EQ(std::memcmp(run[0].state.data(), run[1].state.data(), run[0].state.size() * sizeof(double)), 0);
  }
  EXPECT_GT(disc[0].staleNormals, 0);  // most normals left behind, in the planar part
  EXPECT_EQ(disc[1].staleNormals, 0);  // every normal turned at every step
  EXPECT_EQ(mixed[1].staleNormals, 0);
  EXPECT_GT(disc[0].breaks, 0);
  EXPECT_GE(disc[0].rebuilds, 2);
  EXPECT_GT(mixed[0].generalPairs, 0);
  EXPECT_GT(mixed[0].largestForceOnBox, 0);  // the 3D kernels loaded the box
}
