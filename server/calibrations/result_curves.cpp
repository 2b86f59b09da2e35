#include "calibrations/result_curves.hpp"

#include <stdexcept>

namespace scree::server {

calibrate::DepositCurves deposit_curves_from_result(const nlohmann::json& result) {
  const auto deposit = result.find("deposit");
  if (deposit == result.end() || !deposit->is_object() || !deposit->contains("bin_edges_m"))
    throw std::runtime_error("the result has no deposit profile");
  calibrate::DepositCurves out;
  for (const auto& x : deposit->at("bin_edges_m")) out.x_m.push_back(x.get<double>());
  if (out.x_m.size() < 2) throw std::runtime_error("the result's deposit has fewer than two bin edges");
  if (const auto cum = deposit->find("cumulative_percent"); cum != deposit->end() && cum->is_object()) {
    for (const auto& [name, values] : cum->items()) {
      if (!values.is_array() || values.empty()) continue;
      std::vector<double> curve = {0.0};
      for (const auto& v : values) curve.push_back(v.is_number() ? v.get<double>() : 0.0);
      if (curve.size() != out.x_m.size()) throw std::runtime_error("deposit curve '" + name + "' does not match the bins");
      out.cumulative_percent[name] = std::move(curve);
    }
  }
  const auto runout = result.find("runout");
  if (runout != result.end() && runout->is_object() && runout->contains("front_x_m") && (*runout)["front_x_m"].is_number())
    out.runout_m = (*runout)["front_x_m"].get<double>();
  else
    out.runout_m = out.x_m.front();
  return out;
}

}  // namespace scree::server
