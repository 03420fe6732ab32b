#include "engines/KineticEnergyPeak.hpp"

#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

namespace dsem {

void KineticEnergyPeak::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  rules.nonNegative("limit", limit, "J, 0: none");
  if (!scene || !restored) return;  // the state below comes from a file
  rules.nonNegative("peak", peak_, "J");
  rules.atLeast("peak_step", peakStep_, -1, "-1: none yet");
  if (peakStep_ > scene->clock.step) rules.fail("peak_step", "peak_step is after the scene's step");
}

void KineticEnergyPeak::prepare(Scene& scene) {
  checkParameters(&scene);
  if (!restored) peak_ = 0, peakStep_ = -1, above_ = 0;  // a new run; a restored one goes on
}

void KineticEnergyPeak::run(Scene& scene) {
  const double energy = scene.kineticEnergy();
  if (peakStep_ < 0 || energy > peak_) peak_ = energy, peakStep_ = scene.clock.step;
  if (limit > 0 && energy > limit) ++above_;
}

}  // namespace dsem
