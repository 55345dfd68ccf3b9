// The library's modules stand in layers: common -> model -> scenario -> collision -> planning -> task ->
// io / bench -> api (trajectory beside collision, below planning), and the command line above them all. A file may
// include its own module and the layers below it, never one above or beside it: this reads every #include of the
// sources and headers and says which one runs back.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, int> kLayer{{"common", 0},     {"model", 1},    {"scenario", 2}, {"collision", 3},
                                        {"trajectory", 3}, {"planning", 4}, {"task", 5},     {"io", 6},
                                        {"bench", 6},      {"api", 7}};

// The modules a file includes from, by name, with the line.
std::vector<std::pair<std::string, std::string>> includedModules(const fs::path& file) {
  static const std::regex include(R"re(^\s*#\s*include\s+"puma_blocks/([a-z_]+)/)re");
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, include)) out.emplace_back(m[1].str(), line);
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
