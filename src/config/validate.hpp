#pragma once
// Validation in one place: each key's range, the checks across keys (nu_cap < nu_max, ...), the
// [problem] keys against the grid, that the run has an end, and what a restart may change. The
// reader checks each value's own range as it stores it, with this file's check_range; check_config
// runs once the file and every --set are in.
#include <string>
#include <vector>

#include "key_table.hpp"

namespace granhydro::config {

// x against the numeric ends of d's range (bounds on other keys are check_config's): throws
// "head is out of range: must be ..." placed at `where`. `head` is "grid.nx = -3".
void check_range(const KeyDef& d, double x, const std::string& head, const std::string& where);

// Every check of a whole config. `set` says where each key got its value (nullptr for a config
// built in code): a message is placed at the setting that made the config inconsistent.
void check_config(const SimConfig& c, const SetMap* set);

// A restart continues the checkpoint's physics, grid and numerics bit for bit: only the keys of
// [run] (when to stop) and [output] may change. Held against the overrides as written, before any
// is read, so that such a key is refused for what it is; malformed overrides are left to the reader.
void check_restart_overrides(const std::vector<std::string>& overrides, const std::string& checkpoint);
// The config read back from a checkpoint holds the checkpoint's own grid (nx, ny, nz).
void check_restart_grid(const SimConfig& c, int nx, int ny, int nz);

}  // namespace granhydro::config
