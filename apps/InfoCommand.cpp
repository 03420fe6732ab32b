// `dsem info FILE`: what a scene file holds, without running it.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/SceneRun.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace dsem::cli {

namespace {

// What `dsem run FILE` adds to or takes from the list at its default flags
// (apps/SceneRun.hpp), so that nothing runs that this listing does not show.
void printEnginesAsRun(Scene& s) {
  std::vector<std::string> inFile;
  for (const auto& e : s.engines) inFile.push_back(e->name());
  SceneRunOptions defaults;
  defaults.out = ".";
  addRunOutputEngines(s, defaults);
  std::vector<std::string> asRun;
  for (const auto& e : s.engines) asRun.push_back(e->name());
  if (asRun == inFile) {
    std::printf(
        "as run      dsem run FILE runs these engines as listed (--vtk-every N or --checkpoint-every N "
        "would add a recorder in front)\n");
    return;
  }
  std::printf("as run      dsem run FILE (default flags) runs %zu:", asRun.size());
  for (std::size_t k = 0; k < asRun.size(); ++k) std::printf("%s %s", k ? "," : "", asRun[k].c_str());
  std::printf("\n");
  for (const auto& name : asRun)
    if (std::find(inFile.begin(), inFile.end(), name) == inFile.end())
      std::printf("            %s is added in front%s\n", name.c_str(),
                  name == "VtkRecorder" ? ": VTK frames, about 50 to the stop (--vtk-every N sets the period, "
                                          "--no-vtk leaves it out)"
                                        : "");
  for (const auto& name : inFile)
    if (std::find(asRun.begin(), asRun.end(), name) == asRun.end())
      std::printf("            %s is left out\n", name.c_str());
}

}  // namespace

int infoCommand(const Args& args) {
  std::string file;
  const auto app = commandApp("info", "usage: dsem info FILE",
                              "Prints what a scene file (.xml, .xml.gz, .bin) holds: bodies, bonds intact and broken,\n"
                              "engines in order with their periods, time step, step and time.");
  textFlag(*app, "FILE", "FILE", "the scene file", [&](const std::string& f) { file = f; });
  std::vector<std::string> extras;
  try {
    if (parseFlags(*app, args, "dsem info --help", &extras)) return 0;
  } catch (const UsageError&) {
    throw UsageError("usage: dsem info FILE");
  }
  if (file.empty() || !extras.empty()) throw UsageError("usage: dsem info FILE");
  try {
    sceneFormatOf(file);
  } catch (const SceneFileError& e) {
    throw UsageError(e.what());
  }
  const std::unique_ptr<Scene> scene = loadScene(file);
  Scene& s = *scene;
  long fixed = 0;
  for (const Body& b : s.bodies) fixed += b.isFixed(kDofAll) ? 1 : 0;
  const long bonds = static_cast<long>(s.bonds.bonds.size()), intact = s.bonds.intactCount();
  long mode1 = 0;
  for (const auto& b : s.bonds.breaks) mode1 += b.mode == BreakMode::ModeI ? 1 : 0;
  std::printf("file        %s (%s, %ju bytes)\n", file.c_str(), sceneFormatName(sceneFormatOf(file)),
              static_cast<std::uintmax_t>(std::filesystem::file_size(file)));
  std::printf("bodies      %zu (%ld moving, %ld fully fixed), %zu shapes, %zu materials\n", s.bodies.size(),
              static_cast<long>(s.bodies.size()) - fixed, fixed, s.shapes.size(), s.materials.size());
  std::printf("bonds       %ld: %ld intact, %ld broken (%ld mode I, %ld mode II)\n", bonds, intact, bonds - intact,
              mode1, static_cast<long>(s.bonds.breaks.size()) - mode1);
  std::printf("contacts    %zu body pairs, %zu feature pairs listed\n", s.contacts.contacts.size(),
              s.contacts.pairs.size());
  if (s.clock.dt > 0)
    std::printf("time step   %.6g s\n", s.clock.dt);
  else
    std::printf("time step   automatic (chosen from the stability limit at the first step)\n");
  std::printf("clock       step %ld, time %.9g s\n", s.clock.step, s.clock.time);
  if (const auto* p = s.findEngine<PlatenLoader>())
    std::printf("platens     closure %.6g m, load %.6g N, peak %.6g N%s%s\n", p->platenDisplacement(), p->load(),
                p->peakLoad(), p->finished() ? ", finished: " : "", p->finished() ? p->stopReason().c_str() : "");
  std::printf("engines     %zu, in order:\n", s.engines.size());
  for (std::size_t k = 0; k < s.engines.size(); ++k)
    std::printf("  %2zu  %-20s every %ld step%s\n", k + 1, s.engines[k]->name().c_str(), s.engines[k]->period,
                s.engines[k]->period == 1 ? "" : "s");
  printEnginesAsRun(s);
  if (!s.info.empty()) {
    std::printf("built from\n");
    for (const auto& [key, value] : s.info) std::printf("  %-22s %s\n", key.c_str(), value.c_str());
  }
  return 0;
}

}  // namespace dsem::cli
