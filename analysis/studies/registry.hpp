#pragma once
// The suite's own studies. Adding one: its own folder, a `Study <name>_study()` there, and one line in
// registry.cpp. A user's study goes into a copy of this registry in the user's own executable.
#include "analysis/common/registry.hpp"

namespace smcv::analysis {

// Every study of the suite, in the report's order.
const Registry& builtin_registry();

}  // namespace smcv::analysis
