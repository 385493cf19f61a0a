#pragma once
// BD11 §IV's statistic, exactly and on the device: "the highest [value] corresponding to at least 1%
// of the total mass of the layer", i.e. the largest cell value q* such that the cells with q >= q*
// hold at least `fraction` of the total mass (a mass-weighted upper percentile).
//
// Histogram refinement, then an exact finish. A first reduction finds the total mass and each
// quantity's range over the cells with mass (and any sums the caller wants from the same pass).
// Each further reduction bins the cells of the current bracket [lo, hi] into 64 bins, with each
// bin's mass, cell count, smallest and largest value; the bin where the mass from the top reaches
// the fraction becomes the bracket, narrowed to the values its cells really hold. A bracket of one
// value is the answer (ties: many cells sharing it); one of at most kGatherCells cells is gathered
// into a small device array, copied to the host, sorted and walked from the top. No field leaves
// the device, and the answer is one cell's own value, as a host sort of every cell would give
// (the mass sums are in double; their order differs from a sort's only by round-off).
//
// With guesses from the last search (diagnostics/percentile_guess.hpp), the first reduction also
// takes, for each quantity, the mass above a narrow bracket around its last answer and the mass and
// cells inside it: when the answer lies inside, that bracket is the first level's (gathered at once
// when it holds few cells), so a search that took 3-4 passes takes 2.
//
// Templated on the execution space so that a test runs the same code on every backend built.
// The histogram is an array reduction of 4 x 64 doubles per quantity (6 KB for three): cheap on
// host backends, where each thread keeps its own; on a GPU (not yet measured) Kokkos shrinks the
// blocks to fit it in shared memory, and per-team histograms would be the remedy if it shows.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "granhydro/compat.hpp"
#include "granhydro/diagnostics/percentile_guess.hpp"
#include "granhydro/mesh/grid.hpp"
#include "granhydro/mesh/loops.hpp"
#include "granhydro/parallel/communicator.hpp"

namespace granhydro {

namespace percentile {
constexpr int kBins = 64;
// A bracket of at most this many cells is finished on the host: 2 x 512 doubles per quantity to
// copy, against another pass over every cell for a histogram. On BD11's quasi-2D grid (26880
// cells) one histogram level gets there in four steps of five, two in the rest; cells spread
// evenly need two levels up to 64^2 x 512 = 2e6 cells.
constexpr long kGatherCells = 512;
// A guess's bracket (diagnostics/percentile_guess.hpp) is gathered up to this many cells: sorting
// 4096 pairs on the host costs less than the histogram level and the gather it saves, and a
// guess aims at a quarter of it.
constexpr long kGuessGatherCells = PercentileGuesses<1>::kGatherCells;
// Every level leaves out at least the bracket's smallest or largest value, so refinement ends;
// this only bounds the passes for pathological data (the finish then gathers the whole bracket).
constexpr int kMaxLevels = 40;
}  // namespace percentile

// The answers, and the evaluator's own sums over every cell from the first pass.
template <int NQ, int NS>
struct MassPercentiles {
  std::array<double, NQ> value{};  // the statistic of each quantity; 0 when no cell holds mass
  std::array<double, NS> sums{};   // Eval::sums over every cell
  double mass = 0;                 // total mass of the cells (the 100% of the fraction)
  double cells = 0;                // cells holding mass
  int passes = 0;                  // reductions over the cells: 1 + histograms + (1 if gathered)
};

// Eval, copied into the kernels (so: views and numbers, never a pointer to host data):
//   static constexpr int kQuantities (>= 1), kSums (>= 0);
//   KOKKOS_INLINE_FUNCTION double mass(int k, int j, int i) const;      >= 0; 0: not counted
//   KOKKOS_INLINE_FUNCTION void values(int k, int j, int i, double* q) const;   kQuantities values
//   KOKKOS_INLINE_FUNCTION void sums(int k, int j, int i, double* s) const;     adds to kSums sums
// The values are assumed finite (the solver checks its state every step); a NaN is never binned.

namespace percentile_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A pass over the cells of a box as an array reduction (mesh/loops.hpp, reduce_each_cell: rows of i
// on host backends, one cell per index on devices): Pass::add(k, j, i, mass, q, v) accumulates into
// the array v, Pass::init and Pass::join make it a reduction.
template <class Pass>
struct CellPass {
  using value_type = double[];
  unsigned value_count;
  Pass pass;
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i, double* v) const {
    double q[Pass::NQ];
    pass.eval.values(k, j, i, q);
    pass.add(k, j, i, pass.eval.mass(k, j, i), q, v);
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const { pass.init(v); }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join(Dst dst, Src src) const {
    pass.join(dst, src);
  }
};

template <class Space, class Pass>
void reduce_cells(const char* name, const Box& box, const Pass& pass, unsigned count, std::vector<double>& out) {
  out.assign(count, 0.0);
  // an array reduction into host memory takes a View (Kokkos 5 refuses a raw pointer)
  const Kokkos::View<double*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged> result(out.data(), count);
  reduce_each_cell<Space>(name, box, CellPass<Pass>{count, pass}, result);
}

// The first pass: [mass, cells, lo[NQ], hi[NQ], sums[NS], then per quantity n at G + 3n: the mass
// above its guess's bracket [glo, ghi], the mass and the cells inside it] (G = 2 + 2 NQ + NS; the
// last 3 NQ slots stay 0 for a quantity without a guess).
template <class Eval>
struct RangePass {
  static constexpr int NQ = Eval::kQuantities, NS = Eval::kSums, G = 2 + 2 * NQ + NS, kCount = G + 3 * NQ;
  Eval eval;
  double glo[NQ], ghi[NQ];
  bool guessed[NQ];
  KOKKOS_INLINE_FUNCTION void add(int k, int j, int i, double m, const double* q, double* v) const {
    eval.sums(k, j, i, v + 2 + 2 * NQ);
    if (!(m > 0)) return;
    v[0] += m;
    v[1] += 1;
    for (int n = 0; n < NQ; ++n) {
      if (q[n] < v[2 + n]) v[2 + n] = q[n];
      if (q[n] > v[2 + NQ + n]) v[2 + NQ + n] = q[n];
      if (!guessed[n]) continue;
      const bool above = q[n] > ghi[n], inside = q[n] >= glo[n] && q[n] <= ghi[n];
      v[G + 3 * n] += above ? m : 0.0;
      v[G + 3 * n + 1] += inside ? m : 0.0;
      v[G + 3 * n + 2] += inside ? 1.0 : 0.0;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const {
    for (int c = 0; c < kCount; ++c) v[c] = 0.0;
    for (int n = 0; n < NQ; ++n) {
      v[2 + n] = kInf;
      v[2 + NQ + n] = -kInf;
    }
  }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join(Dst dst, Src src) const {
    dst[0] += src[0];
    dst[1] += src[1];
    for (int n = 0; n < NQ; ++n) {
      if (src[2 + n] < dst[2 + n]) dst[2 + n] = src[2 + n];
      if (src[2 + NQ + n] > dst[2 + NQ + n]) dst[2 + NQ + n] = src[2 + NQ + n];
    }
    for (int s = 2 + 2 * NQ; s < kCount; ++s) dst[s] += src[s];
  }
};

// A guess's bracket counts as holding the answer only with a relative margin on the mass either
// side of the wanted one, so that no sum's round-off (the range pass adds in another order than the
// histograms or the final walk) decides: inside the margin the search starts from the range. The
// margin bounds the error of a sum of `cells` terms (cells x epsilon), with room to spare.
inline double guess_margin(double cells) {
  return std::max(1e-12, 4.0 * cells * std::numeric_limits<double>::epsilon());
}

// A histogram pass: per active quantity n and bin b, at n * 4B: mass[B], cells[B], min[B], max[B].
template <class Eval>
struct HistogramPass {
  static constexpr int NQ = Eval::kQuantities, B = percentile::kBins, kPer = 4 * B, kCount = NQ * kPer;
  Eval eval;
  double lo[NQ], hi[NQ], span[NQ];  // the bracket [lo, hi] of each quantity, span = hi - lo
  double inv_span[NQ];              // B / span, at most the largest double (a span of a few denormals)
  bool active[NQ];
  KOKKOS_INLINE_FUNCTION void add(int, int, int, double m, const double* q, double* v) const {
    if (!(m > 0)) return;
    for (int n = 0; n < NQ; ++n) {
      // Membership by the values themselves, as the range pass counts the mass above a bracket and
      // the gather takes its cells: q - lo <= span can round true for a q just above hi, whose mass
      // is in the mass above already.
      if (!active[n] || !(q[n] >= lo[n] && q[n] <= hi[n])) continue;
      const double x = q[n] - lo[n];
      // x B/span is monotone in q, 0 at lo and B (to round-off, so at least B - 1) at the top: the
      // bins are contiguous ranges of values, and the bracket's two ends always fall in different
      // bins (so each level shrinks).
      const double b = x * inv_span[n];
      const int bin = b < double(B - 1) ? int(b) : B - 1;
      double* h = v + n * kPer;
      h[bin] += m;
      h[B + bin] += 1.0;
      if (q[n] < h[2 * B + bin]) h[2 * B + bin] = q[n];
      if (q[n] > h[3 * B + bin]) h[3 * B + bin] = q[n];
    }
  }
  KOKKOS_INLINE_FUNCTION void init(double* v) const {
    for (int n = 0; n < NQ; ++n)
      for (int b = 0; b < B; ++b) {
        v[n * kPer + b] = 0.0;
        v[n * kPer + B + b] = 0.0;
        v[n * kPer + 2 * B + b] = kInf;
        v[n * kPer + 3 * B + b] = -kInf;
      }
  }
  template <class Dst, class Src>
  KOKKOS_INLINE_FUNCTION void join(Dst dst, Src src) const {
    for (int n = 0; n < NQ; ++n)
      for (int b = 0; b < B; ++b) {
        const int o = n * kPer + b;
        dst[o] += src[o];
        dst[o + B] += src[o + B];
        if (src[o + 2 * B] < dst[o + 2 * B]) dst[o + 2 * B] = src[o + 2 * B];
        if (src[o + 3 * B] > dst[o + 3 * B]) dst[o + 3 * B] = src[o + 3 * B];
      }
  }
};

// The cells of the gathering quantities' brackets, into (value, mass) arrays, slot by an atomic
// counter (the order is the backend's; the host sorts).
template <class Space, class Eval>
struct GatherPass {
  static constexpr int NQ = Eval::kQuantities;
  using Array = Kokkos::View<double**, Kokkos::LayoutRight, typename Space::memory_space>;
  using Counter = Kokkos::View<int*, typename Space::memory_space>;
  Eval eval;
  double lo[NQ], hi[NQ];
  bool active[NQ];
  Array value, mass;
  Counter count;
  int capacity;
  KOKKOS_INLINE_FUNCTION void add(double m, const double* q) const {
    if (!(m > 0)) return;
    for (int n = 0; n < NQ; ++n) {
      if (!active[n] || !(q[n] >= lo[n] && q[n] <= hi[n])) continue;
      const int slot = Kokkos::atomic_fetch_add(&count(n), 1);
      if (slot < capacity) {
        value(n, slot) = q[n];
        mass(n, slot) = m;
      }
    }
  }
  KOKKOS_INLINE_FUNCTION void operator()(int k, int j, int i) const {
    double q[NQ];
    eval.values(k, j, i, q);
    add(eval.mass(k, j, i), q);
  }
};

// Where a quantity's search stands: the bracket [lo, hi] of the cells still in question, the mass
// of the cells above it and the bracket's cell count.
struct Bracket {
  enum Stage { refine, gather, done } stage = refine;
  double lo = 0, hi = 0, above = 0, cells = 0;
  double answer = 0;
  void settle(long gather_cells) {
    if (lo == hi) {  // one value left (ties included): it is the answer
      stage = done;
      answer = lo;
    } else if (cells <= double(gather_cells)) {
      stage = gather;
    }
  }
};

// One level: the bin of h (mass, cells, min, max per bin) where the mass from the top reaches want.
inline void choose_bin(Bracket& br, const double* h, double want) {
  constexpr int B = percentile::kBins;
  double cum = br.above;
  int chosen = -1, lowest = -1;
  for (int b = B - 1; b >= 0; --b) {
    if (h[B + b] == 0) continue;
    lowest = b;
    if (cum + h[b] >= want) {
      chosen = b;
      break;
    }
    cum += h[b];
  }
  if (lowest < 0) {  // no value binned (not finite): nothing to answer with
    br.cells = 0;
    br.lo = br.hi = 0.0;
    return;
  }
  if (chosen < 0) {  // round-off kept the sum below want: the answer is the smallest value
    chosen = lowest;
    cum -= h[lowest];
  }
  br.above = cum;
  br.cells = h[B + chosen];
  br.lo = h[2 * B + chosen];
  br.hi = h[3 * B + chosen];
}

// The exact finish: the bracket's cells from the top, until the mass reaches want.
inline double walk_sorted(std::vector<std::pair<double, double>>& cells, double above, double want) {
  // value descending, then mass descending: the order (and so every partial sum) is a function of
  // the cells alone, whatever order the atomics gathered them in
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second > b.second);
  });
  double cum = above;
  for (const auto& c : cells) {
    cum += c.second;
    if (cum >= want) return c.first;
  }
  return cells.empty() ? 0.0 : cells.back().first;  // round-off: the smallest value
}

// A decomposed run's reductions over every rank (parallel/communicator.hpp): each pass's result
// is combined slot by slot as its join does (sums, minima, maxima), so every rank refines the
// same bracket, and the cells of the final bracket are gathered from every rank. One rank: none.
template <int NQ>
void combine_range(const Communicator& comm, std::vector<double>& r) {
  comm.sum(r.data(), 2);
  comm.min(r.data() + 2, NQ);
  comm.max(r.data() + 2 + NQ, NQ);
  comm.sum(r.data() + 2 + 2 * NQ, int(r.size()) - 2 - 2 * NQ);
}
template <int NQ>
void combine_histograms(const Communicator& comm, std::vector<double>& h) {
  constexpr int B = percentile::kBins;
  for (int n = 0; n < NQ; ++n) {
    double* q = h.data() + n * 4 * B;
    comm.sum(q, 2 * B);
    comm.min(q + 2 * B, B);
    comm.max(q + 3 * B, B);
  }
}

}  // namespace percentile_detail

// guesses: the last search's answers, to try first, and updated with this search's (nullptr: none).
template <class Space, class Eval>
MassPercentiles<Eval::kQuantities, Eval::kSums> mass_fraction_maxima(
    const Eval& eval, const Box& box, double fraction, const Communicator& comm = Communicator(),
    PercentileGuesses<Eval::kQuantities>* guesses = nullptr) {
  using namespace percentile_detail;
  constexpr int NQ = Eval::kQuantities, NS = Eval::kSums, B = percentile::kBins;
  MassPercentiles<NQ, NS> out;

  RangePass<Eval> range{eval, {}, {}, {}};
  for (int n = 0; n < NQ; ++n) {
    range.guessed[n] = guesses != nullptr && guesses->half_width[n] >= 0;
    range.glo[n] = range.guessed[n] ? guesses->centre[n] - guesses->half_width[n] : 0.0;
    range.ghi[n] = range.guessed[n] ? guesses->centre[n] + guesses->half_width[n] : 0.0;
  }
  std::vector<double> r;
  reduce_cells<Space>("percentile_range", box, range, RangePass<Eval>::kCount, r);
  if (comm.size() > 1) combine_range<NQ>(comm, r);
  out.passes = 1;
  out.mass = r[0];
  out.cells = r[1];
  for (int s = 0; s < NS; ++s) out.sums[s] = r[2 + 2 * NQ + s];
  const double want = fraction * out.mass;

  Bracket br[NQ];
  bool hit[NQ] = {};
  for (int n = 0; n < NQ; ++n) {
    Bracket& b = br[n];
    b.lo = r[2 + n];
    b.hi = r[2 + NQ + n];
    b.cells = out.cells;
    if (!(out.mass > 0)) {  // no cell holds mass: nothing to take a fraction of
      b.stage = Bracket::done;
      b.answer = 0.0;
    } else if (!(fraction > 0)) {  // the top value holds "at least none" of the mass
      b.stage = Bracket::done;
      b.answer = b.hi;
    } else if (fraction >= 1) {  // all the mass: the smallest value (round-off must not decide)
      b.stage = Bracket::done;
      b.answer = b.lo;
    } else {
      b.settle(percentile::kGatherCells);
      const double* g = r.data() + RangePass<Eval>::G + 3 * n;  // above, inside, cells inside
      if (b.stage == Bracket::refine && range.guessed[n]) {
        ++guesses->tried;
        // The answer is inside [glo, ghi] when the mass above it falls short of want and the mass
        // with it reaches want: that bracket is the first level's.
        const double margin = guess_margin(out.cells);
        hit[n] = g[0] < want * (1 - margin) && g[0] + g[1] >= want * (1 + margin);
        if (hit[n]) {
          ++guesses->hits;
          b.lo = std::max(range.glo[n], b.lo);  // no wider than the values there are
          b.hi = std::min(range.ghi[n], b.hi);
          b.above = g[0];
          b.cells = g[2];
          b.settle(percentile::kGuessGatherCells);
        }
      }
    }
  }

  int levels[NQ] = {};  // the histogram levels each quantity took
  auto any = [&](Bracket::Stage s) {
    for (const Bracket& b : br)
      if (b.stage == s) return true;
    return false;
  };
  for (int level = 0; level < percentile::kMaxLevels && any(Bracket::refine); ++level) {
    HistogramPass<Eval> pass{eval, {}, {}, {}, {}, {}};
    for (int n = 0; n < NQ; ++n) {
      pass.active[n] = br[n].stage == Bracket::refine;
      pass.lo[n] = br[n].lo;
      pass.hi[n] = br[n].hi;
      pass.span[n] = br[n].hi - br[n].lo;
      pass.inv_span[n] = std::min(double(B) / pass.span[n], std::numeric_limits<double>::max());
    }
    std::vector<double> h;
    reduce_cells<Space>("percentile_histogram", box, pass, HistogramPass<Eval>::kCount, h);
    if (comm.size() > 1) combine_histograms<NQ>(comm, h);
    ++out.passes;
    for (int n = 0; n < NQ; ++n) {
      if (!pass.active[n]) continue;
      ++levels[n];
      choose_bin(br[n], h.data() + n * 4 * B, want);
      br[n].settle(percentile::kGatherCells);
    }
  }
  for (Bracket& b : br)
    if (b.stage == Bracket::refine) b.stage = Bracket::gather;  // the level cap: gather it whole

  if (any(Bracket::gather)) {
    using Pass = GatherPass<Space, Eval>;
    double capacity = 0;
    for (const Bracket& b : br)
      if (b.stage == Bracket::gather) capacity = std::max(capacity, b.cells);
    Pass g{eval,
           {},
           {},
           {},
           typename Pass::Array("percentile_values", NQ, long(capacity)),
           typename Pass::Array("percentile_masses", NQ, long(capacity)),
           typename Pass::Counter("percentile_count", NQ),
           int(capacity)};
    for (int n = 0; n < NQ; ++n) {
      g.active[n] = br[n].stage == Bracket::gather;
      g.lo[n] = br[n].lo;
      g.hi[n] = br[n].hi;
    }
    for_each_cell<Space>("percentile_gather", box, g);
    ++out.passes;
    const auto values = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.value);
    const auto masses = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.mass);
    const auto count = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.count);
    for (int n = 0; n < NQ; ++n) {
      if (!g.active[n]) continue;
      std::vector<double> mine(2 * size_t(std::min(count(n), g.capacity)));
      for (size_t c = 0; 2 * c < mine.size(); ++c) {
        mine[2 * c] = values(n, c);
        mine[2 * c + 1] = masses(n, c);
      }
      const std::vector<double> all = comm.size() > 1 ? comm.all_gather(mine) : mine;
      std::vector<std::pair<double, double>> cells(all.size() / 2);
      for (size_t c = 0; c < cells.size(); ++c) cells[c] = {all[2 * c], all[2 * c + 1]};
      br[n].answer = walk_sorted(cells, br[n].above, want);
    }
  }
  for (int n = 0; n < NQ; ++n) out.value[n] = br[n].answer;
  if (guesses != nullptr && out.mass > 0 && fraction > 0 && fraction < 1)
    for (int n = 0; n < NQ; ++n)
      guesses->next(n, br[n].answer, br[n].lo, br[n].hi, br[n].cells, range.guessed[n], hit[n], levels[n]);
  return out;
}

}  // namespace granhydro
