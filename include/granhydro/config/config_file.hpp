#pragma once
// TOML run configs: parse, validate, override (`--set section.key=value`), and print back.
// One table of key definitions (section, key, type, default, allowed range, units, meaning) serves
// the parser, the validation messages, `granhydro check`, and docs/config.md. Host code only
// (library granhydro_config, no Kokkos); the TOML syntax is toml++'s, which stays out of sight.
#include <string>
#include <vector>

#include "granhydro/config/config_error.hpp"
#include "granhydro/config/run_config.hpp"

namespace granhydro {

// Read a TOML file, then apply overrides of the form "section.key=value" in order, then validate.
// Text that is not TOML, unknown sections/keys, wrong types and out-of-range values throw
// ConfigError, placed at "file:line:column" (or at the --set).
SimConfig parse_config_file(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from TOML text (name is used in messages).
SimConfig parse_config_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides = {});

// The config of a restart: `text` is the resolved config that the checkpoint at `checkpoint`
// holds, read as parse_config_text reads it ("CHECKPOINT (its config)" places messages) with the
// overrides applied. A restart continues bit for bit, so an override of any key outside [run] and
// [output] is refused, and the grid must stay the checkpoint's cells (nx, ny, nz). Throws ConfigError.
SimConfig parse_restart_config(const std::string& text, const std::string& checkpoint,
                               const std::vector<std::string>& overrides, int nx, int ny, int nz);

// Every key's own range, the checks across keys (e.g. nu_cap < nu_max, snapshot_from <
// snapshot_to), and that the run has an end (cycles of a driven plate, t_end or max_steps);
// throws ConfigError. parse_config_* run it; call it for a config built in code.
void validate(const SimConfig& c);

// The fully resolved configuration as TOML text that parse_config_text reads back to the same
// SimConfig (every key, all sections). Written into every output and checkpoint.
std::string to_toml(const SimConfig& c);
// One key's value ("section.key") as to_toml writes it: "\"garzo_dufty\"", "0.7". Throws
// ConfigError for an unknown key.
std::string config_value(const SimConfig& c, const std::string& key);

// Markdown reference of every key (units, default, range, meaning): docs/config.md is this text.
std::string config_reference_markdown();

}  // namespace granhydro
