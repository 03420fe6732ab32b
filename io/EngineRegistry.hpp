#pragma once
// The one list of engine types a scene file may hold, with each type's class
// version in scene files. Everything else that enumerates engines is
// generated from DSEM_ENGINE_TYPES:
//   - in io/EngineSerialization.hpp: BOOST_CLASS_VERSION and
//     BOOST_CLASS_TRACKING of each type, the Boost serialize() of each type
//     (the period, then the engine's own fields() member through the
//     EngineFields adapter), and
//     EngineSerializer::dispatch (write or read an engine under its type name,
//     matched by its exact type);
//   - here: makeEngine() (a default engine from its name, as the reader of a
//     scene file needs) and engineTypeNames().
// The scene-file check of an engine is Engine::checkParameters(), the same for
// every type. Adding an engine: docs/adding-an-engine.md.
//
// Boost-free: io/ and the layers above it (apps, tests) may include it.
#include "engines/BondStrainUpdater.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/ForceResetter.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/ProgressReporter.hpp"
#include "engines/RockBondLaw.hpp"
#include "engines/QuasiStaticSolver.hpp"
#include "engines/StrainGaugeRecorder.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/VtkRecorder.hpp"

#include <memory>
#include <string>
#include <vector>

// X(type in namespace dsem, its class version in scene files). The type's
// name() must be the type's name: it is the engine's element name in files.
// A version is raised only together with the archive::since() of the field
// that version added (io/EngineSerialization.hpp); saving checks that the two
// agree.
#define DSEM_ENGINE_TYPES(X) \
  X(ForceResetter, 1)        \
  X(Collider, 2)             \
  X(ContactLaw, 3)           \
  X(BondStrainUpdater, 1)    \
  X(FailureChecker, 1)       \
  X(RockBondLaw, 1)          \
  X(PlatenLoader, 2)         \
  X(CmodRecorder, 1)         \
  X(NewtonIntegrator, 1)     \
  X(ProgressReporter, 1)     \
  X(HistoryRecorder, 1)      \
  X(CheckpointWriter, 1)     \
  X(VtkRecorder, 1)          \
  X(QuasiStaticSolver, 1)    \
  X(StrainGaugeRecorder, 1)

namespace dsem {

// A default engine of the registered type `type`; nullptr for any other name.
inline std::unique_ptr<Engine> makeEngine(const std::string& type) {
#define DSEM_MAKE_ENGINE(Type, version) \
  if (type == #Type) return std::make_unique<Type>();
  DSEM_ENGINE_TYPES(DSEM_MAKE_ENGINE)
#undef DSEM_MAKE_ENGINE
  return nullptr;
}

// The registered type names, in list order.
inline std::vector<std::string> engineTypeNames() {
#define DSEM_ENGINE_NAME(Type, version) #Type,
  return {DSEM_ENGINE_TYPES(DSEM_ENGINE_NAME)};
#undef DSEM_ENGINE_NAME
}

}  // namespace dsem
