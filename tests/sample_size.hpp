#pragma once
// How many seeded runs (or random instances) a campaign test draws. The Release suite draws the
// recorded number and asserts what the whole sample shows: no run outside its bound, the worst run near
// it (non_vacuity.hpp), the broken variant caught. The sanitizer build (ASan + UBSan, `make sanitize`:
// memory and undefined behaviour along the code paths, 10-20x slower) draws the first quarter of the
// same seeded runs, which take the same paths, and asserts what holds for any part of the sample: no
// run outside its bound, every run counted. Its broken variants still run (their paths are checked too).
#include <algorithm>

namespace smcv_test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kWholeSample = false;
#else
inline constexpr bool kWholeSample = true;
#endif

// The runs a campaign test draws: `runs`, or under the sanitizers the first quarter (at least 2).
constexpr int sample(int runs) { return kWholeSample ? runs : std::max(2, runs / 4); }

}  // namespace smcv_test
