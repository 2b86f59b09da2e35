#include "scenario/vtk_writer.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace scree {

namespace {

// body_of: per moving particle its clump (Simulation::body_of_particle), written as "clump" (-1:
// none) to colour or group a clump's spheres in ParaView; empty: no such field.
void write_points_vtu(const std::filesystem::path& path, const ParticleStore& p, std::size_t begin, std::size_t end,
                      std::span<const std::uint32_t> body_of = {}) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.precision(9);
  const std::size_t n = end - begin;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid><Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3& x = p.position_m()[i];
    out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  }
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) out << k << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) out << k + 1 << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) out << "1\n";  // VTK_VERTEX
  out << "</DataArray>\n</Cells>\n<PointData Scalars=\"diameter_m\" Vectors=\"velocity_m_s\">\n";
  auto scalar = [&](const char* name, const char* type, auto value) {
    out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t i = begin; i < end; ++i) out << value(i) << '\n';
    out << "</DataArray>\n";
  };
  auto vector = [&](const char* name, std::span<const Vec3> v) {
    out << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = begin; i < end; ++i) out << v[i].x() << ' ' << v[i].y() << ' ' << v[i].z() << '\n';
    out << "</DataArray>\n";
  };
  scalar("radius_m", "Float64", [&](std::size_t i) { return p.radius_m()[i]; });
  scalar("diameter_m", "Float64", [&](std::size_t i) { return 2.0 * p.radius_m()[i]; });
  scalar("speed_m_s", "Float64", [&](std::size_t i) { return p.velocity_m_s()[i].norm(); });
  scalar("species", "Int32", [&](std::size_t i) { return static_cast<int>(p.species()[i]); });
  scalar("id", "UInt64", [&](std::size_t i) { return p.id()[i]; });
  if (!body_of.empty())
    scalar("clump", "Int64", [&](std::size_t i) {
      return body_of[i] == Simulation::kNoBody ? std::int64_t{-1} : static_cast<std::int64_t>(body_of[i]);
    });
  vector("velocity_m_s", p.velocity_m_s());
  vector("angular_velocity_rad_s", p.angular_velocity_rad_s());
  out << "</PointData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path directory) : dir_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create VTK directory " + dir_.string() + ": " + ec.message());
}

void VtkSeriesWriter::write_static(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  write_points_vtu(dir_ / "base.vtu", p, p.moving_count(), p.size());
  std::ofstream out(dir_ / "walls.vtu");
  if (!out) throw std::runtime_error("cannot write " + (dir_ / "walls.vtu").string());
  out.precision(9);
  std::size_t points = 0;
  for (const Wall& w : sim.walls()) points += w.vertex_count();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid><Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << sim.walls().size()
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Wall& w : sim.walls())
    for (std::size_t k = 0; k < w.vertex_count(); ++k)
      out << w.vertex(k).x() << ' ' << w.vertex(k).y() << ' ' << w.vertex(k).z() << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const Wall& w : sim.walls())
    for (std::size_t k = 0; k < w.vertex_count(); ++k) out << next++ << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  next = 0;
  for (const Wall& w : sim.walls()) out << (next += w.vertex_count()) << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < sim.walls().size(); ++k) out << "7\n";  // VTK_POLYGON
  // Per face: the mesh it belongs to (flume.meshes index; -1 for the flume's own walls) and its
  // material, to colour or threshold the meshes in ParaView.
  out << "</DataArray>\n</Cells>\n<CellData Scalars=\"surface\">\n"
      << "<DataArray type=\"Int32\" Name=\"surface\" format=\"ascii\">\n";
  for (const Wall& w : sim.walls())
    out << (w.surface_id == Wall::kNoSurface ? -1 : static_cast<long>(w.surface_id)) << '\n';
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
  for (const Wall& w : sim.walls()) out << w.material() << '\n';
  out << "</DataArray>\n</CellData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
}

void VtkSeriesWriter::write_frame(const Simulation& sim, double time_s, std::size_t frame) {
  char name[64];
  std::snprintf(name, sizeof name, "grains_%06zu.vtu", frame);
  write_points_vtu(dir_ / name, sim.particles(), 0, sim.particles().moving_count(),
                   sim.rigid_bodies().empty() ? std::span<const std::uint32_t>{} : sim.body_of_particle());
  frames_.emplace_back(time_s, name);
  std::ofstream pvd(dir_ / "grains.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : frames_) pvd << "<DataSet timestep=\"" << t << "\" file=\"" << file << "\"/>\n";
  pvd << "</Collection>\n</VTKFile>\n";
}

}  // namespace scree
