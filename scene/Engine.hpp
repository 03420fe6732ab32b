#pragma once
// The interface of an engine, one verb of the simulation loop (the verbs
// themselves are in engines/). A Scene runs its engines in list
// order once per step; an engine with period N runs on steps that are multiples of N.
#include <string>
#include <vector>

namespace dsem {

class Scene;
// io/EngineSerialization.hpp: saves and restores each engine's parameters and
// internal state for scene files and checkpoints (engines befriend it).
struct EngineSerializer;

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  // Called once before the first step (and again after the scene changes shape,
  // e.g. bodies were added). Engines size their buffers here, not in run().
  virtual void prepare(Scene&) {}
  // The step hook.
  virtual void run(Scene& scene) = 0;
  // Largest total stiffness (N/m) this engine puts on any one body.
  virtual double stiffnessBound(const Scene&) const { return 0; }
  // Adds this engine's stiffness bound for each body to perBody (sized to the
  // bodies). The integrator sums them over the engines and takes the critical
  // time step body by body (Gershgorin, row by row). The default charges every
  // body with stiffnessBound(); engines that know each body's share say so.
  virtual void addStiffnessBounds(const Scene& scene, std::vector<double>& perBody) const {
    const double k = stiffnessBound(scene);
    if (k > 0)
      for (double& v : perBody) v += k;
  }

  long period = 1;
  // True from the moment the engine is read from a scene file until the next
  // Scene::prepare(): the state it holds shaped the trajectory so far, so its
  // prepare() keeps that state instead of recomputing it. That is what makes a
  // restart from a checkpoint exact.
  bool restored = false;
};

}  // namespace dsem
