#pragma once
// One claim of a textbook method checked by a seeded campaign (Chapter 2's controllers and observers):
// how many runs, how many exceeded the bound, the worst measured value over its bound.
#include <string>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

struct MethodCheck {
  std::string method;        // "unit vector"
  std::string claim;         // "reaching time"
  std::string equation;      // "(2.39)"
  int runs = 0;              // runs (channels for the MIMO relay)
  int violations = 0;
  double worst_ratio = 0;    // worst measured value / its bound (<= 1: held)
  std::string note;          // e.g. the chattering counts
};

// One run: a violation when measured > bound + tolerance; worst_ratio takes measured / bound.
void count(MethodCheck& c, double measured, double bound, double tolerance);

nlohmann::json to_json(const MethodCheck& c);

}  // namespace smcv::analysis
