#include "flume/flume_profile.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace scree {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

Vec3 direction_of(double angle_rad) { return {std::cos(angle_rad), 0.0, -std::sin(angle_rad)}; }
Vec3 normal_of(double angle_rad) { return {std::sin(angle_rad), 0.0, std::cos(angle_rad)}; }

}  // namespace

FieldErrors validate_flume_layout(const FlumeSpec& spec) {
  FieldErrors errors;
  if (!positive_finite(spec.width_m)) errors.push_back({"/flume/width_m", "must be > 0"});
  if (!positive_finite(spec.side_wall_height_m)) errors.push_back({"/flume/side_wall_height_m", "must be > 0"});
  if (spec.segments.empty()) errors.push_back({"/flume/segments", "must have at least one segment"});
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    const std::string at = "/flume/segments/" + std::to_string(k);
    if (!positive_finite(spec.segments[k].length_m)) errors.push_back({at + "/length_m", "must be > 0"});
    const double a = spec.segments[k].angle_deg;
    if (!std::isfinite(a) || a < 0.0 || a >= 90.0) errors.push_back({at + "/angle_deg", "must be in [0, 90)"});
  }
  if (!positive_finite(spec.tank.length_m)) errors.push_back({"/flume/tank/length_m", "must be > 0"});
  if (!positive_finite(spec.tank.wall_height_m)) errors.push_back({"/flume/tank/wall_height_m", "must be > 0"});
  if (spec.tank.floor != "continue_slope" && spec.tank.floor != "horizontal")
    errors.push_back({"/flume/tank/floor", "must be \"continue_slope\" or \"horizontal\""});
  if (spec.base.kind != "particles" && spec.base.kind != "flat")
    errors.push_back({"/flume/base/kind", "must be \"particles\" or \"flat\""});
  if (spec.base.kind == "particles") {
    if (!positive_finite(spec.base.diameter_m)) {
      errors.push_back({"/flume/base/diameter_m", "must be > 0"});
    } else if (positive_finite(spec.width_m) && spec.base.diameter_m > spec.width_m) {
      errors.push_back({"/flume/base/diameter_m", "must be <= width_m (" + std::to_string(spec.width_m) + ")"});
    }
  }
  return errors;
}

FlumeProfile::FlumeProfile(const FlumeSpec& spec) : width_m_(spec.width_m) {
  throw_if_any(validate_flume_layout(spec));
  const std::size_t n = spec.segments.size();
  pieces_.resize(n + 1);
  // Build backwards from the start of the last segment, which is the origin.
  Vec3 end_m = Vec3::Zero();
  double x_end_m = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    const double angle = spec.segments[k].angle_deg * kDegToRad;
    const double length = spec.segments[k].length_m;
    Piece& p = pieces_[k + 1];
    p.direction = direction_of(angle);
    p.normal = normal_of(angle);
    p.angle_rad = angle;
    p.length_m = length;
    if (k + 1 == n) {
      p.start_m = Vec3::Zero();
      p.x_start_m = 0.0;
    } else {
      p.start_m = end_m - length * p.direction;
      p.x_start_m = x_end_m - length;
    }
    end_m = p.start_m;
    x_end_m = p.x_start_m;
  }
  Piece& tank = pieces_[0];
  tank.angle_rad = spec.tank.floor == "horizontal" ? 0.0 : pieces_[1].angle_rad;
  tank.direction = direction_of(tank.angle_rad);
  tank.normal = normal_of(tank.angle_rad);
  tank.length_m = spec.tank.length_m;
  tank.start_m = pieces_[1].start_m - tank.length_m * tank.direction;
  tank.x_start_m = pieces_[1].x_start_m - tank.length_m;
}

const FlumeProfile::Piece& FlumeProfile::piece(int segment) const {
  if (segment < kTankSegment || segment >= segment_count())
    throw std::out_of_range("FlumeProfile: segment " + std::to_string(segment) + " out of range");
  return pieces_[static_cast<std::size_t>(segment + 1)];
}

Vec3 FlumeProfile::downstream_direction(int segment) const { return piece(segment).direction; }
Vec3 FlumeProfile::bed_normal(int segment) const { return piece(segment).normal; }
double FlumeProfile::angle_rad(int segment) const { return piece(segment).angle_rad; }
Vec3 FlumeProfile::segment_start_m(int segment) const { return piece(segment).start_m; }
double FlumeProfile::segment_start_x_m(int segment) const { return piece(segment).x_start_m; }
double FlumeProfile::segment_length_m(int segment) const { return piece(segment).length_m; }

double FlumeProfile::channel_end_x_m() const { return pieces_.back().x_start_m + pieces_.back().length_m; }
double FlumeProfile::upstream_end_x_m() const { return pieces_.front().x_start_m; }

std::size_t FlumeProfile::piece_index_at(double x_m) const {
  for (std::size_t i = 0; i + 1 < pieces_.size(); ++i) {
    if (x_m <= pieces_[i].x_start_m + pieces_[i].length_m) return i;
  }
  return pieces_.size() - 1;
}

int FlumeProfile::segment_at(double x_m) const { return static_cast<int>(piece_index_at(x_m)) - 1; }

Vec3 FlumeProfile::bed_point(double x_m) const {
  const Piece& p = pieces_[piece_index_at(x_m)];
  return p.start_m + (x_m - p.x_start_m) * p.direction;
}

ChannelPoint FlumeProfile::to_channel(const Vec3& p_m) const {
  const Vec3 p(p_m.x(), 0.0, p_m.z());
  const std::size_t last = pieces_.size() - 1;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  double best_t = 0.0;
  for (std::size_t i = 0; i <= last; ++i) {
    const Piece& piece = pieces_[i];
    const Vec3 q = p - piece.start_m;
    double t = q.dot(piece.direction);
    if (i > 0 && t < 0.0) t = 0.0;  // the first piece is extended upstream, the last downstream
    if (i < last && t > piece.length_m) t = piece.length_m;
    const double d2 = (q - t * piece.direction).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
      best_t = t;
    }
  }
  const Piece& piece = pieces_[best];
  const Vec3 offset = p - (piece.start_m + best_t * piece.direction);
  // At an interior junction the closest point may be the vertex: sign by the mean normal there.
  Vec3 sign_normal = piece.normal;
  bool at_vertex = false;
  if (best > 0 && best_t <= 0.0) {
    sign_normal += pieces_[best - 1].normal;
    at_vertex = true;
  }
  if (best < last && best_t >= piece.length_m) {
    sign_normal += pieces_[best + 1].normal;
    at_vertex = true;
  }
  const double height = at_vertex ? std::copysign(offset.norm(), offset.dot(sign_normal)) : offset.dot(piece.normal);
  return {piece.x_start_m + best_t, height, static_cast<int>(best) - 1};
}

}  // namespace scree
