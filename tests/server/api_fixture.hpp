#pragma once
// The API in-process, without sockets: a store on a temporary file, a worker pool that runs
// nothing (no worker threads), the router, and dispatch() as the HTTP server calls it. For tests
// that send many requests (fuzzing) or need the handlers' answers without timing noise.
#include <memory>
#include <string>

#include "api/routes.hpp"
#include "jobs/executor.hpp"
#include "support/temp_dir.hpp"

namespace scree::server::test {

// Fails every run at once: the fixture's jobs never run.
class NoRunExecutor final : public Executor {
 public:
  ExecutionOutcome run(const ExecutionRequest&, const ProgressCallback&, const StopSignal&) override {
    return {ExecutionStatus::failed, "", "not run in this test"};
  }
};

class InProcessApi {
 public:
  explicit InProcessApi(ApiKeys keys = {});
  // Routes a request as the HTTP server does (path and query already split and decoded).
  Response call(const std::string& method, const std::string& path, const std::string& body = "",
                std::map<std::string, std::string> headers = {}, std::multimap<std::string, std::string> query = {});
  Store& store() { return *store_; }

 private:
  scree::test::TempDir dir_;
  ApiKeys keys_;
  Log log_;
  Metrics metrics_;
  NoRunExecutor executor_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<ApiContext> ctx_;
  std::unique_ptr<Router> router_;
};

}  // namespace scree::server::test
