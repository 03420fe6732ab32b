// The engine registry (io/EngineRegistry.hpp): every registered engine type
// writes and reads back in each scene-file format, the reader knows exactly
// the registered names, and a field's class version (archive::since) cannot
// drift from the class version.
#include "io/EngineRegistry.hpp"
#include "io/SceneArchive.hpp"
#include "io/SceneSerialization.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"

#include <gtest/gtest.h>

#include <boost/archive/xml_oarchive.hpp>

#include <set>
#include <sstream>
#include <typeinfo>

namespace {

using namespace dsem;

// Two fixed cubes, one above the other: enough for every engine's indices.
void twoBodies(Scene& s) {
  const int cube = s.addShape(boxShape(Vec3(1e-3, 1e-3, 1e-3), 1e-4));
  const int material = s.addMaterial(Material{});
  s.addBody(cube, material, Vec3(0, 0, 0));
  s.addBody(cube, material, Vec3(0, 3e-3, 0));
  for (Body& b : s.bodies) b.fixedDofs = kDofAll;
}

// A registered type whose default instance is not a valid scene-file engine
// gets its example here, by overload; any other type is used as it is made.
// A new type that fails the round trip below needs one.
void example(Engine&, Scene&) {}
void example(PlatenLoader& e, Scene&) {
  e.topPlaten = 1, e.bottomPlaten = 0;
  e.strainRate = 1, e.specimenHeight = 0.05;
}
void example(CmodRecorder& e, Scene& s) { e.setPoints(s, 0, Vec3(0, 1e-3, 0), 1, Vec3(0, 2e-3, 0), Vec3(0, 1, 0)); }
void example(QuasiStaticSolver& e, Scene&) { e.incrementTime = 1e-3, e.planar = true; }
void example(StrainGaugeRecorder& e, Scene& s) {
  e.setAxialPoints(s, 0, Vec3(0, 0, 0), 1, Vec3(0, 3e-3, 0));
  e.setLateralPoints(s, 0, Vec3(-1e-3, 0, 0), 1, Vec3(1e-3, 3e-3, 0));
}

const SceneFormat kFormats[] = {SceneFormat::Xml, SceneFormat::XmlGz, SceneFormat::Binary};

template <class T>
void roundTrip(const char* typeName) {
  SCOPED_TRACE(typeName);
  Scene scene;
  twoBodies(scene);
  T& engine = scene.addEngine<T>();
  example(engine, scene);
  EXPECT_EQ(engine.name(), typeName) << "name() is the element name in files: it must be the registered name";
  // The parameter check alone (a command line's) and with the scene (the file's).
  EXPECT_NO_THROW(engine.checkParameters(nullptr));
  EXPECT_NO_THROW(engine.checkParameters(&scene));
  for (SceneFormat format : kFormats) {
    SCOPED_TRACE(sceneFormatName(format));
    std::string bytes, again;
    std::unique_ptr<Scene> loaded;
    try {
      bytes = sceneToBytes(scene, format);
      loaded = sceneFromBytes(bytes, format, "example");
      again = sceneToBytes(*loaded, format);
    } catch (const std::exception& e) {
      ADD_FAILURE() << typeName << " does not round-trip: " << e.what()
                    << " (a type whose default instance is not valid needs an example() here)";
      continue;
    }
    ASSERT_EQ(loaded->engines.size(), 1u);
    const Engine& read = *loaded->engines[0];
    EXPECT_TRUE(typeid(read) == typeid(T)) << typeid(read).name();
    EXPECT_TRUE(read.restored);
    EXPECT_EQ(again, bytes) << "read back, it writes other bytes";
  }
}

TEST(EngineRegistry, EveryEngineTypeRoundTripsInEachFormat) {
  int types = 0;
#define DSEM_ROUND_TRIP(Type, version) roundTrip<Type>(#Type), ++types;
  DSEM_ENGINE_TYPES(DSEM_ROUND_TRIP)
#undef DSEM_ROUND_TRIP
  EXPECT_EQ(types, static_cast<int>(engineTypeNames().size()));
}

// Through files too: saveScene/loadScene pick the format by the name.
TEST(EngineRegistry, AFileOfEveryEngineTypeReadsBack) {
  Scene scene;
  twoBodies(scene);
#define DSEM_ADD_EXAMPLE(Type, version) example(scene.addEngine<Type>(), scene);
  DSEM_ENGINE_TYPES(DSEM_ADD_EXAMPLE)
#undef DSEM_ADD_EXAMPLE
  const std::string dir = ::testing::TempDir();
  for (const char* suffix : {".xml", ".xml.gz", ".bin"}) {
    const std::string path = dir + "/every_engine" + suffix;
    saveScene(scene, path);
    const auto loaded = loadScene(path);
    ASSERT_EQ(loaded->engines.size(), scene.engines.size()) << path;
    for (std::size_t k = 0; k < scene.engines.size(); ++k)
      EXPECT_TRUE(typeid(*loaded->engines[k]) == typeid(*scene.engines[k])) << path << " engine " << k;
    EXPECT_EQ(sceneToBytes(*loaded, sceneFormatOf(path)), sceneToBytes(scene, sceneFormatOf(path))) << path;
  }
}

TEST(EngineRegistry, MakeKnowsExactlyTheRegisteredNames) {
  const std::vector<std::string> names = engineTypeNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << "a name twice";
  for (const std::string& name : names) {
    const auto e = makeEngine(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->name(), name);
  }
  for (const char* other : {"", "Gravity", "collider", "Engine", "VtkRecorder::Frame", "ContactLaw "})
    EXPECT_EQ(makeEngine(other), nullptr) << other;
}

// ---- archive::since: a field's class version, recorded once ---------------

struct Probe {
  double a = 1, b = 2, c = 3;
  unsigned current = 3;  // what the class version would be
  unsigned levelOfC = 3;
};

std::string writeProbe(Probe& p) {
  std::ostringstream os;
  boost::archive::xml_oarchive ar(os, boost::archive::no_header);
  archive::FieldVersion v{p.current, p.current, "Probe"};
  ar& boost::serialization::make_nvp("a", p.a);
  archive::since(ar, v, 2, "b", p.b);
  archive::since(ar, v, p.levelOfC, "c", p.c);
  v.finish();
  return os.str();
}

TEST(EngineRegistry, AClassVersionAndItsSinceLevelsCannotDrift) {
  Probe good;
  EXPECT_NO_THROW(writeProbe(good));
  Probe fieldWithoutVersion;  // a field of version 4 added, the class version left at 3
  fieldWithoutVersion.levelOfC = 4;
  EXPECT_THROW(writeProbe(fieldWithoutVersion), std::logic_error);
  Probe versionWithoutField;  // the class version raised to 4, no field of version 4
  versionWithoutField.current = 4;
  EXPECT_THROW(writeProbe(versionWithoutField), std::logic_error);
  // The real classes: every registered engine writes (finish() passes), and
  // ContactLaw, at version 3, has its since(3) field.
  Scene scene;
  twoBodies(scene);
  scene.addEngine<ContactLaw>();
  const std::string xml = sceneToBytes(scene, SceneFormat::Xml);
  EXPECT_NE(xml.find("<segment_mean_force_point>"), std::string::npos);
}

// An older file lacks the later fields; the reader lists what it skipped, and
// only those may be absent.
TEST(EngineRegistry, AnOlderFileMayLackExactlyItsLaterFields) {
  Scene scene;
  twoBodies(scene);
  scene.addEngine<ContactLaw>().planar = false;
  std::string xml = sceneToBytes(scene, SceneFormat::Xml);
  const auto c = xml.find("<ContactLaw class_id=");
  ASSERT_NE(c, std::string::npos);
  const auto v = xml.find("version=\"3\"", c);
  ASSERT_NE(v, std::string::npos);
  std::string older = xml;
  older.replace(v, 11, "version=\"1\"");
  for (const char* field : {"planar", "segment_mean_force_point"}) {
    const std::string open = std::string("<") + field + ">", close = std::string("</") + field + ">";
    const auto a = older.find(open, c), b = older.find(close, a);
    ASSERT_NE(b, std::string::npos) << field;
    older.erase(a, b + close.size() - a);
  }
  const auto loaded = sceneFromBytes(older, SceneFormat::Xml, "older.xml");
  EXPECT_EQ(archive::fieldsNotInFile, (std::vector<std::string>{"planar", "segment_mean_force_point"}));
  // A version-3 file without them is malformed.
  std::string truncated = xml;
  const auto a = truncated.find("<segment_mean_force_point>", c);
  truncated.erase(a, truncated.find("</segment_mean_force_point>", a) + 27 - a);
  EXPECT_THROW(sceneFromBytes(truncated, SceneFormat::Xml, "bad.xml"), SceneFileError);
}

}  // namespace
