// GoogleTest main that brackets all tests with Kokkos initialize/finalize. Listing the tests (as
// ctest's discovery does) starts no Kokkos, so backend warnings cannot be mistaken for test names.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <memory>
#include <string>

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing |= std::string(argv[i]).rfind("--gtest_list_tests", 0) == 0;
  ::testing::InitGoogleTest(&argc, argv);
  if (listing) return RUN_ALL_TESTS();
  Kokkos::ScopeGuard guard(argc, argv);
  return RUN_ALL_TESTS();
}
