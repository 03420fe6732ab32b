// The CCNBD test end to end (specimens/CcnbdScene, `dsem ccnbd`): platens placed at
// zero overlap, planar-mirror listing and per-pair skipping against the plain
// evaluation, a small notched disc broken to failure with complete, finite
// output files, and bad input refused before anything is written.
#include "TestSupport.hpp"
#include "TestThreads.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/RunOutput.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dsem;

CcnbdSceneOptions smallDisc(int cells = 150) {
  CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = cells;
  o.strainRate = 4;
  return o;
}

// Runs `steps` steps and returns every body's position and velocity, flat.
std::vector<double> stateAfter(Scene& scene, long steps) {
  for (long s = 0; s < steps; ++s) scene.step();
  std::vector<double> out;
  for (const Body& b : scene.bodies)
    for (int k = 0; k < 3; ++k) out.push_back(b.position[k]), out.push_back(b.velocity[k]);
  return out;
}

TEST(CcnbdTest, PlatensStartTouchingAtZeroOverlapAndEnginesAreInOrder) {
  Scene scene;
  const CcnbdScene t = buildCcnbdScene(scene, smallDisc());
  scene.prepare();
  scene.step();
  // Zero overlap: after one step of closing at v/2 the load is tiny (Kn v dt / 2 per pair).
  EXPECT_LT(t.loader->load(), 1.0);
  std::vector<std::string> names;
  for (const auto& e : scene.engines) names.push_back(e->name());
  const std::vector<std::string> expected = {"ForceResetter",     "Collider",        "ContactLaw",
                                             "BondStrainUpdater", "FailureChecker",  "PlatenLoader",
                                             "CmodRecorder",      "HistoryRecorder", "NewtonIntegrator"};
  EXPECT_EQ(names, expected);
  ASSERT_NE(t.cmod, nullptr);
  EXPECT_GT(t.specimen.bondCount, 150);
  EXPECT_THROW(buildCcnbdScene(scene, smallDisc()), std::invalid_argument);  // not empty any more
}

TEST(CcnbdTest, BadOptionsAreRefusedWithTheirName) {
  auto refused = [](CcnbdSceneOptions o, const char* word) {
    Scene scene;
    try {
      buildCcnbdScene(scene, o);
      ADD_FAILURE() << word << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
    EXPECT_TRUE(scene.bodies.empty());
  };
  CcnbdSceneOptions o = smallDisc();
  o.bondNormalModulus = -1;
  refused(o, "Bn");
  o = smallDisc();
  o.strainRate = 0;
  refused(o, "strain rate");
  o = smallDisc();
  o.strainThreshold = NAN;
  refused(o, "eps_th");
  o = smallDisc();
  o.timeStepSafety = 1.5;
  refused(o, "safety");
  o = smallDisc();
  o.specimen.geometry.notchHalfLength = 0.05;  // longer than the radius
  refused(o, "notch");
}

// The mirror listing stands one pair for two. It is not a pure rounding change:
// bonded faces start exactly 2r apart, so whether a feature pair at zero overlap
// counts as touching (and shares the contact's damping) is decided by rounding,
// differently for a pair and its mirror image. The loaded disc (no breaks here)
// must still deform the same to 1 % (measured: 0.3 % after 3,000 steps), with
// about half the feature pairs.
TEST(CcnbdTest, PlanarMirrorHalvesThePairsAndKeepsTheDeformation) {
  dsem::testing::ScopedThreads one(1);
  std::vector<std::vector<double>> displacement(2);
  std::size_t pairs[2] = {0, 0};
  double load[2] = {0, 0}, cmod[2] = {0, 0};
  for (int mirror : {1, 0}) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    o.compressionCountsTowardFailure = false;  // no breaks: a smooth comparison
    const CcnbdScene t = buildCcnbdScene(scene, o);
    scene.findEngine<Collider>()->planarMirror = mirror == 1;
    std::vector<Vec3> start;
    for (const Body& b : scene.bodies) start.push_back(b.position);
    scene.prepare();
    for (int s = 0; s < 3000; ++s) scene.step();
    for (std::size_t i = 0; i < start.size(); ++i)
      for (int k = 0; k < 2; ++k) displacement[mirror].push_back(scene.bodies[i].position[k] - start[i][k]);
    pairs[mirror] = scene.contacts.pairs.size();
    load[mirror] = t.loader->load();
    cmod[mirror] = t.cmod->cmod();
    EXPECT_TRUE(scene.bonds.breaks.empty());
  }
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < displacement[0].size(); ++i) {
    worst = std::max(worst, std::abs(displacement[1][i] - displacement[0][i]));
    scale = std::max(scale, std::abs(displacement[0][i]));
  }
  std::printf(
      "[ figures ] mirror listing: %zu vs %zu feature pairs; load %.7g vs %.7g N; CMOD %.7g vs %.7g m; "
      "worst displacement difference %.3g of the largest displacement\n",
      pairs[1], pairs[0], load[1], load[0], cmod[1], cmod[0], worst / scale);
  EXPECT_GT(load[0], 20.0);  // really loaded
  EXPECT_NEAR(load[1], load[0], 1e-2 * load[0]);
  EXPECT_NEAR(cmod[1], cmod[0], 1e-2 * std::abs(cmod[0]));
  EXPECT_LT(worst, 1e-2 * scale);
  EXPECT_LT(static_cast<double>(pairs[1]), 0.56 * static_cast<double>(pairs[0]));
  EXPECT_GT(static_cast<double>(pairs[1]), 0.44 * static_cast<double>(pairs[0]));
}

// The cell order is a renumbering: the same disc loaded the same way in the
// Hilbert and in the mesher's order moves the same, body for body (matched by
// their starting positions, which are bit-identical), up to the rounding of
// sums taken in another order. How far rounding alone carries a loaded disc in
// 3000 steps is measured, not guessed: the mesher's order again with every
// body moved by one ulp in x. The two orders may differ by no more than about
// that (within 10x, for chance).
TEST(CcnbdTest, CellOrderChangesNothingButTheRounding) {
  dsem::testing::ScopedThreads one(1);
  struct Run {
    std::map<std::pair<double, double>, Vec3> moved;  // by starting (x, y)
    double load = 0, cmod = 0;
    std::size_t pairs = 0;
  };
  enum { kHilbert, kMesher, kNudged };
  Run run[3];
  for (int r : {kHilbert, kMesher, kNudged}) {
    Scene scene;
    CcnbdSceneOptions o = smallDisc();
    o.compressionCountsTowardFailure = false;  // no breaks: a smooth comparison
    o.specimen.mesh.cellOrder = r == kHilbert ? CellOrder::Hilbert : CellOrder::Mesher;
    const CcnbdScene t = buildCcnbdScene(scene, o);
    std::vector<Vec3> start;
    for (const Body& b : scene.bodies) start.push_back(b.position);
    if (r == kNudged)
      for (Body& b : scene.bodies) b.position.x() = std::nextafter(b.position.x(), INFINITY);
    scene.prepare();
    for (int s = 0; s < 3000; ++s) scene.step();
    for (std::size_t i = 0; i < start.size(); ++i)
      run[r].moved[{start[i].x(), start[i].y()}] = scene.bodies[i].position - start[i];
    run[r].load = t.loader->load();
    run[r].cmod = t.cmod->cmod();
    run[r].pairs = scene.contacts.pairs.size();
    EXPECT_TRUE(scene.bonds.breaks.empty());
  }
  // The largest difference of body displacements between two runs, relative to the largest displacement.
  auto displacementDifference = [](const Run& a, const Run& b) {
    double worst = 0, scale = 0;
    for (const auto& [where, d] : b.moved) {
      const auto it = a.moved.find(where);
      if (it == a.moved.end()) return double{INFINITY};  // a body starts where none of the other run does
      worst = std::max(worst, (it->second - d).norm());
      scale = std::max(scale, d.norm());
    }
    return worst / scale;
  };
  const Run &h = run[kHilbert], &m = run[kMesher], &n = run[kNudged];
  ASSERT_EQ(h.moved.size(), m.moved.size());
  const double orderLoad = std::abs(h.load - m.load) / m.load, nudgeLoad = std::abs(n.load - m.load) / m.load;
  const double orderCmod = std::abs(h.cmod - m.cmod) / std::abs(m.cmod),
               nudgeCmod = std::abs(n.cmod - m.cmod) / std::abs(m.cmod);
  const double orderMove = displacementDifference(h, m), nudgeMove = displacementDifference(n, m);
  std::printf(
      "[ figures ] after 3000 steps: load %.12g (Hilbert) %.12g (mesher) %.12g (mesher, nudged) N; relative "
      "differences from the mesher's order: Hilbert load %.2g, CMOD %.2g, displacements %.2g; one-ulp nudge load "
      "%.2g, CMOD %.2g, displacements %.2g\n",
      h.load, m.load, n.load, orderLoad, orderCmod, orderMove, nudgeLoad, nudgeCmod, nudgeMove);
  EXPECT_GT(m.load, 20.0);  // really loaded
  EXPECT_EQ(h.pairs, m.pairs);
  EXPECT_LT(nudgeLoad, 1e-3);  // the loaded disc is not chaotic at this scale
  EXPECT_LE(orderLoad, 10 * nudgeLoad);
  EXPECT_LE(orderCmod, 10 * nudgeCmod);
  EXPECT_LE(orderMove, 10 * nudgeMove);
}

// Skipping pairs whose rebuild gap exceeds their bodies' relative motion, and
// pairs measured apart until their bodies have moved that far, is exact:
// bit-identical positions, velocities and springs with and without, through
// rebuilds and breaks. Planar kernels on 1 and 2 threads; the 3D kernels
// without mirror listing; and a Collider that refreshes the geometry only every
// second step (the contact law then measures the same geometry twice).
TEST(CcnbdTest, SkippingDistantPairsIsBitIdentical) {
  struct Variant {
    const char* name;
    int threads;
    bool planarKernels, mirror;
    int colliderPeriod;
  };
  const Variant variants[] = {{"planar kernels", 1, true, true, 1},
                              {"planar kernels", 2, true, true, 1},
                              {"3D kernels, no mirror", 1, false, false, 1},
                              {"planar kernels, Collider every 2nd step", 1, true, true, 2}};
  for (const Variant& v : variants) {
    dsem::testing::ScopedThreads n(v.threads);
    dsem::testing::ScopedForceParallel force;
    std::vector<double> with, without;
    for (bool skip : {true, false}) {
      Scene scene;
      CcnbdSceneOptions o = smallDisc();
      o.strainRate = 60;  // fast, so that bodies move through their gaps and rebuilds happen
      o.planarContactKernels = v.planarKernels;
      buildCcnbdScene(scene, o);
      Collider& collider = *scene.findEngine<Collider>();
      collider.skipDistantPairs = skip;
      collider.planarMirror = v.mirror;
      collider.period = v.colliderPeriod;
      scene.prepare();
      std::vector<double>& state = skip ? with : without;
      state = stateAfter(scene, 1500);
      scene.contacts.syncSprings();  // the springs the contact law holds, into the listed pairs
      for (const FeaturePair& fp : scene.contacts.pairs)
        for (int k = 0; k < 3; ++k) state.push_back(fp.shear[k]);
      if (skip) {
        EXPECT_GE(collider.rebuildCount(), 2) << v.name;
        EXPECT_FALSE(scene.bonds.breaks.empty()) << v.name;
        // Some pairs really are skipped, so the comparison tests something.
        const ContactList& list = scene.contacts;
        ASSERT_EQ(list.slack.size(), list.contacts.size());
        long skipped = 0;
        for (std::size_t c = 0; c < list.contacts.size(); ++c)
          for (int k = 0; k < list.contacts[c].pairCount; ++k)
            skipped += list.pairs[list.contacts[c].firstPair + k].gap > list.slack[c];
        EXPECT_GT(skipped, static_cast<long>(list.pairs.size() / 10))
            << v.name << ": " << skipped << " of " << list.pairs.size();
        // And pairs found apart wait out their bodies' motion (ContactLaw's quiet pairs).
        const long quiet = scene.findEngine<ContactLaw>()->quietPairs();
        std::printf(
            "[ figures ] %s, %d thread(s): %ld of %zu listed pairs skipped by the Verlet test, %ld more as quiet\n",
            v.name, v.threads, skipped, list.pairs.size(), quiet);
        EXPECT_GT(quiet, static_cast<long>(list.pairs.size() / 100)) << v.name;
      }
    }
    ASSERT_EQ(with.size(), without.size()) << v.name;
    EXPECT_EQ(std::memcmp(with.data(), without.data(), with.size() * sizeof(double)), 0)
        << v.name << ", " << v.threads << " threads";
  }
}

// ------------------------------------------------------------ the command line

using dsem::testing::CommandResult;
using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

std::vector<std::vector<std::string>> readCsv(const std::string& path, std::string& header) {
  std::ifstream f(path);
  std::getline(f, header);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(CcnbdCli, SmallNotchedDiscBreaksWithCompleteFiniteOutput) {
  TempDir dir;
  const CommandResult r = runDsem("ccnbd --material brisbane-tuff-eq2 --particles 200 --strain-rate 4 --threads 2 --out " + dir.path.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("time step: dt ="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("failure: load fell below 50% of peak"), std::string::npos) << r.output;

  std::string header;
  const auto rows = readCsv(dir.file("history.csv"), header);
  EXPECT_EQ(header, kHistoryHeader);
  ASSERT_GT(rows.size(), 50u);
  long lastStep = -1;
  double peak = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 11u);
    for (const auto& cell : row) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      ASSERT_TRUE(end != cell.c_str() && *end == 0 && std::isfinite(v)) << cell;
    }
    const long step = std::stol(row[0]);
    EXPECT_GT(step, lastStep);
    lastStep = step;
    peak = std::max(peak, std::stod(row[3]));
  }
  EXPECT_EQ(std::stod(rows.front()[9]), 0.0);  // the specimen starts at rest (the platens' motion is not counted)
  const auto& last = rows.back();
  EXPECT_GT(std::stol(last[7]) + std::stol(last[8]), 0);  // bonds broke
  // and the load fell below half the peak (the loader's, read every step; the
  // history rows sample it)
  const std::string summaryText = slurp(dir.file("summary.json"));
  const auto at = summaryText.find("\"peak_load_N\": ");
  ASSERT_NE(at, std::string::npos);
  const double loaderPeak = std::stod(summaryText.substr(at + 15));
  EXPECT_GE(loaderPeak, peak);
  EXPECT_LT(std::stod(last[3]), 0.5 * loaderPeak);

  const auto cracks = readCsv(dir.file("cracks.csv"), header);
  EXPECT_EQ(header, kCracksHeader);
  EXPECT_EQ(static_cast<long>(cracks.size()), std::stol(last[7]) + std::stol(last[8]));

  const std::string summary = slurp(dir.file("summary.json"));
  for (const char* key : {"\"particles\"", "\"bonds\"", "\"dt_s\"", "\"steps\"", "\"peak_load_N\"",
                          "\"cmod_at_2000N_m\"", "\"wall_s\"", "\"particle_steps_per_s\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  // The last row describes the configuration the last step started from.
  EXPECT_NE(summary.find("\"steps\": " + std::to_string(std::stol(last[0]) + 1) + ","), std::string::npos) << summary;
  EXPECT_EQ(summary.find("nan"), std::string::npos);
  // The pictures, when matplotlib is there (the README installs it).
  if (std::filesystem::exists("/usr/bin/python3")) {
    EXPECT_GT(std::filesystem::file_size(dir.file("load_cmod.png")), 10000u) << r.output;
    EXPECT_GT(std::filesystem::file_size(dir.file("cracks.png")), 10000u) << r.output;
  }
}

TEST(CcnbdCli, UntilLoadStopsAtTheTarget) {
  TempDir dir;
  const CommandResult r =
      runDsem("ccnbd --material brisbane-tuff-eq2 --particles 120 --strain-rate 4 --until-load 0.2kN --quiet --out " + dir.path.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("target load reached"), std::string::npos) << r.output;
  std::string header;
  const auto rows = readCsv(dir.file("history.csv"), header);
  ASSERT_FALSE(rows.empty());
  EXPECT_GE(std::stod(rows.back()[3]), 200.0);
  EXPECT_LT(std::stod(rows.back()[3]), 260.0);
}

// A run stopped by SIGTERM ends after the step it is in and still writes every
// file, marked as interrupted, with exit status 130.
TEST(CcnbdCli, SigtermStopsTheRunAndKeepsItsFiles) {
  TempDir dir;
  const CommandResult r =
      runDsem("ccnbd --material brisbane-tuff-eq2 --particles 200 --strain-rate 0.05 --history-every 5 --quiet --out " + dir.path.string() +
              " & PID=$!; sleep 5; kill -TERM $PID; wait $PID; echo \"status $?\"");
  EXPECT_NE(r.output.find("status 130"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGTERM before failure"), std::string::npos) << r.output;
  std::string header;
  const auto rows = readCsv(dir.file("history.csv"), header);
  EXPECT_EQ(header, kHistoryHeader);
  EXPECT_GT(rows.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir.file("cracks.csv")));
  const std::string summary = slurp(dir.file("summary.json"));
  EXPECT_NE(summary.find("\"finished\": false"), std::string::npos) << summary;
}

TEST(CcnbdCli, HelpListsEveryFlagWithUnitAndDefault) {
  const CommandResult r = runDsem("ccnbd --help");
  EXPECT_EQ(r.status, 0);
  for (const char* flag : {"--beta deg",
                           "--out",
                           "--particles",
                           "--seed",
                           "--criterion",
                           "--diameter m",
                           "--thickness m",
                           "--notch-width m",
                           "--notch-half-length m",
                           "--sweep-radius m",
                           "--kn N/m",
                           "--kt N/m",
                           "--restitution",
                           "--mu",
                           "--bn Pa",
                           "--bt Pa",
                           "--eps-th",
                           "--density kg/m^3",
                           "--strain-rate 1/s",
                           "--until-failure",
                           "--until-load",
                           "--threads"})
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag;
  EXPECT_NE(r.output.find("--material NAME|FILE"), std::string::npos);
  EXPECT_NE(r.output.find("(default 3.66454e+10)"), std::string::npos);  // Bn of the default material
  // The defaults shown are the material's: Table 4's eps_th with paper-table4.
  const CommandResult t4 = runDsem("ccnbd --material paper-table4 --help");
  EXPECT_NE(t4.output.find("(default 0.015)"), std::string::npos) << t4.output;  // eps_th
  EXPECT_NE(t4.output.find("material in use (paper-table4)"), std::string::npos) << t4.output;
}

TEST(CcnbdCli, BadInputIsRefusedBeforeAnythingIsWritten) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--notch-half-length 40mm", "notch"},
      {"--notch-width 0", "--notch-width must be > 0"},
      {"--kn -1e7", "--kn must be > 0"},
      {"--bn 50kN", "--bn"},  // a force is not a modulus
      {"--criterion cubic", "--criterion must be linear or quadratic"},
      {"--cell-order random", "--cell-order must be hilbert or mesher"},
      {"--particles 5", "--particles must be in"},
      {"--beta", "--beta needs a value"},
      {"--frobnicate 3", "unknown flag '--frobnicate'"},
      {"--sweep-radius 2mm", "sweep"},
      {"--dt 1e-3", "time step"},
      {"--damping 1", "--damping must be in [0, 1)"},
      {"-o scene.txt", "must end in .xml, .xml.gz or .bin"},
      {"-o s.xml --checkpoint-every 10", "-o writes the scene only"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const std::string out = dir.file("run");
    const CommandResult r = runDsem("ccnbd --material brisbane-tuff-eq2 --particles 120 --quiet --out " + out + " " + c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.status, 4) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << " -> " << r.output;
    EXPECT_EQ(r.output.find("nan"), std::string::npos) << c.args;
    EXPECT_FALSE(std::filesystem::exists(out + "/history.csv")) << c.args;
  }
}

}  // namespace
