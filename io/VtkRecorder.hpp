#pragma once
// Writes the scene as VTK XML unstructured grids for ParaView and VisIt, one
// frame every `period` steps. Each frame is four files in `directory`:
//
//   particles_<step>.vtu  the bodies that are not fully fixed, one cell each
//   bonds_<step>.vtu      every bond as a line between its bodies' centres
//   cracks_<step>.vtu     one polygon per broken bond, on the bond's mid-plane
//   walls_<step>.vtu      the fully fixed bodies (platens)
//
// <step> is the clock step padded to 9 digits. After each frame the collection
// files <baseName>.pvd (ParaView) and <baseName>.visit (VisIt) are rewritten to
// list every frame so far, the four files of a frame as parts (blocks) 0-3,
// and <baseName>.pvsm, a ParaView state that opens the last frame with the
// crack in view (io/ParaviewState.hpp: paraview --state=DIR/scene.pvsm).
//
// A body is drawn as its core polyhedron dilated by the sweep radius with sharp
// edges (every face plane moved out by r), which for the CCNBD prisms is exactly
// the meshed cell: wedges for prisms, hexahedra for boxes, VTK polyhedra for the
// rest. Every file goes to a temporary name first and is renamed into place, so
// a viewer never reads a half-written file and a killed run leaves whole frames.
//
// Place the engine FIRST in the engine list: it then records the state at a
// step boundary (after the previous step's integration, before this step's
// forces), labelled with the clock's step and time.
//
// Restarts: the frame list and the reference positions of the displacements are
// internal state that a checkpoint saves (EngineSerializer). A restored scene
// continues its series: its list ends at the checkpoint, so the files the lost
// run wrote after it are not listed, and those at the steps the series reaches
// again are overwritten. A frame written at or before a listed step replaces
// the listed frames from that step on.
#include "scene/Body.hpp"
#include "scene/Engine.hpp"

#include <array>
#include <string>
#include <vector>

namespace dsem {

struct ParaviewView;  // io/ParaviewState.hpp

class VtkRecorder : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("directory", directory)("base_name", baseName)("collection_directory", collectionDirectory);
    f("frames", frames_)("reference_positions", referencePositions_);
  }

  struct Frame {
    long step = 0;
    double time = 0;  // s
  };

  std::string directory = "vtk";  // created on demand
  std::string baseName = "dsem";  // DIR/<baseName>.pvd and DIR/<baseName>.visit
  // Where the .pvd and .visit go; empty: `directory`. They list the frames by
  // paths relative to it (`dsem run` puts them in its output folder, the
  // frames in vtk/ below it).
  std::string collectionDirectory;

  std::string name() const override { return "VtkRecorder"; }
  // Checks the parameters (std::invalid_argument). Keeps the frames recorded so
  // far: a scene restored from a checkpoint is prepared again and must go on.
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override { writeFrame(scene); }

  // Writes the scene as it is now as the frame of scene.clock.step, then the
  // collection files. Nothing happens when the last frame already has this step
  // (the run driver may call this at the end of a run that just recorded it).
  // A frame at a step at or before listed frames replaces them: the list stays
  // in step order without repeats. Throws std::runtime_error naming the path
  // when the directory cannot be created or a file cannot be written.
  void writeFrame(const Scene& scene);

  const std::vector<Frame>& frames() const { return frames_; }
  // Starts a new series (a run resumed into another folder, where the listed
  // frames are not): the next frame is the first, and displacements count from it.
  void clearFrames() { frames_.clear(); }

  // The four parts of a frame, in their order in the collections (ParaView's blocks).
  static constexpr std::array<const char*, 4> kPartNames = {"particles", "bonds", "cracks", "walls"};

  // File name (no directory) of part 0-3 of the frame at `step`.
  static std::string partFileName(int part, long step);

 private:
  void writeCollections() const;
  // <baseName>.pvsm beside the collection: ParaView opens the frame `view` shows.
  void writeParaviewState(ParaviewView view) const;

  std::vector<Frame> frames_;  // in increasing step order
  // World positions of the bodies at the first listed frame; displacements are
  // measured from them.
  std::vector<Vec3> referencePositions_;
};

// A VTK writer's error code in words: the system's reason for an errno
// ("No space left on device (errno 28)"), VTK's name for its own codes.
std::string vtkWriterErrorText(unsigned long code);

}  // namespace dsem
