#include "flume/flume_walls.hpp"

#include <string>

namespace scree {
namespace {

std::string piece_name(int segment) {
  return segment == kTankSegment ? std::string("tank") : "segment_" + std::to_string(segment);
}

}  // namespace

FlumeWalls build_flume_walls(const FlumeSpec& spec, const FlumeProfile& profile, std::uint16_t base_material,
                             std::uint16_t wall_material) {
  FlumeWalls out;
  const double half_width_m = 0.5 * spec.width_m;
  const Vec3 across = Vec3::UnitY();
  const Vec3 vertical = Vec3::UnitZ();
  const int n = profile.segment_count();

  // Bed of every piece: rectangles sharing their upstream/downstream edges, so no gap at a kink.
  for (int s = kTankSegment; s < n; ++s) {
    const Vec3 start = profile.segment_start_m(s);
    Wall bed =
        Wall::rectangle(start - half_width_m * across, profile.segment_length_m(s) * profile.downstream_direction(s),
                        spec.width_m * across, base_material);
    bed.name = "bed_" + piece_name(s);
    out.walls.push_back(std::move(bed));
  }

  // Side walls. Each piece's side wall is a quadrilateral in the plane y = +-w/2 whose end edges
  // follow a direction shared with the neighbouring piece: vertical at the back wall and at the
  // gate, the bisector of the two bed normals at a kink between segments, the bed normal at the
  // open end. Neighbouring side walls thus meet along one common edge: no gap at a convex kink and
  // no overlap (double contact) at a concave one.
  auto edge_direction = [&](int junction) -> Vec3 {  // junction j: upstream end of segment j
    // (j = -1: the back wall's foot, j = 0: the gate, j = n: the open downstream end)
    if (junction <= 0) return vertical;  // back wall foot and gate
    if (junction >= n) return profile.bed_normal(n - 1);
    return (profile.bed_normal(junction - 1) + profile.bed_normal(junction)).normalized();
  };
  for (int s = kTankSegment; s < n; ++s) {
    const Vec3 normal = profile.bed_normal(s);
    const Vec3 start = profile.segment_start_m(s);
    const Vec3 end = start + profile.segment_length_m(s) * profile.downstream_direction(s);
    const Vec3 e_start = edge_direction(s), e_end = edge_direction(s + 1);
    // Edge lengths: the tank's side walls are as tall as its back wall and gate, measured
    // vertically; a segment's are side_wall_height_m measured normal to its bed.
    const double h_start_m =
        s == kTankSegment ? spec.tank.wall_height_m : spec.side_wall_height_m / e_start.dot(normal);
    const double h_end_m = s == kTankSegment ? spec.tank.wall_height_m : spec.side_wall_height_m / e_end.dot(normal);
    for (const double side : {-1.0, 1.0}) {
      const Vec3 y = side * half_width_m * across;
      Wall wall =
          Wall::quad(start + y, end + y, end + y + h_end_m * e_end, start + y + h_start_m * e_start, wall_material);
      wall.name = std::string(side < 0.0 ? "side_right_" : "side_left_") + piece_name(s);
      out.walls.push_back(std::move(wall));
    }
  }

  // Back wall and gate: vertical, tank.wall_height_m tall, across the whole width.
  const Vec3 back_foot = profile.segment_start_m(kTankSegment);
  const Vec3 gate_foot = profile.segment_start_m(0);
  const Vec3 wall_up = spec.tank.wall_height_m * vertical;
  Wall back = Wall::rectangle(back_foot - half_width_m * across, spec.width_m * across, wall_up, wall_material);
  back.name = "tank_back_wall";
  out.back_wall = out.walls.size();
  out.walls.push_back(std::move(back));
  Wall gate = Wall::rectangle(gate_foot - half_width_m * across, spec.width_m * across, wall_up, wall_material);
  gate.name = "tank_gate";
  gate.removal_time_s = spec.tank.gate_open_time_s;
  out.gate_wall = out.walls.size();
  out.walls.push_back(std::move(gate));
  return out;
}

}  // namespace scree
