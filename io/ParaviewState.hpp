#pragma once
// A ParaView state file beside a run's collection (DIR/scene.pvsm next to
// DIR/scene.pvd), so that `paraview --state=DIR/scene.pvsm` opens the run at
// its last frame with the crack in view: the particles coloured by their
// displacement, the bonds and the crack faces by their state (intact, or
// broken in tension, shear or both), the platens grey.
#include <string>

namespace dsem {

struct ParaviewView {
  std::string collectionFile;      // the .pvd the state reads, as an absolute path
  double time = 0;                 // s: the frame shown (the last one)
  double largestDisplacement = 0;  // m: the top of the displacement colour scale
  double centre[3] = {0, 0, 0};    // m: what the camera looks at
  double halfHeight = 1;           // m: half the height the view shows
};

// The state file's text (ParaView 5.11's XML state; properties it leaves out
// take ParaView's defaults).
std::string paraviewStateText(const ParaviewView& view);

}  // namespace dsem
