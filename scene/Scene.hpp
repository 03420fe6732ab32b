#pragma once
// A Scene is a whole simulation: shapes, materials, bodies, contacts, the clock
// and the ordered engine list. Scene::step() runs the listed engines and nothing else.
#include "scene/Body.hpp"
#include "scene/Bond.hpp"
#include "scene/Contact.hpp"
#include "scene/Engine.hpp"
#include "scene/Shape.hpp"
#include "scene/WorldGeometry.hpp"

#include <iosfwd>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsem {

struct Clock {
  long step = 0;
  double time = 0;  // s
  double dt = 0;    // s; 0 means "choose from the stability limit" at prepare()
};

// Thrown when a run cannot go on physically (a time step past the stability
// limit, a body flying apart). The message says what happened and what to change.
struct StabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Scene {
 public:
  std::vector<Shape> shapes;
  std::vector<Material> materials;
  std::vector<Body> bodies;
  std::vector<Vec3> force, torque;  // per-body accumulators, world frame
  // Per-body sum of the stiffnesses (N/m) of the interactions acting on it this
  // step; the integrator's stability check reads it.
  std::vector<double> stiffness;
  ContactList contacts;
  BondList bonds;
  WorldGeometry geometry;
  Clock clock;
  // What built the scene and from which inputs (`dsem ccnbd` writes its flags
  // here: beta_deg, diameter_m, ...), so a run from a scene file reports them.
  // Values are text; numbers in %.17g.
  std::map<std::string, std::string> info;
  std::vector<std::unique_ptr<Engine>> engines;
  std::ostream* log = nullptr;  // progress and reports; nullptr keeps quiet

  int addShape(Shape s);
  int addMaterial(const Material& m);
  // Body with mass and inertia from its shape and material density.
  int addBody(int shape, int material, const Vec3& position, const Quat& orientation = Quat::Identity());

  template <class E, class... Args>
  E& addEngine(Args&&... args) {
    engines.push_back(std::make_unique<E>(std::forward<Args>(args)...));
    prepared_ = false;
    return static_cast<E&>(*engines.back());
  }
  template <class E>
  E* findEngine() const {
    for (const auto& e : engines)
      if (auto* p = dynamic_cast<E*>(e.get())) return p;
    return nullptr;
  }

  void prepare();  // runs every engine's prepare(); called by step() when needed
  void step();
  void run(long steps);
  void invalidate() { prepared_ = false; }
  bool prepared() const { return prepared_; }

  double kineticEnergy() const;
  // Of the bodies that are not fully fixed: what moves by the dynamics, without
  // walls and platens driven at a prescribed velocity.
  double kineticEnergyOfFreeBodies() const;

 private:
  bool prepared_ = false;
};

}  // namespace dsem
