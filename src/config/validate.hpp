#pragma once
// Validation in one place: each key's range, the checks across keys (nu_cap < nu_max, ...), and
// that the run has an end. The reader checks each value's own range as it stores it, with this
// file's check_range; check_config runs once the file and every --set are in.
#include <string>

#include "key_table.hpp"
#include "where.hpp"

namespace granhydro::config {

// x against the numeric ends of d's range (bounds on other keys are check_config's): throws
// "head is out of range: must be ..." placed at `where`. `head` is "grid.nx = -3".
void check_range(const KeyDef& d, double x, const std::string& head, const std::string& where);

// Every check of a whole config. `set` says where each key got its value (nullptr for a config
// built in code): a message is placed at the setting that made the config inconsistent.
void check_config(const SimConfig& c, const SetMap* set);

}  // namespace granhydro::config
