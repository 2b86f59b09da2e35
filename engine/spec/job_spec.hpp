#pragma once
// The job spec: one document that fully describes a debris-flow run (schemas/job.schema.json).
// These structs are the validated, defaults-filled form; parse_job_spec() in job_spec_json.hpp
// builds them from JSON. Defaults reproduce the source paper's setup (see docs/job-spec.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/clump_library.hpp"
#include "integrate/rayleigh_time.hpp"

namespace scree {

struct TankSpec {
  double length_m = 0.5;       // along the tank floor, from back wall to gate
  double wall_height_m = 1.0;  // height of the vertical back wall and gate, measured vertically from the floor
  // "continue_slope": the floor continues the first segment upstream (default);
  // "horizontal": a horizontal floor ending at the top of the first segment.
  std::string floor = "continue_slope";
  double gate_open_time_s = 0.0;  // the gate is removed at this time (t = 0: after settling)

  bool operator==(const TankSpec&) const = default;
};

struct SegmentSpec {
  double length_m = 0.0;   // along the bed
  double angle_deg = 0.0;  // inclination below horizontal, downstream; 0 for the runout channel

  bool operator==(const SegmentSpec&) const = default;
};

struct BaseSpec {
  std::string kind = "particles";  // "particles" (fixed spheres, triangular close packing) or "flat"
  double diameter_m = 0.01;        // base sphere diameter (kind "particles")

  bool operator==(const BaseSpec&) const = default;
};

struct InteractionSpec {
  double friction = 0.5;
  double rolling_friction = 0.2;
  double restitution = 0.2;
  // Cohesion sjkr energy density k (J/m^3): attractive F = k A while touching; 0 = off.
  double cohesion_energy_density_j_m3 = 0.0;

  bool operator==(const InteractionSpec&) const = default;
};
// A grain-mesh contact's parameters; each omitted member is contact.flow_wall's.
struct MeshContactSpec {
  std::optional<double> friction, rolling_friction, restitution, cohesion_energy_density_j_m3;

  bool operator==(const MeshContactSpec&) const = default;
};

// A triangle-mesh wall in the flume's frame (docs/flume-geometry.md: x along the runout channel
// from its start, y across, z up): a terrain patch, an obstacle, a barrier or a measuring plate.
// Vertices and faces inline; scree-sim reads a "file" (STL, OBJ) into them before the spec is
// parsed (spec/mesh_files.hpp). The faces of one mesh are one connected surface: a grain on a
// shared edge or corner feels one contact.
struct MeshSpec {
  std::string name;
  std::string role = "obstacle";  // "terrain", "obstacle", "barrier" or "plate": a label for outputs
  std::vector<std::array<double, 3>> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices from 0; normal (b - a) x (c - a)
  MeshContactSpec contact;
  // Rigid motion on the flow clock (t = 0 when settling ends, as tank.gate_open_time_s): the mesh
  // translates at velocity_m_s from motion_start_s until motion_end_s (absent: to the end of the
  // run); removal_time_s takes it away (a barrier pulled out; absent: never). Static while settling.
  std::array<double, 3> velocity_m_s{0.0, 0.0, 0.0};
  double motion_start_s = 0.0;
  std::optional<double> motion_end_s;
  std::optional<double> removal_time_s;
  // A rough base of fixed spheres of this diameter (m) laid on the mesh's faces, on the side of
  // their normals, as on the flume's bed (geometry/mesh_base.hpp); static meshes only. Empty: none.
  std::optional<double> base_diameter_m;

  bool operator==(const MeshSpec&) const = default;
};

// The total area of a mesh's faces (m²); its vertex indices must be in range.
double mesh_area_m2(const MeshSpec& mesh);

// Where the grains start instead of the tank (docs/geometry.md, "A release area"): a simple polygon
// in plan view, world x, y (m), at least 3 vertices, either winding. The grains are dropped into the
// prism over it, settle onto whatever lies under it (a terrain mesh, the bed) inside a temporary
// fence along its edges, and the fence is removed at tank.gate_open_time_s (as the gate would be).
struct ReleaseSpec {
  std::vector<std::array<double, 2>> polygon_m;

  bool operator==(const ReleaseSpec&) const = default;
};

struct FlumeSpec {
  double width_m = 0.35;
  double side_wall_height_m = 0.5;  // normal to the bed
  TankSpec tank;
  // Ordered upstream to downstream. x = 0 at the start of the last segment (the runout channel).
  std::vector<SegmentSpec> segments = {{2.0, 38.3}, {1.5, 17.5}, {3.0, 0.0}};
  BaseSpec base;
  std::vector<MeshSpec> meshes;  // triangle-mesh walls beside the flume's own; none by default
  // How the flume's own bed and side walls are built (flume/flume_walls.hpp): "planar", one
  // polygon per piece, or "mesh", each as two triangles with the bed and each side wall one
  // connected surface (one contact over a shared edge or corner); "none": no bed, side walls or
  // base lattice of its own (the meshes are the ground; the segments still give the channel's x).
  std::string walls = "planar";
  // A release area instead of the tank: the tank's back wall and gate are then not built.
  std::optional<ReleaseSpec> release;

  bool operator==(const FlumeSpec&) const = default;
};

struct MaterialSpec {
  double youngs_modulus_pa = 1e9;
  double poisson_ratio = 0.25;

  bool operator==(const MaterialSpec&) const = default;
};

struct SieveClass {
  double diameter_min_m = 0.0;
  double diameter_max_m = 0.0;
  double mass_fraction = 0.0;  // of the species' mass; fractions sum to 1

  bool operator==(const SieveClass&) const = default;
};

// A grain made of rigidly joined spheres (a clump; bodies/clump_shape.hpp): a shape of the library
// or spheres of one's own. Each grain is the shape scaled so that its sieve size (the smallest
// circular hole it passes through) is the diameter drawn from the species' distribution.
struct GrainShapeSpec {
  std::string clump;                 // a library shape (core/clump_library.hpp), or "" when spheres are given
  std::vector<ClumpSphere> spheres;  // a shape of one's own: centres and radii at any scale (m)
  bool operator==(const GrainShapeSpec&) const = default;
};

struct SpeciesSpec {
  std::string name;
  double mass_kg = 0.0;
  double density_kg_m3 = 2650.0;
  // "uniform": diameters uniform by number in [diameter_min_m, diameter_max_m];
  // "sieve": sieve_classes with mass fractions, uniform by number within each class.
  std::string distribution = "uniform";
  double diameter_min_m = 0.0;
  double diameter_max_m = 0.0;
  std::vector<SieveClass> sieve_classes;
  std::optional<MaterialSpec> material;  // overrides the job's elastic material for this species
  std::optional<GrainShapeSpec> shape;   // absent: spheres

  bool operator==(const SpeciesSpec&) const = default;
};

struct ContactSpec {
  // "scree" (default: each model choice below takes its own default) | "liggghts-3.8" (every choice
  // where the two codes differ set to LIGGGHTS 3.8's, run.integrator included; spec/model_preset.hpp)
  std::string preset = "scree";
  // "none" | "cdt" | "epsd" | "epsd2"; see contact/rolling_resistance.hpp
  std::string rolling_model = "epsd2";
  // "exact_no_pull" (default) | "exact_pull" | "liggghts" | "liggghts_no_pull";
  // see contact/restitution_damping.hpp
  std::string damping = "exact_no_pull";
  // "spring_and_dashpot" (default) | "spring_only"; see contact/tangential_history.hpp
  std::string tangential_coulomb = "spring_and_dashpot";
  // "keep_length" (default) | "liggghts"; see contact/tangential_history.hpp
  std::string history_projection = "keep_length";
  InteractionSpec flow_flow{0.5, 0.2, 0.2};
  InteractionSpec flow_base{0.18, 0.2, 0.2};
  InteractionSpec flow_wall{0.18, 0.2, 0.2};

  bool operator==(const ContactSpec&) const = default;
};

// When a phase counts as at rest (observables/rest_detector.hpp). "speed_quantile": the quantile
// `quantile` of the moving grains' speeds (by number) is below max_speed_m_s and no grain is faster
// than cap_speed_m_s (0: no cap), for hold_s without interruption; "max_speed": no grain faster
// than max_speed_m_s for hold_s (the rule before rattlers were discounted).
struct AtRestSpec {
  std::string rule = "speed_quantile";
  double max_speed_m_s = 0.01;
  double quantile = 0.99;      // in (0, 1]
  double cap_speed_m_s = 0.1;  // 0: no cap
  double hold_s = 0.2;
  double min_time_s = 0.5;  // never stop the phase earlier than this

  bool operator==(const AtRestSpec&) const = default;
};

struct RunSpec {
  double end_time_s = 10.0;
  double time_step_s = 0.0;  // 0: automatic (effective_rayleigh_fraction x smallest Rayleigh time)
  // The automatic step's fraction of T_R, (0, 0.5]; 0 (the default): the integrator's own,
  // effective_rayleigh_fraction below.
  double rayleigh_fraction = 0.0;
  std::uint64_t seed = 1;
  double output_interval_s = 0.05;
  double settle_max_time_s = 3.0;  // limit of the settling phase in the closed tank
  // The end of settling: rattlers and grains dropping into pockets are discounted (no cap); the
  // velocities are zeroed when settling ends, so its residual motion never reaches the flow.
  AtRestSpec settle_at_rest{"speed_quantile", 0.01, 0.99, 0.0, 0.1, 0.0};
  AtRestSpec at_rest;  // the end of the flow
  // "synchronized_implicit_damping" (default: the synchronised scheme with its dashpots stable for
  // about twice the step) | "synchronized_verlet" | "velocity_verlet" (LIGGGHTS fix nve/sphere);
  // simulation.hpp
  std::string integrator = "synchronized_implicit_damping";

  bool operator==(const RunSpec&) const = default;
};

// The automatic step's fraction of the smallest Rayleigh time: run.rayleigh_fraction when given,
// else the integrator's own: 0.3 for the implicit-damping predictor, 0.2 for the explicit schemes,
// whose dashpots are stable only up to about there with strong damping (docs/physics.md, "How far
// the step can go").
inline double effective_rayleigh_fraction(const RunSpec& run) {
  if (run.rayleigh_fraction > 0.0) return run.rayleigh_fraction;
  return run.integrator == "synchronized_implicit_damping" ? kImplicitDampingRayleighFraction
                                                           : kDefaultRayleighFraction;
}

// Gridded hazard fields in map view (observables/hazard_fields.hpp, docs/hazard-outputs.md).
inline constexpr std::size_t kMaxHazardGridCells = std::size_t{1} << 22;  // 2048 x 2048
struct HazardFieldsSpec {
  double cell_size_m = 0.02;
  double kernel_width_m = 0.0;       // the coarse-graining Gaussian's standard deviation (m); 0: cell_size_m
  double packing_fraction = 0.6;     // flow depth = solid depth / packing_fraction
  double depth_threshold_m = 0.005;  // cells at least this deep count for speed, pressure, arrival, impact (m)
  // World [x_min, y_min, x_max, y_max] (m); empty: the flume's footprint, tank to channel end.
  std::optional<std::array<double, 4>> extent_m;
  // The map the field files are written in: a projected CRS (EPSG code, 1024..32766) whose
  // easting and northing of the world point (0, 0) are origin_m (m); world x runs east, y north.
  // Empty: the engine's local frame.
  struct Crs {
    int epsg = 0;
    std::array<double, 2> origin_m{0.0, 0.0};
    bool operator==(const Crs&) const = default;
  };
  std::optional<Crs> crs;

  bool operator==(const HazardFieldsSpec&) const = default;
};

struct ObservablesSpec {
  double deposit_bin_width_m = 0.2;
  double segregation_bin_width_m = 0.5;
  std::vector<double> stations_x_m;               // virtual measuring stations (flow depth, velocity, force)
  std::optional<HazardFieldsSpec> hazard_fields;  // empty: no gridded fields

  bool operator==(const ObservablesSpec&) const = default;
};

// Quadratic drag of still air on every moving grain (integrate/air_drag.hpp); off by default.
struct AirSpec {
  double density_kg_m3 = 0.0;      // air density; 0 = no drag
  double drag_coefficient = 0.47;  // C_d of a sphere

  bool operator==(const AirSpec&) const = default;
};

// How the heap's angle is fitted to its surface (repose/heap_angle.hpp, docs/repose.md).
struct ReposeFitSpec {
  std::uint64_t sectors = 8;          // azimuthal sectors, each fitted on its own; in [2, 64]
  double bin_width_m = 0.0;           // radial bin width; 0: the number-mean grain diameter
  double flank_low_fraction = 0.15;   // the flank ends (toe) where the surface drops below this x heap height
  double flank_high_fraction = 0.85;  // ... and starts (crest) where it drops below this x heap height

  bool operator==(const ReposeFitSpec&) const = default;
};

// The angle-of-repose test (scenario "repose"): the grains fill a cylinder standing on a rough
// circular plate, settle, and the cylinder is lifted; grains that leave the plate are removed.
// Sizes of 0 are derived (repose/repose_sizes.hpp): the cylinder is 10 x the largest grain
// diameter wide and as tall as the loose fill needs, the plate 4 x the cylinder.
struct ReposeSpec {
  double cylinder_diameter_m = 0.0;   // between opposite faces of the polygonal cylinder; 0: automatic
  double cylinder_height_m = 0.0;     // 0: automatic (above the loose fill)
  std::uint64_t cylinder_sides = 24;  // faces of the polygonal prism; in [8, 128]
  double lift_speed_m_s = 0.1;        // upward speed of the cylinder; 0: removed at once (collapse)
  double plate_diameter_m = 0.0;      // grains beyond it have fallen off; 0: 4 x cylinder diameter
  BaseSpec base;                      // the plate's surface: fixed spheres or flat
  ReposeFitSpec fit;

  bool operator==(const ReposeSpec&) const = default;
};

struct JobSpec {
  std::string name = "job";
  std::vector<std::string> tags;
  // "flume" (default): the debris-flow flume; "repose": the angle-of-repose test (ReposeSpec).
  // Each scenario has its own section (flume and observables, or repose); the others' are errors.
  std::string scenario = "flume";
  FlumeSpec flume;
  MaterialSpec material;
  std::vector<SpeciesSpec> species;
  ContactSpec contact;
  RunSpec run;
  ObservablesSpec observables;
  AirSpec air;
  ReposeSpec repose;  // scenario "repose" only

  bool operator==(const JobSpec&) const = default;
};

}  // namespace scree
