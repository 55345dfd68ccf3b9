// The fuzzers' seed corpora, regressions among them (tests/fuzz/corpus_*), replayed through the loaders in every
// test run, and so under ASan and UBSan in CI's sanitizer suite too: each file loads or is refused with an
// InputError, never another exception or a crash. A finding of scripts/fuzz becomes a file here.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {
namespace {

std::vector<std::filesystem::path> corpus(const std::string& name) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(PUMA_BLOCKS_SOURCE_DIR) /
                                                               "tests" / "fuzz" / ("corpus_" + name)))
    if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

std::string bytesOf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs `load` on every file of the corpus; returns how many loaded (the others threw InputError).
template <typename Load>
int replay(const std::string& name, Load load) {
  const std::vector<std::filesystem::path> files = corpus(name);
  EXPECT_GE(files.size(), 3u) << "corpus_" << name;
  int loaded = 0;
  for (const std::filesystem::path& file : files) {
    try {
      load(bytesOf(file), file.filename().string());
      ++loaded;
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": not an InputError: " << e.what();
    }
  }
  return loaded;
}

TEST(FuzzCorpusReplay, ScenariosLoadOrAreRefused) {
  const int loaded = replay("scenario", [](const std::string& text, const std::string& source) {
    (void)parseScenario(text, source, PUMA_BLOCKS_SOURCE_DIR);
  });
  EXPECT_GE(loaded, 1) << "the corpus should hold good scenarios as seeds";
}

TEST(FuzzCorpusReplay, UrdfsLoadOrAreRefused) {
  EXPECT_GE(replay("urdf", [](const std::string& text, const std::string& source) {
              (void)RobotModel::fromUrdfString(text, source);
            }),
            1);
}

TEST(FuzzCorpusReplay, SrdfsLoadOrAreRefused) {
  EXPECT_GE(replay("srdf", [](const std::string& text, const std::string& source) {
              (void)SelfCollisionMatrix::fromSrdfString(text, source);
            }),
            1);
}

}  // namespace
}  // namespace puma_blocks
