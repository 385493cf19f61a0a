#include "granhydro/io/history.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "granhydro/io/snapshot.hpp"

namespace granhydro {

namespace {
constexpr const char* kHeader =
    "step,time,cycle,dt,mass,momentum_x,momentum_y,momentum_z,energy,kinetic,ma_1pct,ma_max_1pct,"
    "plate_force,nu_floor_cells,floor_mass_added,floor_energy_added,T_floor_cells,cap_cells,fallback_cells,"
    "step_retries,sts_stages,dt_bound\n";

[[noreturn]] void fail(const std::string& path, const char* what) {
  throw IoError("history file " + path + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

HistoryWriter::HistoryWriter(const std::string& path, long keep_until_step) : path_(path) {
  std::vector<std::string> kept;
  if (keep_until_step >= 0) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const bool header = line.rfind("step,", 0) == 0;
      if (header || std::strtol(line.c_str(), nullptr, 10) <= keep_until_step) kept.push_back(line);
    }
  }
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) fail(path, "cannot open");
  if (kept.empty()) kept.push_back(std::string(kHeader, std::strlen(kHeader) - 1));
  for (const auto& l : kept)
    if (std::fprintf(f_, "%s\n", l.c_str()) < 0) fail(path, "write failed");
  if (std::fflush(f_) != 0) fail(path, "write failed");
}

HistoryWriter::~HistoryWriter() {
  if (f_) std::fclose(f_);
}

void HistoryWriter::write(Simulation& sim, double ma_max) {
  const Totals t = sim.totals();
  const Counters& c = sim.counters();
  const double ma = sim.mass_fraction_max(CellQuantity::mach);
  if (std::fprintf(f_,
                   "%ld,%.17g,%.9g,%.9g,%.17g,%.9g,%.9g,%.9g,%.17g,%.9g,%.6g,%.6g,%.9g,%.0f,%.9g,%.9g,%.0f,%.0f,%.0f,"
                   "%.0f,%d,%s\n",
                   sim.steps(), sim.time(), sim.plate().cycles(sim.time()), sim.last_dt(), t.mass, t.momentum[0],
                   t.momentum[1], t.momentum[2], t.energy, t.kinetic, ma, std::fmax(ma, ma_max),
                   sim.diagnostics().plate_force, c.nu_floor_cells, c.mass_added, c.energy_added, c.T_floor_cells,
                   c.cap_cells, c.fallback_cells, c.step_retries, sim.last_step().sts_stages,
                   step_bound_name(sim.last_step().bound)) < 0 ||
      std::fflush(f_) != 0)
    fail(path_, "write failed");
}

}  // namespace granhydro
