// The memory check before a run (include/granhydro/driver/memory.hpp).
#include "granhydro/driver/memory.hpp"

#include <algorithm>

#include <sys/resource.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "granhydro/config/config_file.hpp"
#include "granhydro/mesh/fields.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/numerics/super_time_step.hpp"

namespace granhydro {
namespace {

// The first number after `key` in a /proc-style file ("MemAvailable:   123 kB"), times `unit`.
double proc_value(const char* path, const std::string& key, double unit) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      std::istringstream s(line.substr(key.size()));
      double v = -1;
      if (s >> v) return v * unit;
    }
  return -1;
}

// A file holding one number (cgroup v2 memory.max / memory.current); -1 for "max" or absent.
double file_number(const char* path) {
  std::ifstream in(path);
  double v = -1;
  if (in >> v) return v;
  return -1;
}

void take_smaller(AvailableMemory& a, double bytes, const char* source, bool per_process = false) {
  if (bytes < 0) return;
  if (a.bytes < 0 || bytes < a.bytes) {
    a.bytes = bytes;
    a.source = source;
    a.per_process = per_process;
  }
}

}  // namespace

MemoryEstimate estimate_memory(const SimConfig& c, bool restart, const RankShare& share) {
  const int bx = share.nx > 0 ? share.nx : c.grid.nx, by = share.ny > 0 ? share.ny : c.grid.ny;
  const Grid g = Grid::make(bx, by, c.grid.nz, c.grid.Lx * bx / c.grid.nx, c.grid.Ly * by / c.grid.ny, c.grid.Lz);
  const double w = sizeof(double);
  const double block = double(g.nx) * double(g.ny) * double(g.nz);
  // the outputs' and the restart's arrays: the whole grid's when gathered, else the block's
  const double cells = share.whole_outputs ? double(c.grid.nx) * double(c.grid.ny) * double(c.grid.nz) : block;
  const double ghosted = double(g.NX()) * double(g.NY()) * double(g.NZ());
  MemoryEstimate m;
  m.fields = Fields::bytes(g, uses_super_time_stepping(c.numerics), uses_fused_stage(c.numerics));
  // Host buffers, in values: the initial state (kNCons ghosted arrays); a checkpoint (the conserved
  // copy, then HDF5's in-memory image and its copy: 3 x kNCons); a snapshot (9 fields, then 2 x the
  // image). Device backends also mirror U (checkpoint) and W (snapshot) to the host.
  const bool snapshots = c.output.snapshot_phase > 0 || c.output.snapshot_steps > 0;
  const double ncons = int(kNCons), nprim = int(kNPrim);
  double init = ncons * ghosted, ckpt = 3.0 * ncons * cells, snap = snapshots ? 27.0 * cells : 0.0;
  if (!kHostMemory) {
    ckpt += ncons * ghosted;
    if (snapshots) snap += nprim * ghosted;
  }
  const double peak = std::fmax(init, std::fmax(ckpt, snap));
  const double held = restart ? ncons * cells : 0.0;  // the checkpoint read at start, kept for the run
  m.host = w * (peak + held);
  m.total = m.host + (kHostMemory ? m.fields : 0.0);
  return m;
}

AvailableMemory available_memory(bool node_only) {
  AvailableMemory a;
  if (const char* env = std::getenv("GRANHYDRO_MEMORY_AVAILABLE")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && v >= 0) {
      a.bytes = v;
      a.source = "GRANHYDRO_MEMORY_AVAILABLE";
      return a;
    }
  }
  double avail = proc_value("/proc/meminfo", "MemAvailable:", 1024.0);
  if (avail >= 0) {
    take_smaller(a, avail, "MemAvailable in /proc/meminfo");
  } else {
    const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) take_smaller(a, double(pages) * double(page), "sysconf(_SC_AVPHYS_PAGES)");
  }
  const double cg_max = file_number("/sys/fs/cgroup/memory.max"), cg_cur = file_number("/sys/fs/cgroup/memory.current");
  if (cg_max >= 0 && cg_cur >= 0) take_smaller(a, std::fmax(cg_max - cg_cur, 0.0), "the cgroup's memory.max");
  struct rlimit rl {};
  if (!node_only && getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    const double used = proc_value("/proc/self/status", "VmSize:", 1024.0);
    take_smaller(a, std::fmax(double(rl.rlim_cur) - std::fmax(used, 0.0), 0.0), "RLIMIT_AS (ulimit -v)", true);
  }
  return a;
}

std::string memory_text(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  char b[48];
  std::snprintf(b, sizeof b, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return b;
}

void check_memory(const SimConfig& c, bool restart, const RankShare& share) {
  const GridConfig& gc = c.grid;
  const Grid g = Grid::make(gc.nx, gc.ny, gc.nz, gc.Lx, gc.Ly, gc.Lz);
  char shape[96];
  std::snprintf(shape, sizeof shape, "grid %d x %d x %d (%.4g cells)", gc.nx, gc.ny, gc.nz,
                double(gc.nx) * double(gc.ny) * double(gc.nz));
  const MemoryEstimate m = estimate_memory(c, restart, share);
  // This process's own limit holds its share; the node's memory, the shares of all its ranks.
  const auto refuse_above = [&](const AvailableMemory& a, int n) {
    if (a.bytes < 0 || n * m.total <= a.bytes) return;
    const std::string per = n > 1 ? " for each of the " + std::to_string(n) + " ranks on this node" : "";
    throw ConfigError(std::string(shape) + " needs about " + memory_text(n * m.total) + " of memory (solver arrays " +
                      memory_text(m.fields) + ", output buffers " + memory_text(m.host) + per + "), but only " +
                      memory_text(a.bytes) + " is available (" + a.source + "); use fewer cells (grid.nx, grid.ny, " +
                      "grid.nz)" + (n > 1 ? " or fewer ranks on a node" : ""));
  };
  const AvailableMemory a = available_memory();
  const int n = std::max(share.ranks_on_node, 1);
  if (a.per_process) {
    refuse_above(a, 1);
    refuse_above(available_memory(/*node_only=*/true), n);
  } else {
    refuse_above(a, n);
  }
  // The host kernels walk (k, j) rows with an int index (the flat device loops use a long one).
  const long long rows = (long long)g.NY() * (long long)g.NZ();
  if (rows > INT_MAX)
    throw ConfigError(std::string(shape) + " has " + std::to_string(rows) +
                      " rows of cells (ny x nz with ghosts), more than the kernels' int index allows (2^31 - 1)");
}

}  // namespace granhydro
