// The client's transport against stand-in servers (fake_server.hpp): --timeout bounds a server
// that never answers and one that trickles, requests carry Host with the port, and https://
// works with a CA file, fails clearly without one, and works with --insecure.
#include <gtest/gtest.h>

#include <chrono>

#include "client_harness.hpp"
#include "fake_server.hpp"

namespace scree::client::test {
namespace {

const std::string kJob = R"({"id": 7, "name": "fake-job", "status": "queued", "progress": {"fraction": 0}})";

struct TimedRun {
  ClientRun run;
  double wall_s = 0.0;
};

TimedRun timed(const std::vector<std::string>& args, const Env& env = {}) {
  const auto start = std::chrono::steady_clock::now();
  TimedRun t{scree(args, env)};
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

std::string url_of(const FakeServer& server, const std::string& scheme = "http") {
  return scheme + "://127.0.0.1:" + std::to_string(server.port());
}

// Ends with exit 3 after `timeout_s`: it waited that long, and not much longer (the margin is
// the client's start and exit on a busy machine).
void expect_timed_out(const TimedRun& t, double timeout_s) {
  EXPECT_EQ(t.run.exit_code, 3) << t.run.err;
  EXPECT_NE(t.run.err.find("did not answer within --timeout"), std::string::npos) << t.run.err;
  EXPECT_GE(t.wall_s, timeout_s);
  EXPECT_LT(t.wall_s, timeout_s + 1.0);
}

TEST(ClientTransport, AServerThatNeverAnswersTimesOut) {
  const FakeServer server(Behaviour::silent, "");
  expect_timed_out(timed({"--timeout", "2", "--server", url_of(server), "status", "1"}), 2.0);
}

TEST(ClientTransport, AServerThatAnswersOneByteASecondTimesOut) {
  const FakeServer server(Behaviour::trickle, json_answer(kJob));  // about 170 s at that rate
  expect_timed_out(timed({"--timeout", "2", "--server", url_of(server), "status", "7"}), 2.0);
  EXPECT_EQ(server.requests().size(), 1u);  // it did get the request: the wait was for the answer
}

TEST(ClientTransport, ARequestWithABodyTimesOutToo) {
  TempDir dir;
  const FakeServer server(Behaviour::silent, "");
  expect_timed_out(timed({"--timeout", "1", "--server", url_of(server), "submit",
                          write_json(dir.path(), "job.json", tiny_spec("x"))}),
                   1.0);
}

TEST(ClientTransport, RequestsCarryHostWithPortPrefixAcceptAndKey) {
  const FakeServer server(Behaviour::answer, json_answer(kJob));
  const TimedRun t = timed({"--json", "--server", url_of(server) + "/scree/", "status", "7"}, {"SCREE_API_KEY=k-123"});
  ASSERT_EQ(t.run.exit_code, 0) << t.run.err;
  EXPECT_EQ(nlohmann::json::parse(t.run.out)["name"], "fake-job");
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 1u);
  const std::string& r = requests[0];
  EXPECT_EQ(r.rfind("GET /scree/v1/jobs/7 HTTP/1.1\r\n", 0), 0u) << r;
  EXPECT_NE(r.find("\r\nHost: 127.0.0.1:" + std::to_string(server.port()) + "\r\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\r\nAccept: application/json\r\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\r\nAuthorization: Bearer k-123\r\n"), std::string::npos) << r;
  EXPECT_EQ(r.find("Expect:"), std::string::npos) << r;
}

TEST(ClientTransport, PostsTheJsonBody) {
  TempDir dir;
  const FakeServer server(Behaviour::answer, json_answer(kJob));
  const std::string spec = write_json(dir.path(), "job.json", tiny_spec("posted"));
  const ClientRun run = scree({"--server", url_of(server), "submit", spec});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "7\n");
  const std::string r = server.requests().at(0);
  EXPECT_EQ(r.rfind("POST /v1/jobs HTTP/1.1\r\n", 0), 0u) << r;
  EXPECT_NE(r.find("\r\nContent-Type: application/json\r\n"), std::string::npos) << r;
  EXPECT_EQ(nlohmann::json::parse(r.substr(r.find("\r\n\r\n") + 4))["name"], "posted");
}

class ClientHttps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    tls_ = make_self_signed_certificate(dir_->path().string());
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static inline std::unique_ptr<TempDir> dir_;
  static inline TlsFiles tls_;
};

TEST_F(ClientHttps, WorksWithTheServersCaFile) {
  const FakeServer server(Behaviour::answer, json_answer(kJob), tls_);
  const ClientRun run = scree({"--server", url_of(server, "https"), "--ca-file", tls_.certificate_pem, "status", "7"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("fake-job"), std::string::npos) << run.out;
  const std::string r = server.requests().at(0);
  EXPECT_NE(r.find("\r\nHost: 127.0.0.1:" + std::to_string(server.port()) + "\r\n"), std::string::npos) << r;
  // The same CA file from the environment.
  EXPECT_EQ(
      scree({"--server", url_of(server, "https"), "status", "7"}, {"SCREE_CA_FILE=" + tls_.certificate_pem}).exit_code,
      0);
}

TEST_F(ClientHttps, AnUntrustedCertificateIsUnreachableWithTheReason) {
  const FakeServer server(Behaviour::answer, json_answer(kJob), tls_);
  const ClientRun run = scree({"--server", url_of(server, "https"), "status", "7"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("no TLS connection to https://127.0.0.1:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("certificate"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--ca-file"), std::string::npos) << run.err;
  EXPECT_TRUE(server.requests().empty());
}

TEST_F(ClientHttps, InsecureSkipsTheCertificateCheck) {
  const FakeServer server(Behaviour::answer, json_answer(kJob), tls_);
  const ClientRun run = scree({"--insecure", "--server", url_of(server, "https"), "status", "7"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(server.requests().size(), 1u);
}

TEST(ClientTransport, ServerUrlsAreChecked) {
  for (const char* url :
       {"ftp://example.org", "http://", "http://host:99999", "http://host:8x", "http://user@host", "https://host/a?b"})
    EXPECT_EQ(scree({"--server", url, "list"}).exit_code, 2) << url;
  EXPECT_EQ(scree({"--timeout", "0", "list"}).exit_code, 2);
  EXPECT_EQ(scree({"--timeout", "inf", "list"}).exit_code, 2);
}

}  // namespace
}  // namespace scree::client::test
