// The exact wording of config errors: each names the place (file:line:column or the --set), the
// key, the value as written and what is allowed, on one line. toml++'s own reasons for text that
// is not TOML appear after "invalid TOML: ".
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "parse_helpers.hpp"

namespace {

using granhydro_test::parse_error;

TEST(ConfigMessages, FloatSpellingsTomlForbids) {
  // "5." is not TOML (digits must follow the point); nor are ".5", leading zeros or "1e".
  EXPECT_EQ(parse_error("[drive]\nH = 5.\n"),
            "x.toml:2:7: drive.H = 5.: invalid TOML: expected decimal digit, saw '\\n' (while parsing a "
            "floating-point number)");
  EXPECT_EQ(parse_error("[drive]\nH = .5\n"),
            "x.toml:2:5: drive.H = .5: invalid TOML: expected decimal digit, saw '.' (while parsing a "
            "floating-point number)");
  EXPECT_EQ(parse_error("[grid]\nnx = 032\n"),
            "x.toml:2:9: grid.nx = 032: invalid TOML: leading zeroes are prohibited (while parsing a decimal "
            "integer)");
  EXPECT_EQ(parse_error("[drive]\nH = 1e\n"),
            "x.toml:2:7: drive.H = 1e: invalid TOML: expected decimal digit, saw '\\n' (while parsing a "
            "floating-point number)");
  EXPECT_EQ(parse_error("[drive]\nH = 1__0\n"),
            "x.toml:2:7: drive.H = 1__0: invalid TOML: underscores may only follow digits (while parsing a "
            "decimal integer)");
}

TEST(ConfigMessages, OutOfRangeNamesFileLineKeyAndRange) {
  EXPECT_EQ(parse_error("[grid]\n\nnx = -3\n"),
            "x.toml:3:6: grid.nx = -3 is out of range: must be an integer in [1, 100000]");
  EXPECT_EQ(parse_error("[granular]\ne = 0\n"),
            "x.toml:2:5: granular.e = 0 is out of range: must be a number in (0, 1]");
  EXPECT_EQ(parse_error("[drive]\nGamma = -0.5 # negative\n"),
            "x.toml:2:9: drive.Gamma = -0.5 is out of range: must be a number >= 0");
  EXPECT_EQ(parse_error("[grid]\nLx = inf\n"),
            "x.toml:2:6: grid.Lx = inf is out of range: must be a finite number > 0");
  EXPECT_EQ(parse_error("[grid]\nLx = nan\n"),
            "x.toml:2:6: grid.Lx = nan is out of range: must be a finite number > 0");
  EXPECT_EQ(parse_error("[grid]\nnx = 0"),  // the value ends the file, no newline
            "x.toml:2:6: grid.nx = 0 is out of range: must be an integer in [1, 100000]");
  EXPECT_EQ(parse_error("[grid]\nnx = 1_000_000\n"),
            "x.toml:2:6: grid.nx = 1_000_000 is out of range: must be an integer in [1, 100000]");
}

TEST(ConfigMessages, UnknownKeysAndSectionsListWhatExists) {
  EXPECT_EQ(parse_error("[grid]\nnxx = 3\n"),
            "x.toml:2:1: unknown key 'grid.nxx' (did you mean 'grid.nx'? keys of [grid]: nx, ny, nz, Lx, Ly, Lz, "
            "periodic_z)");
  EXPECT_EQ(parse_error("[grid]\ne = 0.5\n"),
            "x.toml:2:1: unknown key 'grid.e' ('e' is a key of [granular]; keys of [grid]: nx, ny, nz, Lx, Ly, Lz, "
            "periodic_z)");
  EXPECT_EQ(parse_error("[gird]\nnx = 3\n"),
            "x.toml:1:2: unknown section [gird] (did you mean [grid]? sections: grid, granular, drive, walls, "
            "floors, numerics, init, problem, run, output, sweep)");
  EXPECT_EQ(parse_error("[plotting]\n"),
            "x.toml:1:2: unknown section [plotting] (sections: grid, granular, drive, walls, floors, "
            "numerics, init, "
            "problem, run, output, sweep)");
}

TEST(ConfigMessages, WrongTypes) {
  EXPECT_EQ(parse_error("[grid]\nnx = 32.0\n"),
            "x.toml:2:6: grid.nx = 32.0: must be an integer in [1, 100000] (got a float)");
  EXPECT_EQ(parse_error("[grid]\nLx = \"168\"\n"),
            "x.toml:2:6: grid.Lx = \"168\": must be a number > 0 (got a string)");
  EXPECT_EQ(parse_error("[drive]\nGamma = true\n"),
            "x.toml:2:9: drive.Gamma = true: must be a number >= 0 (got a boolean)");
  EXPECT_EQ(parse_error("[numerics]\ntransport = 1\n"),
            "x.toml:2:13: numerics.transport = 1: must be true or false (got an integer)");
  EXPECT_EQ(parse_error("[numerics]\ntransport = True\n"),
            "x.toml:2:13: numerics.transport = True: must be true or false (got a bare word)");
  EXPECT_EQ(parse_error("[walls]\nslip = free_slip\n"),
            "x.toml:2:8: walls.slip = free_slip: must be one of \"no_slip\", \"free_slip\" (strings are written in "
            "quotes: \"free_slip\")");
  EXPECT_EQ(parse_error("[walls]\nslip = 1\n"),
            "x.toml:2:8: walls.slip = 1: must be one of \"no_slip\", \"free_slip\" (got an integer)");
}

TEST(ConfigMessages, EnumsAndStrings) {
  EXPECT_EQ(parse_error("[walls]\nslip = \"sticky\"\n"),
            "x.toml:2:8: walls.slip = \"sticky\": must be one of \"no_slip\", \"free_slip\"");
  EXPECT_EQ(parse_error("[numerics]\nintegrator = \"RK2\"\n"),
            "x.toml:2:14: numerics.integrator = \"RK2\": must be one of \"euler\", \"rk2\"");
  EXPECT_EQ(parse_error("[output]\ndir = \"\"\n"), "x.toml:2:7: output.dir = \"\": must be a non-empty string");
  EXPECT_EQ(parse_error("[output]\ndir = ''\n"), "x.toml:2:7: output.dir = '': must be a non-empty string");
  EXPECT_EQ(parse_error("[output]\ndir = \"out/run\n"),
            "x.toml:2:15: output.dir = \"out/run: invalid TOML: unterminated string (no closing quote on its "
            "line)");
  EXPECT_EQ(parse_error("[output]\ndir = \"a\\qb\"\n"),
            "x.toml:2:10: output.dir = \"a\\qb\": invalid TOML: unknown escape sequence '\\q' (while parsing a "
            "string)");
  // A multi-line value is quoted on one line.
  EXPECT_EQ(parse_error("[walls]\nslip = \"\"\"\nsticky\"\"\"\n"),
            "x.toml:2:8: walls.slip = \"\"\"\\nsticky\"\"\": must be one of \"no_slip\", \"free_slip\"");
}

TEST(ConfigMessages, StructureErrors) {
  EXPECT_EQ(parse_error("nx = 3\n[grid]\n"),
            "x.toml:1:1: key 'nx' is outside any section (it belongs in [grid]); put it under a [section] header");
  EXPECT_EQ(parse_error("[grid]\nnx = 3\nnx = 4\n"),
            "x.toml:3:6: grid.nx = 4: invalid TOML: cannot redefine existing integer 'nx' (while parsing a "
            "key-value pair)");
  EXPECT_EQ(parse_error("[grid]\n[drive]\n[grid]\n"),
            "x.toml:3:1: invalid TOML: cannot redefine existing table 'grid' (while parsing a table header); the "
            "line reads '[grid]'");
  EXPECT_EQ(parse_error("[grid]\nnx 32\n"),
            "x.toml:2:4: invalid TOML: expected '=', saw '3' (while parsing a key-value pair); the line reads "
            "'nx 32'");
  EXPECT_EQ(parse_error("[grid]\nnx =\n"),
            "x.toml:2:5: grid.nx: invalid TOML: expected value, saw '\\n' (while parsing a key-value pair)");
  EXPECT_EQ(parse_error("[grid]\nnx = 3 4\n"),
            "x.toml:2:8: grid.nx = 3 4: invalid TOML: expected a comment or whitespace, saw '4' (while parsing a "
            "key-value pair)");
  EXPECT_EQ(parse_error("[grid]\nnx = [1, 2]\n"),
            "x.toml:2:6: grid.nx = [1, 2]: must be an integer in [1, 100000] (got an array)");
  EXPECT_EQ(parse_error("[grid.sub]\n"),
            "x.toml:1:7: grid.sub: tables nested deeper than section.key are not supported (keys of [grid]: nx, "
            "ny, nz, Lx, Ly, Lz, periodic_z)");
  EXPECT_EQ(parse_error("[[grid]]\n"), "x.toml:1:3: arrays of tables are not supported: [[grid]]");
  EXPECT_EQ(parse_error("[grid\n"),
            "x.toml:1:6: invalid TOML: expected ']', saw '\\n' (while parsing a table header); the line reads "
            "'[grid'");
  EXPECT_EQ(parse_error("[grid]\nsub.nx = 3\n"),
            "x.toml:2:1: grid.sub: tables nested deeper than section.key are not supported (keys of [grid]: nx, "
            "ny, nz, Lx, Ly, Lz, periodic_z)");
}

TEST(ConfigMessages, BinaryTextIsNamedByteByByte) {
  EXPECT_EQ(parse_error(std::string("[grid]\nnx = 1\0"
                                    "2\n",
                                    16)),
            "x.toml:2:7: NUL character (byte 0x00): a config file must be UTF-8 text (is this a binary file?); "
            "the line reads 'nx = 1\\x002'");
  EXPECT_EQ(parse_error("[grid] # \xC3\xA9\xE9\n"),
            "x.toml:1:11: byte 0xE9 is not valid UTF-8: a config file must be UTF-8 text (is this a binary "
            "file?); the line reads '[grid] # \\xC3\\xA9\\xE9'");
  EXPECT_EQ(parse_error("[grid]\rnx = 1\n").substr(0, 49), "x.toml:1:7: control character (byte 0x0D): a conf");
}

TEST(ConfigMessages, ChecksAcrossKeysBlameTheLaterSetting) {
  // nu_cap is set after nu_max: the nu_cap line made the pair inconsistent.
  EXPECT_EQ(parse_error("[granular]\nnu_max = 0.6\nnu_cap = 0.61\n"),
            "x.toml:3:10: granular.nu_cap = 0.61 is out of range: must be a number in (0, granular.nu_max); "
            "granular.nu_max = 0.6 (x.toml:2:10)");
  // Only nu_max is set: blame its line, and say that nu_cap is the default.
  EXPECT_EQ(parse_error("[granular]\nnu_max = 0.6\n"),
            "x.toml:2:10: granular.nu_cap = 0.645 (default) is out of range: must be a number in (0, "
            "granular.nu_max); granular.nu_max = 0.6");
  EXPECT_EQ(parse_error("[numerics]\ndt_max = 1e-3\ndt_min = 1e-2\n"),
            "x.toml:3:10: numerics.dt_max = 1e-3 is out of range: must be a number > numerics.dt_min; "
            "numerics.dt_min = 1e-2");
  EXPECT_EQ(parse_error("[output]\nsnapshot_from = 5\nsnapshot_to = 5\n"),
            "x.toml:3:15: output.snapshot_to = 5 is out of range: must be a number > output.snapshot_from; "
            "output.snapshot_from = 5 (x.toml:2:17)");
  EXPECT_EQ(parse_error("[init]\nnu0 = 0.65\n"),
            "x.toml:2:7: init.nu0 = 0.65 is out of range: must be a number in (0, granular.nu_max); "
            "granular.nu_max = 0.65 (default)");
  // Reading order is the file's, also across sections that toml++ keeps sorted by name.
  EXPECT_EQ(parse_error("[init]\nnu0 = 0.62\n[granular]\nnu_cap = 0.55\nnu_max = 0.6\n"),
            "x.toml:5:10: init.nu0 = 0.62 is out of range: must be a number in (0, granular.nu_max); "
            "granular.nu_max = 0.6");
}

TEST(ConfigMessages, RestartKeepsTheCheckpointsPhysicsAndGrid) {
  using granhydro::parse_restart_config;
  const std::string text = granhydro::to_toml(granhydro::SimConfig{});
  const auto restart_error = [&](const std::vector<std::string>& overrides, int nx = 168) {
    return granhydro_test::error_of([&] { parse_restart_config(text, "A/checkpoint.h5", overrides, nx, 1, 160); });
  };
  EXPECT_EQ(restart_error({"run.max_steps=30", "granular.e=0.9"}),
            "--set granular.e=0.9: granular.e cannot change on a restart: a restart continues A/checkpoint.h5 with "
            "the checkpoint's own physics, grid and numerics (only run.* and output.* keys, and numerics.rkl2_kernel, "
            "may change); start a new run from its config.toml to change granular.e");
  // The name as written, spaces around it dropped; refused before the reader sees it, typo or not.
  EXPECT_EQ(restart_error({" granular.ell_max = 5"}).substr(0, 64),
            "--set  granular.ell_max = 5: granular.ell_max cannot change on a");
  EXPECT_EQ(restart_error({"gird.nx=3"}).substr(0, 41), "--set gird.nx=3: gird.nx cannot change on");
  // An override that is no section.key is the reader's to refuse.
  EXPECT_EQ(restart_error({"grid"}), "--set grid: expected section.key=value, e.g. --set grid.nx=64");
  EXPECT_EQ(restart_error({}, 64),
            "the grid of the configuration differs from the checkpoint's; --set cannot change grid.*");
  EXPECT_EQ(granhydro_test::error_of([] { parse_restart_config("[grid]\nnx = 0\n", "A/c.h5", {}, 0, 1, 160); }),
            "A/c.h5 (its config):2:6: grid.nx = 0 is out of range: must be an integer in [1, 100000]");
  const granhydro::SimConfig c =
      parse_restart_config(text, "A/checkpoint.h5",
                           {"run.max_steps=30", "output.history_steps=5", "numerics.rkl2_kernel=fused"}, 168, 1, 160);
  EXPECT_EQ(c.run.max_steps, 30);
  EXPECT_EQ(c.output.history_steps, 5);
  // the kernels of the RKL2 stages change no number: the one numerics key a restart may set
  EXPECT_EQ(c.numerics.rkl2_kernel, granhydro::Rkl2Kernel::fused);
  EXPECT_EQ(restart_error({"numerics.rkl2_kernel=split", "numerics.cfl=0.3"}).substr(0, 52),
            "--set numerics.cfl=0.3: numerics.cfl cannot change o");
}

}  // namespace
