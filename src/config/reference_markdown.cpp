// config_reference_markdown: docs/config.md, generated from the key table so that the reference
// cannot drift from what the reader accepts (the ConfigDocs test compares the two).
#include "granhydro/config/config_file.hpp"
#include "key_table.hpp"
#include "value_text.hpp"

namespace granhydro {
using namespace config;  // this file only: the key table's names, unqualified
namespace {

// Markdown table cells may not contain '|'.
std::string cell(std::string s) {
  std::string out;
  for (const char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

const char* type_words(Type t) {
  switch (t) {
    case Type::integer: return "integer";
    case Type::real: return "float";
    case Type::boolean: return "boolean";
    case Type::string: return "string";
    case Type::choice: return "string";
  }
  return "";
}

std::string allowed_words(const KeyDef& d) {
  switch (type_of(d)) {
    case Type::boolean: return "`true`, `false`";
    case Type::string: return "non-empty";
    case Type::choice: {
      std::string s;
      for (const Choice& ch : *choices_of(d)) s += (s.empty() ? "`" : ", `") + toml_string(ch.name) + "`";
      return s;
    }
    case Type::integer:
      // An unsigned member still holds only what a TOML integer can say.
      if (std::holds_alternative<std::uint64_t*>(field_of(d, SimConfig{})))
        return range_text(d) + " (at most 2^63 - 1)";
      return range_text(d);
    case Type::real: return range_text(d);
  }
  return "";
}

}  // namespace

std::string config_reference_markdown() {
  static const SimConfig defaults{};
  std::string md;
  md += "# Run configuration reference\n\n";
  md +=
      "<!-- Generated from the key table in src/config/key_table.cpp by config_reference_markdown();\n"
      "     regenerate with `cmake --build --preset openmp --target config_doc_update`.\n"
      "     The config_tests suite fails while this file and the table disagree. -->\n\n";
  md +=
      "A run is described by a TOML file and, optionally, `--set section.key=value` overrides.\n"
      "Every key is optional; a key left out keeps the default below. Each key `section.key` is the\n"
      "member `SimConfig::section.key` (include/granhydro/config/run_config.hpp).\n\n";
  md +=
      "Units: the grain mass M, the grain diameter sigma and gravity g are 1, so lengths are in grain\n"
      "diameters (`sigma`), times in `t0` = sqrt(sigma/g), temperatures (energies) in `M g sigma`;\n"
      "`-` marks a dimensionless number.\n\n";
  md +=
      "## File format\n\n"
      "TOML 1.0, read by [toml++](https://marzer.github.io/tomlplusplus/): all of TOML's syntax is\n"
      "legal, e.g. 'literal' and \"\"\"multi-line\"\"\" strings, dotted keys (`grid.nx = 64`), inline\n"
      "tables (`grid = { nx = 64, nz = 80 }`), `1_000`, `0x40`, comments anywhere. On top of the\n"
      "syntax the reader is strict about the meaning:\n\n"
      "- the tables are the sections below and nothing deeper: each value is `section.key`, so no\n"
      "  nested tables (`[grid.refine]`), no arrays of tables (`[[grid]]`), no keys outside a section;\n"
      "- an unknown section or key is an error that names the closest real one;\n"
      "- each key and each section header at most once (TOML's own rule);\n"
      "- a value has its key's type: an integer is accepted for a float key (`Lx = 168`); a float for\n"
      "  an integer key, a string for a number, a number for a boolean, an array, a table or a date is\n"
      "  an error;\n"
      "- the file is UTF-8 text.\n\n"
      "Any error stops the program with exit code 2 and one line that names the file, the line and\n"
      "column, the key and what is allowed, e.g.\n\n"
      "    run.toml:12:6: grid.nx = -3 is out of range: must be an integer in [1, 100000]\n"
      "    run.toml:4:1: unknown key 'grid.nxx' (did you mean 'grid.nx'? keys of [grid]: nx, ...)\n"
      "    run.toml:3:9: grid.nx = 064: invalid TOML: leading zeroes are prohibited (while parsing a decimal "
      "integer)\n\n";
  md +=
      "## Overrides\n\n"
      "`--set section.key=value` (repeatable) changes one key after the file is read. Overrides are\n"
      "applied in the order given and take precedence over the file; a later `--set` of the same key\n"
      "wins. The value is a TOML value (`--set numerics.cfl=2.5e-1`, `--set grid.periodic_z=true`,\n"
      "`--set \"output.dir='my run'\"`), except that a string may also be written as a bare word:\n"
      "`--set walls.slip=free_slip` and `--set 'walls.slip=\"free_slip\"'` are the same.\n"
      "Errors name the override, e.g. `--set grid.nx=0: grid.nx = 0 is out of range: ...`.\n\n"
      "The checks across keys (`granular.nu_cap < granular.nu_max`, `init.nu0 < granular.nu_max`,\n"
      "`numerics.dt_max > numerics.dt_min`, `output.snapshot_to > output.snapshot_from`, and that the\n"
      "run ends: `run.cycles > 0` with a driven plate (`drive.g`, `drive.fstar` and `drive.Gamma`\n"
      "all > 0), `run.t_end > 0`, or `run.max_steps > 0`, which needs `run.t_end > 0` when the plate\n"
      "is not driven) run after all overrides, so an override may fix a pair that the file leaves\n"
      "inconsistent.\n\n"
      "Every output and checkpoint holds the fully resolved configuration in this format (all\n"
      "sections, all keys), which reads back to exactly the same configuration.\n";
  for (const SectionDef& s : sections()) {
    md += std::string("\n## [") + s.name + "]\n\n" + s.meaning + "\n\n";
    md += "| key | type | default | allowed | units | meaning |\n";
    md += "|---|---|---|---|---|---|\n";
    for (const KeyDef& d : key_table()) {
      if (std::string_view(d.section) != s.name) continue;
      md += "| `" + std::string(d.key) + "` | " + type_words(type_of(d)) + " | `" + cell(format_value(d, defaults)) +
            "` | " + cell(allowed_words(d)) + " | " + cell(d.units) + " | " + cell(d.meaning) + " |\n";
    }
  }
  return md;
}

}  // namespace granhydro
