// ASCII VTK XML PolyData writer.
#include "sedrock/dem/vtk_io.hpp"

#include <iomanip>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"

namespace sedrock::dem {

void write_vtp(const std::string& path, const Pack& pack) {
  std::ostringstream o;
  const std::size_t n = pack.grains.size();
  o << std::setprecision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n"
    << "<PointData Scalars=\"radius\">\n<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (const auto& g : pack.grains) o << g.r << '\n';
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  for (const auto& g : pack.grains) o << g.id << '\n';
  o << "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& g : pack.grains) o << g.x << ' ' << g.y << ' ' << g.z << '\n';
  o << "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << i << '\n';
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << i + 1 << '\n';
  o << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  write_file_atomic(path, o.str());
}

}  // namespace sedrock::dem
