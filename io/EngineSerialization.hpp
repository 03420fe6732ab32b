#pragma once
// Boost.Serialization of every engine: its parameters and the internal state
// that carries from one step to the next (the Collider's reference positions,
// the platens' reference and peak, the CMOD gauge's anchors, the integrator's
// time-step limit and planar inertias, the recorders' progress). Scratch
// buffers are not stored: prepare() sizes them again.
//
// The engine list is polymorphic. Rather than Boost's pointer export registry
// (which a static library can silently drop), each engine is written as its
// type name followed by the engine itself under that name, and read back
// through makeEngine() (io/EngineRegistry.hpp): a name this build does not
// know is refused by name.
// Included only by io/SceneArchive.cpp.
#include "io/EngineRegistry.hpp"
#include "io/SceneSerialization.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>

// Each registered engine's class version, and no address tracking: engines are
// stored by value under their names, never through pointers.
#define DSEM_ENGINE_CLASS_TRAITS(Type, version) \
  BOOST_CLASS_VERSION(dsem::Type, version)      \
  BOOST_CLASS_TRACKING(dsem::Type, boost::serialization::track_never)
DSEM_ENGINE_TYPES(DSEM_ENGINE_CLASS_TRAITS)
#undef DSEM_ENGINE_CLASS_TRAITS
// Classes inside engines.
BOOST_CLASS_VERSION(dsem::VtkRecorder::Frame, 1)
BOOST_CLASS_VERSION(dsem::CriticalTimeStep, 1)
BOOST_CLASS_TRACKING(dsem::VtkRecorder::Frame, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::CriticalTimeStep, boost::serialization::track_never)

namespace dsem {

// What an engine's fields() member (in its own header) writes its fields
// through: f("name", member) reads or writes one element, f.since(level,
// "name", member) one that class version `level` added (archive::since: the
// one place that version is recorded), f.maybeNonFinite("name", x) a double
// that may be infinite or NaN. Engines know nothing of Boost: this adapter is
// the whole of the bridge.
template <class Ar>
class EngineFields {
 public:
  EngineFields(Ar& ar, archive::FieldVersion& version) : ar_(ar), version_(version) {}
  template <class T>
  EngineFields& operator()(const char* name, T& field) {
    ar_& boost::serialization::make_nvp(name, field);
    return *this;
  }
  template <class T>
  EngineFields& since(unsigned level, const char* name, T& field) {
    archive::since(ar_, version_, level, name, field);
    return *this;
  }
  EngineFields& maybeNonFinite(const std::string& name, double& field) {
    archive::maybeNonFinite(ar_, name.c_str(), field);
    return *this;
  }

 private:
  Ar& ar_;
  archive::FieldVersion& version_;
};

// The Boost serialize() of each type is generated from io/EngineRegistry.hpp:
// the period (common()), then the engine's own fields().
struct EngineSerializer {
  template <class Ar>
  static void common(Ar& ar, Engine& e) {
    ar& boost::serialization::make_nvp("period", e.period);
    if constexpr (Ar::is_loading::value) e.restored = true;
  }

  template <class Ar, class E>
  static void fields(Ar& ar, E& e, archive::FieldVersion& v) {
    EngineFields<Ar> f(ar, v);
    e.fields(f);
  }

  // Saves or loads `e` under its type name, matched by its exact type (a
  // subclass of a registered engine is not that engine). Returns false for a
  // type the registry does not hold (it then touches nothing).
  template <class Ar>
  static bool dispatch(Ar& ar, Engine& e) {
    using boost::serialization::make_nvp;
    // The XML element is the type name, so an edited name does not pass.
#define DSEM_DISPATCH_ENGINE(Type, version) \
  if (typeid(e) == typeid(Type)) return ar & make_nvp(#Type, static_cast<Type&>(e)), true;
    DSEM_ENGINE_TYPES(DSEM_DISPATCH_ENGINE)
#undef DSEM_DISPATCH_ENGINE
    return false;
  }

  // Every engine type a scene file may name (makeEngine()).
  static std::unique_ptr<Engine> make(const std::string& type) { return makeEngine(type); }

  // Checks the parameters, indices and stored state of an engine read from a
  // file (the checks prepare() makes, without preparing): Engine::checkParameters.
  static void check(const Scene& scene, const Engine& e);
};

}  // namespace dsem

namespace boost::serialization {

template <class Ar>
void serialize(Ar& ar, dsem::CriticalTimeStep& c, unsigned version) {
  dsem::archive::knownVersion<dsem::CriticalTimeStep>(ar, version, "CriticalTimeStep");
  dsem::archive::maybeNonFinite(ar, "dt", c.dt);
  ar& make_nvp("stiffness", c.stiffness) & make_nvp("body", c.body);
}

// Each registered engine: its class version checked, the period, its fields,
// then the check that its class version is its highest since() level.
#define DSEM_ENGINE_SERIALIZE(Type, version_)                                                    \
  template <class Ar>                                                                            \
  void serialize(Ar& ar, dsem::Type& e, unsigned version) {                                      \
    dsem::archive::FieldVersion v = dsem::archive::fieldVersion<dsem::Type>(ar, version, #Type); \
    dsem::EngineSerializer::common(ar, e);                                                       \
    dsem::EngineSerializer::fields(ar, e, v);                                                    \
    v.finish();                                                                                  \
  }
DSEM_ENGINE_TYPES(DSEM_ENGINE_SERIALIZE)
#undef DSEM_ENGINE_SERIALIZE

template <class Ar>
void serialize(Ar& ar, dsem::VtkRecorder::Frame& f, unsigned version) {
  dsem::archive::knownVersion<dsem::VtkRecorder::Frame>(ar, version, "VtkRecorder::Frame");
  ar& make_nvp("step", f.step) & make_nvp("time", f.time);
}

}  // namespace boost::serialization
