#pragma once
// Prints one progress line every `period` steps: step, simulated time, kinetic
// energy, contacts in touch and the estimated wall time left.
#include "scene/Engine.hpp"

#include <chrono>

namespace dsem {

class ProgressReporter : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("target_step", targetStep);
  }

  explicit ProgressReporter(long targetStep = 0) : targetStep(targetStep) {}
  std::string name() const override { return "ProgressReporter"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  long targetStep;  // for the ETA; 0 = unknown

 private:
  std::chrono::steady_clock::time_point start_;
  long startStep_ = 0;
};

}  // namespace dsem
