#include "io/SceneArchive.hpp"

#include "io/EngineSerialization.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"
#include "scene/ParameterRules.hpp"

#include <algorithm>
#include <boost/archive/archive_exception.hpp>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/archive/xml_archive_exception.hpp>
#include <boost/archive/xml_iarchive.hpp>
#include <boost/archive/xml_oarchive.hpp>
#include <boost/crc.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <boost/iostreams/stream.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

BOOST_CLASS_VERSION(dsem::Scene, dsem::kSceneFileVersion)
BOOST_CLASS_TRACKING(dsem::Scene, boost::serialization::track_never)
BOOST_SERIALIZATION_SPLIT_FREE(dsem::Scene)

namespace {
// What the root of every scene archive says first: another Boost archive that
// happens to parse is still not a scene.
const std::string kSceneSignature = "dsem-scene";
// An engine list longer than this is a corrupt count, not a scene.
constexpr std::size_t kMaxEngines = 1000;
}  // namespace

namespace boost::serialization {

template <class Ar>
void save(Ar& ar, const dsem::Scene& s, unsigned) {
  std::string signature = kSceneSignature;
  ar << make_nvp("format", signature);
  ar << make_nvp("info", s.info);
  ar << make_nvp("clock", s.clock);
  ar << make_nvp("shapes", s.shapes) << make_nvp("materials", s.materials) << make_nvp("bodies", s.bodies);
  ar << make_nvp("bonds", s.bonds) << make_nvp("contacts", s.contacts);
  std::size_t count = s.engines.size();
  ar << make_nvp("engine_count", count);
  for (const auto& e : s.engines) {
    std::string type = e->name();
    ar << make_nvp("engine_type", type);
    if (!dsem::EngineSerializer::dispatch(ar, *e))
      throw std::logic_error("engine " + type + " has no scene-file serialization (io/EngineSerialization.hpp)");
  }
}

template <class Ar>
void load(Ar& ar, dsem::Scene& s, unsigned version) {
  dsem::archive::knownVersion<dsem::Scene>(ar, version, "Scene");
  std::string signature;
  ar >> make_nvp("format", signature);
  if (signature != kSceneSignature)
    throw std::invalid_argument("not a dsem scene: its root says '" + signature.substr(0, 40) + "', not '" +
                                kSceneSignature + "'");
  ar >> make_nvp("info", s.info);
  ar >> make_nvp("clock", s.clock);
  ar >> make_nvp("shapes", s.shapes) >> make_nvp("materials", s.materials) >> make_nvp("bodies", s.bodies);
  ar >> make_nvp("bonds", s.bonds) >> make_nvp("contacts", s.contacts);
  std::size_t count = 0;
  ar >> make_nvp("engine_count", count);
  if (count > kMaxEngines) throw std::invalid_argument("engine_count " + std::to_string(count) + " is not plausible");
  for (std::size_t k = 0; k < count; ++k) {
    std::string type;
    ar >> make_nvp("engine_type", type);
    std::unique_ptr<dsem::Engine> e = dsem::EngineSerializer::make(type);
    if (!e)
      throw std::invalid_argument("engine " + std::to_string(k) + ": unknown engine class '" + type.substr(0, 60) +
                                  "'");
    dsem::EngineSerializer::dispatch(ar, *e);
    s.engines.push_back(std::move(e));
  }
  s.force.assign(s.bodies.size(), dsem::Vec3::Zero());
  s.torque.assign(s.bodies.size(), dsem::Vec3::Zero());
  s.stiffness.assign(s.bodies.size(), 0.0);
  s.invalidate();
}

}  // namespace boost::serialization

namespace dsem {

namespace {

// ---- structural checks -------------------------------------------------------

[[noreturn]] void wrong(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

void finite(const std::string& where, const char* field, double v) {
  if (!std::isfinite(v)) wrong(where, std::string(field) + " is " + formatNumber(v) + ", not a finite number");
}
void finite(const std::string& where, const char* field, const Vec3& v) {
  if (!v.allFinite()) wrong(where, std::string(field) + " has a component that is not a finite number");
}
void positive(const std::string& where, const char* field, double v) {
  if (!(v > 0) || !std::isfinite(v)) wrong(where, std::string(field) + " = " + formatNumber(v) + " must be > 0");
}
void inRange(const std::string& where, const char* field, long v, long size, const char* of) {
  if (v < 0 || v >= size)
    wrong(where,
          std::string(field) + " = " + std::to_string(v) + " is not one of the " + std::to_string(size) + " " + of);
}

}  // namespace

void EngineSerializer::check(const Scene& scene, const Engine& engine) {
  try {
    engine.checkParameters(&scene);
  } catch (const ParameterError& e) {
    throw ParameterError(e.engine, e.field, std::string("engine ") + e.what());
  }
}

namespace {

void checkClock(const Clock& clock) {
  if (!(clock.step >= 0)) wrong("clock", "step must be >= 0");
  finite("clock", "time", clock.time);
  checkTimeStep(clock.dt);
}

void checkShape(const Shape& sh, const std::string& where) {
  const long nv = static_cast<long>(sh.vertices.size());
  if (nv == 0) wrong(where, "has no vertices");
  for (const Vec3& v : sh.vertices) finite(where, "a vertex", v);
  for (const auto& e : sh.edges)
    for (int v : e) inRange(where, "an edge's vertex", v, nv, "vertices of the shape");
  for (const Face& f : sh.faces) {
    if (f.vertices.size() < 3) wrong(where, "has a face with fewer than 3 vertices");
    for (int v : f.vertices) inRange(where, "a face's vertex", v, nv, "vertices of the shape");
    if (!f.normal.allFinite() || std::abs(f.normal.norm() - 1) > 1e-6)
      wrong(where, "has a face normal that is not a unit vector");
  }
  if (!(sh.sweepRadius >= 0) || !std::isfinite(sh.sweepRadius)) wrong(where, "sweep_radius must be >= 0");
  positive(where, "volume", sh.volume);
  for (int k = 0; k < 3; ++k) positive(where, "unit_inertia", sh.unitInertia[k]);
  // The broad phase and the Verlet bounds trust it: it must be the farthest vertex.
  double farthest = 0;
  for (const Vec3& v : sh.vertices) farthest = std::max(farthest, v.norm());
  if (!(std::abs(sh.coreRadius - farthest) <= 1e-9 * farthest + 1e-300))
    wrong(where, "core_radius = " + formatNumber(sh.coreRadius) + " is not the distance of its farthest vertex, " +
                     formatNumber(farthest));
}

void checkBody(const Scene& s, const Body& b, const std::string& where) {
  inRange(where, "shape", b.shape, static_cast<long>(s.shapes.size()), "shapes");
  inRange(where, "material", b.material, static_cast<long>(s.materials.size()), "materials");
  finite(where, "position", b.position);
  finite(where, "velocity", b.velocity);
  finite(where, "angular_velocity", b.angularVelocity);
  finite(where, "prescribed_velocity", b.prescribedVelocity);
  finite(where, "prescribed_angular_velocity", b.prescribedAngularVelocity);
  if (!b.orientation.coeffs().allFinite() || std::abs(b.orientation.norm() - 1) > 1e-6)
    wrong(where, "orientation is not a unit quaternion");
  positive(where, "mass", b.mass);
  for (int k = 0; k < 3; ++k) positive(where, "inertia", b.inertia[k]);
  if (b.fixedDofs > kDofAll)
    wrong(where, "fixed_dofs = " + std::to_string(b.fixedDofs) + " is not a set of the 6 DOF bits");
}

// Where each body's vertices, faces and edges start in the scene-wide
// numbering the feature pairs use (entry i: body i; the last: the total).
struct FeatureNumbering {
  std::vector<long> vertexBegin, faceBegin, edgeBegin;
};

FeatureNumbering featureNumbering(const Scene& s) {
  const std::size_t n = s.bodies.size();
  FeatureNumbering f{std::vector<long>(n + 1, 0), std::vector<long>(n + 1, 0), std::vector<long>(n + 1, 0)};
  for (std::size_t i = 0; i < n; ++i) {
    const Shape& sh = s.shapes[s.bodies[i].shape];
    f.vertexBegin[i + 1] = f.vertexBegin[i] + static_cast<long>(sh.vertices.size());
    f.faceBegin[i + 1] = f.faceBegin[i] + static_cast<long>(sh.faces.size());
    f.edgeBegin[i + 1] = f.edgeBegin[i] + static_cast<long>(sh.edges.size());
  }
  return f;
}

void checkBond(const Scene& s, const Bond& b, const std::string& where) {
  const long nBodies = static_cast<long>(s.bodies.size());
  inRange(where, "body1", b.body1, nBodies, "bodies");
  inRange(where, "body2", b.body2, nBodies, "bodies");
  if (b.body1 == b.body2) wrong(where, "joins a body to itself");
  inRange(where, "face1", b.face1, static_cast<long>(s.shapes[s.bodies[b.body1].shape].faces.size()), "faces of body1");
  inRange(where, "face2", b.face2, static_cast<long>(s.shapes[s.bodies[b.body2].shape].faces.size()), "faces of body2");
  finite(where, "anchor1", b.anchor1);
  finite(where, "anchor2", b.anchor2);
  finite(where, "normal1", b.normal1);
  finite(where, "normal2", b.normal2);
  positive(where, "area", b.area);
  positive(where, "length", b.length);
  finite(where, "eps_n", b.strainNormal);
  finite(where, "eps_t", b.strainTangential);
}

void checkBreaks(const Scene& s) {
  const long nBonds = static_cast<long>(s.bonds.bonds.size());
  long previousStep = 0;
  for (std::size_t k = 0; k < s.bonds.breaks.size(); ++k) {
    const BondBreak& br = s.bonds.breaks[k];
    const std::string where = "break " + std::to_string(k);
    inRange(where, "bond", br.bond, nBonds, "bonds");
    if (!s.bonds.bonds[br.bond].broken) wrong(where, "names bond " + std::to_string(br.bond) + ", which is intact");
    if (br.step < previousStep || br.step > s.clock.step) wrong(where, "is out of step order");
    previousStep = br.step;
    finite(where, "time", br.time);
    finite(where, "position", br.position);
    finite(where, "eps_n", br.strainNormal);
    finite(where, "eps_t", br.strainTangential);
    if (br.mode != BreakMode::ModeI && br.mode != BreakMode::ModeII) wrong(where, "mode must be 1 (I) or 2 (II)");
  }
}

// The rock law's per-bond state: none, or one per bond.
void checkRockStates(const Scene& s) {
  const auto& rock = s.bonds.rock;
  if (rock.empty()) return;
  if (rock.size() != s.bonds.bonds.size())
    wrong("bonds", "hold " + std::to_string(rock.size()) + " rock-law states for " +
                       std::to_string(s.bonds.bonds.size()) + " bonds");
  for (std::size_t k = 0; k < rock.size(); ++k) {
    const std::string where = "rock-law state of bond " + std::to_string(k);
    positive(where, "band", rock[k].band);
    for (double d : rock[k].damage)
      if (!(d >= 0 && d <= 1)) wrong(where, "damage must be in [0, 1]");
    for (const Vec3& v : {rock[k].spread1[0], rock[k].spread1[1], rock[k].spread2[0], rock[k].spread2[1]})
      if (!v.allFinite()) wrong(where, "its spreads must be finite");
    if (!(rock[k].dissipatedOpening >= 0) || !(rock[k].dissipatedSliding >= 0))
      wrong(where, "dissipated energies must be finite and >= 0");
    if (static_cast<int>(rock[k].onset) > 3) wrong(where, "onset must be 0-3");
  }
}

// Feature pair p of contact ct: its features belong to the contact's bodies.
void checkFeaturePair(const FeaturePair& fp, long p, const Contact& ct, const FeatureNumbering& numbering) {
  const std::string pw = "feature pair " + std::to_string(p);
  auto feature = [&](int index, const std::vector<long>& begin, int body, const char* kind) {
    if (index < begin[body] || index >= begin[body + 1])
      wrong(pw, std::string("its ") + kind + " " + std::to_string(index) + " is not a " + kind + " of body " +
                    std::to_string(body));
  };
  switch (fp.kind) {
    case FeatureKind::VertexFace:
      feature(fp.first, numbering.vertexBegin, ct.body1, "vertex");
      feature(fp.second, numbering.faceBegin, ct.body2, "face");
      break;
    case FeatureKind::FaceVertex:
      feature(fp.first, numbering.faceBegin, ct.body1, "face");
      feature(fp.second, numbering.vertexBegin, ct.body2, "vertex");
      break;
    case FeatureKind::EdgeEdge:
      feature(fp.first, numbering.edgeBegin, ct.body1, "edge");
      feature(fp.second, numbering.edgeBegin, ct.body2, "edge");
      break;
    default:
      wrong(pw, "kind must be 0 (vertex-face), 1 (face-vertex) or 2 (edge-edge)");
  }
  if (fp.weight != 1 && fp.weight != 2) wrong(pw, "weight must be 1 or 2");
  if (!(fp.gap >= 0) || !std::isfinite(fp.gap)) wrong(pw, "gap must be >= 0");
  finite(pw, "shear", fp.shear);
}

// The contacts in (body1, body2) order, each owning the next slice of the pair list.
void checkContacts(const Scene& s) {
  const FeatureNumbering numbering = featureNumbering(s);
  const long nBodies = static_cast<long>(s.bodies.size());
  const auto& pairs = s.contacts.pairs;
  const long nPairs = static_cast<long>(pairs.size());
  long nextPair = 0;
  std::pair<int, int> previous(-1, -1);
  for (std::size_t c = 0; c < s.contacts.contacts.size(); ++c) {
    const Contact& ct = s.contacts.contacts[c];
    const std::string where = "contact " + std::to_string(c);
    inRange(where, "body1", ct.body1, nBodies, "bodies");
    inRange(where, "body2", ct.body2, nBodies, "bodies");
    if (!(ct.body1 < ct.body2)) wrong(where, "needs body1 < body2");
    if (!(std::pair(ct.body1, ct.body2) > previous)) wrong(where, "is out of (body1, body2) order");
    previous = {ct.body1, ct.body2};
    if (ct.firstPair != nextPair || ct.pairCount < 1 || ct.pairCount > nPairs - ct.firstPair)
      wrong(where, "its feature pairs are not the next slice of the pair list");
    nextPair += ct.pairCount;
    for (long p = ct.firstPair; p < ct.firstPair + ct.pairCount; ++p) checkFeaturePair(pairs[p], p, ct, numbering);
  }
  if (nextPair != nPairs) wrong("contacts", "the pair list has pairs that belong to no contact");
}

}  // namespace

// Section by section, each after the sections its indices point into.
void checkSceneStructure(const Scene& s) {
  checkClock(s.clock);
  for (std::size_t i = 0; i < s.shapes.size(); ++i) checkShape(s.shapes[i], "shape " + std::to_string(i));
  for (std::size_t i = 0; i < s.materials.size(); ++i)
    checkMaterial(s.materials[i], "material " + std::to_string(i));  // scene/ParameterRules.hpp
  for (std::size_t i = 0; i < s.bodies.size(); ++i) checkBody(s, s.bodies[i], "body " + std::to_string(i));
  for (std::size_t k = 0; k < s.bonds.bonds.size(); ++k) checkBond(s, s.bonds.bonds[k], "bond " + std::to_string(k));
  checkBreaks(s);
  checkRockStates(s);
  checkContacts(s);
  for (const auto& e : s.engines) EngineSerializer::check(s, *e);
}

namespace {

// ---- formats -----------------------------------------------------------------

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

constexpr unsigned kContainerVersion = 1;

std::string xmlText(const Scene& scene) {
  std::ostringstream os;
  {
    boost::archive::xml_oarchive ar(os);
    ar << boost::serialization::make_nvp("scene", scene);
  }  // the archive writes its closing tags when destroyed
  return os.str();
}

std::string gzip(const std::string& text) {
  std::string out;
  {
    boost::iostreams::filtering_ostream os;
    boost::iostreams::gzip_params params(boost::iostreams::gzip::default_compression);
    params.mtime = 0;  // no time stamp: the same scene gives the same bytes
    os.push(boost::iostreams::gzip_compressor(params));
    os.push(boost::iostreams::back_inserter(out));
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  return out;
}

std::string gunzip(const std::string& bytes) {
  boost::iostreams::filtering_istream is;
  is.push(boost::iostreams::gzip_decompressor());
  is.push(boost::iostreams::array_source(bytes.data(), bytes.size()));
  std::string out((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  return out;
}

std::uint32_t crc32(const char* data, std::size_t size) {
  boost::crc_32_type crc;
  crc.process_bytes(data, size);
  return crc.checksum();
}

std::string binaryBytes(const Scene& scene) {
  std::ostringstream os(std::ios::binary);
  {
    boost::archive::binary_oarchive ar(os);
    ar << boost::serialization::make_nvp("scene", scene);
  }
  const std::string payload = os.str();
  char header[96];
  std::snprintf(header, sizeof header, "%s %u bin %zu %08x\n", kSceneSignature.c_str(), kContainerVersion,
                payload.size(), crc32(payload.data(), payload.size()));
  return header + payload;
}

// The explanation of a Boost archive exception for a person.
std::string explain(const boost::archive::archive_exception& e, SceneFormat format) {
  using boost::archive::archive_exception;
  switch (e.code) {
    case archive_exception::invalid_signature:
      return "not a Boost.Serialization archive (bad signature)";
    case archive_exception::unsupported_version:
      return "written by a newer Boost.Serialization than this build reads; use the dsem that wrote it, or a newer one";
    case archive_exception::unsupported_class_version:
      return std::string("written by a newer dsem (") + e.what() + ")";
    case archive_exception::input_stream_error:
      return format == SceneFormat::Binary
                 ? "truncated or unreadable (the archive ended early)"
                 : "unreadable XML: a value is not a number of its kind, or the file ends early";
    case archive_exception::array_size_too_short:
    case archive_exception::invalid_class_name:
    case archive_exception::unregistered_class:
      return std::string("corrupt: ") + e.what();
    default:
      return std::string("corrupt or not a scene: ") + e.what();
  }
}

// The start tags of an XML text in document order, with the line each starts
// on and its nesting depth (so that an absent field's whole subtree can be
// passed over).
struct ElementName {
  std::string name;
  int line;
  int depth;
};

std::vector<ElementName> elementNames(const std::string& text) {
  std::vector<ElementName> names;
  int line = 1, depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '<' || i + 1 >= text.size()) continue;
    const char c = text[i + 1];
    if (c == '/') {
      --depth;
      continue;
    }
    if (c == '?' || c == '!') continue;
    std::size_t j = i + 1;
    while (j < text.size() && text[j] != '>' && text[j] != '/' && !std::isspace(static_cast<unsigned char>(text[j])))
      ++j;
    names.push_back({text.substr(i + 1, j - i - 1), line, depth});
    const std::size_t close = text.find('>', j);
    const bool selfClosing = close != std::string::npos && close > i && text[close - 1] == '/';
    if (!selfClosing) ++depth;
  }
  return names;
}

std::unique_ptr<Scene> readXml(const std::string& text) {
  auto scene = std::make_unique<Scene>();
  {
    std::istringstream is(text);
    boost::archive::xml_iarchive ar(is);
    ar >> boost::serialization::make_nvp("scene", *scene);
  }
  // Boost checks the names of end tags only: a renamed or unknown field in a
  // start tag would pass unnoticed. The scene just read, written again, must
  // name the same elements in the same order.
  // Written again, the scene has the fields of the current class versions; a
  // field a later version added is absent from an older file. The readers
  // skipped exactly those (archive::since()), in file order, and listed them
  // in archive::fieldsNotInFile: the comparison lets each be absent once, in
  // that order.
  const auto read = elementNames(text), expected = elementNames(xmlText(*scene));
  const std::vector<std::string>& absent = archive::fieldsNotInFile;
  std::size_t nextAbsent = 0;
  std::size_t k = 0, e = 0;
  for (; k < read.size() || e < expected.size(); ++k, ++e) {
    // (The file may end where the absent fields would have been.)
    while (e < expected.size() && (k >= read.size() || read[k].name != expected[e].name) &&
           nextAbsent < absent.size() && expected[e].name == absent[nextAbsent]) {
      const int depth = expected[e].depth;
      for (++e; e < expected.size() && expected[e].depth > depth;) ++e;
      ++nextAbsent;
    }
    if (k >= read.size() && e >= expected.size()) break;
    if (k < read.size() && e < expected.size() && read[k].name == expected[e].name) continue;
    if (k >= read.size())
      throw std::invalid_argument("malformed scene XML: it ends before <" + expected[e].name + ">");
    throw std::invalid_argument("malformed scene XML: unknown field <" + read[k].name.substr(0, 60) + "> on line " +
                                std::to_string(read[k].line) +
                                (e < expected.size() ? ", where <" + expected[e].name + "> belongs" : std::string()));
  }
  return scene;
}

std::unique_ptr<Scene> readBinary(const std::string& bytes) {
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string::npos || eol > 200) throw std::invalid_argument("its header line is missing or damaged");
  const std::string header = bytes.substr(0, eol);
  char signature[32] = {0}, kind[8] = {0};
  unsigned version = 0, crc = 0;
  unsigned long long size = 0;
  if (std::sscanf(header.c_str(), "%31s %u %7s %llu %x", signature, &version, kind, &size, &crc) != 5 ||
      signature != kSceneSignature || std::string(kind) != "bin")
    throw std::invalid_argument("its header line '" + header.substr(0, 60) + "' is not a dsem binary scene header");
  if (version > kContainerVersion)
    throw std::invalid_argument("written by a newer dsem (binary container version " + std::to_string(version) +
                                ", this build reads " + std::to_string(kContainerVersion) + ")");
  const std::size_t have = bytes.size() - eol - 1;
  if (have != size)
    throw std::invalid_argument("truncated or padded: the header promises " + std::to_string(size) +
                                " bytes of scene, the file holds " + std::to_string(have));
  const std::uint32_t actual = crc32(bytes.data() + eol + 1, have);
  if (actual != crc) {
    char msg[128];
    std::snprintf(msg, sizeof msg, "checksum mismatch (header %08x, content %08x): the file is corrupt", crc, actual);
    throw std::invalid_argument(msg);
  }
  auto scene = std::make_unique<Scene>();
  boost::iostreams::stream<boost::iostreams::array_source> is(bytes.data() + eol + 1, have);
  boost::archive::binary_iarchive ar(is);
  ar >> boost::serialization::make_nvp("scene", *scene);
  return scene;
}

}  // namespace

SceneFormat sceneFormatOf(const std::string& path) {
  if (endsWith(path, ".xml.gz")) return SceneFormat::XmlGz;
  if (endsWith(path, ".xml")) return SceneFormat::Xml;
  if (endsWith(path, ".bin")) return SceneFormat::Binary;
  throw SceneFileError(path + ": unknown scene file type: the name must end in .xml, .xml.gz or .bin");
}

const char* sceneFormatName(SceneFormat f) {
  switch (f) {
    case SceneFormat::Xml:
      return "xml";
    case SceneFormat::XmlGz:
      return "xml.gz";
    case SceneFormat::Binary:
      return "bin";
  }
  return "?";
}

std::string sceneToBytes(const Scene& scene, SceneFormat format) {
  // The springs the contact law holds and the twins' copies may lag behind
  // (ContactList::syncSprings): the file holds every spring as a law writing
  // every listed pair at every step would have left it. A refresh of copies, not a change of
  // state, so done on the caller's scene (a no-op unless a run left it stale).
  const_cast<ContactList&>(scene.contacts).syncSprings();
  switch (format) {
    case SceneFormat::Xml:
      return xmlText(scene);
    case SceneFormat::XmlGz:
      return gzip(xmlText(scene));
    case SceneFormat::Binary:
      return binaryBytes(scene);
  }
  throw std::logic_error("sceneToBytes: unknown format");
}

std::unique_ptr<Scene> sceneFromBytes(const std::string& bytes, SceneFormat format, const std::string& name) {
  auto fail = [&](const std::string& why) -> SceneFileError { return SceneFileError(name + ": " + why); };
  if (bytes.empty()) throw fail("the file is empty");
  const bool looksBinary = bytes.compare(0, kSceneSignature.size() + 1, kSceneSignature + " ") == 0;
  const bool looksGzip =
      bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
  const bool looksXml = bytes.compare(0, 5, "<?xml") == 0;
  const char* holds = looksBinary ? "a binary (.bin) scene"
                      : looksGzip ? "gzip data (.xml.gz)"
                      : looksXml  ? "XML"
                                  : nullptr;
  const bool matches = (format == SceneFormat::Binary && looksBinary) || (format == SceneFormat::XmlGz && looksGzip) ||
                       (format == SceneFormat::Xml && looksXml);
  if (!matches) {
    if (holds)
      throw fail(std::string("the name says .") + sceneFormatName(format) + " but the file holds " + holds +
                 "; rename it or convert it");
    throw fail(std::string("not a dsem scene file: a .") + sceneFormatName(format) + " file starts with " +
               (format == SceneFormat::Binary ? "'dsem-scene'"
                : format == SceneFormat::Xml  ? "'<?xml'"
                                              : "the gzip magic bytes"));
  }
  std::unique_ptr<Scene> scene;
  // Every list item takes at least 4 bytes of a binary payload and more of XML.
  archive::itemBudget = bytes.size() / 4 + 16;
  archive::fieldsNotInFile.clear();
  try {
    if (format == SceneFormat::Binary) {
      scene = readBinary(bytes);
    } else {
      std::string text;
      if (format == SceneFormat::XmlGz) {
        try {
          text = gunzip(bytes);
        } catch (const std::exception& e) {
          throw std::invalid_argument(std::string("corrupt gzip data (") + e.what() + ")");
        }
        if (text.compare(0, 5, "<?xml") != 0) throw std::invalid_argument("the gzip data is not XML");
        archive::itemBudget = text.size() / 4 + 16;
      }
      scene = readXml(format == SceneFormat::XmlGz ? text : bytes);
    }
    checkSceneStructure(*scene);
  } catch (const archive::NewerClassVersion& e) {
    throw fail(std::string("written by a newer dsem (") + e.what() + "); use a newer dsem to read it");
  } catch (const boost::archive::xml_archive_exception& e) {
    throw fail(std::string("malformed scene XML: ") + e.what());
  } catch (const boost::archive::archive_exception& e) {
    throw fail(explain(e, format));
  } catch (const std::bad_alloc&) {
    throw fail("corrupt: a count in it asks for more memory than there is");
  } catch (const std::length_error&) {
    throw fail("corrupt: a count in it is impossibly large");
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  return scene;
}

void saveScene(const Scene& scene, const std::string& path) {
  const SceneFormat format = sceneFormatOf(path);
  std::string bytes;
  try {
    bytes = sceneToBytes(scene, format);
  } catch (const boost::archive::archive_exception& e) {
    throw SceneFileError(path + ": cannot serialize the scene: " + e.what());
  }
  try {
    writeFileAtomically(path, bytes);
  } catch (const std::exception& e) {
    throw SceneFileError(path + ": " + e.what());
  }
}

std::unique_ptr<Scene> loadScene(const std::string& path) {
  const SceneFormat format = sceneFormatOf(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneFileError(path + ": cannot open: " + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SceneFileError(path + ": cannot read: " + std::strerror(errno));
  return sceneFromBytes(bytes, format, path);
}

}  // namespace dsem
