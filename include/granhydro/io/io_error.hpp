#pragma once
// The one error type of io/: a file that cannot be created, written, synced, renamed or read.
#include <stdexcept>

namespace granhydro {

// what() names the path and why (errno text or the HDF5 call). Callers exit with code 1 (an
// unreadable checkpoint given on the command line: 2).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granhydro
