#pragma once
// Displacement-controlled loading by two rigid platens (docs/design.md section 6): the
// platens approach each other at a constant strain rate and the load is their
// reaction along the loading axis, y.
//
// Conventions:
//  - topPlaten sits at +y of the specimen, bottomPlaten at -y; both are fully fixed
//    (fixedDofs = kDofAll) so that they move only at their prescribed velocity.
//  - Closing speed v = strainRate * specimenHeight (the disc diameter); each platen
//    moves at v/2 towards the centre (top -v/2 y, bottom +v/2 y), which keeps the
//    specimen centred and the two reactions equal in a quasi-static test.
//  - Reactions come from scene.force, the y component: the specimen pushes the top
//    platen up, so loadTop = +F_y(top), and the bottom one down, loadBottom =
//    -F_y(bottom); both positive in compression. load = (loadTop + loadBottom) / 2:
//    the mean cancels the specimen's inertial force (their difference), to first
//    order, when the test is not perfectly quasi-static.
//  - platenDisplacement is how much the platens have closed (m, positive), from
//    their positions at the first prepare() (later prepare() calls keep that
//    reference so a re-prepared scene continues its history). It is measured at
//    the same configuration as the forces it is read with.
//
// Order: it reads this step's contact and bond forces, so every ContactLaw and
// BondStrainUpdater must come before it; the NewtonIntegrator must come after it,
// or displacement and load would belong to different steps (checked at prepare()).
//
// Stopping: finished() latches true, with a stopReason(), when
//  - targetLoad > 0 and load >= targetLoad: "target load reached"; or
//  - the peak so far is above minimumPeak and the load has fallen below
//    failureDropFraction x peak: "failure: load fell below 50% of peak 5123 N".
//    minimumPeak, and no failure before rampTime is over, keep the noise of
//    first contact from reading as a failure.
// On finishing, the platens are halted (prescribed velocity zero) from that step
// on, so a driver that runs a few steps more does not keep crushing the specimen;
// the loads are still measured. The driver checks finished() to end its loop.
#include "scene/Body.hpp"
#include "scene/Engine.hpp"

#include <string>

namespace dsem {

class PlatenLoader : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("top_platen", topPlaten)("bottom_platen", bottomPlaten)("strain_rate", strainRate);
    f("specimen_height", specimenHeight)("failure_drop_fraction", failureDropFraction)("minimum_peak", minimumPeak);
    f("target_load", targetLoad)("reference_set", referenceSet_)("top_y0", topY0_)("bottom_y0", bottomY0_);
    f("load_top", loadTop_)("load_bottom", loadBottom_)("load", load_)("closure", displacement_)("peak", peak_);
    f("finished", finished_)("stop_reason", reason_)("finish_step", finishStep_);
    f.since(2, "ramp_time", rampTime).since(2, "load_filter_time", loadFilterTime).since(2, "filtered_load", filteredLoad_);
  }

  std::string name() const override { return "PlatenLoader"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  int topPlaten = -1, bottomPlaten = -1;  // body indices
  double strainRate = 0;                  // 1/s, > 0
  double specimenHeight = 0;              // m, > 0 (the disc diameter)
  double failureDropFraction = 0.5;       // in (0, 1)
  double minimumPeak = 10;                // N, >= 0
  double targetLoad = 0;                  // N, 0 = none
  // s: the closing speed rises from 0 to its full value over this time as
  // (1 - cos(pi t / rampTime)) / 2, so that the platens do not strike the
  // specimen (a contact's dashpot answers a sudden speed at once); 0: full
  // speed from the first step.
  double rampTime = 0;
  // s: the peak and the failure rule read the load smoothed by a first-order
  // filter of this time constant, so that one step's jolt of a fragment on a
  // platen is not a peak; 0: the load as measured (the paper's law).
  double loadFilterTime = 0;

  double closingSpeed() const { return strainRate * specimenHeight; }  // m/s
  double loadTop() const { return loadTop_; }                          // N
  double loadBottom() const { return loadBottom_; }                    // N
  double load() const { return load_; }                                // N
  // The load the peak and the stop rules read: filtered with loadFilterTime, else load().
  double watchedLoad() const { return loadFilterTime > 0 ? filteredLoad_ : load_; }
  double platenDisplacement() const { return displacement_; }          // m
  double peakLoad() const { return peak_; }                            // N
  bool finished() const { return finished_; }
  const std::string& stopReason() const { return reason_; }
  long finishStep() const { return finishStep_; }
  // Takes back a stop (a run resumed with a new target: loaded to 2 kN, now on
  // to failure); the next prepare() sets the platens moving again. The peak
  // and the reference stay.
  void reopen() {
    finished_ = false;
    reason_.clear();
    finishStep_ = -1;
  }  // clock.step of the run that finished, -1 before

 private:
  void halt(Scene& scene) const;
  void setSpeed(Scene& scene, double fraction) const;
  double speedFraction(double t) const;  // of the full closing speed, at time t

  bool referenceSet_ = false;
  double topY0_ = 0, bottomY0_ = 0;  // reference platen positions, m
  double loadTop_ = 0, loadBottom_ = 0, load_ = 0, displacement_ = 0, peak_ = 0;
  double filteredLoad_ = 0;  // N, with loadFilterTime
  bool finished_ = false;
  std::string reason_;
  long finishStep_ = -1;
};

}  // namespace dsem
