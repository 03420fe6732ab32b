#include "engines/PlatenLoader.hpp"

#include "engines/BondStrainUpdater.hpp"
#include "engines/RockBondLaw.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/Integrator.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace dsem {
namespace {

[[noreturn]] void bad(const std::string& what, double value, const std::string& must) {
  std::ostringstream msg;
  msg << "PlatenLoader: " << what << " = " << value << " " << must;
  throw std::invalid_argument(msg.str());
}

}  // namespace

void PlatenLoader::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  rules.positive("strain_rate", strainRate, "1/s", "strainRate");
  rules.positive("specimen_height", specimenHeight, "m", "specimenHeight");
  rules.inInterval("failure_drop_fraction", failureDropFraction, 0, true, 1, true, nullptr, "failureDropFraction");
  rules.nonNegative("minimum_peak", minimumPeak, "N", "minimumPeak");
  rules.nonNegative("target_load", targetLoad, "N, 0: none", "targetLoad");
  rules.nonNegative("ramp_time", rampTime, "s, 0: none", "rampTime");
  rules.nonNegative("load_filter_time", loadFilterTime, "s, 0: none", "loadFilterTime");
  if (!scene) return;
  rules.bodyIndex("top_platen", topPlaten, *scene, "topPlaten");
  rules.bodyIndex("bottom_platen", bottomPlaten, *scene, "bottomPlaten");
  if (topPlaten == bottomPlaten)
    rules.fail("top_platen", "top_platen and bottom_platen are the same body (topPlaten = bottomPlaten = " +
                                 std::to_string(topPlaten) + " in C++)");
  if (!restored) return;
  for (const auto& [field, v] : {std::pair<const char*, double>{"top_y0", topY0_},
                                 {"bottom_y0", bottomY0_},
                                 {"load_top", loadTop_},
                                 {"load_bottom", loadBottom_},
                                 {"load", load_},
                                 {"closure", displacement_},
                                 {"peak", peak_},
                                 {"filtered_load", filteredLoad_}})
    rules.finite(field, v, "a recorded load or position");
}

void PlatenLoader::prepare(Scene& scene) {
  checkParameters(&scene);
  for (const auto& [label, index] :
       {std::pair<const char*, int>{"topPlaten", topPlaten}, {"bottomPlaten", bottomPlaten}}) {
    // A partly free platen would be pushed around by the specimen and the
    // prescribed closing would no longer hold.
    if (scene.bodies[index].fixedDofs != kDofAll)
      bad(label, index, "must have all its degrees of freedom fixed (fixedDofs = kDofAll)");
  }
  if (!(scene.bodies[topPlaten].position.y() > scene.bodies[bottomPlaten].position.y()))
    bad("topPlaten", topPlaten, "must lie above (+y of) bottomPlaten, or the platens would move apart");

  int self = -1;
  for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k)
    if (scene.engines[k].get() == this) self = k;
  if (self >= 0) {
    for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k) {
      const Engine* e = scene.engines[k].get();
      const bool force = dynamic_cast<const ContactLaw*>(e) || dynamic_cast<const BondStrainUpdater*>(e) ||
                         dynamic_cast<const RockBondLaw*>(e);
      if (force && k > self)
        throw std::invalid_argument("PlatenLoader reads this step's forces: put " + e->name() + " before it");
      if (dynamic_cast<const Integrator*>(e) && k < self)
        throw std::invalid_argument(
            "PlatenLoader must run before the NewtonIntegrator (or QuasiStaticSolver), or load and displacement "
            "would belong to different steps");
    }
  }

  if (!referenceSet_) {
    topY0_ = scene.bodies[topPlaten].position.y();
    bottomY0_ = scene.bodies[bottomPlaten].position.y();
    referenceSet_ = true;
  }
  if (finished_) {
    halt(scene);
    return;
  }
  setSpeed(scene, speedFraction(scene.clock.time + 0.5 * scene.clock.dt));
}

double PlatenLoader::speedFraction(double t) const {
  if (rampTime > 0 && t < rampTime) return 0.5 * (1 - std::cos(std::numbers::pi * t / rampTime));
  return 1.0;
}

void PlatenLoader::setSpeed(Scene& scene, double fraction) const {
  const double half = 0.5 * fraction * closingSpeed();
  Body& top = scene.bodies[topPlaten];
  Body& bottom = scene.bodies[bottomPlaten];
  top.prescribedVelocity = Vec3(0, -half, 0);
  bottom.prescribedVelocity = Vec3(0, half, 0);
  top.prescribedAngularVelocity.setZero();
  bottom.prescribedAngularVelocity.setZero();
  // The integrator copies prescribed velocities into the velocities; setting them
  // here too makes the state consistent before the first step.
  top.velocity = top.prescribedVelocity;
  bottom.velocity = bottom.prescribedVelocity;
}

void PlatenLoader::halt(Scene& scene) const {
  for (int i : {topPlaten, bottomPlaten}) {
    scene.bodies[i].prescribedVelocity.setZero();
    scene.bodies[i].velocity.setZero();
  }
}

void PlatenLoader::run(Scene& scene) {
  loadTop_ = scene.force[topPlaten].y();
  loadBottom_ = -scene.force[bottomPlaten].y();
  load_ = 0.5 * (loadTop_ + loadBottom_);
  displacement_ =
      (topY0_ - scene.bodies[topPlaten].position.y()) + (scene.bodies[bottomPlaten].position.y() - bottomY0_);
  if (finished_) return;  // the reason and the peak stay as they were at the stop

  // The load the stop rules and the peak read: as measured, or smoothed over
  // loadFilterTime (a first-order filter, as a load cell's bandwidth does).
  if (loadFilterTime > 0) filteredLoad_ += (load_ - filteredLoad_) * std::min(1.0, scene.clock.dt / loadFilterTime);
  const double watched = watchedLoad();
  if (watched > peak_) peak_ = watched;
  std::string reason;
  if (targetLoad > 0 && load_ >= targetLoad) {
    reason = "target load reached";
  } else if (peak_ > minimumPeak && watched < failureDropFraction * peak_ && scene.clock.time >= rampTime) {
    // (During the speed ramp the load is the first contact's noise, not a failure.)
    std::ostringstream msg;
    // Whole newtons for kN-size peaks (the CCNBD case), a few digits for small ones.
    msg << "failure: load fell below " << failureDropFraction * 100 << "% of peak " << std::fixed
        << std::setprecision(peak_ >= 100 ? 0 : 2) << peak_ << " N";
    reason = msg.str();
  }
  if (!reason.empty()) {
    finished_ = true;
    reason_ = std::move(reason);
    finishStep_ = scene.clock.step;
    halt(scene);
    return;
  }
  // The speed of this step's motion, read at its middle.
  if (rampTime > 0) setSpeed(scene, speedFraction(scene.clock.time + 0.5 * scene.clock.dt));
}

}  // namespace dsem
