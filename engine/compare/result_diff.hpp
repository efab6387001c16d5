#pragma once
// Compares two visaccess/result-1 documents (a golden and a fresh result, or two oracles'
// or backends' results): verdicts, tried samples and the chosen access exactly; counts
// and bisected values within a tolerance. Returns one readable line per difference; empty when they agree.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "visaccess/compare/tolerance.hpp"

namespace visaccess {

// The deepest nesting of objects and arrays a result may have. A result-1 document is 5
// deep (root, directions, a direction, gripper, a trial's point); the margin
// is for keys the project may add. A hostile file nested 100000 deep would otherwise
// overflow the stack in every recursive walk of it (dump, compare, destroy).
inline constexpr std::size_t max_result_depth = 64;

// Reads a JSON file written by `analyze --json` (or any JSON, for diff to compare): refused
// with a UsageError (exit 2) naming the file when it cannot be read, is not JSON, or nests
// deeper than max_result_depth (checked while parsing, before the tree is built).
nlohmann::ordered_json read_result_file(const std::string& path);

// How many objects and arrays nest in `j` (a scalar: 0, [] : 1, [[1]]: 2), found without
// recursion.
std::size_t json_depth(const nlohmann::ordered_json& j);

// What check_expectations needs that a document lacks (a `result` object with a boolean
// `accessible`, a `directions` list of objects each with a string `name`), or nullopt.
std::optional<std::string> result_document_defect(const nlohmann::ordered_json& j);

// JSON equality in which the order of an object's keys does not matter (ordered_json's ==
// compares them in order, so a result rewritten by another tool would differ from itself).
bool same_json(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b);

// Bisected stand-offs, overlaps and clearances are compared within `lengths` (one pixel, or
// one pixel over the finger length for an overlap, at the expected document's resolution).
// Throws std::invalid_argument when either document nests deeper than max_result_depth.
std::vector<std::string> diff_results(const nlohmann::ordered_json& expected, const nlohmann::ordered_json& actual,
                                      const CountTolerance& tolerance, const BisectionTolerance& lengths = one_pixel);

}  // namespace visaccess
