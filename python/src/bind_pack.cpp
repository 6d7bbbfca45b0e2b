// Packs between pack.csv and NumPy: _read_pack(path) -> dict of arrays, _write_pack(path, ...).
// The C++ pack is an array of grain structs and Python's is one array per field, so both
// directions copy (N grains: 40 N bytes); a pack is small beside the images made from it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"

namespace py = pybind11;

namespace sedrock::python {

namespace {

py::dict read_pack(const std::string& path) {
  const dem::Pack pack = dem::read_pack_csv(path);
  const auto n = static_cast<py::ssize_t>(pack.grains.size());
  py::array_t<std::int64_t> ids(n);
  py::array_t<double> positions({n, py::ssize_t(3)});
  py::array_t<double> radii(n);
  auto id = ids.mutable_unchecked<1>();
  auto x = positions.mutable_unchecked<2>();
  auto r = radii.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const dem::Grain& g = pack.grains[std::size_t(i)];
    id(i) = g.id;
    x(i, 0) = g.x;
    x(i, 1) = g.y;
    x(i, 2) = g.z;
    r(i) = g.r;
  }
  py::dict d;
  d["ids"] = ids;
  d["positions"] = positions;
  d["radii"] = radii;
  if (pack.has_box)
    d["box"] = py::make_tuple(pack.box.lo[0], pack.box.hi[0], pack.box.lo[1], pack.box.hi[1], pack.box.lo[2], pack.box.hi[2]);
  else
    d["box"] = py::none();
  d["periodic"] = py::make_tuple(pack.periodic[0], pack.periodic[1], pack.periodic[2]);
  d["dimension"] = pack.dimension;
  d["seed"] = pack.seed >= 0 ? py::object(py::int_(pack.seed)) : py::object(py::none());
  return d;
}

// The arrays are checked for shape and dtype by the Python layer (sedrock/__init__.py); here the
// pack gets every check a pack file gets (dem::check_pack) before anything is written.
void write_pack(const std::string& path, py::array_t<std::int64_t, py::array::c_style> ids,
                py::array_t<double, py::array::c_style> positions, py::array_t<double, py::array::c_style> radii,
                std::optional<std::array<double, 6>> box, std::array<bool, 3> periodic, int dimension,
                std::optional<std::int64_t> seed, const std::string& comment) {
  const auto n = ids.shape(0);
  if (ids.ndim() != 1 || radii.ndim() != 1 || radii.shape(0) != n || positions.ndim() != 2 || positions.shape(0) != n ||
      positions.shape(1) != 3)
    throw dem::InputError("'positions' must be N x 3 and 'ids' and 'radii' of length N");
  dem::Pack pack;
  pack.dimension = dimension;
  pack.periodic = periodic;
  pack.seed = seed ? *seed : -1;
  if (pack.seed < -1) throw dem::InputError("'seed' must be >= 0 or None");
  auto id = ids.unchecked<1>();
  auto x = positions.unchecked<2>();
  auto r = radii.unchecked<1>();
  pack.grains.resize(std::size_t(n));
  for (py::ssize_t i = 0; i < n; ++i) pack.grains[std::size_t(i)] = {id(i), x(i, 0), x(i, 1), x(i, 2), r(i)};
  if (pack.grains.empty()) throw dem::InputError("'pack': no grains (a pack file holds at least one)");
  if (box) {
    pack.has_box = true;
    for (int a = 0; a < 3; ++a) {
      pack.box.lo[std::size_t(a)] = (*box)[std::size_t(2 * a)];
      pack.box.hi[std::size_t(a)] = (*box)[std::size_t(2 * a + 1)];
    }
  }
  {
    py::gil_scoped_release release;
    dem::check_pack(pack, "'pack' for '" + path + "'");
    if (!pack.has_box) pack.box = dem::grain_bounds(pack);
    dem::write_pack_csv(path, pack, comment);
  }
}

}  // namespace

void bind_pack(py::module_& m) {
  m.def("_read_pack", &read_pack, py::arg("path"));
  m.def("_write_pack", &write_pack, py::arg("path"), py::arg("ids"), py::arg("positions"), py::arg("radii"),
        py::arg("box"), py::arg("periodic"), py::arg("dimension"), py::arg("seed"), py::arg("comment"));
}

}  // namespace sedrock::python
