// Scene files (io/SceneArchive), exact restart and `dsem run/info/convert`:
//  - every field of a loaded scene equals the saved one, in all three formats;
//  - a loaded scene steps on bit-identically with the scene it was saved from
//    (1 and 2 threads), through breaks, contact rebuilds and failure;
//  - a run killed with SIGKILL and resumed from its last checkpoint ends with a
//    history and final scene byte-identical to a run never interrupted;
//  - xml -> bin -> xml and xml -> xml.gz -> xml give back the first file;
//  - a file from a newer dsem, or naming an unknown engine, is refused by name.
#include "TestSupport.hpp"
#include "TestThreads.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace dsem;
using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

// A small disc that breaks early and fails within ~2,800 steps: strains and
// breaks, rebuilt contact lists with springs, a peak and a fall.
CcnbdSceneOptions breakingDisc() {
  CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = 150;
  o.strainThreshold = 0.004;
  o.strainRate = 10;
  return o;
}
// Table 4's material: these tests were written against its runs (a 150-cell
// disc that breaks within a few thousand steps).
const char* kBreakingDiscFlags = "--material paper-table4 --particles 150 --eps-th 0.004 --strain-rate 10";

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

// Field by field, bit for bit: the independent check that nothing was lost.
void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    ASSERT_TRUE(sameBits(x.position, y.position) && sameBits(x.velocity, y.velocity) &&
                sameBits(x.angularVelocity, y.angularVelocity) && sameBits(x.inertia, y.inertia) &&
                sameBits(x.mass, y.mass) && x.shape == y.shape && x.material == y.material &&
                x.fixedDofs == y.fixedDofs && sameBits(x.prescribedVelocity, y.prescribedVelocity) &&
                std::memcmp(x.orientation.coeffs().data(), y.orientation.coeffs().data(), 4 * sizeof(double)) == 0)
        << "body " << i;
  }
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    ASSERT_EQ(a.shapes[i].vertices.size(), b.shapes[i].vertices.size());
    for (std::size_t v = 0; v < a.shapes[i].vertices.size(); ++v)
      ASSERT_TRUE(sameBits(a.shapes[i].vertices[v], b.shapes[i].vertices[v]));
    ASSERT_EQ(a.shapes[i].edges, b.shapes[i].edges);
    ASSERT_EQ(a.shapes[i].faces.size(), b.shapes[i].faces.size());
    for (std::size_t f = 0; f < a.shapes[i].faces.size(); ++f) {
      ASSERT_EQ(a.shapes[i].faces[f].vertices, b.shapes[i].faces[f].vertices);
      ASSERT_TRUE(sameBits(a.shapes[i].faces[f].normal, b.shapes[i].faces[f].normal));
    }
    ASSERT_TRUE(sameBits(a.shapes[i].sweepRadius, b.shapes[i].sweepRadius) &&
                sameBits(a.shapes[i].volume, b.shapes[i].volume));
  }
  ASSERT_EQ(a.bonds.bonds.size(), b.bonds.bonds.size());
  for (std::size_t k = 0; k < a.bonds.bonds.size(); ++k) {
    const Bond &x = a.bonds.bonds[k], &y = b.bonds.bonds[k];
    ASSERT_TRUE(x.body1 == y.body1 && x.body2 == y.body2 && x.face1 == y.face1 && x.face2 == y.face2 &&
                sameBits(x.anchor1, y.anchor1) && sameBits(x.anchor2, y.anchor2) && sameBits(x.area, y.area) &&
                sameBits(x.length, y.length) && sameBits(x.strainNormal, y.strainNormal) &&
                sameBits(x.strainTangential, y.strainTangential) && x.broken == y.broken)
        << "bond " << k;
  }
  ASSERT_EQ(a.bonds.breaks.size(), b.bonds.breaks.size());
  for (std::size_t k = 0; k < a.bonds.breaks.size(); ++k)
    ASSERT_TRUE(a.bonds.breaks[k].bond == b.bonds.breaks[k].bond && a.bonds.breaks[k].step == b.bonds.breaks[k].step &&
                a.bonds.breaks[k].mode == b.bonds.breaks[k].mode &&
                sameBits(a.bonds.breaks[k].position, b.bonds.breaks[k].position));
  ASSERT_EQ(a.contacts.contacts.size(), b.contacts.contacts.size());
  ASSERT_EQ(a.contacts.pairs.size(), b.contacts.pairs.size());
  for (std::size_t p = 0; p < a.contacts.pairs.size(); ++p) {
    const FeaturePair &x = a.contacts.pairs[p], &y = b.contacts.pairs[p];
    ASSERT_TRUE(x.key() == y.key() && x.weight == y.weight && std::memcmp(&x.gap, &y.gap, sizeof x.gap) == 0 &&
                sameBits(x.shear, y.shear))
        << "feature pair " << p;
  }
  EXPECT_EQ(a.clock.step, b.clock.step);
  EXPECT_TRUE(sameBits(a.clock.time, b.clock.time) && sameBits(a.clock.dt, b.clock.dt));
  EXPECT_EQ(a.info, b.info);
  ASSERT_EQ(a.engines.size(), b.engines.size());
  for (std::size_t k = 0; k < a.engines.size(); ++k) {
    EXPECT_EQ(a.engines[k]->name(), b.engines[k]->name());
    EXPECT_EQ(a.engines[k]->period, b.engines[k]->period);
  }
  const auto *pa = a.findEngine<PlatenLoader>(), *pb = b.findEngine<PlatenLoader>();
  ASSERT_TRUE(pa && pb);
  EXPECT_TRUE(sameBits(pa->load(), pb->load()) && sameBits(pa->peakLoad(), pb->peakLoad()) &&
              sameBits(pa->platenDisplacement(), pb->platenDisplacement()));
  EXPECT_EQ(pa->finished(), pb->finished());
  EXPECT_EQ(pa->stopReason(), pb->stopReason());
  const auto *ha = a.findEngine<HistoryRecorder>(), *hb = b.findEngine<HistoryRecorder>();
  ASSERT_TRUE(ha && hb);
  ASSERT_EQ(ha->rows().size(), hb->rows().size());
  for (std::size_t r = 0; r < ha->rows().size(); ++r)
    ASSERT_TRUE(ha->rows()[r].step == hb->rows()[r].step && sameBits(ha->rows()[r].load_N, hb->rows()[r].load_N) &&
                sameBits(ha->rows()[r].cmod_m, hb->rows()[r].cmod_m));
  for (std::size_t k = 0; k < HistoryRecorder::markLoads.size(); ++k)
    EXPECT_TRUE(sameBits(ha->cmodAtMark(k), hb->cmodAtMark(k)) ||
                (std::isnan(ha->cmodAtMark(k)) && std::isnan(hb->cmodAtMark(k))));
}

class SceneFormats : public ::testing::TestWithParam<SceneFormat> {};

TEST_P(SceneFormats, EveryFieldOfABrokenLoadedDiscComesBackBitIdentical) {
  Scene scene;
  buildCcnbdScene(scene, breakingDisc());
  scene.run(1200);  // past the first breaks and several rebuilds
  ASSERT_GT(scene.bonds.breaks.size(), 5u);
  ASSERT_GT(scene.contacts.pairs.size(), 1000u);
  long springs = 0;
  scene.contacts.syncSprings();  // the springs the contact law holds, into the listed pairs
  for (const auto& p : scene.contacts.pairs) springs += p.shear.squaredNorm() > 0 ? 1 : 0;
  ASSERT_GT(springs, 10) << "the test needs tangential springs in use";
  const std::string bytes = sceneToBytes(scene, GetParam());
  const auto loaded = sceneFromBytes(bytes, GetParam(), "memory");
  expectSameScene(scene, *loaded);
  // Saving what was loaded gives the same bytes.
  EXPECT_EQ(sceneToBytes(*loaded, GetParam()), bytes);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, SceneFormats, ::testing::Values(SceneFormat::Xml, SceneFormat::XmlGz, SceneFormat::Binary),
    [](const auto& info) {
      return std::string(info.param == SceneFormat::Xml ? "xml" : info.param == SceneFormat::XmlGz ? "xml_gz" : "bin");
    });

// The loaded copy must go on exactly as the original: the Collider keeps its
// reference positions (no rebuild at load), the integrator its time step and
// planar inertias, the platens their reference and peak.
TEST(SceneRestart, ALoadedSceneStepsOnBitIdenticallyThroughFailure) {
  for (int threads : {1, 2}) {
    dsem::testing::ScopedThreads use(threads);
    dsem::testing::ScopedForceParallel parallel;
    Scene original;
    buildCcnbdScene(original, breakingDisc());
    original.run(700);
    const auto copy = sceneFromBytes(sceneToBytes(original, SceneFormat::Binary), SceneFormat::Binary, "memory");
    const long rebuildsBefore = original.findEngine<Collider>()->rebuildCount();
    auto* loader = original.findEngine<PlatenLoader>();
    auto* copyLoader = copy->findEngine<PlatenLoader>();
    while (!loader->finished() && original.clock.step < 6000) {
      original.step();
      copy->step();
    }
    ASSERT_TRUE(loader->finished()) << "the disc should fail within 6,000 steps";
    EXPECT_TRUE(copyLoader->finished());
    EXPECT_GT(original.findEngine<Collider>()->rebuildCount(), rebuildsBefore);  // a rebuild after the load
    EXPECT_GT(original.bonds.breaks.size(), 20u);
    expectSameScene(original, *copy);
    EXPECT_EQ(sceneToBytes(original, SceneFormat::Binary), sceneToBytes(*copy, SceneFormat::Binary))
        << threads << " thread(s)";
  }
}

TEST(SceneFiles, SavingIsAtomicAndAFailedSaveKeepsTheOldFile) {
  TempDir dir;
  Scene scene;
  buildCcnbdScene(scene, breakingDisc());
  const std::string path = dir.file("s.bin");
  saveScene(scene, path);
  const std::string good = slurp(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // Make the temporary name unwritable: the save must fail and leave s.bin as it was.
  std::filesystem::create_directory(path + ".tmp");
  scene.run(10);
  EXPECT_THROW(saveScene(scene, path), SceneFileError);
  EXPECT_EQ(slurp(path), good);
  EXPECT_NO_THROW(loadScene(path));
}

TEST(SceneFiles, ANewerClassVersionOrAnUnknownEngineIsRefusedByName) {
  Scene scene;
  buildCcnbdScene(scene, breakingDisc());
  const std::string xml = sceneToBytes(scene, SceneFormat::Xml);
  auto error = [](const std::string& bytes) {
    try {
      sceneFromBytes(bytes, SceneFormat::Xml, "edited.xml");
    } catch (const SceneFileError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  // The scene's own class version, one past this build's.
  std::string newer = xml;
  const std::string tag =
      "<scene class_id=\"0\" tracking_level=\"0\" version=\"" + std::to_string(kSceneFileVersion) + "\">";
  const auto at = newer.find(tag);
  ASSERT_NE(at, std::string::npos) << xml.substr(0, 400);
  newer.replace(
      at, tag.size(),
      "<scene class_id=\"0\" tracking_level=\"0\" version=\"" + std::to_string(kSceneFileVersion + 1) + "\">");
  EXPECT_NE(error(newer).find("edited.xml: written by a newer dsem"), std::string::npos) << error(newer);
  // An engine's class version (the Collider's), one past.
  std::string newerEngine = xml;
  const auto c = newerEngine.find("<Collider class_id=");
  ASSERT_NE(c, std::string::npos);
  const auto v = newerEngine.find("version=\"1\"", c);
  newerEngine.replace(v, 11, "version=\"2\"");
  EXPECT_NE(error(newerEngine).find("written by a newer dsem"), std::string::npos) << error(newerEngine);
  // An engine this build does not know.
  std::string unknown = xml;
  const auto t = unknown.find("<engine_type>ContactLaw</engine_type>");
  ASSERT_NE(t, std::string::npos);
  unknown.replace(t, 37, "<engine_type>FancyLaw</engine_type>");
  EXPECT_NE(error(unknown).find("unknown engine class 'FancyLaw'"), std::string::npos) << error(unknown);
}

TEST(SceneFiles, AnOlderContactLawVersionLoadsWithItsOwnDefaults) {
  // ContactLaw version 1 had no `planar` field (nor version 3's force-point
  // switch): such files (the scenes of issue 4) still load, with the 3D
  // kernels they were written for, and an edit that drops the fields from a
  // version 3 file is still refused.
  Scene scene;
  buildCcnbdScene(scene, breakingDisc());
  ASSERT_TRUE(scene.findEngine<ContactLaw>()->planar);
  const std::string xml = sceneToBytes(scene, SceneFormat::Xml);
  const auto c = xml.find("<ContactLaw class_id=");
  ASSERT_NE(c, std::string::npos);
  const auto v = xml.find("version=\"3\"", c);
  const std::string field = "\n\t\t<planar>1</planar>";
  const std::string meanPoint = "\n\t\t<segment_mean_force_point>0</segment_mean_force_point>";
  const auto f = xml.find(field, c);
  ASSERT_NE(v, std::string::npos);
  ASSERT_NE(f, std::string::npos);
  ASSERT_NE(xml.find(meanPoint, c), std::string::npos);
  std::string older = xml;
  older.erase(older.find(meanPoint, c), meanPoint.size());  // version 3's field
  older.erase(f, field.size());                             // version 2's
  std::string dropped = older;
  older.replace(v, 11, "version=\"1\"");
  const auto loaded = sceneFromBytes(older, SceneFormat::Xml, "older.xml");
  EXPECT_FALSE(loaded->findEngine<ContactLaw>()->planar);
  EXPECT_EQ(loaded->bodies.size(), scene.bodies.size());
  EXPECT_THROW(sceneFromBytes(dropped, SceneFormat::Xml, "dropped.xml"), SceneFileError);
  // A misspelt start tag where the new field belongs is the structure check's to refuse.
  std::string misspelt = xml;
  misspelt.replace(f, field.size(), "\n\t\t<plnar>1</planar>");
  try {
    sceneFromBytes(misspelt, SceneFormat::Xml, "misspelt.xml");
    ADD_FAILURE() << "a misspelt field was accepted";
  } catch (const SceneFileError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown field <plnar>"), std::string::npos) << e.what();
  }
}

// ---- the command line ---------------------------------------------------------

TEST(SceneCli, CcnbdWritesASceneThatInfoDescribesAndConvertRoundTrips) {
  TempDir dir;
  auto r = runDsem(std::string("ccnbd ") + kBreakingDiscFlags + " --beta 30 -o " + dir.file("s.xml"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = runDsem("info " + dir.file("s.xml"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* want : {"moving, 2 fully fixed), ", "intact, 0 broken",
                           "engines     9, in order:", "1  ForceResetter        every 1 step", "9  NewtonIntegrator",
                           "clock       step 0", "beta_deg               30", "time step   automatic"})
    EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
  for (const char* other : {"s.bin", "s.xml.gz"}) {
    ASSERT_EQ(runDsem("convert " + dir.file("s.xml") + " " + dir.file(other)).status, 0);
    ASSERT_EQ(runDsem("convert " + dir.file(other) + " " + dir.file(std::string("back-") + other + ".xml")).status, 0);
    EXPECT_EQ(slurp(dir.file(std::string("back-") + other + ".xml")), slurp(dir.file("s.xml"))) << other;
  }
}

// The run is killed with SIGKILL (a crash: nothing is cleaned up) between two
// checkpoints and resumed by the same command; it must end exactly where the
// uninterrupted run ends, for 1 and for 2 threads.
TEST(SceneCli, ARunKilledAndResumedFromItsCheckpointEndsBitIdentical) {
  TempDir dir;
  ASSERT_EQ(runDsem(std::string("ccnbd ") + kBreakingDiscFlags + " -o " + dir.file("s.xml")).status, 0);
  const std::string out = dir.file("run");
  const std::string flags = " --out " + out + " --checkpoint-every 400 --history-every 10 --quiet";
  // The reference, never interrupted, to failure.
  auto r = runDsem("run " + dir.file("s.xml") + flags + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string history = slurp(out + "/history.csv"), final = slurp(out + "/final.bin"),
                    cracks = slurp(out + "/cracks.csv");
  ASSERT_GT(std::count(history.begin(), history.end(), '\n'), 200);
  ASSERT_NE(slurp(out + "/summary.json").find("\"stop_reason\": \"failure"), std::string::npos);
  std::filesystem::remove_all(out);
  for (int threads : {1, 2}) {
    const std::string t = " --threads " + std::to_string(threads);
    // Killed at step 1,337: the last checkpoint is at 1,200, mid-failure.
    r = runDsem("run " + dir.file("s.xml") + flags + t, "DSEM_TEST_KILL_AT_STEP=1337");
    ASSERT_EQ(r.status, -1) << "the run should have died of SIGKILL\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out + "/final.bin"));
    r = runDsem("info " + out + "/checkpoint.bin");
    ASSERT_NE(r.output.find("clock       step 1200,"), std::string::npos) << r.output;
    // Resumed: the same flags, from the checkpoint.
    r = runDsem("run " + out + "/checkpoint.bin" + flags + t);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("resuming at step 1200"), std::string::npos) << r.output;
    EXPECT_TRUE(slurp(out + "/history.csv") == history) << threads << " thread(s): history differs";
    EXPECT_TRUE(slurp(out + "/final.bin") == final) << threads << " thread(s): final scene differs";
    EXPECT_TRUE(slurp(out + "/cracks.csv") == cracks) << threads << " thread(s): cracks differ";
    std::filesystem::remove_all(out);
  }
  // Stopped cleanly at step 900 (as --until-step or Ctrl-C stop a run) and
  // resumed from final.bin without the limit: the same end again.
  r = runDsem("run " + dir.file("s.xml") + flags + " --until-step 900");
  ASSERT_EQ(r.status, 0) << r.output;
  r = runDsem("run " + out + "/final.bin" + flags);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resuming at step 900"), std::string::npos) << r.output;
  EXPECT_TRUE(slurp(out + "/history.csv") == history) << "from final.bin: history differs";
  EXPECT_TRUE(slurp(out + "/final.bin") == final) << "from final.bin: final scene differs";
}

// Loaded to a target, then on to failure: the stop is taken back. (Not
// bit-identical to a run straight to failure: reaching the target halts the
// platens for the step it is reached in.)
TEST(SceneCli, ARunStoppedAtATargetLoadGoesOnToFailureWhenResumed) {
  TempDir dir;
  ASSERT_EQ(runDsem(std::string("ccnbd ") + kBreakingDiscFlags + " -o " + dir.file("s.xml")).status, 0);
  const std::string out = dir.file("run");
  auto r = runDsem("run " + dir.file("s.xml") + " --out " + out + " --until-load 200 --no-vtk --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_NE(slurp(out + "/summary.json").find("\"stop_reason\": \"target load reached\""), std::string::npos);
  r = runDsem("run " + out + "/final.bin --until-failure --no-vtk --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string summary = slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"stop_reason\": \"failure: load fell below 50% of peak"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"target_load_N\": 0,"), std::string::npos) << summary;
}

// A fresh run into a folder with earlier results moves them aside first, so a
// run that fails at its first step (here: a body flung at 1e6 m/s) leaves the
// earlier results whole.
TEST(SceneCli, AFreshRunKeepsTheEarlierResultsOfItsFolder) {
  TempDir dir;
  const std::string scene = dir.file("s.xml"), out = dir.file("run");
  ASSERT_EQ(runDsem(std::string("ccnbd ") + kBreakingDiscFlags + " -o " + scene).status, 0);
  auto r =
      runDsem("run " + scene + " --out " + out + " --until-step 300 --vtk-every 100 --checkpoint-every 100 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> files = {"history.csv",    "summary.json", "final.bin",
                                          "checkpoint.bin", "scene.pvd",    "vtk/particles_000000000.vtu"};
  std::vector<std::string> before;
  for (const auto& f : files) before.push_back(slurp(out + "/" + f));
  std::string xml = slurp(scene);
  const auto at = xml.find("<velocity>");
  ASSERT_NE(at, std::string::npos);
  const auto x = xml.find("<x>", at);
  xml.replace(x, xml.find("</x>", x) - x, "<x>1e6");
  { std::ofstream(dir.file("flung.xml"), std::ios::binary) << xml; }
  r = runDsem("run " + dir.file("flung.xml") + " --out " + out + " --vtk-every 100 --checkpoint-every 100 --quiet");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find(dir.file("flung.xml") + ": unstable at step 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("moved to " + out + "/earlier-1"), std::string::npos) << r.output;
  for (std::size_t k = 0; k < files.size(); ++k)
    EXPECT_TRUE(slurp(out + "/earlier-1/" + files[k]) == before[k]) << files[k];
}

}  // namespace
