// The public API of config/ (include/granhydro/config/config_file.hpp): a file or a text, then
// the overrides, then the checks of the whole config. Each job lives in its own file:
//   key_table.cpp      the keys (section, key, range, units, meaning, member) and the lookups
//   toml_reader.cpp    TOML text -> SimConfig, via toml++; the text's lines and columns
//   syntax_error.cpp   messages for text that is not TOML
//   toml_guard.cpp     text that toml++ 3.3 must not be given (goes at toml++ >= 3.4)
//   assign.cpp         a value into its key's member; --set section.key=value
//   validate.cpp       ranges, checks across keys, [problem] against the grid, that the run
//                      ends, what a restart may change
//   value_text.cpp     values as TOML and as words, names suggested for typos, to_toml
//   reference_markdown.cpp   docs/config.md
//   sweep_plan.cpp     the frequencies of `granhydro sweep`
#include "granhydro/config/config_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "toml_reader.hpp"
#include "validate.hpp"

namespace granhydro {
namespace {

// The whole file, or a ConfigError with the system's reason.
std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) config::fail("", "cannot read config file " + path + ": " + std::strerror(errno));
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  const int err = errno;  // e.g. EISDIR: fopen opens a directory, the read fails
  std::fclose(f);
  if (bad) config::fail("", "cannot read config file " + path + ": " + std::strerror(err));
  return text;
}

}  // namespace

SimConfig parse_config_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides) {
  SimConfig c;
  config::Settings settings;
  config::read_toml(text, name, c, settings);
  for (const std::string& o : overrides) config::apply_override(o, c, settings);
  config::check_config(c, &settings.at);
  return c;
}

SimConfig parse_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_config_text(read_file(path), path, overrides);
}

SimConfig parse_restart_config(const std::string& text, const std::string& checkpoint,
                               const std::vector<std::string>& overrides, int nx, int ny, int nz) {
  config::check_restart_overrides(overrides, checkpoint);
  SimConfig c = parse_config_text(text, checkpoint + " (its config)", overrides);
  config::check_restart_grid(c, nx, ny, nz);
  return c;
}

}  // namespace granhydro
