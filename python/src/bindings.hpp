// The pieces of the `sedrock._sedrock` extension module, one file each; module.cpp calls them.
#pragma once
#include <pybind11/pybind11.h>

namespace sedrock::python {

/// Packs: read_pack / write_pack on arrays (bind_pack.cpp).
void bind_pack(pybind11::module_& m);
/// Label images: read_labels / write_labels and the measures on label arrays (bind_labels.cpp).
void bind_labels(pybind11::module_& m);
/// Box counting of crack sets given as geometry (bind_cracks.cpp).
void bind_cracks(pybind11::module_& m);

/// The apps' stages run from Python: run(stage, config, out, threads, progress) (bind_run.cpp).
void bind_run(pybind11::module_& m);

}  // namespace sedrock::python
