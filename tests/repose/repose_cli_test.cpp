// scree-sim with a repose job: validate names the scenario, run writes the repose result document
// (valid against its schema), bad input exits 2 with every pointer, flume-only options are refused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "schema_check.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& args) {
  const std::string cmd = std::string("OMP_NUM_THREADS=1 ") + SCREE_SIM_PATH + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class ReposeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scree-repose-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

// A soft, small heap that collapses at once: a run of a few seconds.
const char* kTinyRepose = R"({
  "name": "cli-repose", "scenario": "repose",
  "material": {"youngs_modulus_pa": 1e7},
  "species": [{"name": "small", "mass_kg": 0.2, "diameter_min_m": 0.008, "diameter_max_m": 0.012}],
  "repose": {"cylinder_diameter_m": 0.06, "lift_speed_m_s": 0, "base": {"kind": "flat"}},
  "run": {"end_time_s": 0.4, "output_interval_s": 0.1, "settle_max_time_s": 0.1}
})";

TEST_F(ReposeCli, ValidateNamesTheScenario) {
  const Outcome o = run("validate " + write("job.json", kTinyRepose).string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("valid (scenario repose, 1 species)"), std::string::npos) << o.output;
}

TEST_F(ReposeCli, RunWritesTheReposeResult) {
  const fs::path out = dir_ / "result.json";
  const Outcome o = run("run " + write("job.json", kTinyRepose).string() + " --out " + out.string() + " --threads 1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("angle of repose"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  std::ifstream in(out);
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["scenario"], "repose");
  EXPECT_EQ(r["spec"]["name"], "cli-repose");
  EXPECT_TRUE(r["series"]["cylinder_bottom_m"][0].is_null());  // lift speed 0: removed at once
  std::ifstream schema_file(SCREE_REPOSE_RESULT_SCHEMA_PATH);
  scree::testing::SchemaCheck check(nlohmann::json::parse(schema_file));
  const auto problems = check.check(r);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
}

TEST_F(ReposeCli, BadInputExitsTwoAndNamesEveryBadField) {
  const fs::path job = write("bad.json", R"({"scenario": "repose", "flume": {},
      "species": [{"name": "s", "mass_kg": 1, "diameter_min_m": 0.01, "diameter_max_m": 0.02}],
      "repose": {"cylinder_diameter_m": 0.03, "cylinder_sides": 4, "fit": {"sectors": 0}}})");
  for (const std::string& cmd :
       {"validate " + job.string(), "run " + job.string() + " --out " + (dir_ / "r.json").string()}) {
    const Outcome o = run(cmd);
    EXPECT_EQ(o.exit_code, 2) << o.output;
    for (const char* pointer : {"/repose/cylinder_sides", "/repose/fit/sectors", "/flume"})
      EXPECT_NE(o.output.find(pointer), std::string::npos) << pointer << "\n" << o.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "r.json"));
}

TEST_F(ReposeCli, FlumeOnlyOptionsAreRefused) {
  const Outcome o = run("run " + write("job.json", kTinyRepose).string() + " --out " + (dir_ / "r.json").string() +
                        " --vtk " + (dir_ / "vtk").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("are for flume jobs"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir_ / "r.json.partial"));
}

}  // namespace
