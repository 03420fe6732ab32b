#include "engines/ForceResetter.hpp"

#include "scene/Parallel.hpp"
#include "scene/Scene.hpp"

namespace dsem {

void ForceResetter::run(Scene& scene) {
  // In parallel, over the same ranges as the integrator's loop over bodies:
  // each thread clears the lines it read last, where one thread would first
  // have to take half of them back from the other core's cache.
  const long n = static_cast<long>(scene.force.size());
#pragma omp parallel for schedule(static) if (n >= parallelThresholds.bodies)
  for (long i = 0; i < n; ++i) {
    scene.force[i].setZero();
    scene.torque[i].setZero();
    scene.stiffness[i] = 0;
  }
}

}  // namespace dsem
