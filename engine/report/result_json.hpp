#pragma once
// The visaccess/result-1 JSON of formats.md.
#include <nlohmann/json.hpp>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {

using Json = nlohmann::ordered_json;

// The full result, timings included.
Json result_to_json(const AnalysisResult& result);
// The same without timings or machine-specific fields (renderer): what goldens keep.
Json strip_run_specific(Json result);

}  // namespace visaccess
