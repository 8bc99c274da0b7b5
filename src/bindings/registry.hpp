// Registration of the parts of the placard_discovery._core module.
//
// Each src/bindings/<part>.cpp defines its part with
//
//   PD_BINDING(ewfd) { m.def(...); py::class_<...>(m, ...); }
//
// and CMake compiles every file of src/bindings/ into the one module, so that a new
// binding never edits a shared file. Parts run in name order at import time.
#pragma once

#include <pybind11/pybind11.h>

#include <map>
#include <string>

namespace placard_discovery::bindings {

using BindFunction = void (*)(pybind11::module_&);

/// The registered parts, by name.
std::map<std::string, BindFunction>& registry();

/// Adds a part to the registry at static-initialization time.
struct Registrar {
  Registrar(const char* name, BindFunction fn) { registry()[name] = fn; }
};

}  // namespace placard_discovery::bindings

#define PD_BINDING(name)                                                              \
  static void pd_bind_##name(pybind11::module_& m);                                   \
  static ::placard_discovery::bindings::Registrar pd_registrar_##name(#name,          \
                                                                      &pd_bind_##name); \
  static void pd_bind_##name(pybind11::module_& m)
