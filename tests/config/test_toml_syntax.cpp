// The reader is toml++: all of TOML 1.0 is legal syntax, syntax errors say line and column, and
// granhydro's own strictness (known sections and keys, nothing deeper than section.key, the key's
// type) holds on top. Also `--set` with TOML values, and the checks that a run has an end.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "parse_helpers.hpp"

namespace {

using granhydro::SimConfig;
using granhydro_test::error_of;
using granhydro_test::parse;
using granhydro_test::parse_error;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ---- syntax errors -----------------------------------------------------------------------

TEST(TomlSyntax, SyntaxErrorsSayLineAndColumn) {
  EXPECT_EQ(parse_error("[grid]\nnx = 1\n\nnz = 064\n"),
            "x.toml:4:9: grid.nz = 064: invalid TOML: leading zeroes are prohibited (while parsing a decimal "
            "integer)");
  EXPECT_EQ(parse_error("[grid]\n  nx 32\n"),
            "x.toml:2:6: invalid TOML: expected '=', saw '3' (while parsing a key-value pair); the line reads "
            "'nx 32'");
  EXPECT_EQ(parse_error("# a comment\n[grid\n"),
            "x.toml:2:6: invalid TOML: expected ']', saw '\\n' (while parsing a table header); the line reads "
            "'[grid'");
  // Every syntax error is placed at a line and a column of the file, on one line.
  const std::regex placed(R"(x\.toml:[0-9]+:[0-9]+: [^\n]+)");
  for (const char* text : {"[grid]\nnx = 3 4\n", "[grid]\nnx =\n", "[output]\ndir = \"a\\qb\"\n", "[grid]]\n",
                           "[run]\nt_end = 1e\n", "[grid]\nnx = 1\nnx = 2\n", "[a]\n[a]\n", "= 3\n",
                           "[output]\ndir = \"\"\"open\n", "[grid]\nnx = { a = 1\n", "[grid]\nnx = [1,\n"}) {
    const std::string message = parse_error(text);
    EXPECT_TRUE(std::regex_match(message, placed)) << text << " -> " << message;
  }
}

TEST(TomlSyntax, AnUnquotedWordGetsItsKeysMessage) {
  EXPECT_EQ(parse_error("[walls]\nslip = no_slip # the plate\n"),
            "x.toml:2:8: walls.slip = no_slip: must be one of \"no_slip\", \"free_slip\" (strings are written in "
            "quotes: \"no_slip\")");
  EXPECT_EQ(parse_error("[numerics]\ncollisional_loss = False\n"),
            "x.toml:2:20: numerics.collisional_loss = False: must be true or false (got a bare word)");
}

// Outside strings and comments a non-ASCII character is never TOML, and toml++ 3.3 reads one there
// through undefined behaviour: the reader refuses it first (src/config/toml_guard.hpp).
TEST(TomlSyntax, NonAsciiOnlyInStringsAndComments) {
  EXPECT_EQ(parse_error("[grid]\nnx = \xC3\xA9\n"),
            "x.toml:2:6: non-ASCII character '\xC3\xA9' outside a string or comment (TOML allows such "
            "characters only in strings and comments); the line reads 'nx = \xC3\xA9'");
  EXPECT_TRUE(contains(parse_error("[output] # \xC3\xA9\ndir = \"\xC3\xA9\"\n  \xC3\xBC = 1\n"),
                       "x.toml:3:3: non-ASCII character '\xC3\xBC' outside a string"));
  // A quote inside a bare value opens no string: toml++ reads on to the next space.
  EXPECT_TRUE(contains(parse_error("[grid]\nLx = 64'''\xC3\xA9\n"), "x.toml:2:11: non-ASCII character"));
  EXPECT_EQ(parse("# caf\xC3\xA9\n[output] # \xC3\xA9\ndir = \"\xC3\xA9/\xC3\xBC\" # \xC3\xBC\n").output.dir,
            "\xC3\xA9/\xC3\xBC");
  EXPECT_EQ(parse("[output]\ndir = '''\\\xC3\xA9'''\n").output.dir, "\\\xC3\xA9");
  EXPECT_EQ(parse("[output]\ndir = \"\"\"a\\\n  x\xC3\xA9\"\"\"\n").output.dir, "ax\xC3\xA9");
  EXPECT_EQ(parse("[output]\ndir = \"\"\"a\"\"\"\"\" # \xC3\xA9\n").output.dir, "a\"\"");
  EXPECT_TRUE(contains(parse_error("[output]\ndir = \"\"\"a\\\n  \xC3\xA9\"\"\"\n"),
                       "x.toml:3:3: non-ASCII character '\xC3\xA9' right after a backslash in a multi-line"));
}

// ---- unknown names -----------------------------------------------------------------------

TEST(TomlSyntax, UnknownNamesSuggestTheClosest) {
  EXPECT_TRUE(contains(parse_error("[numerics]\ncfl_difusive = 0.3\n"),
                       "x.toml:2:1: unknown key 'numerics.cfl_difusive' (did you mean 'numerics.cfl_diffusive'?"));
  EXPECT_TRUE(contains(parse_error("[init]\nseeed = 3\n"), "(did you mean 'init.seed'?"));
  EXPECT_TRUE(contains(parse_error("[drive]\ngamma = 2\n"), "(did you mean 'drive.Gamma'?"));
  EXPECT_TRUE(contains(parse_error("[numeric]\ncfl = 0.3\n"),
                       "x.toml:1:2: unknown section [numeric] (did you mean [numerics]?"));
  EXPECT_TRUE(contains(parse_error("numerics.cfl_diffusiv = 0.3\n"),
                       "x.toml:1:10: unknown key 'numerics.cfl_diffusiv' (did you mean 'numerics.cfl_diffusive'?"));
  // The first problem in reading order is reported, whatever order toml++ keeps its tables in.
  EXPECT_TRUE(contains(parse_error("[run]\ncycles = -1\n[grid]\nnxx = 3\n"), "x.toml:2:10: run.cycles = -1"));
  EXPECT_TRUE(contains(parse_error("[run]\ncyles = 1\n[grid]\nnx = 0\n"), "x.toml:2:1: unknown key 'run.cyles'"));
}

// ---- TOML beyond key = value is legal syntax ----------------------------------------------

TEST(TomlSyntax, StringsOfEveryKind) {
  EXPECT_EQ(parse("[output]\ndir = 'C:\\out\\run'\n").output.dir, "C:\\out\\run");
  EXPECT_EQ(parse("[output]\ndir = \"\"\"\nline\\\n   joined\"\"\"\n").output.dir, "linejoined");
  EXPECT_EQ(parse("[output]\ndir = '''\nraw \\n'''\n").output.dir, "raw \\n");
  EXPECT_EQ(parse("[walls]\nslip = 'no_slip'\n").walls.slip, granhydro::WallSlip::no_slip);
}

TEST(TomlSyntax, TablesAndKeysOfEverySpelling) {
  const SimConfig c = parse(
      "grid = { nx = 64, Lx = 32.0 }\n"
      "drive.Gamma = 3.0\n"
      "\"init\".'seed' = 7\n"
      "[numerics]\n"
      "\"cfl\" = 0.3\n");
  EXPECT_EQ(c.grid.nx, 64);
  EXPECT_EQ(c.grid.Lx, 32.0);
  EXPECT_EQ(c.drive.Gamma, 3.0);
  EXPECT_EQ(c.init.seed, 7u);
  EXPECT_EQ(c.numerics.cfl, 0.3);
}

TEST(TomlSyntax, NumbersOfEverySpelling) {
  const SimConfig c = parse("[grid]\nnx = 0x40\nny = 0o7\nnz = 0b1010\nLx = 1_000\n[drive]\nGamma = +2.5e0\n");
  EXPECT_EQ(c.grid.nx, 64);
  EXPECT_EQ(c.grid.ny, 7);
  EXPECT_EQ(c.grid.nz, 10);
  EXPECT_EQ(c.grid.Lx, 1000.0);
  EXPECT_EQ(c.drive.Gamma, 2.5);
}

// ---- granhydro's strictness on top ------------------------------------------------------

TEST(TomlSyntax, NothingDeeperThanSectionKey) {
  EXPECT_EQ(parse_error("[grid]\nnx = [64, 128]\n"),
            "x.toml:2:6: grid.nx = [64, 128]: must be an integer in [1, 100000] (got an array)");
  EXPECT_EQ(parse_error("[grid]\nnx = { value = 64 }\n"),
            "x.toml:2:6: grid.nx = { value = 64 }: must be an integer in [1, 100000] (got a table)");
  EXPECT_EQ(parse_error("[grid.refine]\nlevel = 2\n"),
            "x.toml:1:7: grid.refine: tables nested deeper than section.key are not supported (keys of [grid]: "
            "nx, ny, nz, Lx, Ly, Lz, periodic_z)");
  EXPECT_EQ(parse_error("grid.n.x = 2\n"),
            "x.toml:1:6: grid.n.x: tables nested deeper than section.key are not supported (did you mean "
            "'grid.nx'?)");
  EXPECT_EQ(parse_error("[[grid]]\nnx = 2\n"), "x.toml:1:3: arrays of tables are not supported: [[grid]]");
  EXPECT_EQ(parse_error("grid = 2\n"),
            "x.toml:1:1: 'grid' is a section, not a key: write its keys under a [grid] header");
  EXPECT_EQ(parse_error("nx = 2\n"),
            "x.toml:1:1: key 'nx' is outside any section (it belongs in [grid]); put it under a [section] "
            "header");
  EXPECT_EQ(parse_error("[run]\nt_end = 07:32:00\n"),
            "x.toml:2:9: run.t_end = 07:32:00: must be a number >= 0 (got a date or time)");
}

TEST(TomlSyntax, EachKeyOnce) {
  // Whether written plainly, dotted or as an inline table: TOML itself forbids a second definition.
  EXPECT_TRUE(contains(parse_error("[grid]\nnx = 1\nnx = 2\n"), "x.toml:3:"));
  EXPECT_TRUE(contains(parse_error("grid.nx = 1\n[grid]\nnx = 2\n"), "x.toml:2:"));
  EXPECT_TRUE(contains(parse_error("grid = { nx = 1 }\ngrid.nz = 2\n"), "x.toml:2:"));
}

// ---- --set takes TOML values -------------------------------------------------------------

TEST(TomlOverrides, TakeTomlValues) {
  EXPECT_EQ(parse("", {"output.dir='C:\\runs\\a'"}).output.dir, "C:\\runs\\a");
  EXPECT_EQ(parse("", {"output.dir=\"tab\\there\""}).output.dir, "tab\there");
  EXPECT_EQ(parse("", {"output.dir=plain words # kept"}).output.dir, "plain words # kept");
  EXPECT_EQ(parse("", {"numerics.cfl=2.5e-1"}).numerics.cfl, 0.25);
  EXPECT_EQ(parse("", {"grid.Lx=1_024"}).grid.Lx, 1024.0);
  EXPECT_EQ(parse("", {"grid.nx=0x20"}).grid.nx, 32);
  EXPECT_EQ(parse("", {"grid.periodic_z=true"}).grid.periodic_z, true);
  EXPECT_EQ(parse("", {"numerics.transport = false  # off"}).numerics.transport, false);
  EXPECT_EQ(parse("", {"walls.thermal='inelastic'"}).walls.thermal, granhydro::WallThermal::inelastic);
}

TEST(TomlOverrides, BadValuesNameTheKey) {
  EXPECT_EQ(parse_error("", {"numerics.cfl=0.2.5"}),
            "--set numerics.cfl=0.2.5: numerics.cfl = 0.2.5: invalid TOML: expected decimal digit or exponent, "
            "saw '.' (while parsing a floating-point number)");
  EXPECT_EQ(parse_error("", {"grid.periodic_z=\"yes\""}),
            "--set grid.periodic_z=\"yes\": grid.periodic_z = \"yes\": must be true or false (got a string)");
  EXPECT_EQ(parse_error("", {"grid.periodic_z=TRUE"}),
            "--set grid.periodic_z=TRUE: grid.periodic_z = TRUE: must be true or false (got a bare word)");
  EXPECT_EQ(parse_error("", {"numerics.cfl=[0.1]"}),
            "--set numerics.cfl=[0.1]: numerics.cfl = [0.1]: must be a number in (0, 1] (got an array)");
  EXPECT_TRUE(
      contains(parse_error("", {"output.dir='open"}), "--set output.dir='open: output.dir = 'open: invalid TOML: "));
  EXPECT_EQ(parse_error("", {"grid.nx=1\n[run]"}),
            "--set grid.nx=1\\n[run]: grid.nx = 1\\n[run]: invalid TOML: unexpected text after the value");
}

// ---- the run must end --------------------------------------------------------------------

TEST(RunEnd, NothingToRunIsRefused) {
  EXPECT_EQ(parse_error("[run]\ncycles = 0\n"),
            "x.toml:2:10: nothing to run: set run.cycles > 0 (with drive.Gamma > 0 and drive.g > 0), run.t_end "
            "> 0 or run.max_steps > 0");
  // Blamed on the last of the settings involved: here the override.
  EXPECT_TRUE(contains(parse_error("[run]\ncycles = 5\n", {"drive.Gamma=0"}), "--set drive.Gamma=0: nothing to run"));
  EXPECT_EQ(parse_error("[drive]\nfstar = 0.5\n[run]\nmax_steps = 10\n", {"drive.g=0"}),
            "--set drive.g=0: run.max_steps alone needs an end time: set run.t_end > 0 (the plate is not driven)");
  SimConfig c;
  c.run.cycles = 0;
  EXPECT_EQ(error_of([&] { granhydro::validate(c); }),
            "nothing to run: set run.cycles > 0 (with drive.Gamma > 0 and drive.g > 0), run.t_end > 0 or "
            "run.max_steps > 0");
}

TEST(RunEnd, EveryWayToEndIsAccepted) {
  EXPECT_NO_THROW(parse("[run]\ncycles = 0\nt_end = 5.0\n"));                     // an end time
  EXPECT_NO_THROW(parse("[drive]\ng = 0\n[run]\nt_end = 5.0\nmax_steps = 3\n"));  // both
  EXPECT_NO_THROW(parse("[run]\ncycles = 0\nmax_steps = 3\n"));                   // driven plate: steps alone
  EXPECT_NO_THROW(parse("[run]\ncycles = 0\n", {"run.t_end=1"}));                 // fixed by an override
}

}  // namespace
