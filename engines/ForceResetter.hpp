#pragma once
#include "scene/Engine.hpp"

namespace dsem {

// Clears the per-body force, torque and stiffness accumulators; first in every engine list.
class ForceResetter : public Engine {
 public:
  std::string name() const override { return "ForceResetter"; }
  void run(Scene& scene) override;
};

}  // namespace dsem
