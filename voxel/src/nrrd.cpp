// The label image as NRRD, written tile by tile (nrrd.hpp).
#include "sedrock/voxel/nrrd.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"

namespace sedrock::voxel {

namespace {
std::string raw_name_of(const std::string& nhdr) {
  const std::filesystem::path p(nhdr);
  return (p.parent_path() / (p.stem().string() + ".raw")).string();
}
std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

NrrdWriter::NrrdWriter(const std::string& nhdr_path, const VoxelLattice& whole)
    : nhdr_(nhdr_path), raw_(raw_name_of(nhdr_path)), whole_(whole) {
  const std::string tmp = raw_ + ".tmp";
  fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) throw IoError("cannot create '" + tmp + "': " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(whole.count())) != 0)
    throw IoError("cannot size '" + tmp + "' to " + std::to_string(whole.count()) + " bytes: " + std::strerror(errno));
}

NrrdWriter::~NrrdWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(raw_ + ".tmp", ec);
  }
}

void NrrdWriter::write(const LabelVolume& t) {
  const auto& d = t.lattice.dims;
  const auto& f = t.lattice.first;
  for (int a = 0; a < 3; ++a)
    if (f[a] < whole_.first[a] || f[a] + d[a] > whole_.first[a] + whole_.dims[a])
      throw IoError("nrrd: a tile outside the image");
  const auto& w = whole_.dims;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j) {
      const std::int64_t gi = f[0] - whole_.first[0], gj = f[1] - whole_.first[1] + j, gk = f[2] - whole_.first[2] + k;
      const off_t at = static_cast<off_t>((gk * w[1] + gj) * w[0] + gi);
      const std::uint8_t* row = t.labels.data() + t.index(0, j, k);
      std::size_t left = static_cast<std::size_t>(d[0]);
      off_t pos = at;
      while (left > 0) {
        const ssize_t n = ::pwrite(fd_, row, left, pos);
        if (n <= 0) throw IoError("cannot write '" + raw_ + ".tmp': " + std::strerror(errno));
        left -= static_cast<std::size_t>(n);
        row += n;
        pos += n;
      }
    }
}

void NrrdWriter::commit() {
  if (::fsync(fd_) != 0 || ::close(fd_) != 0) {
    fd_ = -1;
    throw IoError("cannot finish '" + raw_ + ".tmp': " + std::strerror(errno));
  }
  fd_ = -1;
  const double h = whole_.voxel_m;
  std::ostringstream o;
  o << "NRRD0004\n# sedrock labels: 0 pore, 1 grain, 2 cement, 3 clay; SI units (metres)\n";
  o << "type: uint8\ndimension: 3\nspace dimension: 3\n";
  o << "sizes: " << whole_.dims[0] << ' ' << whole_.dims[1] << ' ' << whole_.dims[2] << "\n";
  o << "space directions: (" << g17(h) << ",0,0) (0," << g17(h) << ",0) (0,0," << g17(h) << ")\n";
  o << "space origin: (" << g17(whole_.centre_m(0, 0)) << ',' << g17(whole_.centre_m(1, 0)) << ','
    << g17(whole_.centre_m(2, 0)) << ")\n";
  o << "space units: \"m\" \"m\" \"m\"\ncenterings: cell cell cell\nencoding: raw\n";
  o << "data file: " << std::filesystem::path(raw_).filename().string() << "\n";
  const std::string tmp = nhdr_ + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << o.str();
    if (!f) throw IoError("cannot write '" + tmp + "'");
  }
  commit_file(raw_ + ".tmp", raw_);
  commit_file(tmp, nhdr_);
  committed_ = true;
}

LabelVolume read_nrrd(const std::string& nhdr_path) {
  std::ifstream in(nhdr_path);
  if (!in) throw InputError("cannot open '" + nhdr_path + "'");
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0) throw InputError("'" + nhdr_path + "' is not a NRRD header");
  LabelVolume v;
  std::string data_file;
  bool sized = false, spaced = false, origin = false;
  auto bad = [&](const std::string& why) { throw InputError("'" + nhdr_path + "': " + why); };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) bad("a line without 'field: value': " + line);
    const std::string key = line.substr(0, colon), val = line.substr(colon + 2);
    if (key == "type" && val != "uint8") bad("type must be uint8");
    if (key == "dimension" && val != "3") bad("dimension must be 3");
    if (key == "encoding" && val != "raw") bad("encoding must be raw");
    if (key == "sizes") {
      std::istringstream s(val);
      if (!(s >> v.lattice.dims[0] >> v.lattice.dims[1] >> v.lattice.dims[2])) bad("sizes needs three numbers");
      for (auto d : v.lattice.dims)
        if (d < 1) bad("sizes must be positive");
      sized = true;
    }
    if (key == "space directions") {
      double h = 0;
      if (std::sscanf(val.c_str(), "(%lf,", &h) != 1 || !(h > 0) || !std::isfinite(h)) bad("space directions: no voxel size");
      v.lattice.voxel_m = h;
      spaced = true;
    }
    if (key == "space origin") {
      double c[3];
      if (std::sscanf(val.c_str(), "(%lf,%lf,%lf)", &c[0], &c[1], &c[2]) != 3) bad("space origin needs (x,y,z)");
      for (int a = 0; a < 3; ++a) v.lattice.origin_m[a] = c[a];  // the centre of voxel 0, corrected below
      origin = true;
    }
    if (key == "data file") data_file = val;
  }
  if (!sized || !spaced || !origin || data_file.empty()) bad("needs sizes, space directions, space origin and data file");
  for (int a = 0; a < 3; ++a) v.lattice.origin_m[a] -= 0.5 * v.lattice.voxel_m;
  // Checked before anything is allocated: the product, then the data file's length.
  if (static_cast<double>(v.lattice.dims[0]) * static_cast<double>(v.lattice.dims[1]) *
          static_cast<double>(v.lattice.dims[2]) > static_cast<double>(kMaxVoxels))
    bad("sizes: more than 2^31 voxels");
  const std::string raw = (std::filesystem::path(nhdr_path).parent_path() / data_file).string();
  std::ifstream r(raw, std::ios::binary);
  if (!r) bad("cannot open its data file '" + raw + "'");
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(raw, ec);
  if (ec || bytes != static_cast<std::uintmax_t>(v.lattice.count()))
    bad("its data file '" + raw + "' does not hold exactly " + std::to_string(v.lattice.count()) + " bytes");
  v.labels.resize(static_cast<std::size_t>(v.lattice.count()));
  r.read(reinterpret_cast<char*>(v.labels.data()), static_cast<std::streamsize>(v.labels.size()));
  if (r.gcount() != static_cast<std::streamsize>(v.labels.size()) || r.peek() != EOF)
    bad("its data file '" + raw + "' does not hold exactly " + std::to_string(v.labels.size()) + " bytes");
  check_labels(v, nhdr_path);
  return v;
}

}  // namespace sedrock::voxel
