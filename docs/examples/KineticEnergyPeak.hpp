#pragma once
// Records the largest kinetic energy of the scene so far and the step it came
// at; with a limit set, stops nothing but counts the steps above it.
#include "scene/Engine.hpp"

namespace dsem {

class KineticEnergyPeak : public Engine {
 public:
  std::string name() const override { return "KineticEnergyPeak"; }
  void prepare(Scene& scene) override;
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()
  void run(Scene& scene) override;

  double limit = 0;  // J; 0: none

  double peak() const { return peak_; }
  long peakStep() const { return peakStep_; }
  long stepsAboveLimit() const { return above_; }

 private:
  friend struct EngineSerializer;  // io/EngineSerialization.hpp reads and writes the state

  double peak_ = 0;     // J
  long peakStep_ = -1;  // -1: no step yet
  long above_ = 0;      // class version 2
};

}  // namespace dsem
