#pragma once
// Raw offsets into the field arrays, for kernels whose inner loop must vectorise.
//
// Kokkos's View indexing converts every index to size_t, which gcc cannot follow as an affine
// function of i, so a row of View reads never vectorised (numerics/flux.cpp's Column says the same
// for the inviscid faces). Every Array4 of a Fields has the same extents after its first (LayoutRight,
// i fastest), so one offset o = k*sk + j*sj + i addresses cell (k, j, i) in all of them, and
// variable v of an array is v*sv further on. Kernels written on these offsets are the same code on
// every backend: a host row walks o from its row's start, a device thread computes o from its
// (k, j, i). Bounds are guarded by the address sanitizer of the debug preset, not by the View.
#include <type_traits>
#include <utility>

#include "granhydro/mesh/fields.hpp"

namespace granhydro {

struct Strides {
  long sv = 0, sk = 0, sj = 0;  // variable, k, j (i is 1)

  static Strides of(const Array4& a) { return {long(a.stride(0)), long(a.stride(1)), long(a.stride(2))}; }
  KOKKOS_INLINE_FUNCTION long cell(int k, int j, int i) const { return k * sk + j * sj + i; }
  // One cell along direction d (0: x, 1: y, 2: z).
  KOKKOS_INLINE_FUNCTION long along(int d) const { return d == 0 ? 1L : (d == 1 ? sj : sk); }
};

// The active directions as a bit mask (1: x, 2: y, 4: z), the template argument of kernels that
// skip the inactive ones at compile time.
inline int active_mask(const Grid& g) { return int(g.active(0)) | int(g.active(1)) << 1 | int(g.active(2)) << 2; }

// Calls work(std::integral_constant<int, mask>{}) with the grid's mask as a compile-time constant.
template <class Work>
void with_active_mask(const Grid& g, Work&& work) {
  switch (active_mask(g)) {
    case 0: return work(std::integral_constant<int, 0>{});  // a single cell (tests of the local terms)
    case 1: return work(std::integral_constant<int, 1>{});
    case 2: return work(std::integral_constant<int, 2>{});
    case 3: return work(std::integral_constant<int, 3>{});
    case 4: return work(std::integral_constant<int, 4>{});
    case 5: return work(std::integral_constant<int, 5>{});
    case 6: return work(std::integral_constant<int, 6>{});
    default: return work(std::integral_constant<int, 7>{});
  }
}

}  // namespace granhydro
