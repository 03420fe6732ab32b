#include "scene/Scene.hpp"

#include "scene/ParameterRules.hpp"

#include <cmath>

namespace dsem {

int Scene::addShape(Shape s) {
  if (!(s.volume > 0)) throw std::invalid_argument("shape has no volume: build it with a ShapeBuilder function");
  shapes.push_back(std::move(s));
  prepared_ = false;
  return static_cast<int>(shapes.size()) - 1;
}

int Scene::addMaterial(const Material& m) {
  checkMaterial(m);  // scene/ParameterRules.hpp
  materials.push_back(m);
  return static_cast<int>(materials.size()) - 1;
}

int Scene::addBody(int shape, int material, const Vec3& position, const Quat& orientation) {
  if (shape < 0 || shape >= static_cast<int>(shapes.size())) throw std::out_of_range("addBody: no such shape");
  if (material < 0 || material >= static_cast<int>(materials.size()))
    throw std::out_of_range("addBody: no such material");
  Body b;
  b.shape = shape;
  b.material = material;
  b.position = position;
  b.orientation = orientation.normalized();
  const double rho = materials[material].density;
  b.mass = rho * shapes[shape].volume;
  b.inertia = rho * shapes[shape].unitInertia;
  bodies.push_back(b);
  force.emplace_back(Vec3::Zero());
  stiffness.push_back(0);
  torque.emplace_back(Vec3::Zero());
  prepared_ = false;
  return static_cast<int>(bodies.size()) - 1;
}

void Scene::prepare() {
  force.assign(bodies.size(), Vec3::Zero());
  stiffness.assign(bodies.size(), 0);
  torque.assign(bodies.size(), Vec3::Zero());
  geometry.buildTopology(*this);
  geometry.updatePositions(*this);
  for (auto& e : engines) {
    e->checkParameters(this);  // every engine, even one whose prepare() does not call it
    e->prepare(*this);
  }
  for (auto& e : engines) e->restored = false;
  if (!(clock.dt > 0)) throw std::invalid_argument("no time step: add a NewtonIntegrator or set clock.dt");
  prepared_ = true;
}

void Scene::step() {
  if (!prepared_) prepare();
  for (auto& e : engines)
    if (clock.step % e->period == 0) e->run(*this);
  ++clock.step;
  clock.time += clock.dt;
}

void Scene::run(long steps) {
  for (long k = 0; k < steps; ++k) step();
}

namespace {
double bodyKineticEnergy(const Body& b) {
  const Vec3 wBody = b.orientation.conjugate() * b.angularVelocity;
  return 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * wBody.dot(b.inertia.cwiseProduct(wBody));
}
}  // namespace

double Scene::kineticEnergy() const {
  double e = 0;
  for (const auto& b : bodies) e += bodyKineticEnergy(b);
  return e;
}

double Scene::kineticEnergyOfFreeBodies() const {
  double e = 0;
  for (const auto& b : bodies)
    if (!b.isFixed(kDofAll)) e += bodyKineticEnergy(b);
  return e;
}

}  // namespace dsem
