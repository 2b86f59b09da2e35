#pragma once
// The bed of the flume as a polyline in the x-z plane, and the mapping between world points and
// channel coordinates (curvilinear distance along the bed, height above it).
//
// Convention (paper §2.1: "the start of the horizontal channel as x = 0, x-axis points along the
// runout direction, and the z-axis points upward"): segments run upstream -> downstream;
// segment k descends at angle theta_k, downstream direction d_k = (cos theta_k, 0, -sin theta_k),
// bed normal n_k = (sin theta_k, 0, cos theta_k). The world origin is the start of the LAST segment;
// y runs across the channel, which spans y in [-w/2, +w/2]. The tank floor is one more straight
// piece upstream of segment 0 (segment index -1): it continues segment 0 ("continue_slope") or is
// horizontal ("horizontal").
#include <cstddef>
#include <vector>

#include "core/field_error.hpp"
#include "core/vec3.hpp"
#include "spec/job_spec.hpp"

namespace scree {

// Index of the tank floor among the bed pieces, where a segment index is expected.
inline constexpr int kTankSegment = -1;

// Checks what the flume geometry needs from the spec (pointers under "/flume"). The job-spec
// parser checks the same bounds; this guards specs built in code.
FieldErrors validate_flume_layout(const FlumeSpec& spec);

struct ChannelPoint {
  double x_m = 0.0;       // curvilinear distance along the bed; 0 at the start of the last segment
  double height_m = 0.0;  // distance above the bed along the local bed normal (negative below)
  int segment = 0;        // bed piece of the closest bed point; kTankSegment (-1) for the tank floor
};

class FlumeProfile {
 public:
  // Throws InvalidInput when validate_flume_layout(spec) reports errors.
  explicit FlumeProfile(const FlumeSpec& spec);

  // Maps a world point to channel coordinates using the closest point of the bed polyline in the
  // x-z plane (y is ignored). Beyond the two ends of the bed the end pieces are extended, so x may
  // fall below upstream_end_x_m() or above channel_end_x_m(). At a kink whose closest bed point is
  // the vertex itself, height is the distance to the vertex, signed by the mean of the two normals.
  ChannelPoint to_channel(const Vec3& p_m) const;

  // segment in [kTankSegment, segment_count()); out of range throws std::out_of_range.
  Vec3 downstream_direction(int segment) const;  // unit
  Vec3 bed_normal(int segment) const;            // unit, pointing up out of the bed
  double angle_rad(int segment) const;           // inclination below horizontal
  Vec3 segment_start_m(int segment) const;       // upstream end of the piece on the bed (y = 0)
  double segment_start_x_m(int segment) const;   // curvilinear x of that point
  double segment_length_m(int segment) const;

  // The bed point (y = 0) at curvilinear x; the end pieces are extended beyond the bed's ends.
  Vec3 bed_point(double x_m) const;
  // The bed piece that holds curvilinear x (the upstream piece at a junction; ends extended).
  int segment_at(double x_m) const;

  double channel_end_x_m() const;   // downstream end of the bed: the length of the last segment
  double upstream_end_x_m() const;  // foot of the tank's back wall
  int segment_count() const { return static_cast<int>(pieces_.size()) - 1; }
  double width_m() const { return width_m_; }

 private:
  struct Piece {
    Vec3 start_m;    // upstream end, y = 0
    Vec3 direction;  // unit, downstream
    Vec3 normal;     // unit, up out of the bed
    double length_m;
    double x_start_m;  // curvilinear x of start_m
    double angle_rad;
  };
  const Piece& piece(int segment) const;
  std::size_t piece_index_at(double x_m) const;

  std::vector<Piece> pieces_;  // pieces_[0] is the tank floor, pieces_[k + 1] is segment k
  double width_m_ = 0.0;
};

}  // namespace scree
