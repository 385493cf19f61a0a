#pragma once
// The checks of the [problem] keys against the grid, which no single key's range can say
// (config/problem_checks.cpp). Internal to config/: the validation of validate.cpp calls it
// once every key is known, after all overrides.
#include <functional>
#include <string>

#include "granhydro/config/run_config.hpp"

namespace granhydro {

// Where a key got its value ("run.toml:12", "--set grid.nx=64"), or "" where it kept its default.
using KeyLocator = std::function<std::string(const char* key)>;

// Throws a one-line ConfigError that names the [problem] key and the key it conflicts with,
// placed where the [problem] key was set (else the other key, else problem.name).
void check_problem(const SimConfig& c, const KeyLocator& where);

}  // namespace granhydro
