#pragma once
// The interface of an engine, one verb of the simulation loop (the verbs
// themselves are in engines/, and those that write files in io/). A Scene runs its engines in list
// order once per step; an engine with period N runs on steps that are multiples of N.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dsem {

class Scene;

// A parameter value (or, given a scene, a body index or stored state) that an
// engine (or the data: a material, the clock; or a specimen) refuses. `engine` is its name() ("PlatenLoader"), `field`
// the parameter's name in scene files ("strain_rate"; docs/adding-an-engine.md lists them), so a caller can say which
// option or element set it. The message starts with the engine's name and names the field, its value and the rule:
// "PlatenLoader: strain_rate = 0 must be > 0 and finite (1/s; strainRate = 0 in C++)".
struct ParameterError : std::invalid_argument {
  ParameterError(std::string engineName, std::string fieldName, const std::string& message, std::string valueText = "",
                 std::string ruleText = "")
      : std::invalid_argument(message),
        engine(std::move(engineName)),
        field(std::move(fieldName)),
        value(std::move(valueText)),
        rule(std::move(ruleText)) {}
  std::string engine, field;
  // The refused value as text and the rule it broke ("must be in [0, 1)"),
  // where the rule is one of scene/ParameterRules.hpp's (else both empty): a
  // caller that names the field its own way (a flag, an option) words the
  // message from them.
  std::string value, rule;
};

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

  // Whether this engine's parameters are valid, throwing ParameterError for
  // the first that is not. With scene == nullptr, the parameter values alone
  // (nothing else is needed: a command line can check its options before it
  // builds anything); with a scene, also the body indices the parameters name
  // and, while `restored`, that the state read from a file fits the scene.
  // Scene::prepare() calls it for every engine before its prepare(), an
  // engine's prepare() first thing (so that a prepare() called directly checks
  // too), and the scene-file reader for every engine read: each rule is
  // written once, the rules every engine shares (period >= 1) here, an
  // engine's own in its checkOwnParameters() (docs/adding-an-engine.md).
  void checkParameters(const Scene* scene = nullptr) const {
    if (period < 1)
      throw ParameterError(name(), "period",
                           name() + ": period = " + std::to_string(period) + " must be >= 1 (runs every N steps)");
    checkOwnParameters(scene);
  }

  long period = 1;
  // True from the moment the engine is read from a scene file until the next
  // Scene::prepare(): the state it holds shaped the trajectory so far, so its
  // prepare() keeps that state instead of recomputing it. That is what makes a
  // restart from a checkpoint exact.
  bool restored = false;

 protected:
  // An engine's own rules (scene/ParameterRules.hpp has the usual ones), in
  // the terms of checkParameters(). The default: none.
  virtual void checkOwnParameters(const Scene* /*scene*/) const {}
};

}  // namespace dsem
