// Every committed seed and regression input of fuzz/corpus/<target>/ through its target's
// function (fuzz/targets.hpp). A broken invariant aborts the test program, naming it; an
// exception that escapes fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "targets.hpp"

namespace {

namespace fs = std::filesystem;
using Target = int (*)(const std::uint8_t*, std::size_t);

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(SCREE_FUZZ_CORPUS_DIR) / target))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& target, Target run) {
  const auto files = inputs(target);
  ASSERT_FALSE(files.empty()) << "no seeds for " << target;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(EXPECT_EQ(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0));
  }
}

TEST(FuzzSeedReplay, JobSpec) { replay("job_spec", scree::fuzz::job_spec); }
TEST(FuzzSeedReplay, Experiment) { replay("experiment", scree::fuzz::experiment); }
TEST(FuzzSeedReplay, CalibrationRequest) { replay("calibration_request", scree::fuzz::calibration_request); }
TEST(FuzzSeedReplay, UrlRouter) { replay("url_router", scree::fuzz::url_router); }
TEST(FuzzSeedReplay, Checkpoint) { replay("checkpoint", scree::fuzz::checkpoint); }
TEST(FuzzSeedReplay, Utf8) { replay("utf8", scree::fuzz::utf8); }
TEST(FuzzSeedReplay, Http) { replay("http", scree::fuzz::http); }

}  // namespace
