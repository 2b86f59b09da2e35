#include "support/experiment_doc.hpp"

namespace scree::test {

nlohmann::json experiment_doc() {
  return {{"name", "phi_l 33 run 1"},
          {"lab", "test lab"},
          {"date", "2021-05-13"},
          {"flume",
           {{"width_m", 0.2},
            {"side_wall_height_m", 0.3},
            {"segments",
             {{{"length_m", 0.8}, {"angle_deg", 38.3}},
              {{"length_m", 0.6}, {"angle_deg", 17.5}},
              {{"length_m", 1.2}, {"angle_deg", 0.0}}}}}},
          {"species",
           {{{"name", "large"}, {"mass_kg", 1.0}, {"diameter_min_m", 0.04}, {"diameter_max_m", 0.06}},
            {{"name", "small"}, {"mass_kg", 2.0}, {"diameter_min_m", 0.015}, {"diameter_max_m", 0.025}}}},
          {"deposit",
           {{"x_m", {-1.5, -1.4, -1.3, -1.2}},
            {"cumulative_percent",
             {{"all", {5.0, 40.0, 80.0, 100.0}},
              {"large", {0.0, 30.0, 70.0, 100.0}},
              {"small", {8.0, 45.0, 85.0, 100.0}}}}}},
          {"runout_m", -1.15},
          {"notes", "synthetic test data"}};
}

}  // namespace scree::test
