// The sweep's table: measuring one finished run, reading back the rows already written, and
// writing sweep.csv and sweep.h5.
#include "sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "granhydro/analysis/column_pattern.hpp"
#include "granhydro/io/durable_file.hpp"
#include "granhydro/io/hdf5_util.hpp"
#include "granhydro/io/snapshot.hpp"

namespace fs = std::filesystem;

namespace granhydro {
namespace {

std::string number(double v, int digits = 9) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

struct SummaryValue {
  double mean = std::nan(""), sd = std::nan("");
  long cycles = 0;
};

// cycles_summary.csv: quantity, mean, sd, cycles, first_cycle, last_cycle.
std::map<std::string, SummaryValue> read_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read " + path + ": the run of this frequency has no cycle summary");
  std::map<std::string, SummaryValue> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto c = split_csv_line(line);
    if (c.size() < 4) continue;
    out[c[0]] = {std::strtod(c[1].c_str(), nullptr), std::strtod(c[2].c_str(), nullptr), std::atol(c[3].c_str())};
  }
  return out;
}

// The pattern snapshots of the measured cycles, in cycle order: (cycle, m(x)).
struct Profile {
  double cycle;
  std::vector<double> m;
};
std::vector<Profile> pattern_profiles(const SimConfig& run_cfg, const SweepConfig& sweep, double* Lx) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(run_cfg.output.dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("snap_", 0) == 0 && name.size() > 3 && name.substr(name.size() - 3) == ".h5")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<Profile> out;
  const double from = sweep.spinup_cycles, to = sweep.spinup_cycles + double(sweep.measured_cycles);
  for (const std::string& f : files) {
    GridShape g;
    const SnapshotMeta meta = read_snapshot_meta(f, &g);
    double d = std::fabs(meta.phase - sweep.pattern_phase);
    d = std::fmin(d, 1.0 - d);
    if (meta.cycle < from - 1e-6 || meta.cycle >= to || d > 1e-3) continue;
    out.push_back({meta.cycle,
                   column_mass_profile(read_snapshot_field(f, "nu"), g.nx, g.ny, g.nz, g.dz, run_cfg.granular.sigma)});
    *Lx = g.dx * g.nx;
  }
  std::sort(out.begin(), out.end(), [](const Profile& a, const Profile& b) { return a.cycle < b.cycle; });
  return out;
}

// The mean over snapshot pairs `lag` cycles apart of corr(a, b).
template <class Corr>
double mean_over_pairs(const std::vector<Profile>& p, int lag, Corr corr) {
  double sum = 0;
  int n = 0;
  for (size_t a = 0; a < p.size(); ++a)
    for (size_t b = a + 1; b < p.size(); ++b)
      if (std::fabs(p[b].cycle - p[a].cycle - lag) < 1e-3) {
        const double c = corr(p[a].m, p[b].m);
        if (!std::isnan(c)) {
          sum += c;
          ++n;
        }
      }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> c{"folder",
                                          "f_star",
                                          "Gamma",
                                          "spinup_cycles",
                                          "measured_cycles",
                                          "ma_max_mean",
                                          "ma_max_sd",
                                          "ma_contact_mean",
                                          "ma_contact_sd",
                                          "dpdz_max_mean",
                                          "dpdz_max_sd",
                                          "dpdx_max_mean",
                                          "dpdx_max_sd",
                                          "ux_mean",
                                          "ux_sd",
                                          "ux_layer_mean",
                                          "ux_layer_sd",
                                          "takeoff_phase",
                                          "landing_phase",
                                          "steps_per_cycle",
                                          "pattern_snapshots",
                                          "depth",
                                          "stripes",
                                          "lambda",
                                          "lambda_star",
                                          "pattern_amplitude",
                                          "subharmonic_corr",
                                          "harmonic_corr",
                                          "column_corr_1",
                                          "column_corr_2"};
  return c;
}

SweepRow measure_sweep_run(const SimConfig& run_cfg, const SweepConfig& sweep, const SweepPoint& point) {
  auto s = read_summary(run_cfg.output.dir + "/cycles_summary.csv");
  if (s["ma_max_1pct"].cycles != sweep.measured_cycles)
    throw IoError(run_cfg.output.dir + "/cycles_summary.csv summarises " + std::to_string(s["ma_max_1pct"].cycles) +
                  " cycles, not the " + std::to_string(sweep.measured_cycles) + " measured: the run did not finish");
  double Lx = run_cfg.grid.Lx;
  const std::vector<Profile> p = pattern_profiles(run_cfg, sweep, &Lx);
  double depth = std::nan(""), amplitude = std::nan("");
  int stripes = 0;
  if (!p.empty()) {
    const auto c = mode_coefficients(p.back().m);
    depth = c[0].real();
    stripes = stripe_count(p.back().m);
    if (stripes > 0) amplitude = std::abs(c[size_t(stripes)]) / depth;
  }
  const double ls = stripes > 0 ? lambda_star(Lx, depth, stripes) : std::nan("");
  const auto mode = [stripes](const std::vector<double>& a, const std::vector<double>& b) {
    return mode_correlation(a, b, stripes);
  };
  const auto whole = [](const std::vector<double>& a, const std::vector<double>& b) { return pearson(a, b); };
  return {point.folder,
          number(point.fstar, 12),
          number(run_cfg.drive.Gamma, 12),
          number(sweep.spinup_cycles, 12),
          std::to_string(sweep.measured_cycles),
          number(s["ma_max_1pct"].mean),
          number(s["ma_max_1pct"].sd),
          number(s["ma_max_contact"].mean),
          number(s["ma_max_contact"].sd),
          number(s["dpdz_1pct_mean"].mean),
          number(s["dpdz_1pct_mean"].sd),
          number(s["dpdx_1pct_mean"].mean),
          number(s["dpdx_1pct_mean"].sd),
          number(s["ux_mass_mean"].mean),
          number(s["ux_mass_mean"].sd),
          number(s["ux_layer_mean"].mean),
          number(s["ux_layer_mean"].sd),
          number(s["takeoff_phase"].mean),
          number(s["landing_phase"].mean),
          number(s["steps"].mean),
          std::to_string(p.size()),
          number(depth),
          std::to_string(stripes),
          number(stripes > 0 ? Lx / stripes : std::nan("")),
          number(ls),
          number(amplitude),
          number(stripes > 0 ? mean_over_pairs(p, 1, mode) : std::nan("")),
          number(stripes > 0 ? mean_over_pairs(p, 2, mode) : std::nan("")),
          number(mean_over_pairs(p, 1, whole)),
          number(mean_over_pairs(p, 2, whole))};
}

SweepTable read_sweep_csv(const std::string& path) {
  SweepTable t;
  std::ifstream in(path);
  if (!in) return t;
  std::string line;
  std::getline(in, line);
  std::string header;
  for (const std::string& c : sweep_columns()) header += (header.empty() ? "" : ",") + c;
  if (line != header)
    throw IoError(path +
                  " is not a sweep table of this granhydro (its header differs): move it away or pass --overwrite");
  while (std::getline(in, line)) {
    const SweepRow r = split_csv_line(line);
    if (r.size() != sweep_columns().size())
      throw IoError(path + ": a row with " + std::to_string(r.size()) + " cells, not " +
                    std::to_string(sweep_columns().size()));
    t[r[0]] = r;
  }
  return t;
}

void write_sweep_table(const std::string& folder, const SweepTable& rows, const std::string& config) {
  std::vector<const SweepRow*> order;
  for (const auto& kv : rows) order.push_back(&kv.second);
  std::sort(order.begin(), order.end(), [](const SweepRow* a, const SweepRow* b) {
    return std::strtod((*a)[1].c_str(), nullptr) < std::strtod((*b)[1].c_str(), nullptr);
  });
  const auto& cols = sweep_columns();
  std::string csv;
  for (size_t c = 0; c < cols.size(); ++c) csv += (c ? "," : "") + cols[c];
  csv += "\n";
  for (const SweepRow* r : order) {
    for (size_t c = 0; c < r->size(); ++c) csv += (c ? "," : "") + (*r)[c];
    csv += "\n";
  }
  // sweep.h5: one float64 dataset per numeric column, rows in f* order; the folder names follow
  // from f* (fstar_%.4f) and are left out.
  const std::string h5_path = folder + "/sweep.h5";
  const h5::ErrorSilencer silence;
  h5::Handle f =
      h5::create_memory_file(h5_path + ".tmp", 64 * 1024 + config.size() + 8 * cols.size() * order.size(), h5_path);
  h5::write_attr(f.get(), "format", std::string("granhydro-sweep"), h5_path);
  h5::write_attr(f.get(), "format_version", 1, h5_path);
  h5::write_attr(f.get(), "config", config, h5_path);
  for (size_t c = 1; c < cols.size(); ++c) {
    std::vector<double> v;
    for (const SweepRow* r : order) v.push_back(std::strtod((*r)[c].c_str(), nullptr));
    h5::write_dataset(f.get(), cols[c], {hsize_t(v.size())}, v.data(), h5_path);
  }
  const h5::FileImage image = h5::close_to_image(f, h5_path);
  fileutil::replace_file(h5_path, image.bytes.get(), image.size, /*sync=*/true, h5_path);
  // sweep.csv last: it is the record of which frequencies are done, so a kill between the two
  // files leaves the row missing from both rather than a sweep.h5 that lags for good.
  const std::string csv_path = folder + "/sweep.csv";
  fileutil::replace_file(csv_path, csv, /*sync=*/true, csv_path);
}

}  // namespace granhydro
