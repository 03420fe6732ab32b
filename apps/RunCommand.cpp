// `dsem run FILE`: runs any scene file (a scene written by `dsem ccnbd -o`, a
// checkpoint, a final.bin) and writes what `dsem ccnbd --out` writes. A
// checkpoint resumes where it was written: --until-step counts from the
// scene's step 0, so the same command serves a fresh run and a resumed one.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/SceneRun.hpp"
#include "apps/Units.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Format.hpp"
#include "scene/Scene.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace dsem::cli {

namespace {

const char* kRunAbout =
    "Runs a scene file (.xml, .xml.gz or .bin: a scene from dsem ccnbd -o, a checkpoint or a\n"
    "final.bin) and writes DIR/history.csv, cracks.csv, summary.json, final.bin and the pictures.\n"
    "A checkpoint or final.bin goes on from its step and keeps its history; a scene at step 0\n"
    "run into a folder with earlier results moves them to DIR/earlier-N first.";

const char* kRunFooter =
    "Exit status: 0 finished, 1 error (a bad or unreadable scene file), 2 bad flags,\n"
    "3 numerical stability stop, 4 stopped at --max-strain, 130 interrupted (files still written).";

// Where a run of `file` writes by default: a checkpoint or final state lives in
// the output folder of the run it belongs to.
std::string defaultOut(const std::string& file) {
  const std::filesystem::path p(file);
  const std::string name = p.filename().string();
  if (name == "checkpoint.bin" || name == "final.bin") return p.parent_path().empty() ? "." : p.parent_path().string();
  std::string stem = p.filename().string();
  for (const char* ext : {".xml.gz", ".xml", ".bin"}) {
    const std::string e = ext;
    if (stem.size() > e.size() && stem.compare(stem.size() - e.size(), e.size(), e) == 0) {
      stem.resize(stem.size() - e.size());
      break;
    }
  }
  return stem;
}

}  // namespace

int runCommand(const Args& args) {
  SceneRunOptions o;
  std::string file;
  bool outGiven = false;
  const auto app = commandApp("run", "usage: dsem run FILE [flags]", kRunAbout, kRunFooter);
  auto count = [&](const char* name, const std::string& help, long& target) {
    return stepCountFlag(*app, name, help, [&target](long n) { target = n; });
  };
  textFlag(*app, "FILE", "FILE", "the scene file", [&](const std::string& f) { file = f; });
  textFlag(*app, "--out", "DIR",
           "output directory (default: the folder of a checkpoint.bin or\n"
           "final.bin, else FILE's name without its extension, here)",
           [&](const std::string& v) {
             o.out = v;
             outGiven = true;
           });
  count("--until-step", "stop at step N, counted from the scene's step 0", o.untilStep);
  CLI::Option* untilFailure =
      switchFlag(*app, "--until-failure", "stop when the load falls below half its peak (platen tests)",
                 [&] { o.targetLoad = 0; });
  CLI::Option* untilLoad = untilLoadFlag(*app, "stop when the load reaches this many newtons (accepts kN)",
                                         [&](double v) { o.targetLoad = v; });
  maxStrainFlag(*app,
                "stop unfinished at this platen closure / D (default: the scene's, else " +
                    formatNumber(SceneRunOptions::kDefaultMaxStrain) + ")",
                [&](double v) { o.maxStrain = v; });
  count("--history-every", "steps between history rows (default: the scene's)", o.historyEvery);
  long vtkEvery = 0;
  CLI::Option* vtk =
      count("--vtk-every", "VTK frames every N steps (default: the scene's; a fresh run about 50)", vtkEvery);
  CLI::Option* noVtk = switchFlag(
      *app, "--no-vtk", "no VTK frames (they go to DIR/vtk, DIR/scene.pvd and DIR/scene.visit list them)", [] {});
  count("--checkpoint-every", "write DIR/checkpoint.bin every N steps", o.checkpointEvery);
  threadsFlag(*app, [](int n) { omp_set_num_threads(n); });
  switchFlag(*app, "--quiet", "no progress lines", [&] { o.quiet = true; });
  switchFlag(*app, "--no-pictures", "no load_cmod.png and cracks.png", [&] { o.pictures = false; });
  std::vector<std::string> extras;
  if (parseFlags(*app, args, "dsem run --help", &extras)) return 0;
  if (!extras.empty()) throw UsageError("one scene file only ('" + file + "' and '" + extras.front() + "')");
  if (const CLI::Option* last = givenLast(*app, {untilLoad, untilFailure}); last == untilFailure) o.targetLoad = 0;
  if (const CLI::Option* last = givenLast(*app, {vtk, noVtk}))
    o.vtkEvery = last == noVtk ? SceneRunOptions::kVtkOff : vtkEvery;
  if (file.empty()) throw UsageError("which scene file? usage: dsem run FILE [flags] (see dsem run --help)");
  try {
    sceneFormatOf(file);
  } catch (const SceneFileError& e) {
    throw UsageError(e.what());
  }
  if (!outGiven) o.out = defaultOut(file);
  o.source = file;
  std::unique_ptr<Scene> scene = loadScene(file);
  scene->log = o.quiet ? nullptr : &std::cout;
  return runScene(*scene, o);
}

}  // namespace dsem::cli
