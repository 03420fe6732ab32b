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

// The field function of each engine type, EngineSerializer::fields(ar, e, v),
// is the one place its scene-file fields are written: its parameters, then
// the state it carries from step to step, each under its element name, in
// file order. A field a later class version added is written
// `archive::since(ar, v, level, "name", field)`. Engines befriend this struct
// so that it reaches their private state. The Boost serialize() of each type
// is generated from io/EngineRegistry.hpp: the period (common()), then fields().
struct EngineSerializer {
  template <class Ar>
  static void common(Ar& ar, Engine& e) {
    ar& boost::serialization::make_nvp("period", e.period);
    if constexpr (Ar::is_loading::value) e.restored = true;
  }

  template <class Ar>
  static void fields(Ar&, ForceResetter&, archive::FieldVersion&) {}  // the period only

  template <class Ar>
  static void fields(Ar& ar, Collider& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("skin", e.skin_) & make_nvp("automatic_skin", e.autoSkin_);
    ar& make_nvp("planar_mirror", e.planarMirror) & make_nvp("skip_distant_pairs", e.skipDistantPairs);
    ar& make_nvp("rebuilds", e.rebuilds_);
    ar& make_nvp("reference_positions", e.refPosition_) & make_nvp("reference_orientations", e.refOrientation_);
  }

  template <class Ar>
  static void fields(Ar& ar, ContactLaw& e, archive::FieldVersion& v) {
    ar& boost::serialization::make_nvp("minimum_pairs_per_body", e.minimumPairsPerBody);
    archive::since(ar, v, 2, "planar", e.planar);  // version 1: 3D kernels only
    // Version 2 and before: the closest points, the only force point then.
    archive::since(ar, v, 3, "segment_mean_force_point", e.segmentMeanForcePoint);
  }

  template <class Ar>
  static void fields(Ar& ar, BondStrainUpdater& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("bn", e.normalModulus) & make_nvp("bt", e.tangentialModulus);
  }

  template <class Ar>
  static void fields(Ar& ar, FailureChecker& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    // By name, so that an XML file says what it means.
    std::string criterion = criterionName(e.criterion);
    ar& make_nvp("criterion", criterion);
    if constexpr (Ar::is_loading::value)
      if (!criterionFromName(criterion, e.criterion))
        throw std::invalid_argument("FailureChecker: criterion '" + criterion + "' is neither linear nor quadratic");
    ar& make_nvp("eps_th", e.strainThreshold) & make_nvp("compression_counts", e.compressionCountsTowardFailure);
  }

  template <class Ar>
  static void fields(Ar& ar, PlatenLoader& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("top_platen", e.topPlaten) & make_nvp("bottom_platen", e.bottomPlaten);
    ar& make_nvp("strain_rate", e.strainRate) & make_nvp("specimen_height", e.specimenHeight);
    ar& make_nvp("failure_drop_fraction", e.failureDropFraction) & make_nvp("minimum_peak", e.minimumPeak);
    ar& make_nvp("target_load", e.targetLoad);
    ar& make_nvp("reference_set", e.referenceSet_) & make_nvp("top_y0", e.topY0_) & make_nvp("bottom_y0", e.bottomY0_);
    ar& make_nvp("load_top", e.loadTop_) & make_nvp("load_bottom", e.loadBottom_) & make_nvp("load", e.load_);
    ar& make_nvp("closure", e.displacement_) & make_nvp("peak", e.peak_) & make_nvp("finished", e.finished_);
    ar& make_nvp("stop_reason", e.reason_) & make_nvp("finish_step", e.finishStep_);
  }

  template <class Ar>
  static void fields(Ar& ar, CmodRecorder& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("body_a", e.bodyA_) & make_nvp("body_b", e.bodyB_);
    ar& make_nvp("anchor_a", e.anchorA_) & make_nvp("anchor_b", e.anchorB_) & make_nvp("normal", e.normal_);
    ar& make_nvp("initial_separation", e.separation0_) & make_nvp("cmod", e.cmod_);
  }

  template <class Ar>
  static void fields(Ar& ar, NewtonIntegrator& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("gravity", e.gravity) & make_nvp("damping", e.damping) & make_nvp("planar", e.planar);
    ar& make_nvp("safety_factor", e.safetyFactor) & make_nvp("max_step_fraction", e.maxStepFraction);
    ar& make_nvp("automatic_dt", e.autoDt_);
    ar& make_nvp("critical", e.critical_);
    ar& make_nvp("inverse_mass", e.inverseMass_) & make_nvp("planar_inertia", e.planarInertia_);
  }

  template <class Ar>
  static void fields(Ar& ar, ProgressReporter& e, archive::FieldVersion&) {
    ar& boost::serialization::make_nvp("target_step", e.targetStep);
  }

  template <class Ar>
  static void fields(Ar& ar, HistoryRecorder& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("row_every", e.rowEvery) & make_nvp("rows", e.rows_);
    ar& make_nvp("has_latest", e.hasLatest_) & make_nvp("latest", e.latest_);
    for (std::size_t k = 0; k < e.cmodAtMark_.size(); ++k)
      archive::maybeNonFinite(ar, ("cmod_at_mark" + std::to_string(k)).c_str(), e.cmodAtMark_[k]);
    ar& make_nvp("previous_load", e.previousLoad_) & make_nvp("previous_cmod", e.previousCmod_);
    ar& make_nvp("peak_cmod", e.peakCmod_) & make_nvp("peak_closure", e.peakClosure_) &
        make_nvp("peak_step", e.peakStep_);
    ar& make_nvp("mode1", e.mode1_) & make_nvp("mode2", e.mode2_) & make_nvp("breaks_counted", e.breaksCounted_);
  }

  template <class Ar>
  static void fields(Ar& ar, CheckpointWriter& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("path", e.path) & make_nvp("last_step", e.lastStep_);
  }

  template <class Ar>
  static void fields(Ar& ar, VtkRecorder& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("directory", e.directory) & make_nvp("base_name", e.baseName);
    ar& make_nvp("collection_directory", e.collectionDirectory);
    ar& make_nvp("frames", e.frames_) & make_nvp("reference_positions", e.referencePositions_);
  }

  template <class Ar>
  static void fields(Ar& ar, QuasiStaticSolver& e, archive::FieldVersion&) {
    using boost::serialization::make_nvp;
    ar& make_nvp("planar", e.planar) & make_nvp("increment_time", e.incrementTime);
    ar& make_nvp("relative_tolerance", e.relativeTolerance) & make_nvp("max_iterations", e.maxIterations);
    ar& make_nvp("max_cuts", e.maxCuts) & make_nvp("locate_events", e.locateEvents);
    ar& make_nvp("event_tolerance", e.eventTolerance) & make_nvp("max_events_per_increment", e.maxEventsPerIncrement);
    ar& make_nvp("handover_ratio", e.handoverRatio) & make_nvp("dynamic_safety_factor", e.dynamicSafetyFactor);
    ar& make_nvp("dynamic_damping", e.dynamicDamping) & make_nvp("kink_width", e.kinkWidth);
    ar& make_nvp("handover_on_instability", e.handoverOnInstability) & make_nvp("handover_reason", e.handoverReason_);
    ar& make_nvp("length_scale", e.lengthScale_) & make_nvp("unknown_inertia", e.inertiaOfUnknown_);
    ar& make_nvp("stopped", e.stopped_) & make_nvp("stop_reason", e.stopReason_) &
        make_nvp("handover_due", e.handoverDue_);
    ar& make_nvp("residual", e.residual_) & make_nvp("iterations", e.iterations_) & make_nvp("solves", e.solves_);
    ar& make_nvp("events", e.events_) & make_nvp("cuts", e.cuts_);
    ar& make_nvp("rates", e.rate_) & make_nvp("turn_rates", e.turnRate_);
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
