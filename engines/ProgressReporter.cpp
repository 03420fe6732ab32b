#include "engines/ProgressReporter.hpp"

#include "engines/ContactLaw.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <cstdio>
#include <ostream>

namespace dsem {

void ProgressReporter::checkOwnParameters(const Scene*) const {
  ParameterRules(*this).atLeast("target_step", targetStep, 0, "0: unknown", "targetStep");
}

void ProgressReporter::prepare(Scene& scene) {
  checkParameters(&scene);
  start_ = std::chrono::steady_clock::now();
  startStep_ = scene.clock.step;
}

void ProgressReporter::run(Scene& scene) {
  if (!scene.log || scene.clock.step == startStep_) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long done = scene.clock.step - startStep_;
  char eta[64] = "?";
  if (targetStep > scene.clock.step && done > 0)
    std::snprintf(eta, sizeof eta, "%.1f s",
                  wall / static_cast<double>(done) * static_cast<double>(targetStep - scene.clock.step));
  const ContactLaw* law = scene.findEngine<ContactLaw>();
  char line[256];
  std::snprintf(line, sizeof line, "step %ld%s%s  t = %.4e s  Ek = %.4e J  touching pairs = %ld  wall %.1f s  ETA %s\n",
                scene.clock.step, targetStep > 0 ? "/" : "", targetStep > 0 ? std::to_string(targetStep).c_str() : "",
                scene.clock.time, scene.kineticEnergy(), law ? law->activePairs() : 0L, wall, eta);
  *scene.log << line << std::flush;
}

}  // namespace dsem
