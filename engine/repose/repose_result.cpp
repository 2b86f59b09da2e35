#include "repose/repose_result.hpp"

namespace scree::repose {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json sectors_json(const HeapAngle& a) {
  json sectors = json::array();
  for (const SectorFit& s : a.sectors)
    sectors.push_back({{"angle_deg", optional_number(s.angle_deg)},
                       {"slope", s.slope},
                       {"intercept_m", s.intercept_m},
                       {"flank_start_m", s.flank_start_m},
                       {"flank_end_m", s.flank_end_m},
                       {"points", s.points}});
  return sectors;
}

json series_json(const ReposeSeries& s) {
  json bottom = json::array();
  for (const std::optional<double>& b : s.cylinder_bottom_m) bottom.push_back(optional_number(b));
  return {{"t_s", s.t_s},
          {"kinetic_energy_mean_j", s.kinetic_energy_mean_j},
          {"coordination_number", s.coordination_number},
          {"coordination_number_all", s.coordination_number_all},
          {"cylinder_bottom_m", bottom}};
}

json stats_json(const ReposeStats& s) {
  return {{"grains", s.grains},
          {"grain_mass_kg", s.grain_mass_kg},
          {"grains_on_plate", s.grains_on_plate},
          {"grains_lost", s.grains_lost},
          {"lost_mass_kg", s.lost_mass_kg},
          {"base_particles", s.base_particles},
          {"steps", s.steps},
          {"time_step_s", s.time_step_s},
          {"wall_s", s.wall_s},
          {"particle_steps_per_s", s.particle_steps_per_s},
          {"settle_time_s", s.settle_time_s},
          {"settle_at_rest", s.settle_at_rest},
          {"lift_time_s", s.lift_time_s},
          {"simulated_time_s", s.simulated_time_s},
          {"threads", s.threads},
          {"ended_by", std::string(to_string(s.ended_by))},
          {"final_quantile_speed_m_s", s.final_quantile_speed_m_s},
          {"final_max_speed_m_s", s.final_max_speed_m_s},
          {"final_kinetic_energy_mean_j", s.final_kinetic_energy_mean_j}};
}

}  // namespace

nlohmann::json to_json(const ReposeResult& r) {
  json sector_angles = json::array();
  std::size_t fitted = 0;
  for (const SectorFit& s : r.angle.sectors) {
    sector_angles.push_back(optional_number(s.angle_deg));
    fitted += s.angle_deg ? 1 : 0;
  }
  return {{"scenario", "repose"},
          {"angle_deg", optional_number(r.angle.angle_deg)},
          {"angle_sectors_deg", sector_angles},
          {"angle_std_deg", optional_number(r.angle.angle_std_deg)},
          {"heap_height_m", r.angle.heap_height_m},
          {"heap_radius_m", optional_number(r.angle.heap_radius_m)},
          {"profile", {{"r_m", r.angle.profile_r_m}, {"height_m", r.angle.profile_height_m}}},
          {"fit",
           {{"sectors", r.angle.sectors.size()},
            {"sectors_fitted", fitted},
            {"bin_width_m", r.angle.bin_width_m},
            {"flank_low_m", r.angle.flank_low_m},
            {"flank_high_m", r.angle.flank_high_m},
            {"sector_fits", sectors_json(r.angle)}}},
          {"geometry",
           {{"cylinder_diameter_m", r.geometry.cylinder_diameter_m},
            {"cylinder_height_m", r.geometry.cylinder_height_m},
            {"cylinder_sides", r.geometry.cylinder_sides},
            {"plate_diameter_m", r.geometry.plate_diameter_m},
            {"plate_surface_m", r.geometry.plate_surface_m},
            {"fill_top_m", r.geometry.fill_top_m},
            {"mean_grain_diameter_m", r.mean_diameter_m}}},
          {"species", r.species_names},
          {"series", series_json(r.series)},
          {"stats", stats_json(r.stats)},
          {"spec", r.spec},
          {"seed", r.seed},
          {"version", r.version}};
}

}  // namespace scree::repose
