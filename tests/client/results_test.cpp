// scree result (every part in every format, --out), scree runout and scree plot (SVG and PNG
// files that open) against a real server with one finished tiny job.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "font_coverage.hpp"
#include "png_image.hpp"
#include "server_fixture.hpp"

namespace scree::client::test {
namespace {

using ClientResults = ClientServerTest;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + what.size())) ++n;
  return n;
}

TEST_F(ClientResults, FullResultIsTheResultDocument) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const ClientRun run = client({"result", finished_job_id()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto doc = nlohmann::json::parse(run.out);
  EXPECT_TRUE(doc.contains("deposit"));
  EXPECT_TRUE(doc.contains("series"));
  EXPECT_TRUE(doc["runout"].contains("front_x_m"));
  EXPECT_EQ(client({"result", finished_job_id(), "--format", "csv"}).exit_code, 2);  // JSON only
}

TEST_F(ClientResults, EveryPartInEveryFormat) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string id = finished_job_id();
  const std::vector<std::pair<std::string, std::string>> first_columns = {
      {"deposit", "x_left_m"}, {"series", "t_s"}, {"stations", "x_m"}, {"runout", "front_x_m"}};
  for (const auto& [part, first] : first_columns) {
    SCOPED_TRACE(part);
    const ClientRun json = client({"result", id, "--part", part, "--format", "json"});
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_FALSE(nlohmann::json::parse(json.out).empty()) << json.out;
    EXPECT_EQ(client({"--json", "result", id, "--part", part}).out, json.out);

    const ClientRun csv = client({"result", id, "--part", part, "--format", "csv"});
    ASSERT_EQ(csv.exit_code, 0) << csv.err;
    const auto csv_lines = lines_of(csv.out);
    ASSERT_GE(csv_lines.size(), 2u) << csv.out;
    EXPECT_EQ(csv_lines[0].rfind(first, 0), 0u) << csv_lines[0];
    const std::size_t columns = count_of(csv_lines[0], ",");
    for (const auto& line : csv_lines) EXPECT_EQ(count_of(line, ","), columns) << line;

    const ClientRun table = client({"result", id, "--part", part});  // a table by default
    ASSERT_EQ(table.exit_code, 0) << table.err;
    const auto rows = lines_of(table.out);
    EXPECT_EQ(rows.size(), csv_lines.size());
    EXPECT_EQ(rows[0].rfind(first + "  ", 0), 0u) << rows[0];
    EXPECT_EQ(table.out.find(','), std::string::npos) << table.out;
  }
}

TEST_F(ClientResults, OutWritesTheFileInsteadOfStdout) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string id = finished_job_id();
  const std::string path = (dir() / "deposit.csv").string();
  const ClientRun run = client({"result", id, "--part", "deposit", "--format", "csv", "--out", path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(read_file(path), client({"result", id, "--part", "deposit", "--format", "csv"}).out);
  EXPECT_EQ(client({"result", id, "--out", (dir() / "no-such-dir" / "x.json").string()}).exit_code, 1);
}

TEST_F(ClientResults, ResultOfAnUnfinishedJobIsAConflict) {
  const ClientRun submitted = client({"submit", write_json(dir(), "long.json", tiny_spec("unfinished", 30.0))});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string id = submitted.out.substr(0, submitted.out.find('\n'));
  const ClientRun run = client({"result", id});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("HTTP 409"), std::string::npos) << run.err;
  client({"cancel", id});
}

TEST_F(ClientResults, RunoutTableHasOneRowPerSucceededJob) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const ClientRun run = client({"runout"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto rows = lines_of(run.out);
  ASSERT_EQ(rows.size(), 2u) << run.out;
  EXPECT_EQ(rows[0].rfind("JOB  NAME", 0), 0u) << rows[0];
  EXPECT_NE(rows[0].find("FRONT_X_M"), std::string::npos);
  EXPECT_EQ(rows[1].rfind(finished_job_id() + "  ", 0), 0u) << rows[1];

  const ClientRun by_species = client({"runout", "--species", "large", "--min-fraction", "0.1"});
  ASSERT_EQ(by_species.exit_code, 0) << by_species.err;
  const auto species_rows = lines_of(by_species.out);
  ASSERT_EQ(species_rows.size(), 2u) << by_species.out;
  EXPECT_NE(species_rows[0].find("LARGE_FRACTION"), std::string::npos) << species_rows[0];
  EXPECT_NE(species_rows[1].find(" 0.333 "), std::string::npos) << species_rows[1];  // 1 kg of 3 kg
  EXPECT_EQ(lines_of(client({"runout", "--species", "large", "--min-fraction", "0.9"}).out).size(), 1u);

  const ClientRun json = client({"--json", "runout", "--sort", "x95_m"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["items"].size(), 1u);
  EXPECT_EQ(client({"runout", "--sort", "height"}).exit_code, 2);
}

TEST_F(ClientResults, PlotWritesAnSvgWithThePlottedCurves) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string path = (dir() / "plot.svg").string();
  const ClientRun run = client({"plot", finished_job_id(), "--out", path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string svg = read_file(path);
  EXPECT_TRUE(xml_elements_balanced(svg)) << svg.substr(0, 400);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_GE(count_of(svg, "<g class=\"panel\""), 4u);  // deposit, ⟨E_k⟩, Z, α
  EXPECT_GE(count_of(svg, "<polyline"), 6u);           // all/large/small + three time series
  EXPECT_NE(svg.find("<polyline points=\""), std::string::npos);
  EXPECT_EQ(client({"plot", finished_job_id(), "--out", (dir() / "plot.gif").string()}).exit_code, 2);
  EXPECT_EQ(client({"plot", finished_job_id()}).exit_code, 2);
}

TEST_F(ClientResults, PlotWritesAPngThatDecodes) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string path = (dir() / "plot.png").string();
  const ClientRun run = client({"--json", "plot", finished_job_id(), "--out", path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["format"], "png");
  const PngImage png = decode_png(read_file(path));
  ASSERT_TRUE(png.error.empty()) << png.error;
  EXPECT_GE(png.width_px, 1000u);
  EXPECT_GE(png.height_px, 500u);
  // Mostly white paper, with ink: the frames, text and curves in several colours.
  EXPECT_GT(png.white_fraction(), 0.6);
  EXPECT_LT(png.white_fraction(), 0.995);
  EXPECT_GE(png.distinct_colors(), 5u);
}

// A label of the plot's SVG: where it is anchored and what it says.
struct SvgLabel {
  double x = 0.0, y = 0.0, font_size = 0.0;
  std::string anchor;  // start, middle or end
  std::string text;    // character data, markup and entities resolved
};

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::string character_data(const std::string& xml) {
  std::string out;
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '<') {
      i = xml.find('>', i) + 1;  // a <tspan>: its text stays, its markup goes
      continue;
    }
    bool replaced = false;
    for (const auto& [entity, c] :
         {std::pair{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}})
      if (xml.compare(i, std::string(entity).size(), entity) == 0) {
        out += c;
        i += std::string(entity).size();
        replaced = true;
        break;
      }
    if (!replaced) out += xml[i++];
  }
  return out;
}

// The labels that are not rotated (rotated ones are the y-axis titles).
std::vector<SvgLabel> horizontal_labels(const std::string& svg) {
  std::vector<SvgLabel> labels;
  for (std::size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    const std::size_t tag_end = svg.find('>', at), close = svg.find("</text>", at);
    const std::string tag = svg.substr(at, tag_end - at);
    if (!attribute(tag, "transform").empty()) continue;
    SvgLabel label{std::stod(attribute(tag, "x")), std::stod(attribute(tag, "y")),
                   std::stod(attribute(tag, "font-size")), attribute(tag, "text-anchor"),
                   character_data(svg.substr(tag_end + 1, close - tag_end - 1))};
    if (label.anchor.empty()) label.anchor = "start";
    labels.push_back(std::move(label));
  }
  return labels;
}

// The PNG of a plot whose legend names an experiment in Greek letters and symbols: every label
// of the SVG has ink where it is anchored, and the plot's font has a glyph for every character.
TEST_F(ClientResults, PlotPngDrawsEveryLabelInAFontThatHasItsCharacters) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  nlohmann::json doc = experiment_doc();
  doc["name"] = "WSL Φ_L large µ ⟨1⟩";
  const ClientRun added = experiment_add(doc, "greek.json");
  ASSERT_EQ(added.exit_code, 0) << added.err;
  const std::string eid = added.out.substr(0, added.out.find('\n'));
  const std::string svg_path = (dir() / "greek.svg").string(), png_path = (dir() / "greek.png").string();
  ASSERT_EQ(client({"plot", finished_job_id(), "--experiment", eid, "--out", svg_path}).exit_code, 0);
  const ClientRun run = client({"plot", finished_job_id(), "--experiment", eid, "--out", png_path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string svg = read_file(svg_path);
  const PngImage png = decode_png(read_file(png_path));
  ASSERT_TRUE(png.error.empty()) << png.error;

  const std::vector<SvgLabel> labels = horizontal_labels(svg);
  ASSERT_GE(labels.size(), 40u);  // titles, ticks, axis labels, legends
  bool legend_found = false;
  const double scale = 2.0;  // pixels per SVG unit
  for (const SvgLabel& label : labels) {
    SCOPED_TRACE(label.text);
    legend_found = legend_found || label.text == "measured: WSL Φ_L large µ ⟨1⟩";
    // The first character's box: one font size wide, from the baseline up by a font size.
    const double left = label.anchor == "start" ? label.x
                        : label.anchor == "end" ? label.x - label.font_size
                                                : label.x - label.font_size / 2;
    const auto px = [scale](double v) { return static_cast<std::size_t>(std::max(0.0, v * scale)); };
    EXPECT_GT(png.ink(px(left), px(label.y - label.font_size), px(left + label.font_size), px(label.y)), 5u);
  }
  EXPECT_TRUE(legend_found);
  EXPECT_EQ(png.ink(0, 0, png.width_px - 1, 3), 0u);  // white paper above the title

  const std::string font_family = attribute(svg.substr(0, svg.find('>', svg.find("<svg "))), "font-family");
  const std::string first_family = font_family.substr(0, font_family.find(','));
  std::string all_text;
  for (const SvgLabel& label : labels) all_text += label.text;
  const FontCoverage font = font_coverage(first_family, all_text);
  EXPECT_EQ(font.matched_family, first_family) << "the plots' font is not installed (fonts-dejavu-core)";
  EXPECT_TRUE(font.missing.empty()) << font.missing.size() << " characters without a glyph";
}

// Last in the file: the fixture's server is shared by the suite, and this test adds a succeeded
// job that the runout table above would count.
// scree fields: every hazard field file of a job that asked for them, byte for byte what the
// server serves; a job without fields fails with the server's reason. The same job has a barrier
// and a station: scree plot adds the hydrograph and the barrier's load to its panels.
TEST_F(ClientResults, FieldsWritesEveryHazardFieldFile) {
  nlohmann::json spec = tiny_spec("fields");
  spec["observables"]["hazard_fields"] = {{"cell_size_m", 0.02}};
  spec["flume"]["meshes"] = nlohmann::json::parse(R"([{"name": "dam", "role": "barrier",
      "vertices_m": [[1.0, -0.1, 0.0], [1.0, 0.1, 0.0], [1.0, 0.1, 0.05], [1.0, -0.1, 0.05]],
      "triangles": [[0, 1, 2], [0, 2, 3]]}])");
  const ClientRun submitted = client({"submit", write_json(dir(), "fields.json", spec), "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string id = submitted.out.substr(0, submitted.out.find('\n'));
  const std::string out = (dir() / "fields").string();
  const ClientRun run = client({"fields", id, "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote 11 files"), std::string::npos) << run.out;
  EXPECT_EQ(read_file(out + "/max_depth_m.tif").substr(0, 4), std::string("II*\0", 4));
  EXPECT_EQ(read_file(out + "/deposit_depth_m.asc").rfind("ncols ", 0), 0u);
  EXPECT_NE(read_file(out + "/impact-area.geojson").find("MultiPolygon"), std::string::npos);
  const ClientRun none = client({"fields", finished_job_id(), "--out", out});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("observables.hazard_fields"), std::string::npos) << none.err;
  EXPECT_EQ(client({"fields", id}).exit_code, 2);  // no --out
  // In a map frame of the caller's choosing: the server shifts every file; a bad code is refused.
  const std::string mapped = (dir() / "fields-mapped").string();
  const ClientRun in_map = client({"fields", id, "--out", mapped, "--epsg", "2056", "--origin-m", "2600000,1200000"});
  ASSERT_EQ(in_map.exit_code, 0) << in_map.err;
  const auto corner = [](const std::string& text) {
    const std::size_t at = text.find("xllcorner ");
    return at == std::string::npos ? 0.0 : std::stod(text.substr(at + 10));
  };
  EXPECT_NEAR(corner(read_file(mapped + "/deposit_depth_m.asc")) - corner(read_file(out + "/deposit_depth_m.asc")),
              2600000.0, 1e-6);
  EXPECT_NE(client({"fields", id, "--out", mapped, "--epsg", "7"}).exit_code, 0);
  EXPECT_EQ(client({"fields", id, "--out", mapped, "--origin-m", "1,2"}).exit_code, 2);
  const std::string plot_path = (dir() / "fields-plot.svg").string();
  const ClientRun plot = client({"plot", id, "--out", plot_path});
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  const std::string svg = read_file(plot_path);
  EXPECT_TRUE(xml_elements_balanced(svg));
  EXPECT_NE(svg.find("Discharge at the stations"), std::string::npos);
  EXPECT_NE(svg.find("Load on barrier"), std::string::npos);
  EXPECT_NE(svg.find("Angle of reach"), std::string::npos);
}

// examples/terrain/gully_release.json end to end through the server: the client sends the gully
// raster's bytes and the release GeoJSON, the server runs the job, scree fields fetches GeoTIFFs in
// the spec's map frame (EPSG:2056), which GDAL reads with that CRS and extent where it is installed.
TEST_F(ClientResults, TheGullyExampleRunsThroughTheServerToMappedGeoTiffs) {
  const std::string example = std::string(SCREE_EXAMPLES_DIR) + "/terrain/gully_release.json";
  const ClientRun submitted = client({"submit", example, "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string id = submitted.out.substr(0, submitted.out.find('\n'));
  const std::string out = (dir() / "gully-fields").string();
  const ClientRun run = client({"fields", id, "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string tif = out + "/max_depth_m.tif";
  EXPECT_EQ(read_file(tif).substr(0, 4), std::string("II*\0", 4));
  // The ESRI ASCII twin: the west edge at the map easting of world x = -1.2 m.
  const std::string asc = read_file(out + "/deposit_depth_m.asc");
  const std::size_t at = asc.find("xllcorner ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(asc.substr(at + 10)), 2599998.8, 1e-6);
  if (std::system("command -v gdalinfo > /dev/null 2>&1") == 0) {
    std::string text;
    if (FILE* pipe = popen(("gdalinfo " + tif + " 2>&1").c_str(), "r")) {
      char buf[4096];
      while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) text.append(buf, n);
      pclose(pipe);
    }
    EXPECT_NE(text.find("ID[\"EPSG\",2056]"), std::string::npos) << text;
    EXPECT_NE(text.find("Upper Left  ( 2599998.800, 1200000.400)"), std::string::npos) << text;
    EXPECT_NE(text.find("Lower Right ( 2600001.200, 1199999.600)"), std::string::npos) << text;
  }
}

TEST_F(ClientResults, AJobOfClumpsRunsThroughTheServerAndCountsEachClumpOnce) {
  nlohmann::json spec = tiny_spec("clumps");
  for (auto& species : spec["species"]) species["shape"] = {{"clump", "angular"}};
  const ClientRun submitted = client({"submit", write_json(dir(), "clumps.json", spec), "--wait"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string id = submitted.out.substr(0, submitted.out.find('\n'));
  const ClientRun run = client({"result", id});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(run.out);
  EXPECT_EQ(doc["spec"]["species"][0]["shape"], nlohmann::json({{"clump", "angular"}}));
  // Four spheres per clump in the engine, one grain per clump in the result.
  const double grains = doc["stats"]["particles_moving"].get<double>() + doc["stats"]["particles_lost"].get<double>();
  EXPECT_GT(grains, 0.0);
  double deposit_kg = 0.0;
  for (const auto& m : doc["deposit"]["mass_kg"]["all"]) deposit_kg += m.get<double>();
  double released_kg = 0.0;
  for (const auto& s : spec["species"]) released_kg += s["mass_kg"].get<double>();
  EXPECT_NEAR(deposit_kg + doc["stats"]["lost_mass_kg"].get<double>(), released_kg, 0.1 * released_kg);
}

}  // namespace
}  // namespace scree::client::test
