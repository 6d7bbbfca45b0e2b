// The label image as NRRD: a detached header (labels.nhdr) and the raw uint8 labels (labels.raw,
// x fastest, then y, then z), written piece by piece, so that an image larger than memory is
// written tile by tile (voxel/tiles.hpp). Fiji, 3D Slicer, ParaView and Python's pynrrd read it.
// The header gives the voxel size and the centre of voxel (0,0,0) in metres.
#pragma once
#include <string>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// Writes one whole image's labels.raw from its tiles, then its header; nothing appears under the
/// final names until commit() (both are written as `.tmp` and renamed).
class NrrdWriter {
 public:
  /// @param nhdr_path the header's path; the raw file is its name with `.raw` for `.nhdr`
  /// @param whole     the whole image's lattice
  NrrdWriter(const std::string& nhdr_path, const VoxelLattice& whole);
  ~NrrdWriter();
  NrrdWriter(const NrrdWriter&) = delete;
  NrrdWriter& operator=(const NrrdWriter&) = delete;
  /// Write the labels of `tile` (its lattice a tile of the whole: `first` and `dims` inside it).
  void write(const LabelVolume& tile);
  /// Write the header and rename both files. Throws IoError.
  void commit();
  const std::string& raw_path() const { return raw_; }

 private:
  std::string nhdr_, raw_;
  VoxelLattice whole_;
  int fd_ = -1;
  bool committed_ = false;
};

/// @brief Read a labels.nhdr written by NrrdWriter (its raw file beside it). Throws InputError on a
/// header that is not sedrock's (type uint8, dimension 3, raw encoding, sizes, space directions
/// and origin), sizes of more than 2^31 voxels (the image is read whole), a raw file of the wrong
/// size (checked before the image is allocated) or a value that is not a label.
LabelVolume read_nrrd(const std::string& nhdr_path);

}  // namespace sedrock::voxel
