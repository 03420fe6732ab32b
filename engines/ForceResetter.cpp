#include "engines/ForceResetter.hpp"

#include "scene/Scene.hpp"

namespace dsem {

void ForceResetter::run(Scene& scene) {
  for (auto& f : scene.force) f.setZero();
  for (auto& t : scene.torque) t.setZero();
  for (auto& k : scene.stiffness) k = 0;
}

}  // namespace dsem
