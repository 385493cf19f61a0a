#pragma once
// Where each mass percentile's answer was at the last search, and how wide a bracket around it to
// try first (diagnostics/mass_percentile.hpp). BD11's statistics move little from one step to the
// next, and mostly at a steady rate, so the cells of a narrow bracket around the last answer, moved
// on by its last change, are usually few enough to gather at once: the range pass counts them, and
// the histogram levels are skipped. A search without a guess (the first, a restart's first) starts
// from the whole range. Either way the answer is the same cell's value, but at a round-off tie (a
// cell whose cumulative mass meets the wanted one within the sums' round-off), where the unguessed
// search depends on the order of its sums too. Plain numbers, kept by the caller between searches.

#include <algorithm>
#include <cmath>
#include <limits>

namespace granhydro {

template <int NQ>
struct PercentileGuesses {
  static constexpr double kNone = std::numeric_limits<double>::max();
  static constexpr long kGatherCells = 4096;  // a guess's bracket is gathered up to this many cells,
  static constexpr double kAimCells = 1024;   // and its width aims at this many

  double centre[NQ] = {};  // where the next answer is expected: the last, moved on by its last change
  double half_width[NQ];   // < 0: no guess for this quantity
  double answer[NQ] = {};  // the last search's answers
  double too_wide[NQ];     // the narrowest half width that held too many cells, since the last miss
  long tried = 0;          // quantities searched with a guess,
  long hits = 0;           // and of them, those whose answer lay inside it
  PercentileGuesses() {
    for (int n = 0; n < NQ; ++n) {
      half_width[n] = -1.0;
      too_wide[n] = kNone;
    }
  }

  // The next search's guess for quantity n, from this one's answer and the bracket [lo, hi] of
  // `cells` cells it ended in; guessed: this search had a guess, hit: the answer lay inside it,
  // levels: the histogram levels it took. Centred where the answer goes if it changes as much as
  // it last did. The width: taken at once from the guess (no level), the same, scaled by the cells
  // it held towards kAimCells, and kept below a width that held too many (cells are far from
  // evenly spread: a heavy tail's bracket widened twice can reach its bulk); from the guess but
  // refined (too many cells), half as wide; otherwise (no guess, or the answer outside it), the
  // bracket it ended in and at least twice the guess it missed. Never less than twice this
  // guess's miss.
  void next(int n, double a, double lo, double hi, double cells, bool guessed, bool hit, int levels) {
    const double old = guessed ? half_width[n] : 0.0;
    const double miss = guessed ? std::fabs(a - centre[n]) : 0.0;
    double w;
    if (hit && levels == 0) {
      w = std::min(old * std::clamp(kAimCells / std::max(cells, 1.0), 0.5, 2.0), 0.7 * too_wide[n]);
    } else if (hit) {
      too_wide[n] = std::min(too_wide[n], old);
      w = 0.5 * old;
    } else {
      too_wide[n] = kNone;
      w = std::max(0.5 * (hi - lo), 2.0 * old);
    }
    w = std::max(w, 2.0 * miss);
    centre[n] = guessed ? a + (a - answer[n]) : a;
    answer[n] = a;
    half_width[n] = w >= 0 && w < std::numeric_limits<double>::infinity() && std::isfinite(centre[n]) ? w : -1.0;
  }
};

}  // namespace granhydro
