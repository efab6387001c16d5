#pragma once
// Strict reading of YAML input: every key is known, every value has the right type and
// range, and every error names FILE:LINE:COL of the offending key.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"

namespace visaccess {

// The largest magnitude (metres) of any coordinate, size or length an input may give. Scenes
// are a robot's reach across; far beyond it the oracles' float geometry loses all precision
// (a float's step at 1e4 is 1 mm) and huge values overflow it (Embree refuses rays
// through 1e19, GL silently answers nonsense), so anything larger is refused on load.
inline constexpr double max_coordinate = 1e4;

// A value as error messages show it (inside the message's own quotes): control characters,
// NUL included, escaped as \xHH, and cut after 60 characters with "..." so that a
// megabyte-long bad value does not flood the terminal.
std::string shown(const std::string& value);

// A value and where it stands (the location of its key, or of itself in a sequence).
struct Field {
    YAML::Node node;
    SourceLocation where;
    const std::string& file() const { return where.file; }
    [[noreturn]] void fail(const std::string& message) const { throw InputError(where, message); }
    // Relative paths are relative to the folder of the file that names them.
    std::filesystem::path resolve_path(const std::string& path) const;
};

// Parses a file; throws InputError for an unreadable file (at `named_at`) or bad YAML.
Field load_yaml_file(const std::filesystem::path& path, const SourceLocation& named_at);

// A mapping whose keys are checked against a fixed set.
class MapReader {
public:
    MapReader(const Field& field, std::initializer_list<const char*> allowed);
    bool has(const char* key) const { return find(key) != nullptr; }
    // The field of a key; fails "missing required key" when absent.
    Field required(const char* key) const;
    std::optional<Field> optional(const char* key) const;
    const Field& self() const { return self_; }
    // Exactly one of the keys must be present; returns its name.
    std::string exactly_one(std::initializer_list<const char*> keys) const;

private:
    struct Entry {
        std::string key;
        Field field;
    };
    const Entry* find(const char* key) const;
    Field self_;
    std::vector<Entry> entries_;
};

// A mapping whose keys are the user's own (names of access directions, say): each value
// located at its key, in file order; duplicate keys are errors.
struct NamedField {
    std::string key;
    Field value;
};
std::vector<NamedField> read_named_fields(const Field& f);

// Scalars are untagged plain values (or carry the tag of their type, `!!float 1`); a quoted
// or `!!str` value is a string, never a number or a bool.
double read_number(const Field& f);       // any finite number (a priority, a ratio)
double read_coordinate(const Field& f);   // |x| <= max_coordinate
double read_positive(const Field& f);     // a length: > 0 and <= max_coordinate
double read_non_negative(const Field& f);  // a length: >= 0 and <= max_coordinate
long long read_integer(const Field& f, long long min, long long max);
bool read_bool(const Field& f);           // true | True | TRUE | false | False | FALSE (YAML 1.2 core)
std::string read_string(const Field& f);  // no NUL characters
Vec3 read_vec3(const Field& f);           // a point or a size: each coordinate as read_coordinate
Vec3 read_direction(const Field& f);  // non-zero, any finite scale; returned normalised
std::vector<Field> read_sequence(const Field& f, std::size_t min_items);
// One of `choices`, else an error listing them.
std::string read_choice(const Field& f, std::initializer_list<const char*> choices);
// {position, orientation: {xyzw} | {rpy}} (formats.md).
Pose read_pose(const Field& f);
// The `format:` key, which must come first and name `expected`.
void check_format(const Field& document, const char* expected);

}  // namespace visaccess
