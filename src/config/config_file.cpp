// The public API of config/ (include/granhydro/config/config_file.hpp): a file or a text, then
// the overrides, then the checks of the whole config. Each step lives in its own file:
//   key_table.cpp      the keys (section, key, range, units, meaning, member)
//   toml_reader.cpp    TOML text -> SimConfig, via toml++
//   overrides.cpp      --set section.key=value
//   validate.cpp       ranges, checks across keys, that the run ends
//   toml_writer.cpp    SimConfig -> TOML (to_toml)
//   reference_markdown.cpp   docs/config.md
#include "granhydro/config/config_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "overrides.hpp"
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

}  // namespace granhydro
