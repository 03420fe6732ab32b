// Speed and size of scene files for the default CCNBD (3,164 target cells):
// saving and loading in each format, twice over: the scene as `dsem ccnbd -o`
// writes it (before the first step: no contacts listed) and a checkpoint of
// the loaded disc (after --steps steps: every contact with its feature pairs
// and springs, the history so far). Times are the best of --repeat runs, to
// and from files in --dir (default /tmp).
//
//   bench_scene_files [--steps N] [--repeat N] [--dir DIR] [--particles N]
#include "io/SceneArchive.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void measure(const dsem::Scene& scene, const char* label, const std::string& dir, int repeat) {
  std::printf("%s: %zu bodies, %zu bonds, %zu contacts, %zu feature pairs\n", label, scene.bodies.size(),
              scene.bonds.bonds.size(), scene.contacts.contacts.size(), scene.contacts.pairs.size());
  std::printf("  %-8s %12s %10s %10s\n", "format", "bytes", "save s", "load s");
  for (const char* ext : {"bin", "xml.gz", "xml"}) {
    const std::string path = dir + "/bench_scene." + ext;
    double save = 1e30, load = 1e30;
    for (int r = 0; r < repeat; ++r) {
      const double t0 = now();
      dsem::saveScene(scene, path);
      const double t1 = now();
      const auto loaded = dsem::loadScene(path);
      const double t2 = now();
      save = std::min(save, t1 - t0);
      load = std::min(load, t2 - t1);
    }
    std::printf("  %-8s %12ju %10.3f %10.3f\n", ext, static_cast<std::uintmax_t>(std::filesystem::file_size(path)),
                save, load);
    std::filesystem::remove(path);
  }
}

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  long steps = 2000;
  int repeat = 3, cells = 3164;
  std::string dir = "/tmp";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--steps"))
      steps = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--dir"))
      dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--particles"))
      cells = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_scene_files [--steps N] [--repeat N] [--dir DIR] [--particles N]\n");
      return 2;
    }
  }
  dsem::Scene scene;
  dsem::CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = cells;
  dsem::buildCcnbdScene(scene, o);
  measure(scene, "as built (dsem ccnbd -o)", dir, repeat);
  scene.run(steps);
  char label[64];
  std::snprintf(label, sizeof label, "checkpoint after %ld steps", steps);
  measure(scene, label, dir, repeat);
  return 0;
}
