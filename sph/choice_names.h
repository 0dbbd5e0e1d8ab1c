// Reading the physics choices by name (physics.cc, kernels.cc, membrane.cc): one array of a
// choice's values gives both the names a parameter file may offer and the value a name reads as,
// so that the two cannot disagree. Each value type E has std::string to_string(E) in namespace sph.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

// The value called `name`; throws std::invalid_argument("allowed: a, b, ...") for any other name.
template <class E, std::size_t N>
E value_named(const std::string& name, const E (&values)[N]) {
  std::string allowed;
  for (E v : values) {
    if (name == to_string(v)) return v;
    allowed += (allowed.empty() ? "" : ", ") + to_string(v);
  }
  throw std::invalid_argument("allowed: " + allowed);
}

// The names of `values`, in their order.
template <class E, std::size_t N>
std::vector<std::string> names_of(const E (&values)[N]) {
  std::vector<std::string> list;
  for (E v : values) list.push_back(to_string(v));
  return list;
}

}  // namespace sph
