// ASCII VTK XML PolyData writer.
#include "sedrock/dem/vtk_io.hpp"

#include <iomanip>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"

namespace sedrock::dem {

void write_vtp(const std::string& path, const Pack& pack) { write_vtp(path, pack, {}); }

void write_vtp(const std::string& path, const Pack& pack, const std::vector<VtpBond>& bonds) {
  std::ostringstream o;
  const std::size_t n = pack.grains.size();
  o << std::setprecision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\" NumberOfLines=\""
    << bonds.size() << "\">\n"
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
  o << "</DataArray>\n</Verts>\n";
  if (!bonds.empty()) {
    o << "<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& b : bonds) o << b.a << ' ' << b.b << '\n';
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < bonds.size(); ++k) o << 2 * (k + 1) << '\n';
    o << "</DataArray>\n</Lines>\n<CellData Scalars=\"bond_state\">\n"
      << "<DataArray type=\"Int32\" Name=\"bond_state\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << "-1\n";
    for (const auto& b : bonds) o << b.state << '\n';
    o << "</DataArray>\n</CellData>\n";
  }
  o << "</Piece>\n</PolyData>\n</VTKFile>\n";
  write_file_atomic(path, o.str());
}

}  // namespace sedrock::dem
