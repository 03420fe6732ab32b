// The folders are layers, and each includes only the layers below it:
// apps -> specimens -> io -> engines -> scene (README "Where things live").
// A reversed include (the data reaching for an engine, an engine for a file
// writer) fails here, naming the file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace {

const std::map<std::string, int> kLayer = {{"scene", 0}, {"engines", 1}, {"io", 2}, {"specimens", 3}, {"apps", 4}};

TEST(Layers, EachFolderIncludesOnlyTheLayersBelowIt) {
  namespace fs = std::filesystem;
  const std::regex include(R"re(^\s*#\s*include\s*"([a-z]+)/[^"]+")re");
  int files = 0, includes = 0;
  for (const auto& [folder, layer] : kLayer) {
    const fs::path dir = fs::path(DSEM_SOURCE_DIR) / folder;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp") continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const auto target = kLayer.find(m[1].str());
        if (target == kLayer.end()) continue;  // not one of the layers (a generated header, say)
        ++includes;
        EXPECT_LE(target->second, layer) << folder << "/" << entry.path().filename().string() << ":" << number
                                         << " includes " << m[1].str() << "/, a layer above " << folder << "/";
      }
    }
  }
  // The scan saw the code (a wrong DSEM_SOURCE_DIR would pass vacuously).
  EXPECT_GT(files, 80);
  EXPECT_GT(includes, 200);
}

}  // namespace
