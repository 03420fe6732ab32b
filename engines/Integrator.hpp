#pragma once
// The engine that moves the bodies at the end of a step: the explicit
// NewtonIntegrator (dynamics) or the QuasiStaticSolver (one equilibrium per
// load increment). Engines that must see a configuration before it moves
// (PlatenLoader, HistoryRecorder) and the planar contact kernels (ContactLaw)
// ask for this base, so either method fits the same engine list.
#include "scene/Engine.hpp"

namespace dsem {

class Integrator : public Engine {
 public:
  bool planar = false;  // only x, y and the rotation about z move
};

}  // namespace dsem
