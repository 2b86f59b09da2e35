#pragma once
// One scree-server per test process (ctest runs each test in its own), and one finished tiny job
// made on first use with `scree submit --wait`.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "client_harness.hpp"

namespace scree::client::test {

class ClientServerTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    server_ = std::make_unique<Server>(dir_->path() / "scree.db");
  }
  static void TearDownTestSuite() {
    job_.reset();
    server_.reset();
    dir_.reset();
  }

  static const std::filesystem::path& dir() { return dir_->path(); }
  static std::string url() { return server_->url(); }

  // `scree --server URL ARGS`.
  static ClientRun client(std::vector<std::string> args) {
    args.insert(args.begin(), {"--server", url()});
    return scree(args);
  }

  // `scree experiment add FILE` with the document written to dir()/file.
  static ClientRun experiment_add(const nlohmann::json& doc, const std::string& file) {
    return client({"experiment", "add", write_json(dir(), file, doc)});
  }

  // The `scree submit --wait` run of a tiny job named "client-tiny"; its id is the first line.
  static const ClientRun& finished_job() {
    if (!job_)
      job_ = std::make_unique<ClientRun>(
          client({"submit", write_json(dir(), "tiny.json", tiny_spec("client-tiny")), "--wait"}));
    return *job_;
  }
  static std::string finished_job_id() {
    const ClientRun& run = finished_job();
    return run.out.substr(0, run.out.find('\n'));
  }

 private:
  static inline std::unique_ptr<TempDir> dir_;
  static inline std::unique_ptr<Server> server_;
  static inline std::unique_ptr<ClientRun> job_;
};

}  // namespace scree::client::test
