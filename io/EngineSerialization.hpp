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
// through makeEngine(): a name this build does not know is refused by name.
// Included only by io/SceneArchive.cpp.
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
#include "engines/QuasiStaticSolver.hpp"
#include "io/VtkRecorder.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/SceneSerialization.hpp"

#include <memory>
#include <stdexcept>
#include <string>

BOOST_CLASS_VERSION(dsem::ForceResetter, 1)
BOOST_CLASS_VERSION(dsem::Collider, 1)
BOOST_CLASS_VERSION(dsem::ContactLaw, 3)
BOOST_CLASS_VERSION(dsem::BondStrainUpdater, 1)
BOOST_CLASS_VERSION(dsem::FailureChecker, 1)
BOOST_CLASS_VERSION(dsem::PlatenLoader, 1)
BOOST_CLASS_VERSION(dsem::CmodRecorder, 1)
BOOST_CLASS_VERSION(dsem::NewtonIntegrator, 1)
BOOST_CLASS_VERSION(dsem::ProgressReporter, 1)
BOOST_CLASS_VERSION(dsem::HistoryRecorder, 1)
BOOST_CLASS_VERSION(dsem::CheckpointWriter, 1)
BOOST_CLASS_VERSION(dsem::VtkRecorder, 1)
BOOST_CLASS_VERSION(dsem::QuasiStaticSolver, 1)
BOOST_CLASS_VERSION(dsem::VtkRecorder::Frame, 1)
BOOST_CLASS_VERSION(dsem::CriticalTimeStep, 1)
// Engines are stored by value under their names, never through pointers.
BOOST_CLASS_TRACKING(dsem::ForceResetter, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::Collider, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::ContactLaw, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::BondStrainUpdater, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::FailureChecker, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::PlatenLoader, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::CmodRecorder, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::NewtonIntegrator, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::ProgressReporter, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::HistoryRecorder, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::CheckpointWriter, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::VtkRecorder, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::QuasiStaticSolver, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::VtkRecorder::Frame, boost::serialization::track_never)
BOOST_CLASS_TRACKING(dsem::CriticalTimeStep, boost::serialization::track_never)

namespace dsem {

struct EngineSerializer {
  template <class Ar>
  static void common(Ar& ar, Engine& e) {
    ar& boost::serialization::make_nvp("period", e.period);
    if constexpr (Ar::is_loading::value) e.restored = true;
  }

  template <class Ar>
  static void serialize(Ar& ar, ForceResetter& e, unsigned version) {
    archive::knownVersion<ForceResetter>(ar, version, "ForceResetter");
    common(ar, e);
  }

  template <class Ar>
  static void serialize(Ar& ar, Collider& e, unsigned version) {
    archive::knownVersion<Collider>(ar, version, "Collider");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("skin", e.skin_) & make_nvp("automatic_skin", e.autoSkin_);
    ar& make_nvp("planar_mirror", e.planarMirror) & make_nvp("skip_distant_pairs", e.skipDistantPairs);
    ar& make_nvp("rebuilds", e.rebuilds_);
    ar& make_nvp("reference_positions", e.refPosition_) & make_nvp("reference_orientations", e.refOrientation_);
  }

  template <class Ar>
  static void serialize(Ar& ar, ContactLaw& e, unsigned version) {
    archive::knownVersion<ContactLaw>(ar, version, "ContactLaw");
    common(ar, e);
    ar& boost::serialization::make_nvp("minimum_pairs_per_body", e.minimumPairsPerBody);
    if (version >= 2) ar& boost::serialization::make_nvp("planar", e.planar);  // version 1: 3D kernels only
    // Version 2 and before: the closest points, the only force point then.
    if (version >= 3) ar& boost::serialization::make_nvp("segment_mean_force_point", e.segmentMeanForcePoint);
  }

  template <class Ar>
  static void serialize(Ar& ar, BondStrainUpdater& e, unsigned version) {
    archive::knownVersion<BondStrainUpdater>(ar, version, "BondStrainUpdater");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("bn", e.normalModulus) & make_nvp("bt", e.tangentialModulus);
  }

  template <class Ar>
  static void serialize(Ar& ar, FailureChecker& e, unsigned version) {
    archive::knownVersion<FailureChecker>(ar, version, "FailureChecker");
    using boost::serialization::make_nvp;
    common(ar, e);
    // By name, so that an XML file says what it means.
    std::string criterion = e.criterion == FailureCriterion::Linear ? "linear" : "quadratic";
    ar& make_nvp("criterion", criterion);
    if constexpr (Ar::is_loading::value) {
      if (criterion == "linear")
        e.criterion = FailureCriterion::Linear;
      else if (criterion == "quadratic")
        e.criterion = FailureCriterion::Quadratic;
      else
        throw std::invalid_argument("FailureChecker: criterion '" + criterion + "' is neither linear nor quadratic");
    }
    ar& make_nvp("eps_th", e.strainThreshold) & make_nvp("compression_counts", e.compressionCountsTowardFailure);
  }

  template <class Ar>
  static void serialize(Ar& ar, PlatenLoader& e, unsigned version) {
    archive::knownVersion<PlatenLoader>(ar, version, "PlatenLoader");
    using boost::serialization::make_nvp;
    common(ar, e);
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
  static void serialize(Ar& ar, CmodRecorder& e, unsigned version) {
    archive::knownVersion<CmodRecorder>(ar, version, "CmodRecorder");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("body_a", e.bodyA_) & make_nvp("body_b", e.bodyB_);
    ar& make_nvp("anchor_a", e.anchorA_) & make_nvp("anchor_b", e.anchorB_) & make_nvp("normal", e.normal_);
    ar& make_nvp("initial_separation", e.separation0_) & make_nvp("cmod", e.cmod_);
  }

  template <class Ar>
  static void serialize(Ar& ar, NewtonIntegrator& e, unsigned version) {
    archive::knownVersion<NewtonIntegrator>(ar, version, "NewtonIntegrator");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("gravity", e.gravity) & make_nvp("damping", e.damping) & make_nvp("planar", e.planar);
    ar& make_nvp("safety_factor", e.safetyFactor) & make_nvp("max_step_fraction", e.maxStepFraction);
    ar& make_nvp("automatic_dt", e.autoDt_);
    ar& make_nvp("critical", e.critical_);
    ar& make_nvp("inverse_mass", e.inverseMass_) & make_nvp("planar_inertia", e.planarInertia_);
  }

  template <class Ar>
  static void serialize(Ar& ar, ProgressReporter& e, unsigned version) {
    archive::knownVersion<ProgressReporter>(ar, version, "ProgressReporter");
    common(ar, e);
    ar& boost::serialization::make_nvp("target_step", e.targetStep);
  }

  template <class Ar>
  static void serialize(Ar& ar, HistoryRecorder& e, unsigned version) {
    archive::knownVersion<HistoryRecorder>(ar, version, "HistoryRecorder");
    using boost::serialization::make_nvp;
    common(ar, e);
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
  static void serialize(Ar& ar, CheckpointWriter& e, unsigned version) {
    archive::knownVersion<CheckpointWriter>(ar, version, "CheckpointWriter");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("path", e.path) & make_nvp("last_step", e.lastStep_);
  }

  template <class Ar>
  static void serialize(Ar& ar, VtkRecorder& e, unsigned version) {
    archive::knownVersion<VtkRecorder>(ar, version, "VtkRecorder");
    using boost::serialization::make_nvp;
    common(ar, e);
    ar& make_nvp("directory", e.directory) & make_nvp("base_name", e.baseName);
    ar& make_nvp("collection_directory", e.collectionDirectory);
    ar& make_nvp("frames", e.frames_) & make_nvp("reference_positions", e.referencePositions_);
  }

  template <class Ar>
  static void serialize(Ar& ar, QuasiStaticSolver& e, unsigned version) {
    archive::knownVersion<QuasiStaticSolver>(ar, version, "QuasiStaticSolver");
    using boost::serialization::make_nvp;
    common(ar, e);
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

  // Saves or loads `e` under its type name. Returns false for a type this
  // function does not know (it then touches nothing).
  template <class Ar>
  static bool dispatch(Ar& ar, Engine& e);

  // Every engine type a scene file may name.
  static std::unique_ptr<Engine> make(const std::string& type);

  // Checks the parameters and indices of an engine read from a file (the
  // checks prepare() would make, without preparing), throwing
  // std::invalid_argument with what is wrong.
  static void check(const Scene& scene, const Engine& e);
};

template <class Ar>
bool EngineSerializer::dispatch(Ar& ar, Engine& e) {
  using boost::serialization::make_nvp;
  // The XML element is the type name, so an edited name does not pass.
  if (auto* p = dynamic_cast<ForceResetter*>(&e)) return ar & make_nvp("ForceResetter", *p), true;
  if (auto* p = dynamic_cast<Collider*>(&e)) return ar & make_nvp("Collider", *p), true;
  if (auto* p = dynamic_cast<ContactLaw*>(&e)) return ar & make_nvp("ContactLaw", *p), true;
  if (auto* p = dynamic_cast<BondStrainUpdater*>(&e)) return ar & make_nvp("BondStrainUpdater", *p), true;
  if (auto* p = dynamic_cast<FailureChecker*>(&e)) return ar & make_nvp("FailureChecker", *p), true;
  if (auto* p = dynamic_cast<PlatenLoader*>(&e)) return ar & make_nvp("PlatenLoader", *p), true;
  if (auto* p = dynamic_cast<CmodRecorder*>(&e)) return ar & make_nvp("CmodRecorder", *p), true;
  if (auto* p = dynamic_cast<NewtonIntegrator*>(&e)) return ar & make_nvp("NewtonIntegrator", *p), true;
  if (auto* p = dynamic_cast<ProgressReporter*>(&e)) return ar & make_nvp("ProgressReporter", *p), true;
  if (auto* p = dynamic_cast<HistoryRecorder*>(&e)) return ar & make_nvp("HistoryRecorder", *p), true;
  if (auto* p = dynamic_cast<CheckpointWriter*>(&e)) return ar & make_nvp("CheckpointWriter", *p), true;
  if (auto* p = dynamic_cast<VtkRecorder*>(&e)) return ar & make_nvp("VtkRecorder", *p), true;
  if (auto* p = dynamic_cast<QuasiStaticSolver*>(&e)) return ar & make_nvp("QuasiStaticSolver", *p), true;
  return false;
}

}  // namespace dsem

namespace boost::serialization {

template <class Ar>
void serialize(Ar& ar, dsem::CriticalTimeStep& c, unsigned version) {
  dsem::archive::knownVersion<dsem::CriticalTimeStep>(ar, version, "CriticalTimeStep");
  dsem::archive::maybeNonFinite(ar, "dt", c.dt);
  ar& make_nvp("stiffness", c.stiffness) & make_nvp("body", c.body);
}

#define DSEM_ENGINE_SERIALIZE(Type)                         \
  template <class Ar>                                       \
  void serialize(Ar& ar, dsem::Type& e, unsigned version) { \
    dsem::EngineSerializer::serialize(ar, e, version);      \
  }
DSEM_ENGINE_SERIALIZE(ForceResetter)
DSEM_ENGINE_SERIALIZE(Collider)
DSEM_ENGINE_SERIALIZE(ContactLaw)
DSEM_ENGINE_SERIALIZE(BondStrainUpdater)
DSEM_ENGINE_SERIALIZE(FailureChecker)
DSEM_ENGINE_SERIALIZE(PlatenLoader)
DSEM_ENGINE_SERIALIZE(CmodRecorder)
DSEM_ENGINE_SERIALIZE(NewtonIntegrator)
DSEM_ENGINE_SERIALIZE(ProgressReporter)
DSEM_ENGINE_SERIALIZE(HistoryRecorder)
DSEM_ENGINE_SERIALIZE(CheckpointWriter)
DSEM_ENGINE_SERIALIZE(VtkRecorder)
DSEM_ENGINE_SERIALIZE(QuasiStaticSolver)

template <class Ar>
void serialize(Ar& ar, dsem::VtkRecorder::Frame& f, unsigned version) {
  dsem::archive::knownVersion<dsem::VtkRecorder::Frame>(ar, version, "VtkRecorder::Frame");
  ar& make_nvp("step", f.step) & make_nvp("time", f.time);
}
#undef DSEM_ENGINE_SERIALIZE

}  // namespace boost::serialization
