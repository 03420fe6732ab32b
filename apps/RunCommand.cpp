// `dsem run FILE`: runs any scene file (a scene written by `dsem ccnbd -o`, a
// checkpoint, a final.bin) and writes what `dsem ccnbd --out` writes. A
// checkpoint resumes where it was written: --until-step counts from the
// scene's step 0, so the same command serves a fresh run and a resumed one.
#include "apps/Commands.hpp"
#include "apps/SceneRun.hpp"
#include "apps/Units.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace dsem::cli {

namespace {

const char* kRunHelp =
    "usage: dsem run FILE [flags]\n"
    "Runs a scene file (.xml, .xml.gz or .bin: a scene from dsem ccnbd -o, a checkpoint or a\n"
    "final.bin) and writes DIR/history.csv, cracks.csv, summary.json, final.bin and the pictures.\n"
    "A checkpoint or final.bin goes on from its step and keeps its history; a scene at step 0\n"
    "run into a folder with earlier results moves them to DIR/earlier-N first.\n\n"
    "  --out DIR              output directory (default: the folder of a checkpoint.bin or\n"
    "                         final.bin, else FILE's name without its extension, here)\n"
    "  --until-step N         stop at step N, counted from the scene's step 0\n"
    "  --until-failure        stop when the load falls below half its peak (platen tests)\n"
    "  --until-load N         stop when the load reaches N newtons (accepts kN)\n"
    "  --max-strain -         stop unfinished at this platen closure / D (default: the scene's, else 0.003)\n"
    "  --history-every N      steps between history rows (default: the scene's)\n"
    "  --vtk-every N          VTK frames every N steps (default: the scene's; a fresh run about 50)\n"
    "  --no-vtk               no VTK frames (they go to DIR/vtk, DIR/scene.pvd and DIR/scene.visit list them)\n"
    "  --checkpoint-every N   write DIR/checkpoint.bin every N steps\n"
    "  --threads N            OpenMP threads (default: all cores)\n"
    "  --quiet                no progress lines\n"
    "  --no-pictures          no load_cmod.png and cracks.png\n\n"
    "Exit status: 0 finished, 1 error (a bad or unreadable scene file), 2 bad flags,\n"
    "3 numerical stability stop, 4 stopped at --max-strain, 130 interrupted (files still written).\n";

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
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    auto count = [&](long minimum) {
      const long n = parseInteger(a, value());
      if (n < minimum) throw UsageError(a + " must be >= " + std::to_string(minimum));
      return n;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kRunHelp, stdout);
      return 0;
    } else if (a == "--out") {
      o.out = value();
      outGiven = true;
    } else if (a == "--until-step") {
      o.untilStep = count(1);
    } else if (a == "--until-failure") {
      o.targetLoad = 0;
    } else if (a == "--until-load") {
      o.targetLoad = parseQuantity(a, value(), Quantity::Force);
      if (!(o.targetLoad > 0)) throw UsageError("--until-load must be > 0");
    } else if (a == "--max-strain") {
      o.maxStrain = parseQuantity(a, value(), Quantity::Dimensionless);
      if (!(o.maxStrain > 0 && o.maxStrain <= 0.5)) throw UsageError("--max-strain must be in (0, 0.5]");
    } else if (a == "--history-every") {
      o.historyEvery = count(1);
    } else if (a == "--vtk-every") {
      o.vtkEvery = count(1);
    } else if (a == "--no-vtk") {
      o.vtkEvery = SceneRunOptions::kVtkOff;
    } else if (a == "--checkpoint-every") {
      o.checkpointEvery = count(1);
    } else if (a == "--threads") {
      const long n = parseInteger(a, value());
      if (n < 1 || n > 1024) throw UsageError("--threads must be in [1, 1024]");
      omp_set_num_threads(static_cast<int>(n));
    } else if (a == "--no-pictures") {
      o.pictures = false;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown flag '" + a + "' (see dsem run --help)");
    } else if (file.empty()) {
      file = a;
    } else {
      throw UsageError("one scene file only ('" + file + "' and '" + a + "')");
    }
  }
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
