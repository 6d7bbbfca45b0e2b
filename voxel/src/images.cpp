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

namespace {

/// The lattice a TIFF's first page describes (dims from every page, checked alike), and its
/// description. Leaves `tif` at directory 0.
VoxelLattice tiff_lattice(TIFF* tif, const std::string& path) {
  VoxelLattice lattice;
  std::uint32_t w = 0, hgt = 0;
  char* desc = nullptr;
  std::string description;
  if (TIFFGetField(tif, TIFFTAG_IMAGEDESCRIPTION, &desc) && desc) description = desc;
  std::int64_t pages = 0;
  do {
    std::uint32_t pw = 0, ph = 0;
    std::uint16_t bits = 8, samples = 1, format = SAMPLEFORMAT_UINT;
    if (!TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &pw) || !TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &ph) || pw == 0 || ph == 0)
      throw IoError(path + ": page " + std::to_string(pages) + " has no image width or length");
    TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &format);
    if (bits != 8 || samples != 1 || format != SAMPLEFORMAT_UINT)
      throw IoError(path + ": page " + std::to_string(pages) + " is not 8-bit unsigned single-channel (BitsPerSample " +
                    std::to_string(bits) + ", SamplesPerPixel " + std::to_string(samples) +
                    "): a label image holds one uint8 label per voxel");
    if (pages == 0) {
      w = pw;
      hgt = ph;
    } else if (pw != w || ph != hgt) {
      throw IoError(path + ": page " + std::to_string(pages) + " is " + std::to_string(pw) + " x " + std::to_string(ph) +
                    ", page 0 " + std::to_string(w) + " x " + std::to_string(hgt) + ": the pages of a volume must agree");
    }
    ++pages;
    if (TIFFLastDirectory(tif)) break;
    // Another page is announced: a directory that cannot be read is a truncated or corrupt file,
    // not the end of the volume (libtiff's TIFFReadDirectory returns 0 for both).
    if (!TIFFReadDirectory(tif))
      throw IoError(path + ": page " + std::to_string(pages) + " is announced but its directory cannot be read (truncated or corrupt file)");
  } while (true);
  TIFFSetDirectory(tif, 0);
  lattice.dims = {w, hgt, pages};
  // The voxel size: sedrock's own key, else ImageJ's spacing and unit (Fiji, tifffile), else 0
  // (unknown: the caller must be told it).
  std::istringstream in(description);
  std::string line, unit;
  double spacing = 0;
  std::int64_t images = 0;
  auto number = [&](const std::string& text, const char* field) {
    try {
      std::size_t used = 0;
      const double x = std::stod(text, &used);
      if (used != text.size() && text.find_first_not_of(" \r\t", used) != std::string::npos) throw std::invalid_argument(text);
      return x;
    } catch (const std::exception&) {
      throw IoError(path + ": ImageDescription field '" + field + "' is not a number: '" + text + "'");
    }
  };
  while (std::getline(in, line)) {
    if (line.rfind("sedrock_voxel_m=", 0) == 0) lattice.voxel_m = number(line.substr(16), "sedrock_voxel_m");
    if (line.rfind("spacing=", 0) == 0) spacing = number(line.substr(8), "spacing");
    if (line.rfind("unit=", 0) == 0) unit = line.substr(5);
    if (line.rfind("images=", 0) == 0) images = std::int64_t(number(line.substr(7), "images"));
    if (line.rfind("sedrock_origin_m=", 0) == 0) {
      std::istringstream o(line.substr(17));
      char c1 = 0, c2 = 0;
      o >> lattice.origin_m[0] >> c1 >> lattice.origin_m[1] >> c2 >> lattice.origin_m[2];
      if (!o || c1 != ',' || c2 != ',')
        throw IoError(path + ": ImageDescription field 'sedrock_origin_m' is not three numbers x,y,z: '" + line.substr(17) + "'");
    }
  }
  // ImageJ's header gives the page count (images=, slices=): fewer pages is a truncated file.
  if (images > 0 && images != pages)
    throw IoError(path + ": " + std::to_string(pages) + " pages, but its ImageJ header says images=" + std::to_string(images) +
                  " (truncated or corrupt file)");
  if (lattice.voxel_m == 0 && spacing > 0) {
    const double scale = unit == "micron" || unit == "um" || unit == "\\u00B5m" ? 1e-6
                         : unit == "mm" ? 1e-3 : unit == "nm" ? 1e-9 : unit == "m" ? 1.0 : 0.0;
    lattice.voxel_m = spacing * scale;
  }
  if (!std::isfinite(lattice.voxel_m) || lattice.voxel_m < 0)
    throw IoError(path + ": voxel size " + std::to_string(lattice.voxel_m) + " m is not a finite positive length");
  for (double o : lattice.origin_m)
    if (!std::isfinite(o)) throw IoError(path + ": 'sedrock_origin_m' is not finite");
  return lattice;
}

}  // namespace

VoxelLattice read_tiff_lattice(const std::string& path) {
  TIFFSetWarningHandler(nullptr);
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  if (!tif) throw IoError("cannot open " + path + " as a TIFF");
  try {
    const VoxelLattice l = tiff_lattice(tif, path);
    TIFFClose(tif);
    return l;
  } catch (...) {
    TIFFClose(tif);
    throw;
  }
}

LabelVolume read_tiff(const std::string& path) {
  TIFFSetWarningHandler(nullptr);
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  if (!tif) throw IoError("cannot open " + path + " as a TIFF");
  LabelVolume v;
  try {
    v.lattice = tiff_lattice(tif, path);
  } catch (...) {
    TIFFClose(tif);
    throw;
  }
  if (v.lattice.count() > kMaxVoxels) {
    TIFFClose(tif);
    throw IoError(path + ": " + std::to_string(v.lattice.count()) + " voxels exceed the limit of " + std::to_string(kMaxVoxels));
  }
  const std::int64_t pages = v.lattice.dims[2];
  const auto hgt = static_cast<std::uint32_t>(v.lattice.dims[1]);
  v.labels.resize(static_cast<std::size_t>(v.lattice.count()));
  for (std::int64_t k = 0; k < pages; ++k) {
    TIFFSetDirectory(tif, static_cast<tdir_t>(k));
    for (std::uint32_t row = 0; row < hgt; ++row) {
      if (TIFFReadScanline(tif, v.labels.data() + v.index(0, row, k), row) < 0) {
        TIFFClose(tif);
        throw IoError(path + ": cannot read row " + std::to_string(row) + " of page " + std::to_string(k) +
                      " (truncated or corrupt file)");
      }
    }
  }
  TIFFClose(tif);
  return v;
}

void check_labels(const LabelVolume& v, const std::string& what) {
  for (std::size_t n = 0; n < v.labels.size(); ++n)
    if (v.labels[n] > 3) {
      const auto& d = v.lattice.dims;
      const auto i = static_cast<std::int64_t>(n) % d[0], j = (static_cast<std::int64_t>(n) / d[0]) % d[1],
                 k = static_cast<std::int64_t>(n) / (d[0] * d[1]);
      throw IoError(what + ": label " + std::to_string(v.labels[n]) + " at voxel (" + std::to_string(i) + ", " +
                    std::to_string(j) + ", " + std::to_string(k) + ") is not 0 pore, 1 grain, 2 cement or 3 clay");
    }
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
