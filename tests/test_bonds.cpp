// Cohesive bonds (docs/design.md section 4; paper Eq. 1 and 2) against hand calculations:
//  - bondSharedFaces finds the face pair of two sphero-boxes placed face to face
//    r1 + r2 apart, with A, L0 and anchors as defined, and refuses pairs that do
//    not share a face;
//  - prescribed separation, shear, compression and rotations of a bonded pair give
//    the strains, forces and torques worked out in each test;
//  - a bar of bonded boxes under an end load stretches by F sum(L0_i / (Bn A_i));
//  - both failure criteria hold exactly on their surface and fail just past it;
//    pulled and sheared pairs break at the first step past eps_th, in mode I and
//    mode II, and leave no force behind;
//  - 1 and 2 threads give bit-identical bond forces.
#include "engines/BondStrainUpdater.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "scene/BondFactory.hpp"
#include "scene/Parallel.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "tests/TestThreads.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsem {
namespace {

// Two sphero-cubes, core half extent h, sweep radius r, along x and touching on
// their facing sphero faces: body1 at the origin, body2 at 2 (h + r) on x.
// Bond: face +x of body1 and face -x of body2, A = (2h)^2, L0 = 2r, n = +x,
// bond point V = (h + r, 0, 0), anchors on the core planes x = h and x = h + 2r.
constexpr double kH = 1e-3, kR = 1e-4;
constexpr double kArea = 4 * kH * kH;  // 4e-6 m^2
constexpr double kL0 = 2 * kR;         // 2e-4 m
constexpr double kBn = 50e9, kBt = 10e9;

void bondedPair(Scene& scene) {
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  scene.addBody(shape, mat, Vec3::Zero());
  scene.addBody(shape, mat, Vec3(2 * (kH + kR), 0, 0));
  bondSharedFaces(scene, 0, 1, 1e-9);
}

// Zeroes the accumulators and runs the bond engine once on the bodies as they are.
void evaluate(Scene& scene, BondStrainUpdater& bsu) {
  ForceResetter().run(scene);
  bsu.prepare(scene);
  bsu.run(scene);
}

::testing::AssertionResult vecNear(const Vec3& got, const Vec3& want, double tol) {
  if ((got - want).norm() <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got (" << got.transpose() << "), want (" << want.transpose()
                                       << "), |diff| = " << (got - want).norm() << " > " << tol;
}

// The AVX2 code (BondStrainUpdater::wideInstructions: four bonds a register)
// against the baseline code and against bondState, which the quasi-static
// solver judges with: the same bits for strains, forces and torques, with
// every body turned about a skew axis and skew bond normals and anchors (so
// that every term of every sum matters), 13 intact bonds (a last group of
// one) and a broken one among them.
TEST(BondStrainUpdater, AvxCodeGivesTheBitsOfBondState) {
  Scene scene;
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  constexpr int kPairs = 14;
  for (int i = 0; i < kPairs; ++i) {
    const Vec3 at(0, 10 * kH * i, 0);
    scene.addBody(shape, mat, at);
    scene.addBody(shape, mat, at + Vec3(2 * (kH + kR), 0, 0));
    bondSharedFaces(scene, 2 * i, 2 * i + 1, 1e-9);
  }
  ASSERT_EQ(scene.bonds.bonds.size(), static_cast<std::size_t>(kPairs));
  scene.bonds.bonds[5].broken = true;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  // Skew normals and anchors too (a box's are along its axes, with zeros
  // that would hide the order of a sum).
  for (Bond& bd : scene.bonds.bonds) {
    bd.normal1 = (bd.normal1 + 0.3 * Vec3(u(rng), u(rng), u(rng))).normalized();
    bd.normal2 = (bd.normal2 + 0.3 * Vec3(u(rng), u(rng), u(rng))).normalized();
    bd.anchor1 += 0.5 * kH * Vec3(u(rng), u(rng), u(rng));
    bd.anchor2 += 0.5 * kH * Vec3(u(rng), u(rng), u(rng));
  }
  for (Body& b : scene.bodies) {
    b.position += 2e-5 * Vec3(u(rng), u(rng), u(rng));
    b.orientation = Quat(Eigen::AngleAxisd(0.02 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized())) * b.orientation;
  }
  std::vector<double> numbers[2];
  bool used[2] = {false, false};
  for (int wide : {0, 1}) {
    BondStrainUpdater bsu;
    bsu.wideInstructions = wide == 1;
    evaluate(scene, bsu);
    used[wide] = bsu.wideInstructionsUsed();
    for (const Bond& bd : scene.bonds.bonds) {
      if (bd.broken) continue;  // not updated
      numbers[wide].push_back(bd.strainNormal);
      numbers[wide].push_back(bd.strainTangential);
      const Body &b1 = scene.bodies[bd.body1], &b2 = scene.bodies[bd.body2];
      const BondState st = bondState(bd, b1, b2, b1.orientation.toRotationMatrix(), b2.orientation.toRotationMatrix(),
                                     bsu.normalModulus, bsu.tangentialModulus);
      EXPECT_EQ(std::memcmp(&st.strainNormal, &bd.strainNormal, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&st.strainTangential, &bd.strainTangential, sizeof(double)), 0);
    }
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      numbers[wide].insert(numbers[wide].end(), scene.force[i].data(), scene.force[i].data() + 3);
      numbers[wide].insert(numbers[wide].end(), scene.torque[i].data(), scene.torque[i].data() + 3);
    }
    for (Bond& bd : scene.bonds.bonds) bd.strainNormal = bd.strainTangential = -1;  // no left-overs
  }
  std::printf("[ figures ] %d bonds, AVX2 code %s\n", kPairs,
              used[1] ? "used" : "not available on this processor (both runs baseline)");
  EXPECT_FALSE(used[0]);
  EXPECT_EQ(used[1], processorHasAvx2());
  ASSERT_EQ(numbers[0].size(), numbers[1].size());
  EXPECT_EQ(std::memcmp(numbers[0].data(), numbers[1].data(), numbers[0].size() * sizeof(double)), 0);
  EXPECT_GT(std::abs(numbers[1][0]), 1e-6);  // the bonds are strained: the numbers say something
}

// ---------------------------------------------------------------- BondFactory

TEST(BondFactory, FindsTheFacingPairOfTwoSpheroBoxes) {
  Scene scene;
  bondedPair(scene);
  ASSERT_EQ(scene.bonds.bonds.size(), 1u);
  const Bond& b = scene.bonds.bonds[0];
  EXPECT_EQ(b.body1, 0);
  EXPECT_EQ(b.body2, 1);
  EXPECT_TRUE(vecNear(b.normal1, Vec3(1, 0, 0), 1e-15));
  EXPECT_TRUE(vecNear(b.normal2, Vec3(-1, 0, 0), 1e-15));
  EXPECT_NEAR(b.area, kArea, 1e-20);
  EXPECT_NEAR(b.length, kL0, 1e-18);
  // V = (h + r, 0, 0) moved back by L0/2 = r onto each side.
  EXPECT_TRUE(vecNear(b.anchor1, Vec3(kH, 0, 0), 1e-18));
  EXPECT_TRUE(vecNear(b.anchor2, Vec3(-kH, 0, 0), 1e-18));
  EXPECT_FALSE(b.broken);
  // At rest: no strain, no force.
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  EXPECT_NEAR(scene.bonds.bonds[0].strainNormal, 0, 1e-14);
  EXPECT_NEAR(scene.bonds.bonds[0].strainTangential, 0, 1e-14);
  EXPECT_NEAR(scene.force[0].norm(), 0, 1e-4);
}

// Unequal, offset faces, body2 turned a quarter revolution about x (its frame
// differs from the world): body1 core 1 x 1 x 1 mm half extents, r1 = 0.1 mm;
// body2 core 1 x 0.5 x 0.25 mm, r2 = 0.05 mm, centred 0.3 mm up in y, 0.2 mm in z.
// A1 = 4 mm^2, A2 = (2 * 0.5)(2 * 0.25) = 0.5 mm^2 -> A = 2.25 mm^2;
// c1 = (1, 0, 0) mm, c2 = (1.15, 0.3, 0.2) mm -> L0 = 0.15 mm,
// V = (1.075, 0.15, 0.1) mm, p1 = V - 0.075 x, p2 = V + 0.075 x.
TEST(BondFactory, UnequalOffsetFacesGiveMeanAreaAndCentroidMidpoint) {
  Scene scene;
  const int s1 = scene.addShape(boxShape(Vec3(1e-3, 1e-3, 1e-3), 1e-4));
  const int s2 = scene.addShape(boxShape(Vec3(1e-3, 0.25e-3, 0.5e-3), 0.5e-4));  // turned: y <-> z
  const int mat = scene.addMaterial(Material{});
  scene.addBody(s1, mat, Vec3::Zero());
  const Quat turn(Eigen::AngleAxisd(0.5 * 3.14159265358979323846, Vec3::UnitX()));
  const Vec3 x2(1e-3 + 1.5e-4 + 1e-3, 0.3e-3, 0.2e-3);
  scene.addBody(s2, mat, x2, turn);
  const int k = bondSharedFaces(scene, 0, 1);
  const Bond& b = scene.bonds.bonds[k];
  EXPECT_NEAR(b.area, 2.25e-6, 1e-20);
  EXPECT_NEAR(b.length, 1.5e-4, 1e-18);
  const Vec3 V(1.075e-3, 0.15e-3, 0.1e-3);
  EXPECT_TRUE(vecNear(b.anchor1, V - Vec3(0.75e-4, 0, 0), 1e-18));
  const Body& b2 = scene.bodies[1];
  EXPECT_TRUE(vecNear(b2.position + b2.orientation * b.anchor2, V + Vec3(0.75e-4, 0, 0), 1e-18));
  EXPECT_TRUE(vecNear(b2.orientation * b.normal2, Vec3(-1, 0, 0), 1e-15));
  const FaceArea fa = faceAreaCentroid(scene.shapes[s2], b.face2);
  EXPECT_NEAR(fa.area, 0.5e-6, 1e-20);
  EXPECT_TRUE(vecNear(fa.centroid, Vec3(-1e-3, 0, 0), 1e-18));
}

TEST(BondFactory, AreaCentroidOfAnIrregularFace) {
  // Prism over the triangle (0,0), (3,0), (0,3) mm, height 1 mm: its base is the
  // triangle, area 4.5 mm^2 with centroid at (1, 1) mm in the input frame.
  PrincipalFrame frame;
  const Shape s = triangularPrismShape(Vec3(0, 0, 0), Vec3(3e-3, 0, 0), Vec3(0, 3e-3, 0), 1e-3, 1e-4, &frame);
  bool found = false;
  for (int f = 0; f < static_cast<int>(s.faces.size()); ++f) {
    const Vec3 nIn = frame.rotation * s.faces[f].normal;
    if (nIn.z() > 0.999) {
      const FaceArea fa = faceAreaCentroid(s, f);
      EXPECT_NEAR(fa.area, 4.5e-6, 1e-18);
      EXPECT_TRUE(vecNear(frame.centroid + frame.rotation * fa.centroid, Vec3(1e-3, 1e-3, 1e-3), 1e-15));
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

std::string factoryError(const Vec3& x2, const Quat& q2 = Quat::Identity()) {
  Scene scene;
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  scene.addBody(shape, mat, Vec3::Zero());
  scene.addBody(shape, mat, x2, q2);
  try {
    bondSharedFaces(scene, 0, 1, 1e-6);
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(scene.bonds.bonds.empty());
    return e.what();
  }
  return "no exception";
}

TEST(BondFactory, RefusesBodiesThatShareNoFace) {
  const double d = 2 * (kH + kR);
  // A gap of 1 um: the planes are 0.201 mm apart, not r1 + r2 = 0.2 mm.
  EXPECT_NE(factoryError(Vec3(d + 1e-6, 0, 0)).find("apart"), std::string::npos) << factoryError(Vec3(d + 1e-6, 0, 0));
  // Side by side diagonally: the +x/-x planes are 2r apart but the squares miss.
  EXPECT_NE(factoryError(Vec3(d, d, 0)).find("do not overlap"), std::string::npos) << factoryError(Vec3(d, d, 0));
  // Turned by 0.1 rad about z: no face pair is parallel.
  const Quat tilt(Eigen::AngleAxisd(0.1, Vec3::UnitZ()));
  EXPECT_NE(factoryError(Vec3(d, 0, 0), tilt).find("parallel"), std::string::npos) << factoryError(Vec3(d, 0, 0), tilt);
  Scene scene;
  bondedPair(scene);
  EXPECT_THROW(bondSharedFaces(scene, 0, 0, 1e-6), std::invalid_argument);
  EXPECT_THROW(bondSharedFaces(scene, 0, 2, 1e-6), std::out_of_range);
}

// ---------------------------------------------------------------- BondStrain

// Pulled apart by delta along n: D = (L0 + delta) n, eps_n = delta / L0 = 5e-4,
// |F| = Bn A delta / L0 = 50e9 * 4e-6 * 5e-4 = 100 N, body2 pulled back towards
// body1 (-x), body1 towards body2 (+x); the force acts on the line of centres,
// so no torque. Stiffness per body: max(Bn, Bt) A / L0 = 1e9 N/m.
TEST(BondStrain, NormalSeparation) {
  Scene scene;
  bondedPair(scene);
  const double delta = 1e-7;
  scene.bodies[1].position.x() += delta;
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  const Bond& b = scene.bonds.bonds[0];
  EXPECT_NEAR(b.strainNormal, 5e-4, 1e-12);
  EXPECT_NEAR(b.strainTangential, 0, 1e-14);
  EXPECT_TRUE(vecNear(scene.force[1], Vec3(-100, 0, 0), 1e-6));
  EXPECT_TRUE(vecNear(scene.force[0], Vec3(100, 0, 0), 1e-6));
  EXPECT_EQ(scene.force[0], -scene.force[1]);
  EXPECT_TRUE(vecNear(scene.torque[0], Vec3::Zero(), 1e-15));
  EXPECT_TRUE(vecNear(scene.torque[1], Vec3::Zero(), 1e-15));
  EXPECT_DOUBLE_EQ(scene.stiffness[0], 1e9);
  EXPECT_DOUBLE_EQ(scene.stiffness[1], 1e9);
  EXPECT_DOUBLE_EQ(bsu.stiffnessBound(scene), 1e9);
  std::printf("[ figures  ] separation 1e-7 m: eps_n %.12g (want 5e-4), F2 %.12g N (want -100)\n", b.strainNormal,
              scene.force[1].x());
}

// Body2 shifted by s = 1e-7 m along the in-plane direction u = (0, 0.6, 0.8):
// D = L0 n + s u, D . n = L0 -> eps_n = 0; t_d = s u, eps_t = s / L0 = 5e-4;
// F on body1 = Bt A t_d / L0 = 10e9 * 4e-6 * 5e-4 u = 20 N u (dragged along),
// on body2 -20 N u (held back: the bond resists the shear). Force point
// x = V + s u / 2; torques tau_i = (x - centre_i) x F_i; with u = y they would be
// (h + r) * 20 = 0.022 N m about +z on both. In general (h + r) e_x x 20 u on
// both, exactly: the s u / 2 part of the lever is parallel to F.
TEST(BondStrain, TangentialShear) {
  Scene scene;
  bondedPair(scene);
  const double s = 1e-7;
  const Vec3 u(0, 0.6, 0.8);
  scene.bodies[1].position += s * u;
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  const Bond& b = scene.bonds.bonds[0];
  EXPECT_NEAR(b.strainNormal, 0, 1e-12);
  EXPECT_NEAR(b.strainTangential, 5e-4, 1e-12);
  const Vec3 f1 = 20.0 * u;
  EXPECT_TRUE(vecNear(scene.force[0], f1, 1e-6));
  EXPECT_TRUE(vecNear(scene.force[1], -f1, 1e-6));
  const Vec3 x = Vec3(kH + kR, 0, 0) + 0.5 * s * u;
  const Vec3 t1 = (x - scene.bodies[0].position).cross(f1);
  const Vec3 t2 = (x - scene.bodies[1].position).cross(-f1);
  EXPECT_TRUE(vecNear(scene.torque[0], t1, 1e-9));
  EXPECT_TRUE(vecNear(scene.torque[1], t2, 1e-9));
  // By hand: (h + r) e_x x 20 u = 0.022 (0, -0.8, 0.6) on both.
  EXPECT_TRUE(vecNear(scene.torque[0], 0.022 * Vec3(0, -0.8, 0.6), 1e-9));
  EXPECT_TRUE(vecNear(scene.torque[1], 0.022 * Vec3(0, -0.8, 0.6), 1e-9));
  std::printf("[ figures  ] shear 1e-7 m: eps_t %.12g (want 5e-4), |F| %.12g N (want 20), tau1 (%.6g %.6g %.6g)\n",
              b.strainTangential, scene.force[0].norm(), scene.torque[0].x(), scene.torque[0].y(), scene.torque[0].z());
}

// Pushed together by 1e-7 m: eps_n = -5e-4 is stored, the bond pushes nothing
// (compression belongs to the contact law); its springs still count for dt.
TEST(BondStrain, CompressionStoresNegativeStrainAndGivesNoForce) {
  Scene scene;
  bondedPair(scene);
  scene.bodies[1].position.x() -= 1e-7;
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  EXPECT_NEAR(scene.bonds.bonds[0].strainNormal, -5e-4, 1e-12);
  EXPECT_EQ(scene.bonds.bonds[0].strainTangential, 0.0);
  EXPECT_EQ(scene.force[0], Vec3::Zero());
  EXPECT_EQ(scene.force[1], Vec3::Zero());
  EXPECT_EQ(scene.torque[1], Vec3::Zero());
  EXPECT_DOUBLE_EQ(scene.stiffness[1], 1e9);
}

void rotateBody(Body& b, const Quat& q, const Vec3& pivot) {
  b.position = pivot + q * (b.position - pivot);
  b.orientation = (q * b.orientation).normalized();
}

// Body2 turned by theta about an axis a in the face plane through the bond point
// V. Its anchor p2 = V + r e_x turns with it to V + r R e_x, its normal to -R e_x;
// n bisects e_x and R e_x, so D = r (e_x + R e_x) = 2 r cos(theta/2) n:
// eps_n = cos(theta/2) - 1 (a second-order shortening), t_d = 0, eps_t = 0, and
// no force at all (normal clamped in compression). A point bond has no bending
// stiffness of its own about its bond point.
TEST(BondStrain, RotationAboutTheBondPoint) {
  Scene scene;
  bondedPair(scene);
  const double theta = 1e-3;
  const Vec3 a = Vec3(0, 0.6, 0.8);
  rotateBody(scene.bodies[1], Quat(Eigen::AngleAxisd(theta, a)), Vec3(kH + kR, 0, 0));
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  const Bond& b = scene.bonds.bonds[0];
  const double want = std::cos(0.5 * theta) - 1;  // -1.25e-7
  EXPECT_NEAR(b.strainNormal, want, 1e-14);
  EXPECT_NEAR(b.strainTangential, 0, 1e-12);
  EXPECT_NEAR(scene.force[1].norm(), 0, 1e-3 * 1e-6);  // vs ~200 N for eps_t = 1e-3
  std::printf("[ figures  ] bend 1e-3 rad about bond point: eps_n %.6g (want %.6g), eps_t %.3g, |F| %.3g N\n",
              b.strainNormal, want, b.strainTangential, scene.force[1].norm());
}

// Body2 turned by theta about z through its own centre C2 = (2(h + r), 0, 0).
// Its anchor at C2 - h e_x goes to C2 - h (cos, sin, 0); n = (cos(theta/2),
// sin(theta/2), 0), tangent t = (-sin(theta/2), cos(theta/2), 0), p1 = (h, 0, 0):
// D = (h (1 - cos theta) + 2r, -h sin theta, 0)
// D . n = 2 r cos(theta/2)                 -> eps_n = cos(theta/2) - 1
// D . t = -2 (h + r) sin(theta/2)          -> eps_t = (h + r) sin(theta/2) / r
// F on body1 = Bt A (D . t) t / L0 (normal part clamped): about 220 N along -y,
// body2 gets +220 N along y: its face, swung to -y, is pulled back. Torques
// (x - centre) x F with x = (p1 + p2) / 2; body2's opposes its rotation (-z).
TEST(BondStrain, RotationAboutTheBodyCentre) {
  Scene scene;
  bondedPair(scene);
  const double theta = 1e-3, h = kH, r = kR;
  const Vec3 c2 = scene.bodies[1].position;
  rotateBody(scene.bodies[1], Quat(Eigen::AngleAxisd(theta, Vec3::UnitZ())), c2);
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  const Bond& b = scene.bonds.bonds[0];
  const double half = 0.5 * theta;
  EXPECT_NEAR(b.strainNormal, std::cos(half) - 1, 1e-13);
  const double epsT = (h + r) * std::sin(half) / r;  // 5.49999977e-3
  EXPECT_NEAR(b.strainTangential, epsT, 1e-12);
  const Vec3 t(-std::sin(half), std::cos(half), 0);
  const Vec3 f1 = kBt * kArea * (-2 * (h + r) * std::sin(half)) / kL0 * t;
  EXPECT_TRUE(vecNear(scene.force[0], f1, 1e-6));
  EXPECT_TRUE(vecNear(scene.force[1], -f1, 1e-6));
  const Vec3 p1(h, 0, 0), p2 = c2 - h * Vec3(std::cos(theta), std::sin(theta), 0), x = 0.5 * (p1 + p2);
  EXPECT_TRUE(vecNear(scene.torque[0], x.cross(f1), 1e-9));
  EXPECT_TRUE(vecNear(scene.torque[1], (x - c2).cross(-f1), 1e-9));
  EXPECT_LT(scene.torque[1].z(), 0);
  std::printf("[ figures  ] turn 1e-3 rad about C2: eps_t %.10g (want %.10g), F1 (%.8g %.8g) N, tau2_z %.6g N m\n",
              b.strainTangential, epsT, scene.force[0].x(), scene.force[0].y(), scene.torque[1].z());
}

TEST(BondStrain, RejectsNonPositiveModuli) {
  Scene scene;
  bondedPair(scene);
  BondStrainUpdater bsu;
  bsu.normalModulus = 0;
  try {
    bsu.prepare(scene);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("normalModulus"), std::string::npos) << e.what();
  }
  bsu.normalModulus = 1e9;
  bsu.tangentialModulus = -1;
  try {
    bsu.prepare(scene);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tangentialModulus"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- BondBar

// Adds a constant force to one body: the end load of the bar.
class EndLoad : public Engine {
 public:
  EndLoad(int body, const Vec3& f) : body_(body), f_(f) {}
  std::string name() const override { return "EndLoad"; }
  void run(Scene& scene) override { scene.force[body_] += f_; }

 private:
  int body_;
  Vec3 f_;
};

// Five boxes along x, each with its own cross-section (half side 1, 1.1, ... mm)
// and sweep radius (0.1, 0.12, ... mm), bonded in a chain; body 0 is fixed, body
// 4 carries F = 200 N along +x. In equilibrium every bond carries F in tension,
// so each stretches by F L0_i / (Bn A_i) and the bar by their sum.
TEST(BondBar, EndLoadedBarStretchesByTheSeriesCompliance) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);  // a handful of bodies: threads would only add barriers
  Scene scene;
  const int mat = scene.addMaterial(Material{});
  constexpr int kN = 5;
  const double hx = 1e-3, force = 200;
  double x = 0;
  for (int i = 0; i < kN; ++i) {
    const double hyz = 1e-3 * (1 + 0.1 * i), r = 1e-4 * (1 + 0.2 * i);
    const int s = scene.addShape(boxShape(Vec3(hx, hyz, hyz), r));
    if (i > 0) x += hx + r;
    scene.addBody(s, mat, Vec3(x, 0, 0));
    x += hx + r;
  }
  double compliance = 0;  // sum L0_i / (Bn A_i), m/N
  for (int i = 0; i + 1 < kN; ++i) {
    const int k = bondSharedFaces(scene, i, i + 1);
    const Bond& b = scene.bonds.bonds[k];
    const double ri = 1e-4 * (1 + 0.2 * i), rj = 1e-4 * (1 + 0.2 * (i + 1));
    const double ai = 4e-6 * (1 + 0.1 * i) * (1 + 0.1 * i), aj = 4e-6 * (1 + 0.1 * (i + 1)) * (1 + 0.1 * (i + 1));
    EXPECT_NEAR(b.length, ri + rj, 1e-17);
    EXPECT_NEAR(b.area, 0.5 * (ai + aj), 1e-19);
    compliance += (ri + rj) / (kBn * 0.5 * (ai + aj));
  }
  scene.bodies[0].fixedDofs = kDofAll;
  scene.addEngine<ForceResetter>();
  scene.addEngine<BondStrainUpdater>();
  scene.addEngine<EndLoad>(kN - 1, Vec3(force, 0, 0));
  auto& newton = scene.addEngine<NewtonIntegrator>();
  newton.damping = 0.7;
  const double x0 = scene.bodies[kN - 1].position.x();
  long steps = 0;
  double residual = 0;
  for (; steps < 200000; steps += 100) {
    scene.run(100);
    residual = 0;
    for (int i = 1; i < kN; ++i) residual = std::max(residual, scene.force[i].norm());
    if (residual < 1e-9 * force) break;
  }
  omp_set_num_threads(saved);
  const double elongation = scene.bodies[kN - 1].position.x() - x0;
  const double want = force * compliance;
  std::printf(
      "[ figures  ] bar of %d: elongation %.10g m, F sum L0/(Bn A) = %.10g m, rel err %.2e, "
      "%ld steps of %.3g s, residual %.2e N\n",
      kN, elongation, want, elongation / want - 1, steps + 100, scene.clock.dt, residual);
  EXPECT_LT(residual, 1e-6 * force);
  EXPECT_NEAR(elongation / want, 1.0, 1e-3);
  for (const Bond& b : scene.bonds.bonds) EXPECT_NEAR(b.strainNormal * kBn * b.area, force, 1e-3 * force);
}

// ---------------------------------------------------------------- FailureChecker

TEST(FailureChecker, LinearCriterionAtTheExactThreshold) {
  FailureChecker fc;               // Linear, eps_th = 0.015
  ASSERT_EQ(0.01 + 0.005, 0.015);  // the sum is exact in binary: a true boundary point
  EXPECT_FALSE(fc.exceeds(0.01, 0.005));
  EXPECT_TRUE(fc.exceeds(0.01 + 1e-9, 0.005));
  EXPECT_TRUE(fc.exceeds(0.01, 0.005 + 1e-9));
  EXPECT_FALSE(fc.exceeds(0.015, 0));
  EXPECT_TRUE(fc.exceeds(0.015 + 1e-9, 0));
  EXPECT_FALSE(fc.exceeds(0, 0.015));
  EXPECT_TRUE(fc.exceeds(0, 0.015 + 1e-9));
  // Paper Eq. 2 takes |eps_n|: by default compression counts as much as tension...
  EXPECT_FALSE(fc.exceeds(-0.01, 0.005));
  EXPECT_TRUE(fc.exceeds(-0.01 - 1e-9, 0.005));
  EXPECT_TRUE(fc.exceeds(-0.015 - 1e-9, 0));
  EXPECT_DOUBLE_EQ(fc.ratio(-0.01, 0.005), 1.0);
  // ...and with the option off only the tension the bond carries does (MechSys).
  fc.compressionCountsTowardFailure = false;
  EXPECT_FALSE(fc.exceeds(-0.5, 0.005));
  EXPECT_FALSE(fc.exceeds(-0.5, 0.015));
  EXPECT_TRUE(fc.exceeds(-0.5, 0.015 + 1e-9));
  EXPECT_DOUBLE_EQ(fc.ratio(-0.5, 0.0075), 0.5);
}

// The progress report's "nearest intact bond": the largest criterion value among
// intact bonds, here from strains set by hand (linear: (0.006 + 0.003) / 0.015).
TEST(FailureChecker, WorstRatioIsTheLargestCriterionOfIntactBonds) {
  Scene scene;
  bondedPair(scene);
  FailureChecker fc;
  ASSERT_EQ(scene.bonds.bonds.size(), 1u);
  scene.bonds.bonds[0].strainNormal = 0.006;
  scene.bonds.bonds[0].strainTangential = 0.003;
  EXPECT_NEAR(fc.worstRatio(scene), 0.6, 1e-15);
  scene.bonds.bonds[0].strainNormal = -0.006;  // compression counts by default
  EXPECT_NEAR(fc.worstRatio(scene), 0.6, 1e-15);
  fc.compressionCountsTowardFailure = false;
  EXPECT_NEAR(fc.worstRatio(scene), 0.2, 1e-15);
  scene.bonds.bonds[0].broken = true;
  EXPECT_EQ(fc.worstRatio(scene), 0.0);
}

TEST(FailureChecker, QuadraticCriterionOnTheCircle) {
  FailureChecker fc;
  fc.criterion = FailureCriterion::Quadratic;
  // A 3-4-5 triangle in 1/256ths: every square and sum exact.
  fc.strainThreshold = 5.0 / 256;
  EXPECT_FALSE(fc.exceeds(3.0 / 256, 4.0 / 256));
  EXPECT_TRUE(fc.exceeds(3.0 / 256 + 1e-9, 4.0 / 256));
  EXPECT_TRUE(fc.exceeds(3.0 / 256, 4.0 / 256 + 1e-9));
  EXPECT_FALSE(fc.exceeds(-3.0 / 256, 4.0 / 256));
  EXPECT_TRUE(fc.exceeds(-3.0 / 256 - 1e-9, 4.0 / 256));
  fc.compressionCountsTowardFailure = false;  // only tension counts
  EXPECT_FALSE(fc.exceeds(-1.0, 5.0 / 256));
  EXPECT_TRUE(fc.exceeds(-1.0, 5.0 / 256 + 1e-9));
  fc.compressionCountsTowardFailure = true;
  // At 45 degrees on the paper's circle, eps_th = 0.015: eps = eps_th / sqrt 2.
  fc.strainThreshold = 0.015;
  const double e45 = 0.015 / std::sqrt(2.0);
  EXPECT_FALSE(fc.exceeds(e45 * (1 - 1e-9), e45 * (1 - 1e-9)));
  EXPECT_TRUE(fc.exceeds(e45 * (1 + 1e-9), e45 * (1 + 1e-9)));
  EXPECT_FALSE(fc.exceeds(0.015, 0));
  EXPECT_TRUE(fc.exceeds(0.015 + 1e-9, 0));
  // Inside the circle but outside the linear diamond.
  EXPECT_FALSE(fc.exceeds(0.01, 0.01));
  fc.criterion = FailureCriterion::Linear;
  EXPECT_TRUE(fc.exceeds(0.01, 0.01));
}

TEST(FailureChecker, RejectsBadSetup) {
  Scene scene;
  bondedPair(scene);
  scene.clock.dt = 1e-6;
  auto& fc = scene.addEngine<FailureChecker>();
  fc.strainThreshold = 0;
  EXPECT_THROW(scene.prepare(), std::invalid_argument);
  fc.strainThreshold = 0.015;
  try {
    scene.prepare();  // no BondStrainUpdater before it
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("BondStrainUpdater"), std::string::npos) << e.what();
  }
}

// Moves body2 to its start position plus step * increment: a prescribed path.
class Mover : public Engine {
 public:
  Mover(const Vec3& start, const Vec3& increment) : start_(start), inc_(increment) {}
  std::string name() const override { return "Mover"; }
  void run(Scene& scene) override { scene.bodies[1].position = start_ + static_cast<double>(scene.clock.step) * inc_; }

 private:
  Vec3 start_, inc_;
};

struct BreakRun {
  std::vector<BondBreak> breaks;
  std::vector<double> force0, force1;  // |F| on body0 / body1 after each step
};

// Steps 0..14 of a bonded pair whose body2 moves by `perStep` (in units of L0)
// along `dir` each step: displacement k * 0.0014 L0 at step k.
BreakRun pullStepwise(const Vec3& dir, FailureCriterion criterion) {
  Scene scene;
  bondedPair(scene);
  scene.clock.dt = 1e-6;  // no integrator: the clock only labels the steps
  scene.addEngine<ForceResetter>();
  scene.addEngine<Mover>(scene.bodies[1].position, 0.0014 * kL0 * dir);
  scene.addEngine<BondStrainUpdater>();
  scene.addEngine<FailureChecker>().criterion = criterion;
  BreakRun r;
  for (int k = 0; k < 15; ++k) {
    scene.step();
    r.force0.push_back(scene.force[0].norm());
    r.force1.push_back(scene.force[1].norm());
  }
  r.breaks = scene.bonds.breaks;
  EXPECT_TRUE(scene.bonds.bonds[0].broken);
  EXPECT_EQ(scene.bonds.intactCount(), 0);
  return r;
}

// eps_n = 0.0014 k: 0.014 at step 10 holds, 0.0154 at step 11 breaks (mode I).
// The break step's own force was applied (strains are judged after it); from step
// 12 on both bodies feel nothing.
TEST(FailureChecker, PulledPairBreaksInModeIAtTheFirstStepPastThreshold) {
  const BreakRun r = pullStepwise(Vec3::UnitX(), FailureCriterion::Linear);
  ASSERT_EQ(r.breaks.size(), 1u);
  const BondBreak& b = r.breaks[0];
  EXPECT_EQ(b.step, 11);
  EXPECT_NEAR(b.time, 11e-6, 1e-18);
  EXPECT_EQ(b.bond, 0);
  EXPECT_EQ(b.mode, BreakMode::ModeI);
  EXPECT_NEAR(b.strainNormal, 0.0154, 1e-12);
  EXPECT_NEAR(b.strainTangential, 0, 1e-12);
  // Bond point: midway between p1 = (h, 0, 0) and p2 = (h + L0 + 11 * 0.0014 L0, 0, 0).
  EXPECT_TRUE(vecNear(b.position, Vec3(kH + 0.5 * kL0 * (1 + 11 * 0.0014), 0, 0), 1e-18));
  EXPECT_NEAR(r.force1[10], kBn * kArea * 0.014, 1e-5);  // 2800 N at step 10
  EXPECT_NEAR(r.force1[11], kBn * kArea * 0.0154, 1e-5);
  for (int k = 12; k < 15; ++k) {
    EXPECT_EQ(r.force0[k], 0.0) << "step " << k;
    EXPECT_EQ(r.force1[k], 0.0) << "step " << k;
  }
  std::printf("[ figures  ] pulled pair: break at step %ld, eps_n %.6g, mode %s\n", b.step, b.strainNormal,
              b.mode == BreakMode::ModeI ? "I" : "II");
}

TEST(FailureChecker, ShearedPairBreaksInModeII) {
  const BreakRun r = pullStepwise(Vec3::UnitY(), FailureCriterion::Linear);
  ASSERT_EQ(r.breaks.size(), 1u);
  const BondBreak& b = r.breaks[0];
  EXPECT_EQ(b.step, 11);
  EXPECT_EQ(b.mode, BreakMode::ModeII);
  EXPECT_NEAR(b.strainTangential, 0.0154, 1e-12);
  EXPECT_NEAR(b.strainNormal, 0, 1e-12);
  EXPECT_NEAR(r.force1[10], kBt * kArea * 0.014, 1e-5);  // 560 N at step 10
  for (int k = 12; k < 15; ++k) EXPECT_EQ(r.force1[k], 0.0) << "step " << k;
}

// Along (0.8, 0.6, 0): eps_n = 0.8 e, eps_t = 0.6 e with e = 0.0014 k.
// Linear breaks when 1.4 e > 0.015 (k = 8, e = 0.0112); quadratic when
// e > 0.015 (k = 11). Mode I both (eps_n > eps_t).
TEST(FailureChecker, ObliquePullBreaksEarlierUnderTheLinearCriterion) {
  const Vec3 dir(0.8, 0.6, 0);
  const BreakRun lin = pullStepwise(dir, FailureCriterion::Linear);
  const BreakRun quad = pullStepwise(dir, FailureCriterion::Quadratic);
  ASSERT_EQ(lin.breaks.size(), 1u);
  ASSERT_EQ(quad.breaks.size(), 1u);
  EXPECT_EQ(lin.breaks[0].step, 8);
  EXPECT_EQ(quad.breaks[0].step, 11);
  EXPECT_EQ(lin.breaks[0].mode, BreakMode::ModeI);
  EXPECT_EQ(quad.breaks[0].mode, BreakMode::ModeI);
  EXPECT_NEAR(lin.breaks[0].strainNormal, 0.8 * 8 * 0.0014, 1e-12);
  EXPECT_NEAR(lin.breaks[0].strainTangential, 0.6 * 8 * 0.0014, 1e-12);
}

// Breaks within one step are recorded in bond index order.
TEST(FailureChecker, SimultaneousBreaksInBondOrder) {
  Scene scene;
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  for (int i = 0; i < 4; ++i) scene.addBody(shape, mat, Vec3(2 * (kH + kR) * i, 0, 0));
  // Bonds listed out of chain order: 2-3, 0-1, 1-2.
  bondSharedFaces(scene, 2, 3);
  bondSharedFaces(scene, 0, 1);
  bondSharedFaces(scene, 1, 2);
  for (int i = 0; i < 4; ++i) scene.bodies[i].position.x() *= 1.1;  // every bond at eps_n = 0.1 * 2.2 / 0.2 = 1.1
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  FailureChecker fc;
  fc.run(scene);
  ASSERT_EQ(scene.bonds.breaks.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(scene.bonds.breaks[k].bond, k);
  fc.run(scene);  // broken bonds stay broken and are not recorded twice
  EXPECT_EQ(scene.bonds.breaks.size(), 3u);
}

// ---------------------------------------------------------------- BondDeterminism

using ThreadCount = testing::ScopedThreads;

// 9 x 9 x 9 sphero-cubes bonded to their +x, +y, +z neighbours (3 * 8 * 81 =
// 1944 bonds), then each moved by up to 1 um and turned by up to 1 mrad at random,
// so the bonds stretch, shear and compress and every interior body sums six
// bond forces. Returns forces, torques, stiffnesses and strains as raw doubles.
std::vector<double> gridBondForces(int threads, int* threadsSeen) {
  const ThreadCount tc(threads);
  const testing::ScopedForceParallel forceParallel;
#pragma omp parallel
  {
#pragma omp single
    *threadsSeen = omp_get_num_threads();
  }
  Scene scene;
  const int shape = scene.addShape(boxShape(Vec3(kH, kH, kH), kR));
  const int mat = scene.addMaterial(Material{});
  constexpr int kSide = 9;
  const double pitch = 2 * (kH + kR);
  auto id = [&](int i, int j, int k) { return i + kSide * (j + kSide * k); };
  for (int k = 0; k < kSide; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) scene.addBody(shape, mat, pitch * Vec3(i, j, k));
  for (int k = 0; k < kSide; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        if (i + 1 < kSide) bondSharedFaces(scene, id(i, j, k), id(i + 1, j, k));
        if (j + 1 < kSide) bondSharedFaces(scene, id(i, j, k), id(i, j + 1, k));
        if (k + 1 < kSide) bondSharedFaces(scene, id(i, j, k), id(i, j, k + 1));
      }
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& b : scene.bodies) {
    b.position += 1e-6 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    b.orientation = Quat(Eigen::AngleAxisd(1e-3 * u(rng), axis)) * b.orientation;
  }
  BondStrainUpdater bsu;
  evaluate(scene, bsu);
  std::vector<double> out;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    out.insert(out.end(), scene.force[i].data(), scene.force[i].data() + 3);
    out.insert(out.end(), scene.torque[i].data(), scene.torque[i].data() + 3);
    out.push_back(scene.stiffness[i]);
  }
  for (const Bond& b : scene.bonds.bonds) {
    out.push_back(b.strainNormal);
    out.push_back(b.strainTangential);
  }
  EXPECT_EQ(scene.bonds.bonds.size(), 1944u);
  return out;
}

TEST(BondDeterminism, OneAndTwoThreadsGiveIdenticalBondForces) {
  int seen1 = 0, seen2 = 0;
  const std::vector<double> one = gridBondForces(1, &seen1);
  const std::vector<double> two = gridBondForces(2, &seen2);
  ASSERT_EQ(seen1, 1);
  ASSERT_EQ(seen2, 2);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  // Not a vacuous comparison: the bonds carry force.
  double maxForce = 0;
  for (std::size_t i = 0; i < 729; ++i)
    maxForce = std::max(maxForce, Vec3(one[7 * i], one[7 * i + 1], one[7 * i + 2]).norm());
  EXPECT_GT(maxForce, 100.0);
  std::printf("[ figures  ] 1944 bonds: 1 vs 2 threads bit-identical, largest body force %.4g N\n", maxForce);
}

}  // namespace
}  // namespace dsem
