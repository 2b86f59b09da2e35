#include "scenario/run_checkpoint.hpp"

#include <cstring>

#include "core/durable_file.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

constexpr char kMagic[8] = {'S', 'C', 'R', 'E', 'E', 'C', 'K', 'P'};
constexpr std::uint32_t kFormatVersion = 4;  // 2: hazard fields, wall loads, station mass flux; 3: release; 4: clumps
constexpr std::uint64_t kMaxRows = std::uint64_t{1} << 32;
constexpr std::uint64_t kMaxText = std::uint64_t{1} << 30;

void write_series(ArchiveWriter& out, const Series& s) {
  out.vector(s.t_s);
  out.vector(s.kinetic_energy_mean_j);
  out.vector(s.coordination_number);
  out.vector(s.coordination_number_all);
  out.optionals(s.front_x_m);
  out.optionals(s.segregation_alpha_mean);
  out.optionals(s.segregation_alpha_std);
  out.value<std::uint64_t>(s.stations.size());
  for (const StationSeries& st : s.stations) {
    out.value(st.x_m);
    out.vector(st.t_s);
    out.vector(st.depth_m);
    out.optionals(st.velocity_m_s);
    out.optionals(st.force_n_per_m);
    out.optionals(st.mass_flux_kg_s);
  }
}

Series read_series(ArchiveReader& in) {
  Series s;
  s.t_s = in.vector<double>(kMaxRows);
  s.kinetic_energy_mean_j = in.vector<double>(kMaxRows);
  s.coordination_number = in.vector<double>(kMaxRows);
  s.coordination_number_all = in.vector<double>(kMaxRows);
  s.front_x_m = in.optionals<double>(kMaxRows);
  s.segregation_alpha_mean = in.optionals<double>(kMaxRows);
  s.segregation_alpha_std = in.optionals<double>(kMaxRows);
  const auto stations = in.value<std::uint64_t>();
  if (stations > 100000) in.fail("too many stations");
  for (std::uint64_t k = 0; k < stations; ++k) {
    StationSeries st;
    st.x_m = in.value<double>();
    st.t_s = in.vector<double>(kMaxRows);
    st.depth_m = in.vector<double>(kMaxRows);
    st.velocity_m_s = in.optionals<double>(kMaxRows);
    st.force_n_per_m = in.optionals<double>(kMaxRows);
    st.mass_flux_kg_s = in.optionals<double>(kMaxRows);
    s.stations.push_back(std::move(st));
  }
  const std::size_t n = s.t_s.size();
  if (s.kinetic_energy_mean_j.size() != n || s.coordination_number.size() != n ||
      s.coordination_number_all.size() != n || s.front_x_m.size() != n || s.segregation_alpha_mean.size() != n ||
      s.segregation_alpha_std.size() != n)
    in.fail("time series of different lengths");
  return s;
}

void write_progress(ArchiveWriter& out, const FlowProgress& p) {
  out.value<std::uint8_t>(p.flowing);
  out.value<std::uint8_t>(p.still_since_s.has_value());
  out.value(p.still_since_s.value_or(0.0));
  out.value(p.flow_start_s);
  out.value(p.next_frame);
  out.value<std::uint8_t>(p.gate_open);
  out.value<std::uint8_t>(p.settle_at_rest);
  out.value(p.lost_grains);
  out.value(p.lost_mass_kg);
  out.vector(p.lost_mass_by_species_kg);
  out.string(p.tank_source);
  write_series(out, p.series);
  out.value<std::uint8_t>(p.hazard_fields.has_value());
  if (const auto& h = p.hazard_fields) {
    out.value<std::uint64_t>(h->frames);
    for (const auto* v :
         {&h->max_depth_m, &h->max_speed_m_s, &h->max_pressure_pa, &h->arrival_time_s, &h->last_depth_m})
      out.vector(*v);
  }
  out.value<std::uint64_t>(p.loads.size());
  for (const LoadSeries& l : p.loads) {
    out.string(l.mesh);
    out.string(l.role);
    out.value(l.station_x_m);
    out.vector(l.t_s);
    out.vector(l.mean_force_n);
    out.vector(l.peak_force_n);
    out.vector(l.impulse_n_s);
    out.optionals(l.estimate_force_n);
  }
  out.value<std::uint8_t>(p.release.has_value());
  if (const auto& r = p.release) {
    out.value(r->crown_x_m);
    out.value(r->crown_z_m);
    out.value(r->solid_volume_m3);
    out.value(r->mass_kg);
  }
}

FlowProgress read_progress(ArchiveReader& in) {
  FlowProgress p;
  p.flowing = in.value<std::uint8_t>() != 0;
  const bool still = in.value<std::uint8_t>() != 0;
  const double since = in.value<double>();
  if (still) p.still_since_s = since;
  p.flow_start_s = in.value<double>();
  p.next_frame = in.value<std::uint64_t>();
  p.gate_open = in.value<std::uint8_t>() != 0;
  p.settle_at_rest = in.value<std::uint8_t>() != 0;
  p.lost_grains = in.value<std::uint64_t>();
  p.lost_mass_kg = in.value<double>();
  p.lost_mass_by_species_kg = in.vector<double>(1 << 16);
  p.tank_source = in.string(64);
  p.series = read_series(in);
  if (in.value<std::uint8_t>() != 0) {
    HazardFieldState& h = p.hazard_fields.emplace();
    h.frames = in.value<std::uint64_t>();
    constexpr std::uint64_t kMaxCells = kMaxHazardGridCells;  // the spec's limit
    for (auto* v : {&h.max_depth_m, &h.max_speed_m_s, &h.max_pressure_pa, &h.arrival_time_s, &h.last_depth_m})
      *v = in.vector<double>(kMaxCells);
    if (h.max_speed_m_s.size() != h.max_depth_m.size() || h.max_pressure_pa.size() != h.max_depth_m.size() ||
        h.arrival_time_s.size() != h.max_depth_m.size() || h.last_depth_m.size() != h.max_depth_m.size())
      in.fail("hazard fields of different sizes");
  }
  const auto loads = in.value<std::uint64_t>();
  if (loads > 100000) in.fail("too many load series");
  for (std::uint64_t k = 0; k < loads; ++k) {
    LoadSeries l;
    l.mesh = in.string(kMaxText);
    l.role = in.string(64);
    l.station_x_m = in.value<double>();
    l.t_s = in.vector<double>(kMaxRows);
    l.mean_force_n = in.vector<std::array<double, 3>>(kMaxRows);
    l.peak_force_n = in.vector<double>(kMaxRows);
    l.impulse_n_s = in.vector<std::array<double, 3>>(kMaxRows);
    l.estimate_force_n = in.optionals<double>(kMaxRows);
    const std::size_t n = l.t_s.size();
    if (l.mean_force_n.size() != n || l.peak_force_n.size() != n || l.impulse_n_s.size() != n ||
        l.estimate_force_n.size() != n)
      in.fail("load series of different lengths");
    p.loads.push_back(std::move(l));
  }
  if (in.value<std::uint8_t>() != 0) {
    ReleaseSource& r = p.release.emplace();
    r.crown_x_m = in.value<double>();
    r.crown_z_m = in.value<double>();
    r.solid_volume_m3 = in.value<double>();
    r.mass_kg = in.value<double>();
  }
  return p;
}

}  // namespace

std::string encode_checkpoint(const RunCheckpoint& c) {
  ArchiveWriter payload;
  payload.string(c.spec_text);
  write_progress(payload, c.progress);
  write_snapshot(payload, c.simulation);
  ArchiveWriter out;
  for (char ch : kMagic) out.value(ch);
  out.value(kFormatVersion);
  out.value(static_cast<std::uint32_t>(c.kind));
  out.value(build_fingerprint());
  out.value<std::uint64_t>(payload.bytes().size());
  out.value(fnv1a64(payload.bytes()));
  std::string bytes = out.take();
  bytes += payload.bytes();
  return bytes;
}

RunCheckpoint decode_checkpoint(std::string_view bytes, const std::string& what) {
  ArchiveReader in(bytes, what);
  try {
    char magic[8];
    for (char& ch : magic) ch = in.value<char>();
    if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw CheckpointError(what + ": not a Scree checkpoint");
    const auto version = in.value<std::uint32_t>();
    if (version != kFormatVersion)
      throw CheckpointError(what + ": checkpoint format version " + std::to_string(version) +
                            ", this scree-sim reads " + std::to_string(kFormatVersion));
    const auto kind = in.value<std::uint32_t>();
    if (kind != 1 && kind != 2) throw CheckpointError(what + ": unknown checkpoint kind " + std::to_string(kind));
    if (in.value<std::uint64_t>() != build_fingerprint())
      throw CheckpointError(what +
                            ": written by another build of scree-sim; continuing it need not give the same "
                            "result as a run from the start, so it is not used");
    const auto length = in.value<std::uint64_t>();
    const auto checksum = in.value<std::uint64_t>();
    const std::string_view payload_bytes = bytes.substr(in.offset());
    if (payload_bytes.size() != length)
      throw CheckpointError(what + ": truncated (" + std::to_string(payload_bytes.size()) + " of " +
                            std::to_string(length) + " payload bytes)");
    if (fnv1a64(payload_bytes) != checksum) throw CheckpointError(what + ": corrupt (checksum mismatch)");
    ArchiveReader payload(payload_bytes, what);
    RunCheckpoint c;
    c.kind = static_cast<CheckpointKind>(kind);
    c.spec_text = payload.string(kMaxText);
    c.progress = read_progress(payload);
    c.simulation = read_snapshot(payload);
    if (!payload.at_end()) payload.fail("trailing bytes");
    return c;
  } catch (const ArchiveError& e) {
    throw CheckpointError(e.what());
  }
}

std::string checkpoint_spec_text(const JobSpec& spec) {
  nlohmann::json doc = to_json(spec);
  doc.erase("name");
  doc.erase("tags");
  return doc.dump();
}

std::string checkpoint_mismatch(const RunCheckpoint& c, const JobSpec& spec) {
  const std::string mine = checkpoint_spec_text(spec);
  if (mine == c.spec_text) return {};
  std::string sections;
  try {
    const nlohmann::json theirs = nlohmann::json::parse(c.spec_text), ours = nlohmann::json::parse(mine);
    for (const auto& [key, value] : ours.items())
      if (!theirs.contains(key) || theirs[key] != value) sections += (sections.empty() ? "" : ", ") + key;
  } catch (const nlohmann::json::exception&) {
  }
  return "the checkpoint belongs to another job spec (" + (sections.empty() ? std::string("differing") : sections) +
         " differ)";
}

}  // namespace scree
