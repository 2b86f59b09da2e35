// schemas/job.schema.json and the C++ side cannot drift: the same fields, the same defaults, and
// every constraint the schema states (types, ranges, enums, patterns, required, no unknown keys)
// is also enforced by parse_job_spec at the same pointer.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "spec/job_spec_json.hpp"
#include "spec_test_docs.hpp"

namespace scree {
namespace {

using nlohmann::json;

json schema() { return json::parse(job_schema_text()); }

// One property or array-items schema, with its place in a document.
struct SchemaField {
  std::string pointer;  // in a document, array items at index 0
  std::string pattern;  // array items as "*"
  json node;            // the field's schema
  json parent;          // the schema of the enclosing object (for "required")
  bool is_item = false;
};

void collect(const json& node, const std::string& pointer, const std::string& pattern, std::vector<SchemaField>& out) {
  if (node.contains("properties")) {
    for (const auto& [key, sub] : node["properties"].items()) {
      out.push_back({pointer + "/" + key, pattern + "/" + key, sub, node, false});
      collect(sub, pointer + "/" + key, pattern + "/" + key, out);
    }
  }
  if (node.contains("items")) {
    out.push_back({pointer + "/0", pattern + "/*", node["items"], node, true});
    collect(node["items"], pointer + "/0", pattern + "/*", out);
  }
}

std::vector<SchemaField> schema_fields() {
  std::vector<SchemaField> fields;
  const json root = schema();
  fields.push_back({"", "", root, json::object(), false});
  collect(root, "", "", fields);
  return fields;
}

// Paths of a document: object keys, and the fields of array elements that are objects (as "*").
void document_paths(const json& value, const std::string& pattern, std::set<std::string>& out) {
  if (value.is_object()) {
    for (const auto& [key, sub] : value.items()) {
      out.insert(pattern + "/" + key);
      document_paths(sub, pattern + "/" + key, out);
    }
  } else if (value.is_array() && !value.empty() && value[0].is_object()) {
    out.insert(pattern + "/*");
    for (const auto& element : value) document_paths(element, pattern + "/*", out);
  }
}

bool rejected_at(const json& doc, const std::string& pointer) {
  const ParseResult result = parse_job_spec(doc);
  return !result.spec.has_value() && test::has_error_at(result.errors, pointer);
}

TEST(JobSchema, EmbeddedTextIsTheSchemaFile) {
  std::ifstream file(SCREE_JOB_SCHEMA_PATH);
  ASSERT_TRUE(file.good()) << SCREE_JOB_SCHEMA_PATH;
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(job_schema_text(), text.str());
  EXPECT_EQ(schema()["$schema"], "https://json-schema.org/draft/2020-12/schema");
}

TEST(JobSchema, EveryFieldIsDocumentedAndObjectsAreClosed) {
  for (const auto& f : schema_fields()) {
    EXPECT_TRUE(f.node.contains("description")) << f.pattern;
    if (f.node.value("type", "") == "object") {
      EXPECT_EQ(f.node.value("additionalProperties", true), false) << f.pattern;
    }
  }
}

TEST(JobSchema, FieldsMatchToJsonBothWays) {
  std::set<std::string> from_schema;
  for (const auto& f : schema_fields()) {
    // Items of scalar arrays (tags, stations) are not fields of their own.
    if (f.pattern.empty() || (f.is_item && f.node.value("type", "") != "object")) continue;
    from_schema.insert(f.pattern);
  }
  // The flume's sections and the repose section never share a document: both full specs together.
  std::set<std::string> from_cpp;
  document_paths(to_json(test::full_spec()), "", from_cpp);
  document_paths(to_json(test::full_repose_spec()), "", from_cpp);
  for (const auto& p : from_schema) EXPECT_TRUE(from_cpp.count(p)) << p << " is in the schema but not in to_json";
  for (const auto& p : from_cpp) EXPECT_TRUE(from_schema.count(p)) << p << " is in to_json but not in the schema";
  EXPECT_GE(from_schema.size(), 50u);
}

TEST(JobSchema, DefaultsAreThoseOfTheStructs) {
  const ParseResult minimal = parse_job_spec(test::minimal_doc());
  ASSERT_TRUE(minimal.spec.has_value());
  const json doc = to_json(*minimal.spec);
  const ParseResult minimal_repose = parse_job_spec(test::minimal_repose_doc());
  ASSERT_TRUE(minimal_repose.spec.has_value()) << format_field_errors(minimal_repose.errors);
  const json repose_doc = to_json(*minimal_repose.spec);
  // The default segments have their own angles; a segment's own defaults show on a bare segment.
  json bare_segment = test::minimal_doc();
  bare_segment["flume"]["segments"] = json::parse(R"([{"length_m": 3.0}])");
  const ParseResult with_bare_segment = parse_job_spec(bare_segment);
  ASSERT_TRUE(with_bare_segment.spec.has_value());
  const json segment_doc = to_json(*with_bare_segment.spec);
  // A mesh's own defaults show on a bare mesh.
  json bare_mesh = test::minimal_doc();
  bare_mesh["flume"]["meshes"] =
      json::parse(R"([{"vertices_m": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]}])");
  const ParseResult with_bare_mesh = parse_job_spec(bare_mesh);
  ASSERT_TRUE(with_bare_mesh.spec.has_value()) << format_field_errors(with_bare_mesh.errors);
  const json mesh_doc = to_json(*with_bare_mesh.spec);
  // The hazard fields' defaults show when they are asked for with no settings (but a CRS code).
  json bare_fields = test::minimal_doc();
  bare_fields["observables"]["hazard_fields"] = {{"crs", {{"epsg", 2056}}}};
  const ParseResult with_bare_fields = parse_job_spec(bare_fields);
  ASSERT_TRUE(with_bare_fields.spec.has_value()) << format_field_errors(with_bare_fields.errors);
  const json fields_doc = to_json(*with_bare_fields.spec);
  // Optional fields without a fixed default: conditional on the distribution, or inherited (a
  // species' material from the job's, a mesh's contact from flow_wall), or numbered; the meshes
  // list is left out of to_json when empty (older specs keep their canonical form).
  const std::set<std::string> no_fixed_default = {"/species/*/diameter_min_m",
                                                  "/flume/meshes",
                                                  "/species/*/diameter_max_m",
                                                  "/species/*/material/youngs_modulus_pa",
                                                  "/species/*/material/poisson_ratio",
                                                  "/flume/meshes/*/name",
                                                  "/flume/meshes/*/motion_end_s",
                                                  "/flume/meshes/*/removal_time_s",
                                                  "/flume/meshes/*/contact/friction",
                                                  "/flume/meshes/*/contact/rolling_friction",
                                                  "/flume/meshes/*/contact/restitution",
                                                  "/flume/meshes/*/contact/cohesion_energy_density_j_m3",
                                                  "/observables/hazard_fields",
                                                  "/observables/hazard_fields/extent_m",
                                                  "/flume/walls",
                                                  "/species/*/shape/clump",
                                                  "/species/*/shape/spheres"};
  // Fields to_json writes only when given (older specs keep their canonical form, and so the
  // hashes of every cache); omitted, a rule picks the value (rayleigh_fraction: the integrator's
  // own), so the schema names no fixed default.
  const std::set<std::string> omitted_when_automatic = {"/run/rayleigh_fraction"};
  int compared = 0;
  for (const auto& f : schema_fields()) {
    if (f.is_item || f.pattern.empty()) continue;
    if (omitted_when_automatic.count(f.pattern)) {
      EXPECT_FALSE(doc.contains(json::json_pointer(f.pointer))) << f.pattern;
      EXPECT_FALSE(f.node.contains("default")) << f.pattern;
      ++compared;
      continue;
    }
    if (f.node.contains("default")) {
      const json& d = f.pattern.rfind("/flume/segments/*/", 0) == 0            ? segment_doc
                      : f.pattern.rfind("/flume/meshes/*/", 0) == 0            ? mesh_doc
                      : f.pattern.rfind("/observables/hazard_fields/", 0) == 0 ? fields_doc
                      : f.pattern.rfind("/repose", 0) == 0                     ? repose_doc
                                                                               : doc;
      ASSERT_TRUE(d.contains(json::json_pointer(f.pointer))) << f.pattern;
      EXPECT_EQ(d.at(json::json_pointer(f.pointer)), f.node["default"]) << f.pattern;
      ++compared;
      continue;
    }
    const std::string key = f.pointer.substr(f.pointer.rfind('/') + 1);
    const json required = f.parent.value("required", json::array());
    const bool is_required = std::find(required.begin(), required.end(), key) != required.end();
    EXPECT_TRUE(is_required || f.node.value("type", "") == "object" || no_fixed_default.count(f.pattern))
        << f.pattern << " is optional but has no default";
  }
  EXPECT_GE(compared, 45);
}

// A value of the wrong JSON type for a schema "type".
json wrong_type(const std::string& type) { return type == "number" || type == "integer" ? json("x") : json(1); }

// The valid full document that holds a field: the repose spec for the repose section, else the flume's.
json valid_doc_for(const std::string& pointer) {
  return to_json(pointer.rfind("/repose", 0) == 0 ? test::full_repose_spec() : test::full_spec());
}

TEST(JobSchema, EveryConstraintIsEnforcedAtItsPointer) {
  for (const JobSpec& spec : {test::full_spec(), test::full_repose_spec()}) {
    const ParseResult parsed = parse_job_spec(to_json(spec));
    ASSERT_TRUE(parsed.spec.has_value()) << format_field_errors(parsed.errors);
  }
  int checked = 0;
  auto expect_rejected = [&](const std::string& pointer, const json& value, const std::string& what) {
    json doc = valid_doc_for(pointer);
    if (pointer.empty()) {
      doc = value;
    } else {
      doc[json::json_pointer(pointer)] = value;
    }
    EXPECT_TRUE(rejected_at(doc, pointer)) << what << " at " << pointer << " = " << value.dump();
    ++checked;
  };
  for (const auto& f : schema_fields()) {
    const json& n = f.node;
    if (n.contains("type")) expect_rejected(f.pointer, wrong_type(n["type"]), "type");
    if (n.contains("minimum")) expect_rejected(f.pointer, n["minimum"].get<double>() - 1.0, "minimum");
    if (n.contains("exclusiveMinimum")) expect_rejected(f.pointer, n["exclusiveMinimum"], "exclusiveMinimum");
    if (n.contains("maximum")) expect_rejected(f.pointer, n["maximum"].get<double>() + 1.0, "maximum");
    if (n.contains("exclusiveMaximum")) expect_rejected(f.pointer, n["exclusiveMaximum"], "exclusiveMaximum");
    if (n.contains("enum")) expect_rejected(f.pointer, "not-an-option", "enum");
    if (n.contains("pattern")) expect_rejected(f.pointer, "has space", "pattern");
    if (n.value("minLength", 0) == 1) expect_rejected(f.pointer, "", "minLength");
    if (n.value("minItems", 0) == 1) expect_rejected(f.pointer, json::array(), "minItems");
    if (n.value("additionalProperties", true) == false) {
      json doc = valid_doc_for(f.pointer);
      doc[json::json_pointer(f.pointer + "/not_a_field")] = 1;
      EXPECT_TRUE(rejected_at(doc, f.pointer + "/not_a_field")) << "unknown key in " << f.pattern;
      ++checked;
    }
    for (const auto& key : n.value("required", json::array())) {
      json doc = valid_doc_for(f.pointer);
      doc.at(json::json_pointer(f.pointer)).erase(key.get<std::string>());
      EXPECT_TRUE(rejected_at(doc, f.pointer + "/" + key.get<std::string>())) << "required " << key;
      ++checked;
    }
  }
  EXPECT_GE(checked, 130);
}

// The other side of each constraint: the values the schema allows at its edges (inclusive
// bounds, every enum option) are not blamed on the field (cross-field rules may still object
// elsewhere, e.g. a class fraction of 0 breaks the fraction sum).
TEST(JobSchema, EdgeValuesTheSchemaAllowsAreAccepted) {
  int checked = 0;
  auto expect_not_blamed = [&](const std::string& pointer, const json& value, const std::string& what) {
    json doc = valid_doc_for(pointer);
    doc[json::json_pointer(pointer)] = value;
    const ParseResult result = parse_job_spec(doc);
    EXPECT_FALSE(test::has_error_at(result.errors, pointer))
        << what << " at " << pointer << " = " << value.dump() << "\n"
        << format_field_errors(result.errors);
    ++checked;
  };
  for (const auto& f : schema_fields()) {
    const json& n = f.node;
    if (n.contains("minimum")) expect_not_blamed(f.pointer, n["minimum"], "minimum");
    if (n.contains("maximum")) expect_not_blamed(f.pointer, n["maximum"], "maximum");
    for (const auto& option : n.value("enum", json::array())) expect_not_blamed(f.pointer, option, "enum");
  }
  EXPECT_GE(checked, 35);
}

// The schema states which sections belong to which scenario (if/then/else at its root); the
// parser rejects the same documents at the section's pointer.
TEST(JobSchema, EachScenarioRejectsTheOthersSections) {
  const json root = schema();
  EXPECT_EQ(root["if"]["properties"]["scenario"]["const"], "repose");
  EXPECT_EQ(root["then"]["properties"]["flume"], false);
  EXPECT_EQ(root["then"]["properties"]["observables"], false);
  EXPECT_EQ(root["else"]["properties"]["repose"], false);
  json repose_with_flume = to_json(test::full_repose_spec());
  repose_with_flume["flume"] = json::object();
  EXPECT_TRUE(rejected_at(repose_with_flume, "/flume"));
  json repose_with_observables = to_json(test::full_repose_spec());
  repose_with_observables["observables"] = json::object();
  EXPECT_TRUE(rejected_at(repose_with_observables, "/observables"));
  json flume_with_repose = to_json(test::full_spec());
  flume_with_repose["repose"] = json::object();
  EXPECT_TRUE(rejected_at(flume_with_repose, "/repose"));
}

}  // namespace
}  // namespace scree
