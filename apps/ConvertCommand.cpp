// `dsem convert A B`: the same scene in another format (by the names: .xml,
// .xml.gz, .bin). xml -> bin -> xml gives back the first file byte for byte.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"

#include <cstdio>
#include <filesystem>

namespace dsem::cli {

int convertCommand(const Args& args) {
  std::vector<std::string> files;
  const auto app = commandApp("convert", "usage: dsem convert FROM TO",
                              "Writes the scene in FROM to TO, in the format TO's name says (.xml, .xml.gz or .bin).\n"
                              "TO is replaced only once FROM has been read and checked in full.");
  textFlag(*app, "FROM", "FROM", "the scene file to read", [&](const std::string& f) { files.push_back(f); });
  textFlag(*app, "TO", "TO", "the scene file to write", [&](const std::string& f) { files.push_back(f); });
  std::vector<std::string> extras;
  try {
    if (parseFlags(*app, args, "dsem convert --help", &extras)) return 0;
  } catch (const UsageError&) {
    throw UsageError("usage: dsem convert FROM TO");
  }
  if (files.size() != 2 || !extras.empty()) throw UsageError("usage: dsem convert FROM TO");
  for (const auto& f : files) {
    if (f.empty()) throw UsageError("usage: dsem convert FROM TO");
    try {
      sceneFormatOf(f);
    } catch (const SceneFileError& e) {
      throw UsageError(e.what());
    }
  }
  std::error_code ec;
  if (std::filesystem::equivalent(files[0], files[1], ec)) throw UsageError("FROM and TO are the same file");
  const std::unique_ptr<Scene> scene = loadScene(files[0]);
  saveScene(*scene, files[1]);
  std::printf("%s (%s) -> %s (%s, %ju bytes)\n", files[0].c_str(), sceneFormatName(sceneFormatOf(files[0])),
              files[1].c_str(), sceneFormatName(sceneFormatOf(files[1])),
              static_cast<std::uintmax_t>(std::filesystem::file_size(files[1])));
  return 0;
}

}  // namespace dsem::cli
