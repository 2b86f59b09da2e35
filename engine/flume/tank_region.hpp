#pragma once
// The fill volume of the release tank: the space above the tank floor between the back wall, the
// gate and the two side walls. Back wall and gate are parallel to wall_axis (vertical), so in the
// x-z plane the volume is a parallelogram when the floor is inclined.
#include "core/vec3.hpp"

namespace scree {

struct TankRegion {
  Vec3 origin_m = Vec3::Zero();      // foot of the back wall on the floor, channel centre line (y = 0)
  Vec3 along_floor = Vec3::UnitX();  // unit, downstream along the floor (back wall -> gate)
  Vec3 across = Vec3::UnitY();       // unit, across the channel (+y)
  Vec3 normal = Vec3::UnitZ();       // unit floor normal, pointing up into the tank
  Vec3 wall_axis = Vec3::UnitZ();    // unit direction of the back wall and gate (vertical)
  double length_m = 0.0;             // along the floor, from back wall to gate
  double width_m = 0.0;              // between the side walls
  double height_m = 0.0;             // of the back wall and gate, along wall_axis
  double base_thickness_m = 0.0;     // bed layer on the floor: base sphere diameter, 0 for a flat bed
};

}  // namespace scree
