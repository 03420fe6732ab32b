// Bad scene files (io/SceneArchive, `dsem info/run/convert`): many mutated
// copies of a real scene file (truncations, flipped bytes, edited XML, files
// of the wrong kind) must each give one clear error that names the file and
// the problem, a non-zero exit, no crash, and leave earlier good output alone.
#include "TestSupport.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dsem;
using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

// A disc run far enough to hold contacts with springs, broken bonds and a
// history: every part of the format is in the file.
const Scene& referenceScene() {
  static Scene* scene = [] {
    auto* s = new Scene;
    CcnbdSceneOptions o;
    o.specimen.mesh.targetCells = 60;
    o.strainThreshold = 0.004;
    o.strainRate = 10;
    buildCcnbdScene(*s, o);
    s->run(800);
    return s;
  }();
  return *scene;
}

const std::string& referenceBytes(SceneFormat f) {
  static std::string bytes[3];
  std::string& b = bytes[static_cast<int>(f)];
  if (b.empty()) b = sceneToBytes(referenceScene(), f);
  return b;
}

// What reading `bytes` as a file called `name` does: "" when it loads, else the error.
std::string readError(const std::string& bytes, SceneFormat f, const std::string& name) {
  try {
    sceneFromBytes(bytes, f, name);
  } catch (const SceneFileError& e) {
    return e.what();
  }
  return "";
}

// Positions spread over the whole file, plus the first few bytes (headers).
std::vector<std::size_t> offsets(std::size_t size, std::size_t count) {
  std::vector<std::size_t> at = {0, 1, 2, 3, 5, 8, 13, 21, 34, 55};
  for (std::size_t k = 0; k < count; ++k) at.push_back(size * k / count + (k * 7919) % 97);
  at.erase(std::remove_if(at.begin(), at.end(), [&](std::size_t a) { return a >= size; }), at.end());
  return at;
}

TEST(SceneFileErrors, EveryTruncationIsRefusedByName) {
  for (SceneFormat f : {SceneFormat::Binary, SceneFormat::XmlGz, SceneFormat::Xml}) {
    const std::string& good = referenceBytes(f);
    const std::string name = std::string("cut.") + sceneFormatName(f);
    // XML keeps its meaning without the trailing newline; cut into the last tag at least.
    const std::size_t end = f == SceneFormat::Xml ? good.rfind("</boost_serialization>") + 5 : good.size();
    int tried = 0;
    for (std::size_t at : offsets(end, 150)) {
      const std::string e = readError(good.substr(0, at), f, name);
      ASSERT_EQ(e.rfind(name + ": ", 0), 0u) << "cut at " << at << " of " << good.size() << ": '" << e << "'";
      ++tried;
    }
    EXPECT_GT(tried, 100);
  }
}

TEST(SceneFileErrors, AFlippedByteInABinaryFileIsCaughtByItsChecksum) {
  const std::string& good = referenceBytes(SceneFormat::Binary);
  int tried = 0;
  for (std::size_t at : offsets(good.size(), 300)) {
    for (unsigned char mask : {0x01, 0x80, 0xff}) {
      std::string bad = good;
      bad[at] = static_cast<char>(bad[at] ^ mask);
      const std::string e = readError(bad, SceneFormat::Binary, "flip.bin");
      ASSERT_EQ(e.rfind("flip.bin: ", 0), 0u) << "byte " << at << " ^ " << int(mask) << ": '" << e << "'";
      ++tried;
    }
  }
  EXPECT_GT(tried, 900);
}

// gzip's CRC-32 covers the content, not the header's time stamp or OS byte:
// a flip there may load, but then it must be the very same scene.
TEST(SceneFileErrors, AFlippedByteInAGzipFileIsCaughtOrHarmless) {
  const std::string& good = referenceBytes(SceneFormat::XmlGz);
  const std::string& xml = referenceBytes(SceneFormat::Xml);
  int caught = 0, harmless = 0;
  for (std::size_t at : offsets(good.size(), 200)) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    try {
      const auto scene = sceneFromBytes(bad, SceneFormat::XmlGz, "flip.xml.gz");
      ASSERT_EQ(sceneToBytes(*scene, SceneFormat::Xml), xml) << "byte " << at << " changed the scene silently";
      ++harmless;
    } catch (const SceneFileError& e) {
      ASSERT_EQ(std::string(e.what()).rfind("flip.xml.gz: ", 0), 0u) << e.what();
      ++caught;
    }
  }
  EXPECT_GT(caught, 150);
  EXPECT_LT(harmless, 10);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) out.push_back(line);
  return out;
}

// A flipped byte in XML text may turn one valid number into another (then the
// file is a different, valid scene: XML is meant to be edited). Whatever it
// does, it must not crash, and a scene that loads must differ from the
// original in at most the one value the flip touched.
TEST(SceneFileErrors, AFlippedByteInXmlIsRefusedOrChangesOneValue) {
  const std::string& good = referenceBytes(SceneFormat::Xml);
  const auto goodLines = lines(good);
  int caught = 0;
  for (std::size_t at : offsets(good.size(), 300)) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x04);
    try {
      const auto scene = sceneFromBytes(bad, SceneFormat::Xml, "flip.xml");
      const auto again = lines(sceneToBytes(*scene, SceneFormat::Xml));
      ASSERT_EQ(again.size(), goodLines.size()) << "byte " << at;
      int changed = 0;
      for (std::size_t k = 0; k < again.size(); ++k) changed += again[k] != goodLines[k] ? 1 : 0;
      EXPECT_LE(changed, 1) << "byte " << at << " changed " << changed << " values";
    } catch (const SceneFileError& e) {
      ASSERT_EQ(std::string(e.what()).rfind("flip.xml: ", 0), 0u) << e.what();
      ++caught;
    }
  }
  EXPECT_GT(caught, 50);
}

struct Edit {
  const char* what;
  // Either the new content of the first <element> (value edits), or, when
  // `find` is set, a raw replacement of its first occurrence.
  const char* element;
  std::string value;
  const char* expected;  // in the error message
  std::string find = "";
};

std::vector<Edit> edits() {
  return {
      {"negative contact stiffness", "kn", "-1e7", "material 0: kn = -1e+07 must be > 0"},
      {"threshold out of range", "eps_th", "2", "eps_th = 2 must be in (0, 1)"},
      {"negative time step", "dt", "-1", "clock: dt = -1 must be >= 0"},
      {"a body's shape out of range", "shape", "99999", "body 0: shape = 99999 is not one of the"},
      {"a bond to nowhere", "body1", "-5", "is not one of the"},
      {"not a number", "mass", "nan", "unreadable XML"},
      {"zero strain rate", "strain_rate", "0", "strain_rate = 0 must be > 0"},
      {"unknown criterion", "criterion", "cubic", "criterion 'cubic'"},
      {"unknown engine", "engine_type", "Gravity", "unknown engine class 'Gravity'"},
      {"implausible engine count", "engine_count", "99999999", "engine_count 99999999 is not plausible"},
      {"another archive's root", "format", "yade-scene", "not a dsem scene"},
      {"huge body count", nullptr,
       "<bodies class_id=\"14\" tracking_level=\"0\" version=\"0\">\n\t\t<count>30000000</count>",
       "a list says it holds 30000000 items, more than the file can hold",
       "<bodies class_id=\"14\" tracking_level=\"0\" version=\"0\">\n\t\t<count>"},
      {"a byte field past 255", "fixed_dofs", "256", "fixed_dofs = 256 is out of range"},
      {"core radius edited", "core_radius", "1e-9", "is not the distance of its farthest vertex"},
      {"renamed field", nullptr, "<sweep_radiuz>", "unknown field <sweep_radiuz> on line", "<sweep_radius>"},
      {"renamed field, both tags", nullptr, "<sweep_radiuz>5e-05</sweep_radiuz>", "malformed scene XML",
       "<sweep_radius>5.00000000000000024e-05</sweep_radius>"},
      {"an extra field", nullptr, "<colour>red</colour><restitution>", "XML", "<restitution>"},
      {"newer scene version", nullptr, "<scene class_id=\"0\" tracking_level=\"0\" version=\"7\">",
       "written by a newer dsem", "<scene class_id=\"0\" tracking_level=\"0\" version=\"1\">"},
  };
}

// The file with one edit applied; empty when the text to edit is not there.
std::string applyEdit(const std::string& xml, const Edit& e) {
  std::string out = xml;
  if (!e.find.empty()) {
    const auto at = out.find(e.find);
    if (at == std::string::npos) return "";
    out.replace(at, e.find.size(), e.value);
    return out;
  }
  const std::string open = std::string("<") + e.element + ">", close = std::string("</") + e.element + ">";
  const auto a = out.find(open);
  const auto b = a == std::string::npos ? a : out.find(close, a);
  if (b == std::string::npos) return "";
  out.replace(a + open.size(), b - a - open.size(), e.value);
  return out;
}

TEST(SceneFileErrors, EditedXmlNamesTheProblem) {
  const std::string& good = referenceBytes(SceneFormat::Xml);
  for (const Edit& e : edits()) {
    const std::string bad = applyEdit(good, e);
    ASSERT_FALSE(bad.empty()) << e.what << ": the text to edit is not in the file";
    const std::string error = readError(bad, SceneFormat::Xml, "edited.xml");
    EXPECT_EQ(error.rfind("edited.xml: ", 0), 0u) << e.what << ": '" << error << "'";
    EXPECT_NE(error.find(e.expected), std::string::npos) << e.what << ": '" << error << "'";
  }
}

TEST(SceneFileErrors, WrongKindsOfFileAreRefusedByName) {
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const std::string csv = "step,time_s,platen_disp_m\n0,0,0\n";
  struct Case {
    std::string bytes;
    SceneFormat format;
    const char* expected;
  } cases[] = {
      {"", SceneFormat::Xml, "the file is empty"},
      {"", SceneFormat::Binary, "the file is empty"},
      {png, SceneFormat::Xml, "not a dsem scene file"},
      {csv, SceneFormat::Binary, "not a dsem scene file"},
      {csv, SceneFormat::XmlGz, "not a dsem scene file"},
      {referenceBytes(SceneFormat::Binary), SceneFormat::Xml, "holds a binary (.bin) scene"},
      {referenceBytes(SceneFormat::Xml), SceneFormat::Binary, "holds XML"},
      {referenceBytes(SceneFormat::XmlGz), SceneFormat::Xml, "holds gzip data"},
      {"<?xml version=\"1.0\"?><html></html>", SceneFormat::Xml, "malformed scene XML"},
      {"dsem-scene 9 bin 10 00000000\n0123456789", SceneFormat::Binary, "newer dsem"},
  };
  for (const Case& c : cases) {
    const std::string error = readError(c.bytes, c.format, "wrong");
    EXPECT_EQ(error.rfind("wrong: ", 0), 0u) << c.expected << ": '" << error << "'";
    EXPECT_NE(error.find(c.expected), std::string::npos) << "'" << error << "'";
  }
}

// Through the command line: one line naming the file, a non-zero exit, no
// signal, and the good files of an earlier run untouched.
TEST(SceneFileErrors, CommandsExitCleanlyAndKeepEarlierOutput) {
  TempDir dir;
  const std::string good = dir.file("good.xml");
  { std::ofstream(good, std::ios::binary) << referenceBytes(SceneFormat::Xml); }
  // An earlier good run in out/.
  const std::string out = dir.file("out");
  auto r = runDsem("run " + good + " --out " + out + " --until-step 50 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> kept = {"history.csv", "summary.json", "cracks.csv", "final.bin"};
  std::vector<std::string> before;
  for (const auto& f : kept) before.push_back(slurp(out + "/" + f));
  const std::string converted = dir.file("converted.bin");
  ASSERT_EQ(runDsem("convert " + good + " " + converted).status, 0);
  const std::string convertedBytes = slurp(converted);

  std::vector<std::pair<std::string, std::string>> bad;  // file name, bytes
  const std::string& xml = referenceBytes(SceneFormat::Xml);
  const std::string& bin = referenceBytes(SceneFormat::Binary);
  bad.emplace_back("empty.xml", "");
  bad.emplace_back("truncated.xml", xml.substr(0, xml.size() / 2));
  bad.emplace_back("truncated.bin", bin.substr(0, bin.size() - 100));
  std::string flipped = bin;
  flipped[bin.size() / 3] ^= 0x20;
  bad.emplace_back("flipped.bin", flipped);
  bad.emplace_back("image.xml", std::string("\x89PNG\r\n\x1a\n", 8));
  for (const Edit& e : edits()) {
    const std::string b = applyEdit(xml, e);
    std::string name = e.what;
    std::replace(name.begin(), name.end(), ' ', '_');
    std::replace(name.begin(), name.end(), '\'', '_');
    bad.emplace_back(name + ".xml", b);
  }
  for (const auto& [name, bytes] : bad) {
    const std::string path = dir.file(name);
    { std::ofstream(path, std::ios::binary) << bytes; }
    for (const std::string& command :
         {"info " + path, "run " + path + " --out " + out + " --quiet", "convert " + path + " " + converted}) {
      r = runDsem(command);
      EXPECT_GT(r.status, 0) << command << "\n" << r.output;  // -1 would be a crash
      EXPECT_NE(r.output.find(path + ": "), std::string::npos) << command << "\n" << r.output;
      EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << command << "\n" << r.output;
    }
    for (std::size_t k = 0; k < kept.size(); ++k)
      EXPECT_EQ(slurp(out + "/" + kept[k]), before[k]) << name << ": " << kept[k];
    EXPECT_EQ(slurp(converted), convertedBytes) << name;
  }
  r = runDsem("info " + dir.file("missing.xml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.xml: cannot open: No such file"), std::string::npos) << r.output;
  r = runDsem("info " + dir.file("scene.txt"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("must end in .xml, .xml.gz or .bin"), std::string::npos) << r.output;
}

}  // namespace
