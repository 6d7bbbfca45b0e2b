// Snapshots for ParaView: VTK XML PolyData (.vtp), one vertex per grain with radius and id.
#pragma once
#include <string>
#include <vector>

#include "sedrock/dem/pack.hpp"

namespace sedrock::dem {

/// @brief Write grains as points with "radius" (m) and "id" point data; atomic. Use ParaView's
/// Glyph filter (sphere, scale by radius) to see them.
void write_vtp(const std::string& path, const Pack& pack);

/// A bond drawn as a line between two grains (indices into the pack) with its state
/// (0 intact, 1 broken in tension, 2 broken in shear).
struct VtpBond {
  std::size_t a = 0, b = 0;
  int state = 0;
};

/// @brief As write_vtp, plus the bonds as lines with cell data "bond_state" (-1 on the grains'
/// vertices). In ParaView: Threshold on bond_state to show the broken ones.
void write_vtp(const std::string& path, const Pack& pack, const std::vector<VtpBond>& bonds);

}  // namespace sedrock::dem
