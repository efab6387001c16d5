#pragma once
#include <ostream>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {

// A short human-readable table: each direction, retrievable, samples tried, accessible; the chosen access.
void print_summary(std::ostream& out, const AnalysisResult& result);

}  // namespace visaccess
