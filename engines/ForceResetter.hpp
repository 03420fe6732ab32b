#pragma once
#include "engines/Engine.hpp"

namespace dsem {

// Clears the per-body force and torque accumulators; first in every engine list.
class ForceResetter : public Engine {
 public:
  std::string name() const override { return "ForceResetter"; }
  void run(Scene& scene) override;
};

}  // namespace dsem
