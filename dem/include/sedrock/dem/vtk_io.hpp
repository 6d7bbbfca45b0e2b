// Snapshots for ParaView: VTK XML PolyData (.vtp), one vertex per grain with radius and id.
#pragma once
#include <string>

#include "sedrock/dem/pack.hpp"

namespace sedrock::dem {

/// @brief Write grains as points with "radius" (m) and "id" point data; atomic. Use ParaView's
/// Glyph filter (sphere, scale by radius) to see them.
void write_vtp(const std::string& path, const Pack& pack);

}  // namespace sedrock::dem
