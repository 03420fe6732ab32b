#pragma once
#include "scene/Engine.hpp"

namespace dsem {

// Clears the per-body force, torque and stiffness accumulators; first in every engine list.
class ForceResetter : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields&) {}  // the period only

  std::string name() const override { return "ForceResetter"; }
  void run(Scene& scene) override;
};

}  // namespace dsem
