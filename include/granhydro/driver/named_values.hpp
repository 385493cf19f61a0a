#pragma once
// A struct's numbers as one list of (name, place): AthenaK's HistoryData idea (labels beside the
// values), so one loop serves every number of a tally (its reduction over the ranks here, its
// checkpoint keys and log columns where those are written) and a new member is one new row of its
// list instead of a line in every hand-packed array. Host code: no Kokkos.
#include <cstddef>

#include "granhydro/parallel/communicator.hpp"

namespace granhydro {

// One number of an S: its name (a log column where it is written) and where it lives. A function
// rather than a pointer to member, since C++ has none to one element of an array member
// (Totals::momentum, StepLimits::rate): member<&S::x> or element<&S::v, 1> make it.
template <class S>
struct Named {
  const char* name;
  double& (*at)(S&);
  int digits = 17;  // as a log writes it (io/csv_log.hpp's CsvCell: 17 reads back exactly, 0 a count)
};

namespace named_detail {
template <class S, class T>
S class_of(T S::*);  // never defined: names the class of a pointer to member
}
template <auto M>
double& member(decltype(named_detail::class_of(M))& s) {
  return s.*M;
}
template <auto M, int I>
double& element(decltype(named_detail::class_of(M))& s) {
  return (s.*M)[I];
}

// The list's numbers of s into v (returns how many), and back.
template <class S, std::size_t N>
int pack(const Named<S> (&list)[N], S& s, double* v) {
  for (std::size_t q = 0; q < N; ++q) v[q] = list[q].at(s);
  return int(N);
}
template <class S, std::size_t N>
void unpack(const Named<S> (&list)[N], S& s, const double* v) {
  for (std::size_t q = 0; q < N; ++q) list[q].at(s) = v[q];
}

// Every number of the list over the ranks of comm, in place, in one message: op is
// &Communicator::sum, min or max. The identity on one rank.
using RankOp = void (Communicator::*)(double*, int) const;
template <class S, std::size_t N>
void reduce_over_ranks(const Named<S> (&list)[N], S& s, RankOp op, const Communicator& comm) {
  if (comm.size() == 1) return;
  double v[N];
  pack(list, s, v);
  (comm.*op)(v, int(N));
  unpack(list, s, v);
}

}  // namespace granhydro
