// libFuzzer harness: the label-image reader sedrock-flow takes its --image with (voxel::read_tiff_lattice,
// then voxel::read_tiff, as the flow stage calls them). The input is written to a file (libtiff
// reads by path). Expected outcome: a volume, or voxel::InputError / voxel::IoError naming the file
// (sedrock-flow exits 2 on both).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sedrock-fuzz-tiff-" + std::to_string(getpid()) + ".tif";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const auto lattice = sedrock::voxel::read_tiff_lattice(path);
    // The flow stage refuses images above its memory bound before reading the pixels; the
    // harness reads only images of at most 2^24 voxels (the fuzzer's 1 GiB allocation limit).
    const double voxels = double(lattice.dims[0]) * double(lattice.dims[1]) * double(lattice.dims[2]);
    if (voxels <= double(1 << 24)) (void)sedrock::voxel::read_tiff(path);
  } catch (const sedrock::voxel::InputError&) {
  } catch (const sedrock::voxel::IoError&) {
  }
  return 0;
}
