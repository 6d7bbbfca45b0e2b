// VTK XML ImageData writer (vtk_image.hpp).
#include "sedrock/voxel/vtk_image.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"

namespace sedrock::voxel {

void write_vti(const std::string& path, const LabelVolume& v, const std::vector<float>& vectors,
               const std::string& vectors_name) {
  const std::uint64_t n = static_cast<std::uint64_t>(v.lattice.count());
  if (v.labels.size() != n) throw InputError("vti: the label volume is inconsistent");
  const bool with_vectors = !vectors.empty();
  if (with_vectors && vectors.size() != 3 * n)
    throw InputError("vti: '" + vectors_name + "' needs 3 values per voxel (" + std::to_string(3 * n) + "), got " +
                     std::to_string(vectors.size()));
  const auto& d = v.lattice.dims;
  const double h = v.lattice.voxel_m;
  std::ostringstream head;
  head.precision(12);
  head << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <ImageData WholeExtent=\"0 " << d[0] << " 0 " << d[1] << " 0 " << d[2] << "\" Origin=\""
       << v.lattice.origin_m[0] << " " << v.lattice.origin_m[1] << " " << v.lattice.origin_m[2] << "\" Spacing=\"" << h
       << " " << h << " " << h << "\">\n"
       << "    <Piece Extent=\"0 " << d[0] << " 0 " << d[1] << " 0 " << d[2] << "\">\n"
       << "      <CellData Scalars=\"labels\"" << (with_vectors ? " Vectors=\"" + vectors_name + "\"" : "") << ">\n"
       << "        <DataArray type=\"UInt8\" Name=\"labels\" format=\"appended\" offset=\"0\"/>\n";
  if (with_vectors)
    head << "        <DataArray type=\"Float32\" Name=\"" << vectors_name
         << "\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" << 8 + n << "\"/>\n";
  head << "      </CellData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw IoError("cannot open " + tmp + " for writing");
    const std::string s = head.str();
    f.write(s.data(), static_cast<std::streamsize>(s.size()));
    const std::uint64_t label_bytes = n;
    f.write(reinterpret_cast<const char*>(&label_bytes), 8);
    f.write(reinterpret_cast<const char*>(v.labels.data()), static_cast<std::streamsize>(n));
    if (with_vectors) {
      const std::uint64_t vector_bytes = 3 * n * sizeof(float);
      f.write(reinterpret_cast<const char*>(&vector_bytes), 8);
      f.write(reinterpret_cast<const char*>(vectors.data()), static_cast<std::streamsize>(vector_bytes));
    }
    f << "\n  </AppendedData>\n</VTKFile>\n";
    f.flush();
    if (!f) {
      f.close();
      std::remove(tmp.c_str());
      throw IoError("cannot write " + tmp);
    }
  }
  commit_file(tmp, path);
}

}  // namespace sedrock::voxel
