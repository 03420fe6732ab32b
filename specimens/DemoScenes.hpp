#pragma once
// Scenes built in code: the `dsem demo` drop test and the dense packing used by
// the step benchmark.
#include "scene/Scene.hpp"

#include <cstdint>

namespace dsem {

struct DropSceneOptions {
  int bodies = 300;
  std::uint64_t seed = 1;
  double particleSize = 0.020;  // m, diameter of the random hulls' envelope
  double sweepRadius = 0.002;   // m
  Material material{2650, 1e4, 1e4, 0.5, 0.4};
};

// Random convex sphero-polyhedra (hulls of 6–12 random points) on a lattice above a
// fixed plate inside four fixed walls, under gravity. Engine list: ForceResetter,
// Collider, ContactLaw, NewtonIntegrator. Returns the index of the plate; the
// four walls follow it, the falling bodies precede it.
int buildDropScene(Scene& scene, const DropSceneOptions& options);

// n slightly rotated sphero-cubes on a simple cubic lattice, each overlapping its
// six neighbours, at rest and without gravity: a steady dense contact network.
void buildDensePacking(Scene& scene, int n, std::uint64_t seed = 7);

}  // namespace dsem
