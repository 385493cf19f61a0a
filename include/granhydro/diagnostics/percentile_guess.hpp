#pragma once
// Where each mass percentile's answer was at the last search, and how wide a bracket around it to
// try first (diagnostics/mass_percentile.hpp). BD11's statistics move little from one step to the
// next (and mostly at a steady rate), so the cells of a narrow bracket around the last answer,
// moved on by its last change, are usually few enough to gather at once: the range pass counts them, and the histogram
// levels are skipped. A search without a guess (the first, a restart's first) starts from the whole range; either way
// the answer is the same cell's value. Plain numbers, kept by the caller between searches.

namespace granhydro {

template <int NQ>
struct PercentileGuesses {
  double centre[NQ] = {};  // where the next answer is expected: the last, moved on by its last change
  double half_width[NQ];   // < 0: no guess for this quantity
  double answer[NQ] = {};  // the last search's answers
  double too_wide[NQ];     // the narrowest half width that held too many cells to gather, since the last miss
  long tried = 0;          // quantities searched with a guess,
  long hits = 0;           // and of them, those whose answer lay inside it
  PercentileGuesses() {
    for (int n = 0; n < NQ; ++n) {
      half_width[n] = -1.0;
      too_wide[n] = 1e308;
    }
  }
};

}  // namespace granhydro
