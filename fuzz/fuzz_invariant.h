#pragma once
// What every fuzz target shares. A target returns normally when the engine refuses the input
// with InputError (its documented outcome for bad input) and aborts through fuzz_require when
// an output breaks its contract; any other exception escapes to libFuzzer, which reports it as
// a crash, as it does the sanitizers' findings.
#include <cstdio>
#include <cstdlib>

#define FUZZ_REQUIRE(condition)                                                                 \
  do {                                                                                          \
    if (!(condition)) {                                                                         \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition);    \
      std::abort();                                                                             \
    }                                                                                           \
  } while (0)
