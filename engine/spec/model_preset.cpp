#include "spec/model_preset.hpp"

#include <string>

namespace scree {
namespace {

std::string* slot(JobSpec& spec, const std::string& section, const std::string& field) {
  if (section == "run" && field == "integrator") return &spec.run.integrator;
  if (field == "damping") return &spec.contact.damping;
  if (field == "tangential_coulomb") return &spec.contact.tangential_coulomb;
  if (field == "history_projection") return &spec.contact.history_projection;
  if (field == "rolling_model") return &spec.contact.rolling_model;
  return nullptr;
}

const nlohmann::json* given(const nlohmann::json& doc, const char* section, const char* field) {
  if (!doc.is_object()) return nullptr;
  const auto s = doc.find(section);
  if (s == doc.end() || !s->is_object()) return nullptr;
  const auto f = s->find(field);
  return f == s->end() ? nullptr : &*f;
}

}  // namespace

void apply_model_preset(const nlohmann::json& doc, JobSpec& spec, FieldErrors& errors) {
  if (spec.contact.preset != "liggghts-3.8") return;
  static constexpr struct {
    const char* section;
    const char* field;
    const char* value;
  } kLiggghts38[] = {{"contact", "damping", "liggghts"},
                     {"contact", "tangential_coulomb", "spring_only"},
                     {"contact", "history_projection", "liggghts"},
                     {"contact", "rolling_model", "epsd2"},
                     {"run", "integrator", "velocity_verlet"}};
  for (const auto& f : kLiggghts38) {
    const nlohmann::json* explicit_value = given(doc, f.section, f.field);
    if (explicit_value != nullptr && explicit_value->is_string() && explicit_value->get<std::string>() != f.value) {
      errors.push_back({std::string("/") + f.section + "/" + f.field,
                        "\"" + explicit_value->get<std::string>() +
                            "\" conflicts with contact.preset \"liggghts-3.8\", which sets \"" + f.value +
                            "\" (leave the field out, or drop the preset)"});
      continue;
    }
    *slot(spec, f.section, f.field) = f.value;
  }
}

}  // namespace scree
