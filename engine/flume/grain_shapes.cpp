#include "flume/grain_shapes.hpp"

#include <cmath>
#include <numbers>

namespace scree {

Quaternion random_orientation(Rng& rng) {
  const double u1 = rng.uniform01(), u2 = rng.uniform01(), u3 = rng.uniform01();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double two_pi = 2.0 * std::numbers::pi;
  return Quaternion(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
                    b * std::sin(two_pi * u3));
}

GrainShapes::GrainShapes(const std::vector<SpeciesSpec>& species) {
  FieldErrors errors;
  for (std::size_t k = 0; k < species.size(); ++k) {
    volume_factors_.push_back(kSphereVolumeFactor);
    clumps_.emplace_back();
    const std::optional<GrainShapeSpec>& spec = species[k].shape;
    if (!spec) continue;
    const std::string at = "/species/" + std::to_string(k) + "/shape";
    ClumpShape shape;
    if (!spec->clump.empty()) {
      shape = clump_library_shape(spec->clump, at + "/clump");
    } else {
      shape = clump_shape_of(spec->spheres);
      const FieldErrors found = validate_clump_shape(shape, at);
      if (!found.empty()) {
        errors.insert(errors.end(), found.begin(), found.end());
        continue;
      }
    }
    UnitClump unit;
    unit.shape = scaled_to_sieve_diameter(shape, 1.0);
    unit.props = clump_mass_properties(unit.shape);
    for (std::size_t m = 0; m < unit.shape.size(); ++m)
      unit.enclosing_radius_m =
          std::max(unit.enclosing_radius_m, unit.props.member_offset_m[m].norm() + unit.shape.radius_m[m]);
    volume_factors_.back() = unit.props.volume_m3;
    clumps_.back() = std::move(unit);
  }
  throw_if_any(std::move(errors));
}

bool GrainShapes::any_clumps() const {
  for (const auto& c : clumps_)
    if (c) return true;
  return false;
}

std::vector<GeneratedGrain> GrainShapes::enclosing(const std::vector<GeneratedGrain>& grains) const {
  std::vector<GeneratedGrain> out = grains;
  for (GeneratedGrain& g : out)
    if (const auto& c = clumps_[g.species]) g.diameter_m *= 2.0 * c->enclosing_radius_m;
  return out;
}

std::vector<RigidBodyInit> GrainShapes::add_to_store(const std::vector<GeneratedGrain>& grains,
                                                     const std::vector<Vec3>& centres,
                                                     const std::vector<SpeciesSpec>& species, Rng& rng,
                                                     ParticleStore& store, double& mass_kg) const {
  std::vector<RigidBodyInit> bodies;
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const GeneratedGrain& grain = grains[g];
    const SpeciesSpec& s = species[grain.species];
    const std::optional<UnitClump>& unit = clumps_[grain.species];
    if (!unit) {
      store.add(grain_particle(grain, centres[g], species));
      mass_kg += sphere_mass_kg(grain.diameter_m, s.density_kg_m3);
      continue;
    }
    // The unit clump scaled to the grain's sieve size d: lengths x d, volume x d^3, moments x d^5.
    const double d = grain.diameter_m;
    ClumpShape shape = unit->shape;
    for (Vec3& c : shape.center_m) c *= d;
    for (double& r : shape.radius_m) r *= d;
    ClumpMassProperties props = unit->props;
    props.volume_m3 *= d * d * d;
    props.center_of_mass_m *= d;
    props.principal_moments_m5 *= d * d * d * d * d;
    for (Vec3& b : props.member_offset_m) b *= d;
    ClumpPose pose;
    pose.center_of_mass_m = centres[g];
    pose.orientation = random_orientation(rng);
    ClumpPlacement placement = place_clump(shape, props, s.density_kg_m3, pose, grain.species, grain.species);
    placement.body.grain_radius_m = 0.5 * d;
    for (const ParticleInit& p : placement.members) placement.body.member_ids.push_back(store.add(p));
    mass_kg += placement.body.mass_kg;
    bodies.push_back(std::move(placement.body));
  }
  return bodies;
}

}  // namespace scree
