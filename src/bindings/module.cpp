// The placard_discovery._core module: runs every registered part (registry.hpp).
#include "registry.hpp"

namespace placard_discovery::bindings {

std::map<std::string, BindFunction>& registry() {
  static std::map<std::string, BindFunction> parts;
  return parts;
}

}  // namespace placard_discovery::bindings

PYBIND11_MODULE(_core, m) {
  m.doc() = "C++ core of placard_discovery (grids, OctoMap mapper, EWFD, planner, planar pose)";
  for (const auto& [name, bind] : placard_discovery::bindings::registry()) bind(m);
}
