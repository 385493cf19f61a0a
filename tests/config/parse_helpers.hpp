#pragma once
// Shorthands of the config tests: parse a text named "x.toml", or get the one-line message of the
// ConfigError that parsing (or any call) throws.
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "granhydro/config/config_file.hpp"

namespace granhydro_test {

// The members of SimConfig, each one key (test_config_file.cpp counts them one by one).
constexpr std::size_t kMembers = 85;

// The message of the ConfigError that f throws; fails the test if it throws nothing.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const granhydro::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError was thrown";
  return "";
}

inline std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return error_of([&] { granhydro::parse_config_text(text, "x.toml", overrides); });
}

inline granhydro::SimConfig parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return granhydro::parse_config_text(text, "x.toml", overrides);
}

}  // namespace granhydro_test
