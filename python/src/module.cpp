// The compiled half of the Python package `sedrock` (python/sedrock/__init__.py is the other):
// the version, the one exception type, and the bindings of bind_*.cpp.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/version.hpp"
#include "sedrock/voxel/errors.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_sedrock, m) {
  m.doc() = "sedrock's C++ libraries (dem, voxel) on NumPy arrays; import the package 'sedrock', not this module";
  m.attr("__version__") = sedrock::kVersion;
  // Every error of bad input (a field out of range, a malformed or truncated file) is one Python
  // type, a ValueError, whose message names the field or the file as the apps' errors do.
  static py::exception<sedrock::dem::InputError>& input_error =
      py::register_exception<sedrock::dem::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sedrock::voxel::InputError& e) {
      input_error(e.what());
    } catch (const sedrock::voxel::IoError& e) {
      input_error(e.what());
    }
  });
  sedrock::python::bind_pack(m);
  sedrock::python::bind_labels(m);
  sedrock::python::bind_cracks(m);
  sedrock::python::bind_run(m);
}
