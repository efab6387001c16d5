#pragma once
// AnalysisResult as the visaccess/result-1 JSON of docs/formats.md, both ways: the one place
// that names the result's keys. Writing is nlohmann's to_json (`Json j = result;`); reading
// is from_json (`j.get<AnalysisResult>()`), which validates: a member missing, of the wrong
// type or unknown, or a `result` naming no tried sample, throws a ResultFormatError that
// says where. Read and written again, a result is the same text, byte for byte.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "visaccess/analysis/analysis.hpp"

namespace visaccess {

using Json = nlohmann::ordered_json;

// What makes a document no visaccess/result-1 result, and where in it.
class ResultFormatError : public std::runtime_error {
public:
    // `problem` reads after the member: "has no 'result'", "is a string, expected a number".
    ResultFormatError(std::string path, std::string problem, bool missing);
    const std::string& path() const { return path_; }  // "directions[1].gripper[0].index"; "" for the root
    bool missing() const { return missing_; }           // a member absent (not one of a wrong kind)
    // The same defect seen from the document that holds this part under `member`.
    ResultFormatError within(const std::string& member) const;

private:
    std::string path_, problem_;
    bool missing_;
};

void to_json(Json& j, const AnalysisSettings& s);
void from_json(const Json& j, AnalysisSettings& s);
void to_json(Json& j, const CaptureSummary& c);
void from_json(const Json& j, CaptureSummary& c);
void to_json(Json& j, const OctreeSummary& o);
void from_json(const Json& j, OctreeSummary& o);
void to_json(Json& j, const GripperTrial& t);
void from_json(const Json& j, GripperTrial& t);
// A direction's JSON holds everything but its share of the timings (timing_ms.per_direction).
void to_json(Json& j, const DirectionResult& d);
void from_json(const Json& j, DirectionResult& d);
// The whole result; `oracle`, `renderer` and `timing_ms` are optional on reading (a golden
// keeps none of them), every other member is required.
void to_json(Json& j, const AnalysisResult& r);
void from_json(const Json& j, AnalysisResult& r);

// The result without timings or machine-specific fields (oracle, renderer): what goldens keep.
Json stripped_result_json(const AnalysisResult& r);
// A gripper's id and finger length, as the result's `gripper` member holds them.
Json gripper_json(const AnalysisResult& r);
// A point or direction as a result holds it: rounded to the nanometre, far below any pixel,
// so that the JSON stays the same whatever the last bits of a transform.
Json point_json(const Vec3& v);
// A bisected length or overlap as a result holds it: rounded as a point, null where not measured.
Json measured_json(const std::optional<double>& v);

// The deepest nesting of objects and arrays a result file may have. A result-1 document is
// 5 deep (root, directions, a direction, gripper, a trial's point); the margin is for keys
// the project may add. A hostile file nested 100000 deep would otherwise overflow the
// stack in every recursive walk of it (dump, compare, destroy).
inline constexpr std::size_t max_result_depth = 64;

// Reads a result file written by `analyze --json`: refused with a UsageError (exit 2) naming
// the file when it cannot be read, is not JSON, nests deeper than max_result_depth (checked
// while parsing, before the tree is built) or is no complete visaccess/result-1 result.
AnalysisResult read_result_file(const std::string& path);

}  // namespace visaccess
