#include "contact/pair_table.hpp"

#include <cmath>

namespace scree {

FieldErrors Material::validate(const std::string& pointer) const {
  FieldErrors errors;
  if (!(youngs_modulus_pa > 0.0) || !std::isfinite(youngs_modulus_pa))
    errors.push_back({pointer + "/youngs_modulus_pa", "must be a finite number > 0 Pa"});
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    errors.push_back({pointer + "/poisson_ratio", "must be in (-1, 0.5)"});
  return errors;
}

FieldErrors InteractionParameters::validate(const std::string& pointer) const {
  FieldErrors errors;
  if (!(friction >= 0.0) || !std::isfinite(friction))
    errors.push_back({pointer + "/friction", "must be a finite number >= 0"});
  if (!(rolling_friction >= 0.0) || !std::isfinite(rolling_friction))
    errors.push_back({pointer + "/rolling_friction", "must be a finite number >= 0"});
  if (!(restitution > 0.0 && restitution <= 1.0)) errors.push_back({pointer + "/restitution", "must be in (0, 1]"});
  if (!(cohesion_energy_density_j_m3 >= 0.0) || !std::isfinite(cohesion_energy_density_j_m3))
    errors.push_back({pointer + "/cohesion_energy_density_j_m3", "must be a finite number >= 0"});
  return errors;
}

PairTable::PairTable(const std::vector<Material>& materials,
                     const std::vector<std::vector<InteractionParameters>>& interactions, DampingModel damping_model)
    : count_(materials.size()), materials_(materials), table_(count_ * count_) {
  FieldErrors errors;
  if (materials.empty()) errors.push_back({"/materials", "at least one material is required"});
  for (std::size_t a = 0; a < count_; ++a)
    for (auto& e : materials[a].validate("/materials/" + std::to_string(a))) errors.push_back(e);
  if (interactions.size() != count_) {
    errors.push_back({"/interactions", "must have one row per material (" + std::to_string(count_) + ")"});
  } else {
    for (std::size_t a = 0; a < count_; ++a) {
      if (interactions[a].size() != count_) {
        errors.push_back({"/interactions/" + std::to_string(a),
                          "must have one entry per material (" + std::to_string(count_) + ")"});
        continue;
      }
      for (std::size_t b = a; b < count_; ++b) {
        for (auto& e : interactions[a][b].validate("/interactions/" + std::to_string(a) + "/" + std::to_string(b)))
          errors.push_back(e);
      }
    }
  }
  throw_if_any(std::move(errors));

  // The damping factor depends on the restitution alone: solve once per distinct value.
  std::vector<std::pair<double, double>> eta_of_e;
  auto damping_factor = [&](double e) {
    for (const auto& [known_e, eta] : eta_of_e)
      if (known_e == e) return eta;
    eta_of_e.emplace_back(e, hertz_damping_factor(e, damping_model));
    return eta_of_e.back().second;
  };
  for (std::size_t a = 0; a < count_; ++a) {
    for (std::size_t b = a; b < count_; ++b) {
      const Material& ma = materials[a];
      const Material& mb = materials[b];
      const InteractionParameters& ip = interactions[a][b];
      PairCoefficients c;
      c.effective_youngs_pa = 1.0 / ((1.0 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus_pa +
                                     (1.0 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus_pa);
      c.effective_shear_pa = 1.0 / (2.0 * (2.0 - ma.poisson_ratio) * (1.0 + ma.poisson_ratio) / ma.youngs_modulus_pa +
                                    2.0 * (2.0 - mb.poisson_ratio) * (1.0 + mb.poisson_ratio) / mb.youngs_modulus_pa);
      c.friction = ip.friction;
      c.rolling_friction = ip.rolling_friction;
      c.restitution = ip.restitution;
      c.cohesion_energy_density_j_m3 = ip.cohesion_energy_density_j_m3;
      c.damping_factor = damping_factor(ip.restitution);
      c.tangential_damping_ratio = std::sqrt(4.0 * c.effective_shear_pa / c.effective_youngs_pa);
      table_[a * count_ + b] = c;
      table_[b * count_ + a] = c;
    }
  }
}

}  // namespace scree
