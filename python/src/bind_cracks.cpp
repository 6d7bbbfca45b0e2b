// Box counting of crack sets given as geometry (voxel/crack_box_count.hpp) and the fit of D
// (analysis/fractal.hpp), on NumPy arrays: 2D cracks as segments (N x 4: ax, ay, bx, by, metres),
// 3D cracks as discs (centres N x 3, unit normals N x 3, radii N), or crack centres as points.
// The arrays are copied into the C++ structs (a crack set is small).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "sedrock/analysis/fractal.hpp"
#include "sedrock/voxel/crack_box_count.hpp"
#include "sedrock/voxel/errors.hpp"

namespace py = pybind11;

namespace sedrock::python {

namespace {

using Array = py::array_t<double, py::array::c_style>;

voxel::CrackBoxCountOptions options_of(const std::vector<double>& sizes, int offsets, const std::string& statistic) {
  voxel::CrackBoxCountOptions o;
  o.box_sizes_m = sizes;
  o.offsets = offsets;
  if (offsets < 1 || offsets > 64) throw voxel::InputError("'offsets' must be between 1 and 64");
  if (statistic == "minimum") o.statistic = voxel::OffsetStatistic::Minimum;
  else if (statistic == "mean") o.statistic = voxel::OffsetStatistic::Mean;
  else throw voxel::InputError("'statistic' must be 'minimum' or 'mean', got '" + statistic + "'");
  return o;
}

voxel::AlignedBox box_of(const std::vector<double>& specimen, int nd) {
  if (specimen.size() != std::size_t(2 * nd))
    throw voxel::InputError("'specimen' must hold " + std::to_string(2 * nd) + " numbers (x0 x1 y0 y1" +
                            (nd == 3 ? " z0 z1)" : ")"));
  voxel::AlignedBox b;
  for (int a = 0; a < nd; ++a) {
    b.lo[std::size_t(a)] = specimen[std::size_t(2 * a)];
    b.hi[std::size_t(a)] = specimen[std::size_t(2 * a + 1)];
  }
  return b;
}

/// The box tests a count will make (each crack tests the boxes of its bounding box, at every size
/// and offset), refused above 1e10 (hours) before the work, as sedrock-cracks refuses it.
/// `extents` are each crack's bounding-box sides (m).
void check_work(const std::vector<std::array<double, 3>>& extents, int nd, const voxel::CrackBoxCountOptions& o) {
  double tests = 0;
  for (double a : o.box_sizes_m) {
    if (!(a > 0) || !std::isfinite(a)) throw voxel::InputError("'box_sizes_m' must be finite and > 0");
    for (const auto& e : extents) {
      double t = 1;
      for (int k = 0; k < nd; ++k)  // a crack that is not finite is refused by the count itself
        t *= 1 + (std::isfinite(e[std::size_t(k)]) ? e[std::size_t(k)] : 0.0) / a;
      tests += t;
    }
  }
  tests *= std::pow(double(o.offsets), nd);
  if (!(tests <= 1e10))
    throw voxel::InputError("'box_sizes_m': these sizes would take about " + std::to_string(tests) +
                            " box tests (more than 1e10, hours); use larger boxes or fewer 'offsets'");
}

void need_shape(const Array& a, py::ssize_t rows, py::ssize_t cols, const char* name) {
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || a.shape(1) != cols)
    throw voxel::InputError(std::string("'") + name + "' must be an N x " + std::to_string(cols) + " array of floats");
}

py::dict counts_dict(const std::vector<voxel::BoxCountAt>& counts) {
  std::vector<double> a, n, g;
  for (const auto& c : counts) {
    a.push_back(c.box_size_m);
    n.push_back(c.count);
    g.push_back(c.grid_boxes);
  }
  py::dict d;
  d["box_size_m"] = py::array_t<double>(py::ssize_t(a.size()), a.data());
  d["count"] = py::array_t<double>(py::ssize_t(n.size()), n.data());
  d["grid_boxes"] = py::array_t<double>(py::ssize_t(g.size()), g.data());
  return d;
}

/// The part every count shares: the options and the work bound checked, the specimen's box, the
/// count itself with the GIL released (`count(box, options)`), the result as arrays.
template <class Count>
py::dict counted(const std::vector<std::array<double, 3>>& extents, int nd, const std::vector<double>& specimen,
                 const std::vector<double>& sizes, int offsets, const std::string& statistic, Count count) {
  const auto o = options_of(sizes, offsets, statistic);
  check_work(extents, nd, o);
  const auto b = box_of(specimen, nd);
  std::vector<voxel::BoxCountAt> c;
  {
    py::gil_scoped_release release;
    c = count(b, o);
  }
  return counts_dict(c);
}

py::dict count_segments(const Array& seg, const std::vector<double>& specimen, const std::vector<double>& sizes, int offsets,
                        const std::string& statistic) {
  need_shape(seg, -1, 4, "segments");
  std::vector<voxel::Segment2> s(std::size_t(seg.shape(0)));
  auto v = seg.unchecked<2>();
  std::vector<std::array<double, 3>> ext(s.size());
  for (py::ssize_t i = 0; i < seg.shape(0); ++i) {
    s[std::size_t(i)] = {{v(i, 0), v(i, 1)}, {v(i, 2), v(i, 3)}};
    ext[std::size_t(i)] = {std::abs(v(i, 2) - v(i, 0)), std::abs(v(i, 3) - v(i, 1)), 0.0};
  }
  return counted(ext, 2, specimen, sizes, offsets, statistic,
                 [&](const voxel::AlignedBox& b, const voxel::CrackBoxCountOptions& o) { return voxel::box_count_segments_2(s, b, o); });
}

py::dict count_discs(const Array& centres, const Array& normals, const Array& radii, const std::vector<double>& specimen,
                     const std::vector<double>& sizes, int offsets, const std::string& statistic) {
  need_shape(centres, -1, 3, "centres");
  need_shape(normals, centres.shape(0), 3, "normals");
  if (radii.ndim() != 1 || radii.shape(0) != centres.shape(0))
    throw voxel::InputError("'radii' must be an array of N floats, one a disc");
  std::vector<voxel::Disc3> d(std::size_t(centres.shape(0)));
  auto c = centres.unchecked<2>();
  auto n = normals.unchecked<2>();
  auto r = radii.unchecked<1>();
  std::vector<std::array<double, 3>> ext(d.size());
  for (py::ssize_t i = 0; i < centres.shape(0); ++i) {
    d[std::size_t(i)] = {{c(i, 0), c(i, 1), c(i, 2)}, {n(i, 0), n(i, 1), n(i, 2)}, r(i)};
    ext[std::size_t(i)] = {2 * r(i), 2 * r(i), 2 * r(i)};
  }
  return counted(ext, 3, specimen, sizes, offsets, statistic,
                 [&](const voxel::AlignedBox& b, const voxel::CrackBoxCountOptions& o) { return voxel::box_count_discs_3(d, b, o); });
}

py::dict count_points(const Array& pts, const std::vector<double>& specimen, const std::vector<double>& sizes, int offsets,
                      const std::string& statistic) {
  if (pts.ndim() != 2 || (pts.shape(1) != 2 && pts.shape(1) != 3))
    throw voxel::InputError("'points' must be an N x 2 or N x 3 array of floats");
  const int nd = int(pts.shape(1));
  std::vector<std::array<double, 3>> p(std::size_t(pts.shape(0)));
  auto v = pts.unchecked<2>();
  for (py::ssize_t i = 0; i < pts.shape(0); ++i) p[std::size_t(i)] = {v(i, 0), v(i, 1), nd == 3 ? v(i, 2) : 0.0};
  return counted(std::vector<std::array<double, 3>>(p.size()), nd, specimen, sizes, offsets, statistic,
                 [&](const voxel::AlignedBox& b, const voxel::CrackBoxCountOptions& o) { return voxel::box_count_points(p, b, nd, o); });
}

py::dict fit_dimension(const std::vector<double>& sizes, const std::vector<double>& counts) {
  analysis::BoxCountingFit f;
  try {
    f = analysis::fit_box_counting(sizes, counts);
  } catch (const std::invalid_argument& e) {
    throw voxel::InputError(std::string("box-counting fit: ") + e.what());
  }
  py::dict d;
  d["dimension"] = f.dimension;
  d["dimension_stderr"] = f.dimension_stderr;
  d["intercept"] = f.intercept;
  d["r_squared"] = f.r_squared;
  d["n"] = f.n;
  d["local_slopes"] = py::array_t<double>(py::ssize_t(f.local_slopes.size()), f.local_slopes.data());
  return d;
}

}  // namespace

void bind_cracks(py::module_& m) {
  m.def("_box_count_segments", &count_segments, py::arg("segments"), py::arg("specimen"), py::arg("box_sizes_m"),
        py::arg("offsets"), py::arg("statistic"));
  m.def("_box_count_discs", &count_discs, py::arg("centres"), py::arg("normals"), py::arg("radii"), py::arg("specimen"),
        py::arg("box_sizes_m"), py::arg("offsets"), py::arg("statistic"));
  m.def("_box_count_points", &count_points, py::arg("points"), py::arg("specimen"), py::arg("box_sizes_m"),
        py::arg("offsets"), py::arg("statistic"));
  m.def("_geometric_box_sizes", &voxel::geometric_box_sizes, py::arg("a_max_m"), py::arg("a_min_m"), py::arg("factor"));
  m.def("_fit_box_counting", &fit_dimension, py::arg("box_sizes_m"), py::arg("counts"));
}

}  // namespace sedrock::python
