#pragma once
// The one error type of config/: bad input, refused before anything is written.
#include <stdexcept>

namespace granhydro {

// what() is one line that names the key (e.g. "grid.nx") and the allowed range or values, and the
// file (and line and column, where known). Callers exit with code 2.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granhydro
