// Label images between TIFF and NumPy, and the pore-space measures on label arrays. A label array
// is uint8, indexed [z, y, x] (C order: x fastest, as voxel::LabelVolume stores it), with 0 pore,
// 1 grain, 2 cement, 3 clay. Reading hands the C++ buffer to NumPy without a copy (the array owns
// it); writing and the measures copy the array once into a LabelVolume (N bytes).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/two_point.hpp"

namespace py = pybind11;

namespace sedrock::python {

namespace {

using LabelArray = py::array_t<std::uint8_t, py::array::c_style>;

/// A LabelVolume copied from a [z, y, x] uint8 array (shape and labels checked).
voxel::LabelVolume volume_of(const LabelArray& labels, double voxel_m, const std::array<double, 3>& origin_m) {
  if (labels.ndim() != 3) throw voxel::InputError("'labels' must be a 3D array indexed [z, y, x], got " + std::to_string(labels.ndim()) + "D");
  for (int a = 0; a < 3; ++a)
    if (labels.shape(a) < 1) throw voxel::InputError("'labels' has an empty axis");
  if (!std::isfinite(voxel_m) || !(voxel_m > 0)) throw voxel::InputError("'voxel_size_m' must be finite and > 0");
  for (double o : origin_m)
    if (!std::isfinite(o)) throw voxel::InputError("'origin_m' must be finite");
  voxel::LabelVolume v;
  v.lattice.dims = {labels.shape(2), labels.shape(1), labels.shape(0)};
  v.lattice.voxel_m = voxel_m;
  v.lattice.origin_m = origin_m;
  v.labels.assign(labels.data(), labels.data() + labels.size());
  voxel::check_labels(v, "'labels'");
  return v;
}

py::tuple read_labels(const std::string& path) {
  auto* v = new voxel::LabelVolume;
  try {
    py::gil_scoped_release release;
    *v = voxel::read_tiff(path);
    voxel::check_labels(*v, path);
  } catch (...) {
    delete v;
    throw;
  }
  py::capsule owner(v, [](void* p) { delete static_cast<voxel::LabelVolume*>(p); });
  const auto& d = v->lattice.dims;
  LabelArray labels({py::ssize_t(d[2]), py::ssize_t(d[1]), py::ssize_t(d[0])}, v->labels.data(), owner);
  const auto& o = v->lattice.origin_m;
  return py::make_tuple(labels, v->lattice.voxel_m, py::make_tuple(o[0], o[1], o[2]));
}

void write_labels(const std::string& path, const LabelArray& labels, double voxel_m, std::array<double, 3> origin_m) {
  const voxel::LabelVolume v = volume_of(labels, voxel_m, origin_m);
  py::gil_scoped_release release;
  voxel::write_tiff(path, v);
}

int axis_of(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  throw voxel::InputError("'axis' must be 'x', 'y' or 'z', got '" + axis + "'");
}

}  // namespace

void bind_labels(py::module_& m) {
  m.def("_read_labels", &read_labels, py::arg("path"));
  m.def("_write_labels", &write_labels, py::arg("path"), py::arg("labels"), py::arg("voxel_size_m"), py::arg("origin_m"));
  m.def(
      "_porosity", [](const LabelArray& l) { return voxel::porosity(volume_of(l, 1.0, {0, 0, 0})); }, py::arg("labels"));
  m.def(
      "_label_fraction",
      [](const LabelArray& l, int label) {
        if (label < 0 || label > 3) throw voxel::InputError("'label' must be 0 (pore), 1 (grain), 2 (cement) or 3 (clay)");
        return voxel::label_fraction(volume_of(l, 1.0, {0, 0, 0}), voxel::Label(label));
      },
      py::arg("labels"), py::arg("label"));
  m.def(
      "_connected_porosity",
      [](const LabelArray& l, const std::string& axis) {
        const voxel::LabelVolume v = volume_of(l, 1.0, {0, 0, 0});
        py::gil_scoped_release release;
        return voxel::connected_porosity(v, axis_of(axis));
      },
      py::arg("labels"), py::arg("axis"));
  m.def(
      "_porosity_profile",
      [](const LabelArray& l, const std::string& axis) {
        return voxel::porosity_profile(volume_of(l, 1.0, {0, 0, 0}), axis_of(axis));
      },
      py::arg("labels"), py::arg("axis"));
  m.def(
      "_specific_surface",
      [](const LabelArray& l, double voxel_m) { return voxel::specific_surface_per_m(volume_of(l, voxel_m, {0, 0, 0})); },
      py::arg("labels"), py::arg("voxel_size_m"));
  m.def(
      "_two_point",
      [](const LabelArray& l, int phase, std::int64_t max_lag, double voxel_m) {
        if (phase < 0 || phase > 3) throw voxel::InputError("'phase' must be 0 (pore), 1 (grain), 2 (cement) or 3 (clay)");
        const voxel::LabelVolume v = volume_of(l, voxel_m, {0, 0, 0});
        voxel::TwoPointCorrelation s;
        {
          py::gil_scoped_release release;
          s = voxel::two_point_correlation(v, voxel::Label(phase), max_lag);
        }
        py::dict d;
        std::vector<double> r_m(s.r_voxels.size());
        for (std::size_t i = 0; i < r_m.size(); ++i) r_m[i] = s.r_voxels[i] * voxel_m;
        d["r_m"] = py::array_t<double>(py::ssize_t(r_m.size()), r_m.data());
        d["s2"] = py::array_t<double>(py::ssize_t(s.s2.size()), s.s2.data());
        for (int a = 0; a < 3; ++a)
          d[py::str(std::string("along_") + "xyz"[a])] =
              py::array_t<double>(py::ssize_t(s.along_axis[std::size_t(a)].size()), s.along_axis[std::size_t(a)].data());
        return d;
      },
      py::arg("labels"), py::arg("phase"), py::arg("max_lag"), py::arg("voxel_size_m"));
}

}  // namespace sedrock::python
