#pragma once
// Runs a scene the way `dsem ccnbd --out` and `dsem run FILE` both do: the
// loop with its stop conditions, the progress line, Ctrl-C handling, and what
// lands in the output directory (history.csv, cracks.csv, summary.json,
// final.bin, the pictures; vtk/ and checkpoint.bin when asked for).
//
// Everything a run measures lives in the scene's engines (the HistoryRecorder
// keeps the rows and the CMOD marks, the PlatenLoader the peak), so a run
// resumed from a checkpoint reports exactly what an uninterrupted one would:
// its history.csv is rewritten from the recorded rows and goes on from there.
#include <functional>
#include <limits>
#include <string>

namespace dsem {
class Scene;
}

namespace dsem::cli {

struct SceneRunOptions {
  std::string out;         // output directory (created after the scene has been checked)
  std::string source;      // what the scene came from, for messages ("runs/s.xml", "dsem ccnbd")
  long untilStep = 0;      // stop when clock.step reaches this (from the scene's step 0); 0 = no such limit
  double targetLoad = -1;  // N: > 0 stop at this load, 0 run to failure, < 0 keep the scene's setting
  // Platen closure / D at which an unfinished platen test stops. NaN: the
  // scene's own (Scene::info "run_max_strain", kept for resumed runs), else 0.003.
  double maxStrain = std::numeric_limits<double>::quiet_NaN();
  static constexpr double kDefaultMaxStrain = 0.003;
  long historyEvery = 0;  // steps between history rows; 0 = the scene's, or ~5,000 rows on a fresh run
  // Steps between VTK frames (DIR/vtk/, collections DIR/scene.pvd and .visit):
  // > 0 this; kVtkAutomatic: the scene's own VtkRecorder, or on a fresh run
  // about 50 frames to the stop; kVtkOff: none.
  long vtkEvery = kVtkAutomatic;
  static constexpr long kVtkAutomatic = -1, kVtkOff = 0;
  long checkpointEvery = 0;  // steps between checkpoints; 0 = the scene's CheckpointWriter if any, else none
  bool quiet = false;   // no progress lines
  bool silent = false;  // nothing printed at all: no set-up lines, no report (the Python module)
  bool pictures = true;  // load_cmod.png and cracks.png (off: the numbers only, ~1 s less per run)
  double buildWall = 0;  // s spent building the scene, for the summary
  // Called every `everySteps` steps of the run (the Python module's callback);
  // true stops it there, as finished ("stopped by the caller", exit 0).
  std::function<bool(const Scene&)> observer;
  long everySteps = 0;
};

// A fresh run (the scene at step 0) into a folder that holds an earlier run's
// results first moves them into DIR/earlier-N/, so that no run, failed or
// not, overwrites earlier good output. A resumed run continues its own files.
//
// Returns the exit status: 0 finished (failure, target load or --until-step),
// 4 stopped at --max-strain, 130 interrupted (SIGINT/SIGTERM: every file is
// still written, final.bin holds the exact state to resume from).
// Throws std::runtime_error naming `source` when the scene cannot run.
int runScene(Scene& scene, const SceneRunOptions& options);

// What runScene does to the engine list before it runs: a VtkRecorder (and a
// CheckpointWriter with checkpointEvery) goes in front, or --no-vtk takes one
// out. runScene prints the list it runs; `dsem info` shows it from this.
void addRunOutputEngines(Scene& scene, const SceneRunOptions& options);

}  // namespace dsem::cli
