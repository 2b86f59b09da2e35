// POST /v1/calibrations with bad input: 422 problem+json with a JSON pointer per problem, and
// nothing stored (no calibration, no job). No simulation runs, so this is fast.
#include <gtest/gtest.h>

#include "calibration_fixture.hpp"
#include "experiment_doc.hpp"
#include "server_harness.hpp"

namespace scree::server::test {
namespace {

bool has_pointer(const nlohmann::json& problem, const std::string& pointer, const std::string& text = "") {
  for (const auto& e : problem.value("errors", nlohmann::json::array()))
    if (e.value("pointer", std::string()) == pointer &&
        (text.empty() || e.value("message", std::string()).find(text) != std::string::npos))
      return true;
  return false;
}

class CalibrationErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(ServerConfig{dir_.path() / "errors.db"});
    nlohmann::json exp = experiment_doc();
    const HttpReply r = post_json(port(), "/v1/experiments", exp);
    ASSERT_EQ(r.status, 201) << r.body;
    experiment_id_ = r.json()["id"].get<long long>();
  }
  int port() const { return server_->port(); }
  nlohmann::json request() const {
    return {{"experiment_id", experiment_id_},
            {"base", tiny_spec("base")},
            {"candidates", {"rolling_resistance"}},
            {"seeds", 2}};
  }
  // The request must fail with 422 and the pointer; nothing may be stored.
  void expect_rejected(const nlohmann::json& body, const std::string& pointer, const std::string& text = "") {
    const HttpReply r = post_json(port(), "/v1/calibrations", body);
    EXPECT_EQ(r.status, 422) << r.body;
    EXPECT_EQ(r.header("content-type"), "application/problem+json");
    EXPECT_TRUE(has_pointer(r.json(), pointer, text)) << "want " << pointer << " in " << r.body;
    EXPECT_EQ(http(port(), "GET", "/v1/calibrations").json()["items"].size(), 0u);
    EXPECT_EQ(http(port(), "GET", "/v1/jobs").json()["items"].size(), 0u);
  }
  TempDir dir_;
  std::unique_ptr<ServerProcess> server_;
  long long experiment_id_ = 0;
};

TEST_F(CalibrationErrors, UnknownExperiment) {
  nlohmann::json body = request();
  body["experiment_id"] = 999;
  expect_rejected(body, "/experiment_id", "no experiment 999");
}

TEST_F(CalibrationErrors, MissingOrMistypedExperimentId) {
  nlohmann::json body = request();
  body.erase("experiment_id");
  expect_rejected(body, "/experiment_id", "is required");
  body["experiment_id"] = "one";
  expect_rejected(body, "/experiment_id", "positive integer");
}

TEST_F(CalibrationErrors, InvalidBaseSpecCarriesTheValidatorsPointerUnderBase) {
  nlohmann::json body = request();
  body["base"]["run"]["end_time_s"] = -1.0;
  body["base"]["species"][0]["mass_kg"] = "heavy";
  expect_rejected(body, "/base/run/end_time_s", "must be > 0");
  expect_rejected(body, "/base/species/0/mass_kg");
  body.erase("base");
  expect_rejected(body, "/base", "is required");
}

TEST_F(CalibrationErrors, UnknownCandidateNamesItsIndex) {
  nlohmann::json body = request();
  body["candidates"] = {"rolling_resistance", "magnetism"};
  expect_rejected(body, "/candidates/1", "unknown candidate 'magnetism'");
}

TEST_F(CalibrationErrors, OptionsOutOfRange) {
  nlohmann::json body = request();
  body["seeds"] = 1;
  expect_rejected(body, "/seeds", "from 2 to 32");
  body = request();
  body["design_levels"] = 1;
  expect_rejected(body, "/design_levels");
  body = request();
  body["probe_multiples"] = {1.0, -2.0};
  expect_rejected(body, "/probe_multiples/1", "positive");
  body = request();
  body["default_noise"] = {{"quantile_m", 0.0}};
  expect_rejected(body, "/default_noise/quantile_m", "positive");
  body = request();
  body["colour"] = "red";
  expect_rejected(body, "/colour", "unknown member");
}

TEST_F(CalibrationErrors, HoldOutPointers) {
  nlohmann::json body = request();
  nlohmann::json bad_base = tiny_spec("holdout");
  bad_base["run"]["end_time_s"] = 0.0;
  body["holdouts"] = {{{"experiment_id", 12345}, {"base", bad_base}}};
  expect_rejected(body, "/holdouts/0/experiment_id", "no experiment 12345");
  expect_rejected(body, "/holdouts/0/base/run/end_time_s");
}

TEST_F(CalibrationErrors, JointPointers) {
  nlohmann::json body = request();
  body["joint"] = "experiment 2";
  expect_rejected(body, "/joint", "must be an array");
  body["joint"] = {{{"experiment_id", 12345}, {"base", tiny_spec("second")}, {"weight", 2}}};
  expect_rejected(body, "/joint/0/experiment_id", "no experiment 12345");
  expect_rejected(body, "/joint/0/weight", "unknown member");
  // A joint fit shares every candidate parameter: a second base that starts from another
  // grain-base friction is refused at its own pointer, naming the parameter.
  nlohmann::json other = tiny_spec("second");
  other["contact"]["flow_base"]["friction"] = 0.33;
  body["joint"] = {{{"experiment_id", experiment_id_}, {"base", tiny_spec("second")}},
                   {{"experiment_id", experiment_id_}, {"base", other}}};
  expect_rejected(body, "/joint/1/base", "base_friction");
  body["joint"] = nlohmann::json::array();
  for (int k = 0; k < 8; ++k) body["joint"].push_back({{"experiment_id", experiment_id_}, {"base", tiny_spec("x")}});
  expect_rejected(body, "/joint", "at most 7");
}

TEST_F(CalibrationErrors, MalformedBodiesAndUnknownIds) {
  EXPECT_EQ(http(port(), "POST", "/v1/calibrations", "{", {{"Content-Type", "application/json"}}).status, 400);
  EXPECT_EQ(http(port(), "POST", "/v1/calibrations", "{}", {{"Content-Type", "text/plain"}}).status, 415);
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations/7").status, 404);
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations/7/report").status, 404);
  EXPECT_EQ(http(port(), "POST", "/v1/calibrations/7:cancel").status, 404);
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations?status=done").status, 400);
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations").json()["items"].size(), 0u);
}

TEST_F(CalibrationErrors, IdempotencyKeyReplaysAndRefusesAnotherBody) {
  // The runner may start the calibration meanwhile; that does not matter here.
  const nlohmann::json body = request();
  const HttpReply first = post_json(port(), "/v1/calibrations", body, {{"Idempotency-Key", "cal-a"}});
  ASSERT_EQ(first.status, 202) << first.body;
  EXPECT_EQ(first.header("location"), "/v1/calibrations/" + std::to_string(first.json()["id"].get<long long>()));
  const HttpReply again = post_json(port(), "/v1/calibrations", body, {{"Idempotency-Key", "cal-a"}});
  EXPECT_EQ(again.status, 202);
  EXPECT_EQ(again.header("idempotent-replayed"), "true");
  EXPECT_EQ(again.json()["id"], first.json()["id"]);
  nlohmann::json other = body;
  other["seeds"] = 3;
  EXPECT_EQ(post_json(port(), "/v1/calibrations", other, {{"Idempotency-Key", "cal-a"}}).status, 422);
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations").json()["items"].size(), 1u);
  // Cancel it (queued or running) so the server has nothing left to do.
  const HttpReply cancel =
      http(port(), "POST", "/v1/calibrations/" + std::to_string(first.json()["id"].get<long long>()) + ":cancel");
  EXPECT_TRUE(cancel.status == 200 || cancel.status == 202) << cancel.body;
}

}  // namespace
}  // namespace scree::server::test
