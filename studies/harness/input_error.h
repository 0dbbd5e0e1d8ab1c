// Bad input (docs/architecture.md: exit code 2, nothing written). The message names the parameter, the
// value given, and what is allowed.
#pragma once

#include <stdexcept>

namespace studies {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace studies
