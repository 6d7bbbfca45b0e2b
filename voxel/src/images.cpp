// TIFF (libtiff) and PNG (libpng) writers for label volumes.
#include "sedrock/voxel/images.hpp"

#include <png.h>
#include <tiffio.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
  }
}

void write_tiff(const std::string& path, const LabelVolume& v) {
  const auto& d = v.lattice.dims;
  if (d[0] > 65535 * 16 || d[1] > 65535 * 16) throw IoError("tiff: image too wide");
  const std::string tmp = path + ".tmp";
  const std::int64_t bytes = v.lattice.count();
  TIFF* tif = TIFFOpen(tmp.c_str(), bytes > (std::int64_t{1} << 31) ? "w8" : "w");
  if (!tif) throw IoError("cannot open " + tmp + " for writing");
  const double h = v.lattice.voxel_m;
  // ImageJ's convention (and tifffile's imagej=True writer): XResolution in pixels per *unit* of
  // the description (here micron) with ResolutionUnit NONE; Fiji then shows h µm per pixel.
  const double px_per_um = 1e-6 / h;
  std::ostringstream desc;
  desc.precision(12);
  desc << "ImageJ=1.54f\nimages=" << d[2] << "\nslices=" << d[2] << "\nunit=micron\nspacing=" << h * 1e6
       << "\nloop=false\nmin=0.0\nmax=3.0\n"
       << "xorigin=" << -v.lattice.origin_m[0] / h << "\nyorigin=" << -v.lattice.origin_m[1] / h
       << "\nzorigin=" << -v.lattice.origin_m[2] / h << "\nsedrock_voxel_m=" << h << "\nsedrock_origin_m="
       << v.lattice.origin_m[0] << "," << v.lattice.origin_m[1] << "," << v.lattice.origin_m[2]
       << "\nsedrock_labels=0 pore, 1 grain, 2 cement, 3 clay\n";
  const std::string description = desc.str();
  bool ok = true;
  for (std::int64_t k = 0; k < d[2] && ok; ++k) {
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(d[0]));
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(d[1]));
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_UINT);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, static_cast<std::uint32_t>(d[1]));
    TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_NONE);
    TIFFSetField(tif, TIFFTAG_XRESOLUTION, static_cast<float>(px_per_um));
    TIFFSetField(tif, TIFFTAG_YRESOLUTION, static_cast<float>(px_per_um));
    TIFFSetField(tif, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
    TIFFSetField(tif, TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(std::min<std::int64_t>(k, 65535)),
                 static_cast<std::uint16_t>(std::min<std::int64_t>(d[2], 65535)));
    if (k == 0) TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
    const std::uint8_t* slice = v.labels.data() + v.index(0, 0, k);
    if (TIFFWriteEncodedStrip(tif, 0, const_cast<std::uint8_t*>(slice), static_cast<tmsize_t>(d[0] * d[1])) < 0) {
      ok = false;
    }
    ok = ok && TIFFWriteDirectory(tif);
  }
  TIFFClose(tif);
  if (!ok) {
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path);
  }
  commit_file(tmp, path);
}

LabelVolume read_tiff(const std::string& path) {
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  if (!tif) throw IoError("cannot open " + path);
  LabelVolume v;
  std::uint32_t w = 0, hgt = 0;
  TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &hgt);
  char* desc = nullptr;
  std::string description;
  if (TIFFGetField(tif, TIFFTAG_IMAGEDESCRIPTION, &desc) && desc) description = desc;
  std::int64_t pages = 0;
  do { ++pages; } while (TIFFReadDirectory(tif));
  TIFFSetDirectory(tif, 0);
  v.lattice.dims = {w, hgt, pages};
  std::istringstream in(description);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("sedrock_voxel_m=", 0) == 0) v.lattice.voxel_m = std::stod(line.substr(16));
    if (line.rfind("sedrock_origin_m=", 0) == 0) {
      std::istringstream o(line.substr(17));
      char comma;
      o >> v.lattice.origin_m[0] >> comma >> v.lattice.origin_m[1] >> comma >> v.lattice.origin_m[2];
    }
  }
  v.labels.resize(static_cast<std::size_t>(v.lattice.count()));
  for (std::int64_t k = 0; k < pages; ++k) {
    TIFFSetDirectory(tif, static_cast<tdir_t>(k));
    for (std::uint32_t row = 0; row < hgt; ++row) {
      if (TIFFReadScanline(tif, v.labels.data() + v.index(0, row, k), row) < 0) {
        TIFFClose(tif);
        throw IoError("cannot read " + path);
      }
    }
  }
  TIFFClose(tif);
  return v;
}

std::array<std::uint8_t, 3> label_colour(std::uint8_t label) {
  switch (label) {
    case 0: return {255, 255, 255};
    case 1: return {150, 150, 150};
    case 2: return {0, 0, 0};
    case 3: return {204, 140, 40};
    default: return {255, 0, 255};
  }
}

RgbImage cross_section(const LabelVolume& v, int axis, std::int64_t index, int scale) {
  if (axis < 0 || axis > 2) throw InputError("cross section: axis must be 0, 1 or 2");
  if (index < 0 || index >= v.lattice.dims[axis]) throw InputError("cross section: index outside the volume");
  if (scale < 1) scale = 1;
  const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  RgbImage im;
  im.width = static_cast<int>(v.lattice.dims[a]) * scale;
  im.height = static_cast<int>(v.lattice.dims[b]) * scale;
  im.rgb.resize(3 * static_cast<std::size_t>(im.width) * im.height);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      std::int64_t c[3];
      c[axis] = index;
      c[a] = x / scale;
      c[b] = v.lattice.dims[b] - 1 - y / scale;
      im.set(x, y, label_colour(v.at(c[0], c[1], c[2])));
    }
  return im;
}

void write_png(const std::string& path, const RgbImage& im) {
  const std::string tmp = path + ".tmp";
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw IoError("cannot open " + tmp + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path);
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(im.width), static_cast<png_uint_32>(im.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < im.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(im.rgb.data() + 3 * static_cast<std::size_t>(y) * im.width));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path);
  }
  commit_file(tmp, path);
}

}  // namespace sedrock::voxel
