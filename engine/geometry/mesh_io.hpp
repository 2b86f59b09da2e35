#pragma once
// Readers of triangle-mesh files for mesh walls: STL (ASCII and binary) and Wavefront OBJ.
//
// Formats:
//  - STL: 3D Systems, StereoLithography Interface Specification, 1989 (ASCII: solid / facet normal
//    / outer loop / vertex ×3 / endloop / endfacet / endsolid; binary: 80-byte header, uint32
//    little-endian triangle count, 50 bytes per triangle: normal 3×float32, vertices 3×3×float32,
//    uint16 attribute byte count). The stored facet normal is ignored: the vertex order a, b, c
//    defines the orientation, normal = (b-a)x(c-a).
//  - OBJ: Wavefront Advanced Visualizer manual, Appendix B1 (Object Files); only `v` and `f`
//    records are read, every other record is ignored.
//
// Every reader ends with weld_mesh(): equal (or nearly equal) vertices become one, degenerate
// triangles are dropped, and a mesh with no triangle left is an error. Coordinates are multiplied
// by `scale` (e.g. 1e-3 for a file in millimetres), so the result is in metres.
//
// No global state: every function is safe to call from several threads at once.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "geometry/triangle_mesh.hpp"

namespace scree {

// What is wrong and where: "line N: ..." for the text formats (1-based), "triangle K ..." (0-based)
// with its byte offset for binary STL; read_mesh_file() prefixes the path ("path: line 12: ...").
class MeshReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ASCII or binary STL. Binary when the size is exactly 84 + 50 × (the count at bytes 80..83) or
// when the bytes do not start with "solid"; otherwise ASCII is tried first, and binary when the
// ASCII parse fails on bytes that are not text (a binary header may start with "solid" too).
// Keywords are case-insensitive, any whitespace separates tokens, several solids may follow each
// other. A binary file longer than its triangle count needs is read up to that count.
// `dropped_degenerate` (optional) receives the number of triangles weld_mesh() dropped.
TriangleMesh parse_stl(std::string_view bytes, double scale = 1.0, std::size_t* dropped_degenerate = nullptr);

// Wavefront OBJ: `v x y z [further numbers]` (a w or vertex colours after x y z are ignored),
// `f` with `i`, `i/t`, `i//n` or `i/t/n` vertex references, 1-based, or negative (relative: -1 is
// the last vertex defined before the line). A positive index may refer to a vertex defined later in
// the file. A polygon with n > 3 vertices becomes the fan (v0, vk, vk+1), k = 1 .. n-2.
TriangleMesh parse_obj(std::string_view text, double scale = 1.0, std::size_t* dropped_degenerate = nullptr);

// By extension, case-insensitive: .stl -> parse_stl, .obj -> parse_obj, .asc -> an ESRI ASCII
// heightmap as terrain (parse_esri_ascii_terrain, raster_terrain.hpp), .tif/.tiff -> a GeoTIFF
// heightmap (parse_geotiff_terrain); otherwise MeshReadError("path: unsupported mesh format ...").
// Every message is prefixed by "path: ".
TriangleMesh read_mesh_file(const std::string& path, double scale = 1.0, std::size_t* dropped_degenerate = nullptr);

// The same, with the EPSG code of the projected CRS that a GeoTIFF names (none for the others).
struct MeshFile {
  TriangleMesh mesh;
  std::optional<int> epsg;
};
MeshFile read_mesh_file_with_crs(const std::string& path, double scale = 1.0,
                                 std::size_t* dropped_degenerate = nullptr);

// The final step of every reader, for a "triangle soup" (`soup.triangles` index `soup.vertices_m`;
// an index out of range is a MeshReadError).
//
// Welding rule: with d the diagonal of the bounding box of the referenced vertices and h = 1e-9 d,
// a vertex becomes the earliest already kept vertex whose coordinates all differ from its own by at
// most h (so vertices written with identical text always weld, and two that differ by less than h
// weld wherever they lie relative to the hash grid); otherwise it is kept. When d = 0, only exactly
// equal vertices weld. Kept vertices keep their first occurrence's position, in the order of first
// occurrence. Vertices are looked up in a hash map over a grid of cell size 2h: the cell of the
// vertex and, per axis, the neighbouring cell on the side of the nearer cell face (8 cells).
//
// Then triangles with two equal indices or a zero area, |(b-a)x(c-a)| <= 1e-14 d², are dropped
// (they carry no contact; counted in `dropped_degenerate`, optional), and vertices no kept
// triangle uses are removed (the others keep their order). The result may have no triangles.
TriangleMesh weld_mesh(const TriangleMesh& soup, std::size_t* dropped_degenerate = nullptr);

}  // namespace scree
