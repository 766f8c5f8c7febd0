#pragma once
// The scenario declarations (scenario_schema.hpp) as a JSON Schema (draft 2020-12, so an editor
// validates a scenario file as it is typed) and as the Markdown scenario reference
// docs/scenarios/<kind>.md. Both are generated; a test compares the checked-in pages with these.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/scenario_schema.hpp"

namespace smcv::analysis::schema {

nlohmann::json json_schema(const Section& top, const std::string& kind);

// `examples`: the shipped scenario files of the kind (file names in scenarios/).
std::string markdown(const Section& top, const std::string& kind, const std::string& title,
                     const std::vector<std::string>& examples);

}  // namespace smcv::analysis::schema
