// The library's modules stand in layers: common -> model -> scenario -> collision -> planning -> task ->
// io / bench -> api (trajectory beside collision, below planning), and the command line above them all. A file may
// include its own module and the layers below it, never one above or beside it: this reads every #include of the
// sources and headers and says which one runs back.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, int> kLayer{{"common", 0},     {"model", 1},    {"scenario", 2}, {"collision", 3},
                                        {"trajectory", 3}, {"planning", 4}, {"task", 5},     {"io", 6},
                                        {"bench", 6},      {"api", 7}};

// The modules a file includes from, by name, with the line: `#include "puma_blocks/MODULE/...`.
std::vector<std::pair<std::string, std::string>> includedModules(const fs::path& file) {
  const std::string prefix = "#include \"puma_blocks/";
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, prefix.size(), prefix) != 0) continue;
    const std::size_t name = start + prefix.size(), slash = line.find('/', name);
    if (slash != std::string::npos) out.emplace_back(line.substr(name, slash - name), line);
  }
  return out;
}

TEST(ModuleLayering, NoModuleIncludesOneAboveOrBesideIt) {
  const fs::path root(PUMA_BLOCKS_SOURCE_DIR);
  int files = 0;
  for (const auto& [module, layer] : kLayer) {
    for (const fs::path& dir : {root / "src" / module, root / "include" / "puma_blocks" / module}) {
      if (!fs::exists(dir)) continue;
      for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        ++files;
        for (const auto& [used, line] : includedModules(entry.path())) {
          if (used == module) continue;
          const auto it = kLayer.find(used);
          ASSERT_NE(it, kLayer.end()) << entry.path() << " includes an unknown module: " << line;
          EXPECT_LT(it->second, layer) << entry.path() << " (" << module << ") includes from " << used << ": "
                                       << line;
        }
      }
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
