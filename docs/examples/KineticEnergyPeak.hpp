#pragma once
// Records the largest kinetic energy of the scene so far and the step it came
// at; with a limit set, stops nothing but counts the steps above it.
#include "scene/Engine.hpp"

namespace dsem {

class KineticEnergyPeak : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("limit", limit)("peak", peak_)("peak_step", peakStep_);
    f.since(2, "steps_above_limit", above_);  // version 1: not counted
  }

  std::string name() const override { return "KineticEnergyPeak"; }
  void prepare(Scene& scene) override;
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()
  void run(Scene& scene) override;

  double limit = 0;  // J; 0: none

  double peak() const { return peak_; }
  long peakStep() const { return peakStep_; }
  long stepsAboveLimit() const { return above_; }

 private:
  double peak_ = 0;     // J
  long peakStep_ = -1;  // -1: no step yet
  long above_ = 0;      // class version 2
};

}  // namespace dsem
