#pragma once
// An engine is one verb of the simulation loop. A Scene runs its engines in list
// order once per step; an engine with period N runs on steps that are multiples of N.
#include <string>

namespace dsem {

class Scene;

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  // Called once before the first step (and again after the scene changes shape,
  // e.g. bodies were added). Engines size their buffers here, not in run().
  virtual void prepare(Scene&) {}
  // The step hook.
  virtual void run(Scene& scene) = 0;
  // Largest total stiffness (N/m) this engine puts on any one body; the
  // integrator takes the critical time step from the largest over all engines.
  virtual double stiffnessBound(const Scene&) const { return 0; }

  long period = 1;
};

}  // namespace dsem
