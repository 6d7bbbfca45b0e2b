// The labelled cross-section of section_picture.hpp, drawn on the cairo Canvas of plot.hpp.
#include "sedrock/stages/section_picture.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "sedrock/stages/plot.hpp"
#include "sedrock/voxel/errors.hpp"

namespace sedrock::app {

int section_zoom(std::int64_t smallest) { return smallest < 200 ? 3 : (smallest < 400 ? 2 : 1); }

void write_label_section(const std::string& path, const voxel::LabelVolume& v, int axis, std::int64_t index,
                         const std::string& title, int zoom) {
  const voxel::RgbImage slice = voxel::cross_section(v, axis, index, 1);  // checks axis and index
  zoom = std::max(1, zoom);
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  // Which labels the slice holds, for the legend.
  std::array<bool, 4> present{};
  for (std::int64_t j = 0; j < v.lattice.dims[b]; ++j)
    for (std::int64_t i = 0; i < v.lattice.dims[a]; ++i) {
      std::int64_t c[3];
      c[axis] = index;
      c[a] = i;
      c[b] = j;
      const std::uint8_t l = v.at(c[0], c[1], c[2]);
      if (l < 4) present[l] = true;
    }
  static constexpr const char* kName[4] = {"pore", "grain", "cement", "clay"};
  std::vector<LegendEntry> legend;
  for (std::uint8_t l = 0; l < 4; ++l)
    if (present[l]) legend.push_back({kName[l], voxel::label_colour(l)});

  const int margin = 16, top = 40;
  const int map_w = slice.width * zoom, map_h = slice.height * zoom;
  const auto lsize = legend_size(legend);
  const int width = std::max({2 * margin + map_w, 2 * margin + lsize[0] + 160, 320});
  const int height = top + map_h + 34 + lsize[1] + 12;
  Canvas cv(width, height);
  cv.text(margin, 10, title, colours::black, Canvas::fit_scale(title, 1.3, width - 2 * margin));
  cv.draw_image(margin, top, slice, zoom);
  cv.rect(margin - 1, top - 1, margin + map_w, top + map_h, colours::black);
  std::ostringstream axes;
  axes << kAxis[a] << " right, " << kAxis[b] << " up; " << slice.width << " x " << slice.height << " voxels of "
       << v.lattice.voxel_m * 1e6 << " µm";
  cv.text(margin, top + map_h + 6, axes.str(), colours::black, Canvas::fit_scale(axes.str(), 1, width - 2 * margin));
  const int row = top + map_h + 30;
  draw_legend(cv, margin, row, legend);
  const int bar_x = margin + lsize[0] + 24;
  draw_scale_bar(cv, bar_x, row + 6, zoom / v.lattice.voxel_m, std::max(20, width - margin - bar_x - 10));
  cv.write(path);
}

void write_middle_section(const std::string& path, const voxel::LabelVolume& v, int axis, const std::string& what) {
  const auto& d = v.lattice.dims;
  if (axis < 0 || axis > 2) throw voxel::InputError("cross section: axis must be 0, 1 or 2");
  const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  const std::int64_t mid = d[axis] / 2;
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  std::ostringstream t;
  t.precision(4);
  t << what << ": section " << kAxis[axis] << " = " << v.lattice.centre_m(axis, mid) * 1e3
    << " mm";
  write_label_section(path, v, axis, mid, t.str(), section_zoom(std::min(d[a], d[b])));
}

}  // namespace sedrock::app
