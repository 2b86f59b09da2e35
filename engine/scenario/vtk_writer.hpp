#pragma once
// ParaView output: VTK XML unstructured grids (.vtu) of the moving grains at each output time,
// the fixed base spheres and the walls once, and a .pvd collection that ParaView opens as a time
// series (VTK file formats, Kitware, "VTK XML Formats"). Grains are points with radius,
// diameter, velocity, speed, angular velocity, species and id: use ParaView's Glyph filter with
// a sphere scaled by "diameter_m" to see them.
#include <filesystem>
#include <string>
#include <vector>

#include "simulation/simulation.hpp"

namespace scree {

class VtkSeriesWriter {
 public:
  // Creates the directory; throws std::runtime_error if it cannot.
  explicit VtkSeriesWriter(std::filesystem::path directory);
  // Writes walls.vtu and base.vtu (fixed particles).
  void write_static(const Simulation& sim);
  // Writes grains_<frame>.vtu and rewrites grains.pvd.
  void write_frame(const Simulation& sim, double time_s, std::size_t frame);

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace scree
