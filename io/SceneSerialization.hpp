#pragma once
// Boost.Serialization of the scene's data types (shapes, materials, bodies,
// bonds, breaks, contacts, the clock, history rows). Included only by
// io/SceneArchive.cpp: the rest of dsem never sees Boost.
//
// Every dsem class has a BOOST_CLASS_VERSION, which Boost stores once per class
// in the file and hands to serialize() on load. Boost itself no longer refuses
// a version newer than the build's (that check is compiled out in
// iserializer.hpp), so every serialize() here calls knownVersion() first: a
// file from a newer dsem is refused by class name instead of being misread.
// A field added later is written `archive::since(ar, v, 2, "new_field", x)`:
// the class version that added it is recorded there, once, and the check that
// the class version is the highest since() level keeps the two in step.
//
// Eigen's vectors and quaternions are mathematical values, not dsem classes:
// they are written without class information (object_serializable) as named
// components, so an XML file reads <x>, <y>, <z>.
//
// Doubles go to XML with 17 significant digits and read back bit-identical;
// non-finite values are never written (they cannot be read back from text),
// which is why a few fields that may be infinite or NaN have their own wrapper.
#include "engines/FailureChecker.hpp"
#include "io/RunOutput.hpp"
#include "scene/Scene.hpp"

#include <boost/serialization/array.hpp>
#include <boost/serialization/collection_size_type.hpp>
#include <boost/serialization/level.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/nvp.hpp>
#include <boost/serialization/split_free.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/tracking.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/version.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

// The current version of each class's layout in scene files.
BOOST_CLASS_VERSION(dsem::Shape, 1)
BOOST_CLASS_VERSION(dsem::Face, 1)
BOOST_CLASS_VERSION(dsem::Material, 1)
BOOST_CLASS_VERSION(dsem::Body, 1)
BOOST_CLASS_VERSION(dsem::Bond, 1)
BOOST_CLASS_VERSION(dsem::BondBreak, 2)
BOOST_CLASS_VERSION(dsem::BondList, 2)
BOOST_CLASS_VERSION(dsem::RockBondState, 1)
BOOST_CLASS_VERSION(dsem::Contact, 1)
BOOST_CLASS_VERSION(dsem::FeaturePair, 1)
BOOST_CLASS_VERSION(dsem::ContactList, 1)
BOOST_CLASS_VERSION(dsem::Clock, 1)
BOOST_CLASS_VERSION(dsem::HistoryRow, 2)

BOOST_CLASS_IMPLEMENTATION(dsem::Vec3, boost::serialization::object_serializable)
BOOST_CLASS_TRACKING(dsem::Vec3, boost::serialization::track_never)
BOOST_CLASS_IMPLEMENTATION(dsem::Quat, boost::serialization::object_serializable)
BOOST_CLASS_TRACKING(dsem::Quat, boost::serialization::track_never)
// Value types are stored by value, never through pointers: no address tracking.
BOOST_CLASS_TRACKING(dsem::Face, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::Shape, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::Body, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::Bond, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::BondBreak, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::RockBondState, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::Contact, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::FeaturePair, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::HistoryRow, boost::serialization::track_never)

namespace dsem::archive {

// Thrown on load when the file holds a class version past this build's.
struct NewerClassVersion : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T, class Ar>
void knownVersion(const Ar&, unsigned version, const char* className) {
  if constexpr (Ar::is_loading::value) {
    constexpr unsigned current = boost::serialization::version<T>::value;
    if (version > current)
      throw NewerClassVersion(std::string("class ") + className + " has version " + std::to_string(version) +
                              " in the file, this build reads up to " + std::to_string(current));
  }
}

// The class version one serialize() reads or writes, for archive::since():
// the file's on load, this build's (`current`) on save. fieldVersion() makes
// one and refuses a file from a newer dsem (knownVersion()).
struct FieldVersion {
  unsigned version;
  unsigned current;
  const char* className;
  // The highest since() level met so far; finish() compares it to `current`.
  unsigned highestSince = 1;

  // After the last field: the class version must be exactly the highest
  // since() level, so that a version is never raised without the field that
  // raised it, nor a field added without its version. (since() refuses a
  // level above the version as it goes.) A logic error of this build, so it
  // fails on every save and load of the class, and in the engine registry test.
  void finish() const {
    if (highestSince != current)
      throw std::logic_error(std::string(className) + " has class version " + std::to_string(current) +
                             " but its highest archive::since() level is " + std::to_string(highestSince) +
                             ": a version is raised together with the field it adds");
  }
};

template <class T, class Ar>
FieldVersion fieldVersion(const Ar& ar, unsigned version, const char* className) {
  knownVersion<T>(ar, version, className);
  return FieldVersion{version, boost::serialization::version<T>::value, className};
}

// Loading: the fields a later class version added that the file being read
// lacks, in the order the reader met them (cleared by the reader for each
// file). The XML reader's field-by-field comparison lets exactly these be
// absent.
inline thread_local std::vector<std::string> fieldsNotInFile;

// A field that class version `level` added: written always, read only from a
// file of that version or later (an older file leaves the field at its
// default). This call is the one place the field's version is recorded.
template <class Ar, class T>
void since(Ar& ar, FieldVersion& v, unsigned level, const char* name, T& field) {
  if (level > v.current || level < 2)
    throw std::logic_error(std::string(v.className) + "." + name + " is a field of version " + std::to_string(level) +
                           " but the class version is " + std::to_string(v.current) +
                           ": raise the class version (io/EngineRegistry.hpp for an engine)");
  if (level > v.highestSince) v.highestSince = level;
  if (v.version >= level)
    ar& boost::serialization::make_nvp(name, field);
  else if constexpr (Ar::is_loading::value)
    fieldsNotInFile.emplace_back(name);
}

// An integer-valued stand-in for a small enum or byte field, so XML shows a
// number and the loader checks the range itself.
template <class Ar, class T>
void smallInteger(Ar& ar, const char* name, T& value) {
  int v = static_cast<int>(value);
  ar& boost::serialization::make_nvp(name, v);
  if constexpr (Ar::is_loading::value) {
    // A byte field: a larger number would wrap into a valid-looking one.
    if (v < 0 || v > 255)
      throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + " is out of range");
    value = static_cast<T>(v);
  }
}

// The most items any one list of the file being read can hold: every item
// takes at least a few bytes of the file, so a count past this is corrupt.
// Checked before the list is allocated, so an edited count cannot ask for
// gigabytes. Set by the reader for the file at hand.
inline thread_local std::size_t itemBudget = 0;

// A double that may be +infinity or NaN (a limit not computed, a mark not
// reached): a flag and a finite value, since text archives cannot read inf/nan.
template <class Ar>
void maybeNonFinite(Ar& ar, const char* name, double& value) {
  // 0 finite, 1 +inf, 2 -inf, 3 NaN
  int kind = std::isnan(value) ? 3 : (std::isinf(value) ? (value > 0 ? 1 : 2) : 0);
  double finite = kind == 0 ? value : 0.0;
  const std::string kindName = std::string(name) + "_kind";
  ar& boost::serialization::make_nvp(kindName.c_str(), kind);
  ar& boost::serialization::make_nvp(name, finite);
  if constexpr (Ar::is_loading::value) {
    switch (kind) {
      case 0:
        value = finite;
        break;
      case 1:
        value = INFINITY;
        break;
      case 2:
        value = -INFINITY;
        break;
      case 3:
        value = NAN;
        break;
      default:
        throw std::invalid_argument(std::string(name) + "_kind must be 0 (finite), 1 (inf), 2 (-inf) or 3 (nan)");
    }
  }
}

}  // namespace dsem::archive

namespace boost::serialization {

using boost::serialization::make_nvp;

// std::vector as <count> and its <item>s. Boost's own vector.hpp allocates
// the whole count before reading one item; this one checks the count against
// the file's size first (dsem::archive::itemBudget).
template <class Ar, class T, class A>
void save(Ar& ar, const std::vector<T, A>& v, unsigned) {
  const collection_size_type count(v.size());
  ar << make_nvp("count", count);
  for (const T& item : v) ar << make_nvp("item", item);
}

template <class Ar, class T, class A>
void load(Ar& ar, std::vector<T, A>& v, unsigned) {
  collection_size_type count;
  ar >> make_nvp("count", count);
  if (static_cast<std::size_t>(count) > dsem::archive::itemBudget)
    throw std::invalid_argument("a list says it holds " + std::to_string(static_cast<std::size_t>(count)) +
                                " items, more than the file can hold");
  v.clear();
  v.resize(count);
  for (T& item : v) ar >> make_nvp("item", item);
}

template <class Ar, class T, class A>
void serialize(Ar& ar, std::vector<T, A>& v, unsigned version) {
  split_free(ar, v, version);
}

template <class Ar>
void serialize(Ar& ar, dsem::Vec3& v, unsigned) {
  ar& make_nvp("x", v[0]) & make_nvp("y", v[1]) & make_nvp("z", v[2]);
}

template <class Ar>
void serialize(Ar& ar, dsem::Quat& q, unsigned) {
  ar& make_nvp("w", q.w()) & make_nvp("x", q.x()) & make_nvp("y", q.y()) & make_nvp("z", q.z());
}

template <class Ar>
void serialize(Ar& ar, dsem::Face& f, unsigned version) {
  dsem::archive::knownVersion<dsem::Face>(ar, version, "Face");
  ar& make_nvp("vertices", f.vertices) & make_nvp("normal", f.normal);
}

template <class Ar>
void serialize(Ar& ar, dsem::Shape& s, unsigned version) {
  dsem::archive::knownVersion<dsem::Shape>(ar, version, "Shape");
  ar& make_nvp("vertices", s.vertices) & make_nvp("edges", s.edges) & make_nvp("faces", s.faces);
  ar& make_nvp("sweep_radius", s.sweepRadius) & make_nvp("volume", s.volume) & make_nvp("unit_inertia", s.unitInertia);
  ar& make_nvp("core_radius", s.coreRadius);
}

template <class Ar>
void serialize(Ar& ar, dsem::Material& m, unsigned version) {
  dsem::archive::knownVersion<dsem::Material>(ar, version, "Material");
  ar& make_nvp("density", m.density) & make_nvp("kn", m.normalStiffness) & make_nvp("kt", m.tangentialStiffness);
  ar& make_nvp("restitution", m.restitution) & make_nvp("friction", m.friction);
}

template <class Ar>
void serialize(Ar& ar, dsem::Body& b, unsigned version) {
  dsem::archive::knownVersion<dsem::Body>(ar, version, "Body");
  ar& make_nvp("position", b.position) & make_nvp("orientation", b.orientation);
  ar& make_nvp("velocity", b.velocity) & make_nvp("angular_velocity", b.angularVelocity);
  ar& make_nvp("mass", b.mass) & make_nvp("inertia", b.inertia);
  ar& make_nvp("shape", b.shape) & make_nvp("material", b.material);
  dsem::archive::smallInteger(ar, "fixed_dofs", b.fixedDofs);
  ar& make_nvp("prescribed_velocity", b.prescribedVelocity);
  ar& make_nvp("prescribed_angular_velocity", b.prescribedAngularVelocity);
}

template <class Ar>
void serialize(Ar& ar, dsem::Bond& b, unsigned version) {
  dsem::archive::knownVersion<dsem::Bond>(ar, version, "Bond");
  ar& make_nvp("body1", b.body1) & make_nvp("body2", b.body2) & make_nvp("face1", b.face1) & make_nvp("face2", b.face2);
  ar& make_nvp("anchor1", b.anchor1) & make_nvp("anchor2", b.anchor2);
  ar& make_nvp("normal1", b.normal1) & make_nvp("normal2", b.normal2);
  ar& make_nvp("area", b.area) & make_nvp("length", b.length);
  ar& make_nvp("eps_n", b.strainNormal) & make_nvp("eps_t", b.strainTangential) & make_nvp("broken", b.broken);
}

template <class Ar>
void serialize(Ar& ar, dsem::BondBreak& b, unsigned version) {
  auto v = dsem::archive::fieldVersion<dsem::BondBreak>(ar, version, "BondBreak");
  ar& make_nvp("step", b.step) & make_nvp("time", b.time) & make_nvp("bond", b.bond) & make_nvp("position", b.position);
  ar& make_nvp("eps_n", b.strainNormal) & make_nvp("eps_t", b.strainTangential);
  dsem::archive::smallInteger(ar, "mode", b.mode);
  int mechanism = static_cast<int>(b.mechanism);  // version 1: the paper's law only, none
  dsem::archive::since(ar, v, 2, "mechanism", mechanism);
  if constexpr (Ar::is_loading::value) {
    if (mechanism < 0 || mechanism > 3) throw std::invalid_argument("mechanism = " + std::to_string(mechanism) + " is out of range");
    b.mechanism = static_cast<dsem::BreakMechanism>(mechanism);
  }
  v.finish();
}

template <class Ar>
void serialize(Ar& ar, dsem::RockBondState& s, unsigned version) {
  dsem::archive::knownVersion<dsem::RockBondState>(ar, version, "RockBondState");
  ar& make_nvp("band", s.band);
  ar& make_nvp("spread1_a", s.spread1[0]) & make_nvp("spread1_b", s.spread1[1]);
  ar& make_nvp("spread2_a", s.spread2[0]) & make_nvp("spread2_b", s.spread2[1]);
  ar& make_nvp("damage_0", s.damage[0]) & make_nvp("damage_1", s.damage[1]);
  ar& make_nvp("damage_2", s.damage[2]) & make_nvp("damage_3", s.damage[3]);
  ar& make_nvp("dissipated_opening", s.dissipatedOpening) & make_nvp("dissipated_sliding", s.dissipatedSliding);
  dsem::archive::smallInteger(ar, "onset", s.onset);
}

template <class Ar>
void serialize(Ar& ar, dsem::BondList& l, unsigned version) {
  auto v = dsem::archive::fieldVersion<dsem::BondList>(ar, version, "BondList");
  ar& make_nvp("bonds", l.bonds) & make_nvp("breaks", l.breaks);
  dsem::archive::since(ar, v, 2, "rock", l.rock);  // version 1: the paper's law only, none
  v.finish();
}

template <class Ar>
void serialize(Ar& ar, dsem::Contact& c, unsigned version) {
  dsem::archive::knownVersion<dsem::Contact>(ar, version, "Contact");
  ar& make_nvp("body1", c.body1) & make_nvp("body2", c.body2) & make_nvp("first_pair", c.firstPair);
  ar& make_nvp("pair_count", c.pairCount);
}

template <class Ar>
void serialize(Ar& ar, dsem::FeaturePair& p, unsigned version) {
  dsem::archive::knownVersion<dsem::FeaturePair>(ar, version, "FeaturePair");
  dsem::archive::smallInteger(ar, "kind", p.kind);
  dsem::archive::smallInteger(ar, "weight", p.weight);
  ar& make_nvp("gap", p.gap) & make_nvp("first", p.first) & make_nvp("second", p.second) & make_nvp("shear", p.shear);
}

// The per-contact slack is not stored: the Collider recomputes it from its
// reference positions before the contact law reads it, every step.
template <class Ar>
void serialize(Ar& ar, dsem::ContactList& l, unsigned version) {
  dsem::archive::knownVersion<dsem::ContactList>(ar, version, "ContactList");
  ar& make_nvp("contacts", l.contacts) & make_nvp("pairs", l.pairs);
  if constexpr (Ar::is_loading::value) l.slack.clear();
}

template <class Ar>
void serialize(Ar& ar, dsem::Clock& c, unsigned version) {
  dsem::archive::knownVersion<dsem::Clock>(ar, version, "Clock");
  ar& make_nvp("step", c.step) & make_nvp("time", c.time) & make_nvp("dt", c.dt);
}

template <class Ar>
void serialize(Ar& ar, dsem::HistoryRow& r, unsigned version) {
  auto v = dsem::archive::fieldVersion<dsem::HistoryRow>(ar, version, "HistoryRow");
  ar& make_nvp("step", r.step) & make_nvp("time_s", r.time_s) & make_nvp("platen_disp_m", r.platen_disp_m);
  ar& make_nvp("load_N", r.load_N) & make_nvp("load_top_N", r.load_top_N) & make_nvp("load_bottom_N", r.load_bottom_N);
  ar& make_nvp("cmod_m", r.cmod_m) & make_nvp("broken_mode1", r.broken_mode1) &
      make_nvp("broken_mode2", r.broken_mode2);
  ar& make_nvp("kinetic_J", r.kinetic_J);
  dsem::archive::since(ar, v, 2, "unbalanced_force_N", r.unbalanced_force_N);  // version 1: not recorded, 0
  v.finish();
}

}  // namespace boost::serialization
