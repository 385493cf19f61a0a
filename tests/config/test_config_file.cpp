// Tests of config/: round trips, overrides, the accepted TOML syntax and validate() on configs built
// in code (that docs/config.md is current: test_config_reference.cpp). The exact wording of errors is
// test_config_messages.cpp's, the bad-config corpus (tests/config/bad/) test_bad_configs.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "config_test_paths.hpp"
#include "granhydro/config/config_file.hpp"
#include "parse_helpers.hpp"

namespace {

using granhydro::SimConfig;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The names of the members where a and b differ. Every member is listed here by hand, not taken
// from the key table, so a member that the table forgets makes the round-trip tests fail.
std::vector<std::string> differing_members(const SimConfig& a, const SimConfig& b) {
  std::vector<std::string> d;
#define GH_SAME(m) \
  if (!(a.m == b.m)) d.push_back(#m)
#define GH_SAME_DOUBLE(m) \
  if (!same_bits(a.m, b.m)) d.push_back(#m)
  GH_SAME(grid.nx);
  GH_SAME(grid.ny);
  GH_SAME(grid.nz);
  GH_SAME_DOUBLE(grid.Lx);
  GH_SAME_DOUBLE(grid.Ly);
  GH_SAME_DOUBLE(grid.Lz);
  GH_SAME(grid.periodic_z);
  GH_SAME_DOUBLE(granular.e);
  GH_SAME_DOUBLE(granular.nu_max);
  GH_SAME_DOUBLE(granular.nu_cap);
  GH_SAME_DOUBLE(granular.sigma);
  GH_SAME_DOUBLE(granular.ell_max);
  GH_SAME(granular.closure);
  GH_SAME_DOUBLE(drive.Gamma);
  GH_SAME_DOUBLE(drive.fstar);
  GH_SAME_DOUBLE(drive.H);
  GH_SAME_DOUBLE(drive.g);
  GH_SAME(drive.mass);
  GH_SAME_DOUBLE(drive.nu_settled);
  GH_SAME(walls.slip);
  GH_SAME(walls.thermal);
  GH_SAME_DOUBLE(walls.e_wall);
  GH_SAME(walls.viscous_pull);
  GH_SAME_DOUBLE(floors.nu_floor);
  GH_SAME_DOUBLE(floors.T_floor);
  GH_SAME(numerics.integrator);
  GH_SAME(numerics.limiter);
  GH_SAME(numerics.riemann);
  GH_SAME(numerics.transport);
  GH_SAME(numerics.collisional_loss);
  GH_SAME_DOUBLE(numerics.cfl);
  GH_SAME_DOUBLE(numerics.cfl_diffusive);
  GH_SAME(numerics.parabolic);
  GH_SAME(numerics.rkl2_kernel);
  GH_SAME(numerics.sts_max_stages);
  GH_SAME_DOUBLE(numerics.dt_growth);
  GH_SAME_DOUBLE(numerics.dt_min);
  GH_SAME_DOUBLE(numerics.dt_max);
  GH_SAME(init.profile);
  GH_SAME_DOUBLE(init.T0);
  GH_SAME_DOUBLE(init.nu0);
  GH_SAME_DOUBLE(init.perturbation);
  GH_SAME(init.seed);
  GH_SAME(init.mode);
  GH_SAME_DOUBLE(init.mode_amplitude);
  GH_SAME(problem.name);
  GH_SAME(problem.direction);
  GH_SAME_DOUBLE(problem.position);
  GH_SAME_DOUBLE(problem.left.nu);
  GH_SAME_DOUBLE(problem.left.ux);
  GH_SAME_DOUBLE(problem.left.uy);
  GH_SAME_DOUBLE(problem.left.uz);
  GH_SAME_DOUBLE(problem.left.T);
  GH_SAME_DOUBLE(problem.right.nu);
  GH_SAME_DOUBLE(problem.right.ux);
  GH_SAME_DOUBLE(problem.right.uy);
  GH_SAME_DOUBLE(problem.right.uz);
  GH_SAME_DOUBLE(problem.right.T);
  GH_SAME_DOUBLE(problem.state.nu);
  GH_SAME_DOUBLE(problem.state.ux);
  GH_SAME_DOUBLE(problem.state.uy);
  GH_SAME_DOUBLE(problem.state.uz);
  GH_SAME_DOUBLE(problem.state.T);
  GH_SAME_DOUBLE(problem.amplitude);
  GH_SAME(problem.modes);
  GH_SAME_DOUBLE(run.cycles);
  GH_SAME_DOUBLE(run.t_end);
  GH_SAME(run.max_steps);
  GH_SAME(output.dir);
  GH_SAME_DOUBLE(output.snapshot_phase);
  GH_SAME_DOUBLE(output.snapshot_from);
  GH_SAME_DOUBLE(output.snapshot_to);
  GH_SAME(output.snapshot_steps);
  GH_SAME(output.history_steps);
  GH_SAME_DOUBLE(output.checkpoint_cycles);
  GH_SAME_DOUBLE(output.wall_limit_s);
  GH_SAME_DOUBLE(output.progress_s);
  GH_SAME_DOUBLE(output.mass_fraction);
  GH_SAME(output.summary_cycles);
  GH_SAME_DOUBLE(sweep.fstar_min);
  GH_SAME_DOUBLE(sweep.fstar_max);
  GH_SAME_DOUBLE(sweep.fstar_step);
  GH_SAME_DOUBLE(sweep.spinup_cycles);
  GH_SAME(sweep.measured_cycles);
  GH_SAME_DOUBLE(sweep.pattern_phase);
#undef GH_SAME
#undef GH_SAME_DOUBLE
  return d;
}
using granhydro_test::kMembers;

// A valid config in which every member differs from the default, with values that are hard to
// print exactly (0.1 + 0.2, 1/3, a subnormal, the largest seed, a string full of escapes).
SimConfig every_member_changed() {
  using namespace granhydro;
  SimConfig c;
  c.grid.nx = 64;
  c.grid.ny = 3;
  c.grid.nz = 100000;
  c.grid.Lx = 64.5;
  c.grid.Ly = 0.1 + 0.2;
  c.grid.Lz = 1.0 / 3.0;
  c.grid.periodic_z = true;
  c.granular.e = 1.0;
  c.granular.nu_max = 0.64;
  c.granular.nu_cap = 0.6399999999999999;
  c.granular.sigma = 1.5;
  c.granular.ell_max = 0.0;
  c.granular.closure = TransportClosure::garzo_dufty;
  c.drive.Gamma = 0.0;
  c.drive.fstar = 0.5;
  c.drive.H = 1e15;  // the first value printed in exponent form
  c.drive.g = 0.0;
  c.drive.mass = LayerMass::settled_depth;
  c.drive.nu_settled = 0.62;
  c.walls.slip = WallSlip::no_slip;
  c.walls.thermal = WallThermal::inelastic;
  c.walls.e_wall = 0.95;
  c.walls.viscous_pull = true;
  c.floors.nu_floor = 1e-9;
  c.floors.T_floor = 5e-324;  // the smallest subnormal
  c.numerics.integrator = Integrator::euler;
  c.numerics.limiter = Limiter::minmod;
  c.numerics.riemann = Riemann::rusanov;
  c.numerics.transport = false;
  c.numerics.collisional_loss = false;
  c.numerics.cfl = 1.0;
  c.numerics.cfl_diffusive = 0.25;
  c.numerics.parabolic = Parabolic::explicit_stages;
  c.numerics.rkl2_kernel = Rkl2Kernel::split;
  c.numerics.sts_max_stages = 7;
  c.numerics.dt_growth = 10.0;
  c.numerics.dt_min = 1.2345678901234567e-12;
  c.numerics.dt_max = 0.05;
  c.init.profile = InitProfile::uniform;
  c.init.T0 = 2.5;
  c.init.nu0 = 0.3;
  c.init.perturbation = 0.0;
  c.init.seed = std::uint64_t(std::numeric_limits<std::int64_t>::max());
  c.init.mode = 3;  // checked only for the shaken layer; this config is a shear wave
  c.init.mode_amplitude = 0.25;
  // A shear wave along z (periodic, 100000 cells) is valid in this box; position is not checked
  // for it, the states only against their own ranges.
  c.problem.name = ProblemKind::shear_wave;
  c.problem.direction = Axis::z;
  c.problem.position = 0.1 + 0.2;
  c.problem.left = FlowState{0.6399999999999999, -1.0 / 3.0, 2.5e-300, -0.0, 1e300};
  c.problem.right = FlowState{5e-324, 1e15, -7.25, 3.0, 0.125};
  c.problem.state = FlowState{0.2, 0.7, -0.1, 1e-9, 2.0 / 3.0};
  c.problem.amplitude = 0.5;
  c.problem.modes = 25000;
  c.run.cycles = 2.75;
  c.run.t_end = 123.456;
  c.run.max_steps = 1000000000000L;
  c.output.dir = "out/a \"quoted\" \\ dir\t\xC3\xA9\x01#x";
  c.output.snapshot_phase = 0.05;
  c.output.snapshot_from = 3.0;
  c.output.snapshot_to = 7.5;
  c.output.snapshot_steps = 10;
  c.output.history_steps = 0;
  c.output.checkpoint_cycles = 0.5;
  c.output.wall_limit_s = 3600.0;
  c.output.progress_s = 0.25;
  c.output.mass_fraction = 0.1 + 0.2;
  c.output.summary_cycles = 7;
  c.sweep.fstar_min = 0.1 + 0.2;
  c.sweep.fstar_max = 0.45;
  c.sweep.fstar_step = 1.0 / 3.0;
  c.sweep.spinup_cycles = 12.5;
  c.sweep.measured_cycles = 3;
  c.sweep.pattern_phase = 0.5;
  return c;
}

using granhydro_test::error_of;
using granhydro_test::parse;
using granhydro_test::parse_error;

// ---- round trips -------------------------------------------------------------------------

TEST(ConfigRoundTrip, EmptyTextGivesDefaults) {
  EXPECT_EQ(differing_members(parse(""), SimConfig{}), std::vector<std::string>{});
  EXPECT_EQ(differing_members(parse("# only a comment\n\n[grid]\n"), SimConfig{}), std::vector<std::string>{});
}

TEST(ConfigRoundTrip, TestConfigChangesEveryMember) {
  // Guards the next test: it only proves something if no member keeps its default.
  EXPECT_EQ(differing_members(SimConfig{}, every_member_changed()).size(), kMembers);
  EXPECT_NO_THROW(granhydro::validate(every_member_changed()));
}

TEST(ConfigRoundTrip, DefaultsSurviveToToml) {
  const SimConfig c{};
  EXPECT_EQ(differing_members(parse(granhydro::to_toml(c)), c), std::vector<std::string>{});
}

TEST(ConfigRoundTrip, EveryMemberChangedSurvivesToTomlBitForBit) {
  const SimConfig c = every_member_changed();
  const std::string text = granhydro::to_toml(c);
  EXPECT_EQ(differing_members(parse(text), c), std::vector<std::string>{}) << text;
  EXPECT_EQ(granhydro::to_toml(parse(text)), text);
}

TEST(ConfigRoundTrip, ToTomlWritesEveryKeyAsToml) {
  const std::string t = granhydro::to_toml(SimConfig{});
  EXPECT_NE(t.find("\n[grid]\nnx = 168\nny = 1\nnz = 160\nLx = 168.0\n"), std::string::npos) << t;
  EXPECT_NE(t.find("\nell_max = 10.0\n"), std::string::npos);
  EXPECT_NE(t.find("\nnu_floor = 1e-06\n"), std::string::npos);
  EXPECT_NE(t.find("\nsnapshot_to = 1e+30\n"), std::string::npos);
  EXPECT_NE(t.find("\nslip = \"free_slip\"\n"), std::string::npos);
  EXPECT_NE(t.find("\nintegrator = \"rk2\"\n"), std::string::npos);
  EXPECT_NE(t.find("\ntransport = true\n"), std::string::npos);
  EXPECT_NE(t.find("\ncfl = 0.4\n"), std::string::npos);
  EXPECT_NE(t.find("\ndir = \"out/run\"\n"), std::string::npos);
  EXPECT_NE(t.find("\nseed = 1\n"), std::string::npos);
  std::size_t assignments = 0, headers = 0;
  std::istringstream in(t);
  for (std::string line; std::getline(in, line);) {
    assignments += line.find(" = ") != std::string::npos;
    headers += !line.empty() && line[0] == '[';
  }
  EXPECT_EQ(assignments, kMembers);
  EXPECT_EQ(headers, 11u);
}

TEST(ConfigRoundTrip, StringEscapesAreWrittenAsToml) {
  SimConfig c;
  c.output.dir = "a\"b\\c\n\x7f";
  const std::string t = granhydro::to_toml(c);
  EXPECT_NE(t.find("dir = \"a\\\"b\\\\c\\n\\u007F\"\n"), std::string::npos) << t;
  EXPECT_EQ(parse(t).output.dir, c.output.dir);
}

// ---- accepted syntax ---------------------------------------------------------------------

TEST(ConfigParse, IntegerIsAcceptedForAFloatKey) {
  const SimConfig c = parse("[grid]\nLx = 168\nLz = 40\n[drive]\nGamma = 0\n[run]\nt_end = 1_000\n");
  EXPECT_EQ(c.grid.Lx, 168.0);
  EXPECT_EQ(c.grid.Lz, 40.0);
  EXPECT_EQ(c.drive.Gamma, 0.0);
  EXPECT_EQ(c.run.t_end, 1000.0);
}

TEST(ConfigParse, EveryEnumValue) {
  using namespace granhydro;
  EXPECT_EQ(parse("[numerics]\nintegrator = \"euler\"").numerics.integrator, Integrator::euler);
  EXPECT_EQ(parse("[numerics]\nintegrator = \"rk2\"").numerics.integrator, Integrator::rk2);
  EXPECT_EQ(parse("[numerics]\nlimiter = \"minmod\"").numerics.limiter, Limiter::minmod);
  EXPECT_EQ(parse("[numerics]\nlimiter = \"mc\"").numerics.limiter, Limiter::mc);
  EXPECT_EQ(parse("[numerics]\nriemann = \"hll\"").numerics.riemann, Riemann::hll);
  EXPECT_EQ(parse("[numerics]\nriemann = \"rusanov\"").numerics.riemann, Riemann::rusanov);
  EXPECT_EQ(parse("[numerics]\nriemann = \"central\"").numerics.riemann, Riemann::central);
  EXPECT_EQ(parse("[walls]\nslip = \"no_slip\"").walls.slip, WallSlip::no_slip);
  EXPECT_EQ(parse("[walls]\nslip = \"free_slip\"").walls.slip, WallSlip::free_slip);
  EXPECT_EQ(parse("[walls]\nthermal = \"adiabatic\"").walls.thermal, WallThermal::adiabatic);
  EXPECT_EQ(parse("[walls]\nthermal = \"inelastic\"").walls.thermal, WallThermal::inelastic);
  EXPECT_EQ(parse("[init]\nprofile = \"hydrostatic\"").init.profile, InitProfile::hydrostatic);
  EXPECT_EQ(parse("[init]\nprofile = \"uniform\"").init.profile, InitProfile::uniform);
  // The defaults are not what the last parse of each key set, so the checks above are not vacuous.
  EXPECT_EQ(parse("[numerics]\nintegrator = \"euler\"\nlimiter = \"minmod\"\nriemann = \"rusanov\"").numerics.riemann,
            Riemann::rusanov);
}

TEST(ConfigParse, BooleansAndIntegers) {
  const SimConfig c = parse(
      "[grid]\nperiodic_z = true\nnx = +12\n[numerics]\ntransport = false\n"
      "[init]\nseed = 9_223_372_036_854_775_807\n[run]\nmax_steps = 0\n");
  EXPECT_TRUE(c.grid.periodic_z);
  EXPECT_EQ(c.grid.nx, 12);
  EXPECT_FALSE(c.numerics.transport);
  EXPECT_EQ(c.init.seed, 9223372036854775807ULL);
  EXPECT_EQ(c.run.max_steps, 0);
}

TEST(ConfigParse, FloatSpellings) {
  const SimConfig c = parse(
      "[numerics]\ndt_min = 1e-6\ndt_max = 2.5E+1\ncfl = 0.5\ncfl_diffusive = 1_0e-1\n"
      "[drive]\ng = -0.0\n[run]\nt_end = 1.0\n");
  EXPECT_EQ(c.numerics.dt_min, 1e-6);
  EXPECT_EQ(c.numerics.dt_max, 25.0);
  EXPECT_EQ(c.numerics.cfl, 0.5);
  EXPECT_EQ(c.numerics.cfl_diffusive, 1.0);
  EXPECT_TRUE(std::signbit(c.drive.g));  // -0.0 is >= 0, and kept as written
}

TEST(ConfigParse, CommentsWhitespaceLineEndings) {
  const std::string text =
      "\xEF\xBB\xBF# a UTF-8 byte order mark, then a comment\r\n"
      "\r\n"
      "  [ grid ]   # header comment\r\n"
      "\tnx=32# no spaces\r\n"
      "  Lx   =\t64.0   \r\n"
      "[output]\n"
      "dir = \"out/#not a comment\" # a comment\n"
      "   # indented comment\n";
  const SimConfig c = parse(text);
  EXPECT_EQ(c.grid.nx, 32);
  EXPECT_EQ(c.grid.Lx, 64.0);
  EXPECT_EQ(c.output.dir, "out/#not a comment");
  // Columns count from after the byte order mark, in characters (code points), as toml++ does.
  EXPECT_EQ(parse_error("\xEF\xBB\xBF[grid]\r\nnx = 0\r\n"),
            "x.toml:2:6: grid.nx = 0 is out of range: must be an integer in [1, 100000]");
  EXPECT_EQ(parse_error("[output] # \xC3\xA9t\xC3\xA9\ndir = \"\xC3\xA9\" # caf\xC3\xA9\n[grid] # \xC3\xA9\nnx = 0\n"),
            "x.toml:4:6: grid.nx = 0 is out of range: must be an integer in [1, 100000]");
  EXPECT_EQ(parse_error("[grid]\n\xC3\xA9 = 1\n").substr(0, 11), "x.toml:2:1:");
  EXPECT_EQ(parse_error("[output]\n'\xC3\xA9\xC3\xA9' = 'x'\ndir = 5\n"),
            "x.toml:2:1: unknown key 'output.\xC3\xA9\xC3\xA9' (keys of [output]: dir, snapshot_phase, "
            "snapshot_from, snapshot_to, snapshot_steps, history_steps, checkpoint_cycles, wall_limit_s, "
            "progress_s, mass_fraction, summary_cycles)");
}

TEST(ConfigParse, StringEscapes) {
  EXPECT_EQ(parse("[output]\ndir = \"a\\\"b\\\\c\\td\\u00E9\\U0001F600\"").output.dir,
            "a\"b\\c\td\xC3\xA9\xF0\x9F\x98\x80");
}

// ---- overrides ---------------------------------------------------------------------------

TEST(ConfigOverrides, AppliedInOrderAndOverTheFile) {
  const std::string file = "[grid]\nnx = 32\nLx = 32\n[drive]\nGamma = 3.0\n";
  const SimConfig c = parse(file, {"grid.nx=64", "drive.Gamma = 1.5", "grid.nx=128", "numerics.cfl=0.25"});
  EXPECT_EQ(c.grid.nx, 128);   // the last of two overrides
  EXPECT_EQ(c.grid.Lx, 32.0);  // the file, untouched
  EXPECT_EQ(c.drive.Gamma, 1.5);
  EXPECT_EQ(c.numerics.cfl, 0.25);  // a key the file does not set
  EXPECT_EQ(c.grid.nz, 160);        // the default
}

TEST(ConfigOverrides, StringsQuotedOrBare) {
  using namespace granhydro;
  EXPECT_EQ(parse("", {"walls.slip=free_slip"}).walls.slip, WallSlip::free_slip);
  EXPECT_EQ(parse("", {"walls.slip=\"free_slip\""}).walls.slip, WallSlip::free_slip);
  EXPECT_EQ(parse("", {"output.dir=out/my run #1"}).output.dir, "out/my run #1");
  EXPECT_EQ(parse("", {"output.dir=\"out/q\\\"\""}).output.dir, "out/q\"");
  EXPECT_EQ(parse("", {"numerics.transport=false"}).numerics.transport, false);
  EXPECT_EQ(parse("", {"grid.Lx=12"}).grid.Lx, 12.0);
}

TEST(ConfigOverrides, CanRepairAPairThatTheFileBreaks) {
  // The checks across keys run after all overrides.
  const SimConfig c = parse("[granular]\nnu_max = 0.6\n", {"granular.nu_cap=0.59"});
  EXPECT_EQ(c.granular.nu_cap, 0.59);
}

TEST(ConfigOverrides, BadOverridesNameTheOverride) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"grid.nx", "--set grid.nx: expected section.key=value, e.g. --set grid.nx=64"},
      {"nx=3", "--set nx=3: expected section.key=value, e.g. --set grid.nx=64"},
      {"a.b.c=1", "--set a.b.c=1: expected section.key=value, e.g. --set grid.nx=64"},
      {".nx=1", "--set .nx=1: expected section.key=value, e.g. --set grid.nx=64"},
      {"grid.nxx=3",
       "--set grid.nxx=3: unknown key 'grid.nxx' (did you mean 'grid.nx'? keys of [grid]: nx, ny, nz, Lx, "
       "Ly, Lz, "
       "periodic_z)"},
      {"gird.nx=3",
       "--set gird.nx=3: unknown section [gird] (did you mean [grid]? sections: grid, granular, drive, "
       "walls, floors, numerics, init, problem, run, output, sweep)"},
      {"grid.nx=abc", "--set grid.nx=abc: grid.nx = abc: must be an integer in [1, 100000] (got a bare word)"},
      {"grid.nx=3.5", "--set grid.nx=3.5: grid.nx = 3.5: must be an integer in [1, 100000] (got a float)"},
      {"grid.nx=0", "--set grid.nx=0: grid.nx = 0 is out of range: must be an integer in [1, 100000]"},
      {"grid.nx=", "--set grid.nx=: grid.nx: missing value after '='"},
      {"grid.nx=3 4", "--set grid.nx=3 4: grid.nx = 3 4: invalid TOML: expected a comment or whitespace, saw '4'"},
      {"grid.Lx=\"3\"", "--set grid.Lx=\"3\": grid.Lx = \"3\": must be a number > 0 (got a string)"},
      {"walls.slip=sticky", "--set walls.slip=sticky: walls.slip = sticky: must be one of \"no_slip\", \"free_slip\""},
      {"numerics.transport=yes",
       "--set numerics.transport=yes: numerics.transport = yes: must be true or false (got a bare word)"},
      {"output.dir=", "--set output.dir=: output.dir = : must be a non-empty string"},
      {"granular.e=1.5", "--set granular.e=1.5: granular.e = 1.5 is out of range: must be a number in (0, 1]"},
  };
  for (const auto& [override_text, expected] : cases)
    EXPECT_EQ(parse_error("", {override_text}), expected) << "--set " << override_text;
}

TEST(ConfigOverrides, ChecksAcrossKeysBlameTheOverride) {
  EXPECT_EQ(parse_error("[granular]\nnu_cap = 0.5\n", {"granular.nu_max=0.45"}),
            "--set granular.nu_max=0.45: granular.nu_cap = 0.5 is out of range: must be a number in (0, "
            "granular.nu_max); granular.nu_max = 0.45");
  EXPECT_EQ(parse_error("[granular]\nnu_max = 0.45\n", {"granular.nu_cap=0.5"}),
            "--set granular.nu_cap=0.5: granular.nu_cap = 0.5 is out of range: must be a number in (0, "
            "granular.nu_max); granular.nu_max = 0.45 (x.toml:2:10)");
}

// ---- files -------------------------------------------------------------------------------

TEST(ConfigFile, MissingFileSaysWhy) {
  EXPECT_EQ(error_of([] { granhydro::parse_config_file("/nonexistent/dir/x.toml"); }),
            "cannot read config file /nonexistent/dir/x.toml: No such file or directory");
}

TEST(ConfigFile, DirectoryIsNotAConfigFile) {
  EXPECT_EQ(error_of([] { granhydro::parse_config_file(granhydro_test::bad_config_dir()); }),
            std::string("cannot read config file ") + granhydro_test::bad_config_dir() + ": Is a directory");
}

TEST(ConfigFile, ReadsTheFileThenTheOverrides) {
  const std::string path = ::testing::TempDir() + "granhydro_config_test.toml";
  const SimConfig written = every_member_changed();
  {
    std::ofstream out(path, std::ios::binary);
    out << granhydro::to_toml(written);
  }
  const SimConfig read = granhydro::parse_config_file(path);
  EXPECT_EQ(differing_members(read, written), std::vector<std::string>{});
  const SimConfig overridden = granhydro::parse_config_file(path, {"grid.nx=7", "output.dir=elsewhere"});
  EXPECT_EQ(differing_members(overridden, written), (std::vector<std::string>{"grid.nx", "output.dir"}));
  EXPECT_EQ(overridden.grid.nx, 7);
  EXPECT_EQ(overridden.output.dir, "elsewhere");
  // Errors in a file name the path and line.
  {
    std::ofstream out(path, std::ios::binary);
    out << "[grid]\n# comment\nnz = 0\n";
  }
  EXPECT_EQ(error_of([&] { granhydro::parse_config_file(path); }),
            path + ":3:6: grid.nz = 0 is out of range: must be an integer in [1, 100000]");
  std::remove(path.c_str());
}

// ---- validate() on configs built in code -------------------------------------------------

TEST(ConfigValidate, AcceptsTheDefaults) { EXPECT_NO_THROW(granhydro::validate(SimConfig{})); }

TEST(ConfigValidate, RejectsBadMembers) {
  using namespace granhydro;
  const std::vector<std::pair<std::function<void(SimConfig&)>, std::string>> cases = {
      {[](SimConfig& c) { c.grid.nx = 0; }, "grid.nx = 0 is out of range: must be an integer in [1, 100000]"},
      {[](SimConfig& c) { c.grid.Lx = std::nan(""); }, "grid.Lx = nan is out of range: must be a finite number > 0"},
      {[](SimConfig& c) { c.granular.e = 1.25; }, "granular.e = 1.25 is out of range: must be a number in (0, 1]"},
      {[](SimConfig& c) { c.walls.slip = static_cast<WallSlip>(7); },
       "walls.slip holds an invalid enum value (7): must be one of \"no_slip\", \"free_slip\""},
      {[](SimConfig& c) { c.output.dir.clear(); }, "output.dir = \"\": must be a non-empty string"},
      {[](SimConfig& c) { c.granular.nu_cap = 0.7; },
       "granular.nu_cap = 0.7 is out of range: must be a number in (0, granular.nu_max); granular.nu_max = "
       "0.65"},
      {[](SimConfig& c) { c.numerics.dt_max = 1e-11; },
       "numerics.dt_max = 1e-11 is out of range: must be a number > numerics.dt_min; numerics.dt_min = "
       "1e-10"},
      {[](SimConfig& c) { c.output.snapshot_to = 0.0; },
       "output.snapshot_to = 0.0 is out of range: must be a number > output.snapshot_from; "
       "output.snapshot_from = 0.0"},
      {[](SimConfig& c) { c.init.seed = std::numeric_limits<std::uint64_t>::max(); },
       "init.seed = 18446744073709551615 is out of range: must be an integer >= 0 (and a 64-bit signed "
       "integer)"},
      {[](SimConfig& c) { c.output.history_steps = -1; },
       "output.history_steps = -1 is out of range: must be an integer >= 0"},
  };
  for (const auto& [change, expected] : cases) {
    SimConfig c;
    change(c);
    EXPECT_EQ(error_of([&] { validate(c); }), expected);
  }
}

}  // namespace
