// The lifted-cylinder scene: the loose fill stays inside the cylinder's circle without overlaps,
// the plate's spheres lie inside the plate, the prism has its faces where the spec says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "repose/repose_scene.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::repose {
namespace {

JobSpec small_spec(const char* repose_json = "{}") {
  nlohmann::json doc = nlohmann::json::parse(R"({"scenario": "repose", "material": {"youngs_modulus_pa": 1e7},
    "species": [{"name": "small", "mass_kg": 1.0, "diameter_min_m": 0.01, "diameter_max_m": 0.02}]})");
  doc["repose"] = nlohmann::json::parse(repose_json);
  const ParseResult parsed = parse_job_spec(doc);
  if (!parsed.spec) throw InvalidInput(parsed.errors);
  return *parsed.spec;
}

TEST(ReposeScene, TheFillStaysInsideTheCylindersCircleWithoutOverlaps) {
  const ReposeScene scene = build_repose_scene(small_spec(R"({"cylinder_diameter_m": 0.1})"));
  const ParticleStore& p = scene.simulation.particles();
  ASSERT_GT(p.moving_count(), 100u);
  EXPECT_EQ(scene.grains, p.moving_count());
  const double plate_surface = scene.geometry.plate_surface_m;
  EXPECT_EQ(plate_surface, 0.01);
  for (std::size_t i = 0; i < p.moving_count(); ++i) {
    const Vec3& x = p.position_m()[i];
    const double r = p.radius_m()[i];
    EXPECT_LE(std::hypot(x.x(), x.y()) + r, 0.05 + 1e-12) << i;
    EXPECT_GE(x.z() - r, plate_surface - 1e-12) << i;
    for (std::size_t j = i + 1; j < p.moving_count(); ++j)
      EXPECT_GE((x - p.position_m()[j]).norm(), r + p.radius_m()[j] - 1e-12) << i << " " << j;
  }
  // The automatic height: one largest grain above the loose fill.
  EXPECT_NEAR(scene.geometry.cylinder_height_m, scene.geometry.fill_top_m + 0.02, 1e-12);
}

TEST(ReposeScene, ThePrismStandsOnThePlateAndReachesItsHeight) {
  const ReposeScene scene = build_repose_scene(small_spec(R"({"cylinder_diameter_m": 0.1, "cylinder_sides": 16,
      "cylinder_height_m": 0.3})"));
  const ReposeGeometry& g = scene.geometry;
  ASSERT_EQ(g.cylinder_walls.size(), 16u);
  EXPECT_EQ(scene.simulation.walls().size(), 16u);  // a particle plate has no wall of its own
  for (const std::size_t w : g.cylinder_walls) {
    const Wall& wall = scene.simulation.walls()[w];
    EXPECT_NEAR(wall.aabb_min().z(), 0.0, 1e-12);
    EXPECT_NEAR(wall.aabb_max().z(), 0.01 + 0.3, 1e-12);
    // Each face's middle touches the inscribed circle.
    const Vec3 mid = 0.25 * (wall.vertex(0) + wall.vertex(1) + wall.vertex(2) + wall.vertex(3));
    EXPECT_NEAR(std::hypot(mid.x(), mid.y()), 0.05, 1e-12);
  }
}

TEST(ReposeScene, ThePlatesSpheresArePackedInsideThePlate) {
  const std::vector<ParticleInit> lattice = plate_lattice(0.3, 0.01, 2, 2650.0);
  // Triangular close packing: one sphere per d^2 sqrt(3) / 2 of the disc its centres may occupy
  // (radius R - d/2).
  const double expected = std::numbers::pi * 0.145 * 0.145 / (0.01 * 0.01 * std::sqrt(3.0) / 2.0);
  EXPECT_NEAR(static_cast<double>(lattice.size()), expected, 0.02 * expected);
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    const Vec3& x = lattice[i].position_m;
    EXPECT_TRUE(lattice[i].fixed);
    EXPECT_EQ(lattice[i].material, 2);
    EXPECT_LE(std::hypot(x.x(), x.y()) + 0.005, 0.15 + 1e-12);
    EXPECT_DOUBLE_EQ(x.z(), 0.005);
    for (std::size_t j = i + 1; j < lattice.size(); ++j) EXPECT_GE((x - lattice[j].position_m).norm(), 0.01 - 1e-12);
  }
}

TEST(ReposeScene, AFlatPlateIsOneWallOfThePlatesMaterial) {
  const ReposeScene scene = build_repose_scene(small_spec(R"({"cylinder_diameter_m": 0.1, "base": {"kind": "flat"}})"));
  EXPECT_EQ(scene.simulation.particles().fixed_count(), 0u);
  EXPECT_EQ(scene.geometry.plate_surface_m, 0.0);
  ASSERT_EQ(scene.simulation.walls().size(), 25u);
  EXPECT_EQ(scene.simulation.walls()[0].material(), 1);                 // species_count: the plate
  EXPECT_EQ(scene.simulation.walls()[1].material(), 2);                 // species_count + 1: the cylinder
  EXPECT_NEAR(scene.simulation.walls()[0].aabb_max().x(), 0.2, 1e-12);  // 4 x the cylinder
}

TEST(ReposeScene, ACylinderLowerThanTheLooseFillIsAnErrorAtItsHeight) {
  try {
    build_repose_scene(small_spec(R"({"cylinder_diameter_m": 0.05, "cylinder_height_m": 0.05})"));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].pointer, "/repose/cylinder_height_m");
    EXPECT_NE(e.errors()[0].message.find("the cylinder must be at least that tall"), std::string::npos);
  }
}

TEST(ReposeScene, TheSeedDecidesTheFill) {
  JobSpec a = small_spec(R"({"cylinder_diameter_m": 0.1})");
  JobSpec b = a;
  b.run.seed = 2;
  const ReposeScene sa = build_repose_scene(a), sa2 = build_repose_scene(a), sb = build_repose_scene(b);
  const auto xa = sa.simulation.particles().position_m(), xa2 = sa2.simulation.particles().position_m();
  ASSERT_EQ(xa.size(), xa2.size());
  for (std::size_t i = 0; i < xa.size(); ++i) EXPECT_EQ(xa[i], xa2[i]);
  EXPECT_NE(sa.simulation.particles().position_m()[0], sb.simulation.particles().position_m()[0]);
}

}  // namespace
}  // namespace scree::repose
