#include "support/reduced_flume.hpp"

namespace scree::test {

nlohmann::json reduced_flume_spec(double end_time_s, double grain_mass_kg) {
  nlohmann::json spec = nlohmann::json::parse(R"({
    "name": "reduced-flume",
    "flume": {"width_m": 0.1, "side_wall_height_m": 0.12,
              "segments": [{"length_m": 0.3, "angle_deg": 32}, {"length_m": 1.0, "angle_deg": 0}],
              "tank": {"length_m": 0.1, "wall_height_m": 0.2}, "base": {"kind": "flat"}},
    "material": {"youngs_modulus_pa": 5e6, "poisson_ratio": 0.25},
    "species": [{"name": "grains", "mass_kg": 0.5, "diameter_min_m": 0.012, "diameter_max_m": 0.016}],
    "contact": {"rolling_model": "none", "flow_base": {"friction": 0.45}},
    "run": {"end_time_s": 1.2, "output_interval_s": 0.25, "settle_max_time_s": 0.25,
            "at_rest": {"max_speed_m_s": 0.03, "hold_s": 0.1, "min_time_s": 0.3}},
    "observables": {"deposit_bin_width_m": 0.025}
  })");
  spec["run"]["end_time_s"] = end_time_s;
  spec["species"][0]["mass_kg"] = grain_mass_kg;
  return spec;
}

}  // namespace scree::test
