// `dsem convert A B`: the same scene in another format (by the names: .xml,
// .xml.gz, .bin). xml -> bin -> xml gives back the first file byte for byte.
#include "apps/Commands.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"

#include <cstdio>
#include <filesystem>

namespace dsem::cli {

int convertCommand(const Args& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::puts(
        "usage: dsem convert FROM TO\nWrites the scene in FROM to TO, in the format TO's name says "
        "(.xml, .xml.gz or .bin).\nTO is replaced only once FROM has been read and checked in full.");
    return 0;
  }
  if (args.size() != 2) throw UsageError("usage: dsem convert FROM TO");
  for (const auto& f : args) {
    if (f.empty() || f[0] == '-') throw UsageError("usage: dsem convert FROM TO");
    try {
      sceneFormatOf(f);
    } catch (const SceneFileError& e) {
      throw UsageError(e.what());
    }
  }
  std::error_code ec;
  if (std::filesystem::equivalent(args[0], args[1], ec)) throw UsageError("FROM and TO are the same file");
  const std::unique_ptr<Scene> scene = loadScene(args[0]);
  saveScene(*scene, args[1]);
  std::printf("%s (%s) -> %s (%s, %ju bytes)\n", args[0].c_str(), sceneFormatName(sceneFormatOf(args[0])),
              args[1].c_str(), sceneFormatName(sceneFormatOf(args[1])),
              static_cast<std::uintmax_t>(std::filesystem::file_size(args[1])));
  return 0;
}

}  // namespace dsem::cli
