#include "geometry/mesh_sources.hpp"

#include <fstream>
#include <sstream>

#include <array>
#include <cctype>
#include <cmath>

#include "geometry/geotiff_terrain.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/raster_terrain.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

struct Placement {
  double scale = 1.0;
  std::array<double, 3> offset{0.0, 0.0, 0.0};
};

// scale and offset_m of a mesh entry; false (with the errors) when either is bad.
bool read_placement(const nlohmann::json& m, const std::string& at, Placement& p, FieldErrors& errors) {
  if (m.contains("scale")) {
    if (!m["scale"].is_number() || !(m["scale"].get<double>() > 0.0) || !std::isfinite(m["scale"].get<double>())) {
      errors.push_back({at + "/scale", "must be a number > 0 (the source's unit in metres)"});
      return false;
    }
    p.scale = m["scale"].get<double>();
  }
  if (m.contains("offset_m")) {
    const nlohmann::json& o = m["offset_m"];
    bool ok = o.is_array() && o.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = o[i].is_number() && std::isfinite(o[i].get<double>());
    if (!ok) {
      errors.push_back({at + "/offset_m", "must be [dx, dy, dz], three finite numbers (m)"});
      return false;
    }
    for (std::size_t i = 0; i < 3; ++i) p.offset[i] = o[i].get<double>();
  }
  return true;
}

void put_inline(nlohmann::json& m, const TriangleMesh& mesh, const Placement& p, const std::string& default_name) {
  nlohmann::json vertices = nlohmann::json::array();
  for (const Vec3& v : mesh.vertices_m)
    vertices.push_back({v.x() + p.offset[0], v.y() + p.offset[1], v.z() + p.offset[2]});
  m["vertices_m"] = std::move(vertices);
  m["triangles"] = mesh.triangles;
  if (!m.contains("name") && !default_name.empty()) m["name"] = default_name;
  for (const char* key : {"file", "data", "scale", "offset_m"}) m.erase(key);
}

// A mesh read from a source, and the EPSG code of the projected CRS a GeoTIFF names.
struct SourceMesh {
  TriangleMesh mesh;
  std::optional<int> epsg;
};

// The bytes of one source in its format ("stl", "obj", "asc" or "tif").
SourceMesh parse_source(const std::string& format, const std::string& bytes, double scale) {
  if (format == "stl") return {parse_stl(bytes, scale), std::nullopt};
  if (format == "obj") return {parse_obj(bytes, scale), std::nullopt};
  if (format == "tif") {
    GeoTiffTerrain t = parse_geotiff_terrain(bytes, scale);
    return {std::move(t.mesh), t.epsg};
  }
  return {parse_esri_ascii_terrain(bytes, scale), std::nullopt};
}

// The mesh of a {"data": {"format", "base64"}} entry; nullopt with the errors when it cannot be read.
std::optional<SourceMesh> read_data(const nlohmann::json& data, const std::string& at, double scale,
                                    FieldErrors& errors) {
  if (!data.is_object() || !data.contains("format") || !data.contains("base64")) {
    errors.push_back({at, "must be {\"format\": \"stl\" | \"obj\" | \"asc\" | \"tif\", \"base64\": the file's bytes}"});
    return std::nullopt;
  }
  const nlohmann::json& format = data["format"];
  if (!format.is_string() || (format != "stl" && format != "obj" && format != "asc" && format != "tif")) {
    errors.push_back(
        {at + "/format", "must be \"stl\", \"obj\", \"asc\" (an ESRI ASCII heightmap) or \"tif\" (a GeoTIFF one)"});
    return std::nullopt;
  }
  std::optional<std::string> bytes =
      data["base64"].is_string() ? decode_base64(data["base64"].get<std::string>()) : std::nullopt;
  if (!bytes) {
    errors.push_back({at + "/base64", "must be the file's bytes in base64 (RFC 4648)"});
    return std::nullopt;
  }
  for (const auto& [key, value] : data.items())
    if (key != "format" && key != "base64") errors.push_back({at + "/" + key, "unknown field"});
  try {
    return parse_source(format.get<std::string>(), *bytes, scale);
  } catch (const MeshReadError& e) {
    errors.push_back({at + "/base64", std::string(format.get<std::string>()) + ": " + e.what()});
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> decode_base64(std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t buffer = 0;
  int bits = 0, padding = 0;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '=') {
      ++padding;
      continue;
    }
    const int v = value(c);
    if (v < 0 || padding > 0) return std::nullopt;  // a bad character, or data after the padding
    buffer = (buffer << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xFF));
    }
  }
  if (padding > 2 || bits >= 6) return std::nullopt;
  return out;
}

namespace {

// flume.release {"file": PATH}: a GeoJSON file read into "geojson" (scree-sim; the server reads no files).
void inline_release_file(nlohmann::json& flume, const std::filesystem::path& spec_folder, FieldErrors& errors) {
  if (!flume.contains("release") || !flume["release"].is_object() || !flume["release"].contains("file")) return;
  nlohmann::json& release = flume["release"];
  const std::string at = "/flume/release/file";
  if (!release["file"].is_string()) {
    errors.push_back({at, "must be the path of a GeoJSON file (.geojson) holding the release polygon"});
    return;
  }
  if (release.contains("geojson")) {
    errors.push_back({at, "give either file or geojson, not both"});
    return;
  }
  std::filesystem::path path(release["file"].get<std::string>());
  if (path.is_relative()) path = spec_folder / path;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in) {
    errors.push_back({at, "cannot read " + path.string()});
    return;
  }
  nlohmann::json geojson = nlohmann::json::parse(text.str(), nullptr, false);
  if (geojson.is_discarded()) {
    errors.push_back({at, path.string() + " is not valid JSON (GeoJSON, RFC 7946)"});
    return;
  }
  release["geojson"] = std::move(geojson);
  release.erase("file");
}

// The map CRS the GeoTIFF terrains name: one EPSG code, which becomes the hazard fields' map frame
// (observables.hazard_fields.crs, its origin the world origin's map position, -offset_m) when the
// spec asks for fields and names none; a spec naming another code, or rasters naming two, is refused.
class RasterCrsSeen {
 public:
  void add(const std::optional<int>& epsg, const Placement& p, const std::string& at, FieldErrors& errors) {
    if (!epsg) return;
    if (epsg_ && *epsg_ != *epsg) {
      errors.push_back({at, "names EPSG:" + std::to_string(*epsg) + ", an earlier terrain EPSG:" +
                                std::to_string(*epsg_) + ": give every raster in one map CRS"});
      return;
    }
    if (epsg_) return;
    epsg_ = epsg;
    origin_m_ = {-p.offset[0], -p.offset[1]};
    metres_ = p.scale == 1.0;
    at_ = at;
  }
  void apply(nlohmann::json& doc, FieldErrors& errors) const {
    if (!epsg_ || !doc.contains("observables") || !doc["observables"].is_object()) return;
    nlohmann::json& obs = doc["observables"];
    if (!obs.contains("hazard_fields") || !obs["hazard_fields"].is_object()) return;
    nlohmann::json& fields = obs["hazard_fields"];
    if (fields.contains("crs")) {
      const nlohmann::json& crs = fields["crs"];
      if (crs.is_object() && crs.contains("epsg") && crs["epsg"].is_number_integer() && crs["epsg"] != *epsg_)
        errors.push_back({"/observables/hazard_fields/crs/epsg",
                          "is EPSG:" + crs["epsg"].dump() + ", but " + at_ + " is in EPSG:" + std::to_string(*epsg_)});
      return;
    }
    if (metres_) fields["crs"] = {{"epsg", *epsg_}, {"origin_m", origin_m_}};
  }

 private:
  std::optional<int> epsg_;
  std::array<double, 2> origin_m_{0.0, 0.0};
  bool metres_ = true;
  std::string at_;
};

}  // namespace

FieldErrors inline_mesh_sources(nlohmann::json& doc, const std::optional<std::filesystem::path>& spec_folder) {
  FieldErrors errors;
  if (!doc.is_object() || !doc.contains("flume") || !doc["flume"].is_object()) return errors;
  if (spec_folder) inline_release_file(doc["flume"], *spec_folder, errors);
  if (errors.empty()) errors = inline_release_geojson(doc);
  nlohmann::json& meshes = doc["flume"]["meshes"];
  if (!meshes.is_array()) {
    if (meshes.is_null()) doc["flume"].erase("meshes");
    return errors;  // the parser reports a non-array
  }
  RasterCrsSeen crs_seen;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    nlohmann::json& m = meshes[k];
    const bool file = m.is_object() && m.contains("file") && spec_folder;
    const bool data = m.is_object() && m.contains("data");
    if (!file && !data) continue;
    const std::string at = "/flume/meshes/" + std::to_string(k);
    if (file && data) {
      errors.push_back({at + "/data", "give either file or data, not both"});
      continue;
    }
    Placement p;
    if (!read_placement(m, at, p, errors)) continue;
    if (data) {
      if (std::optional<SourceMesh> source = read_data(m["data"], at + "/data", p.scale, errors)) {
        crs_seen.add(source->epsg, p, at + "/data", errors);
        put_inline(m, source->mesh, p, "");
      }
      continue;
    }
    if (!m["file"].is_string()) {
      errors.push_back(
          {at + "/file", "must be the path of an STL, OBJ, ESRI ASCII (.asc) or GeoTIFF (.tif) heightmap file"});
      continue;
    }
    std::filesystem::path path(m["file"].get<std::string>());
    if (path.is_relative()) path = *spec_folder / path;
    try {
      const MeshFile file = read_mesh_file_with_crs(path.string(), p.scale);
      crs_seen.add(file.epsg, p, at + "/file", errors);
      put_inline(m, file.mesh, p, path.stem().string());
    } catch (const MeshReadError& e) {
      errors.push_back({at + "/file", e.what()});
    }
  }
  if (errors.empty()) crs_seen.apply(doc, errors);
  return errors;
}

}  // namespace scree
