#include "visaccess/io/yaml_doc.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "visaccess/core/pose.hpp"

namespace visaccess {

namespace {

constexpr std::size_t max_yaml_bytes = 64u << 20;  // far above any scene; yaml-cpp needs ~10x in memory
constexpr std::size_t shown_length = 60;

const char* const tag_float = "tag:yaml.org,2002:float";
const char* const tag_int = "tag:yaml.org,2002:int";
const char* const tag_bool = "tag:yaml.org,2002:bool";
const char* const tag_str = "tag:yaml.org,2002:str";

}  // namespace

std::string shown(const std::string& value) {
    std::size_t end = std::min(value.size(), shown_length);
    // Never cut inside a UTF-8 sequence (continuation bytes are 10xxxxxx).
    while (end < value.size() && end > 0 && (static_cast<unsigned char>(value[end]) & 0xC0) == 0x80) --end;
    std::string out;
    for (std::size_t i = 0; i < end; ++i) {
        const auto c = static_cast<unsigned char>(value[i]);
        if (c < 0x20 || c == 0x7F) {
            static constexpr char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 0xF];
        } else {
            out += static_cast<char>(c);
        }
    }
    if (end < value.size()) out += "... (" + std::to_string(value.size()) + " characters)";
    return out;
}

// Records where each document starts; the rest of the parser's events are not needed.
class DocumentStarts : public YAML::EventHandler {
public:
    std::vector<YAML::Mark> marks;
    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

static SourceLocation at(const std::string& file, const YAML::Mark& m) {
    // yaml-cpp marks are 0-based; a node without a mark (-1) is reported at line 1.
    return {file, static_cast<std::size_t>(std::max(m.line, 0)) + 1, static_cast<std::size_t>(std::max(m.column, 0)) + 1};
}

std::filesystem::path Field::resolve_path(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.is_absolute()) return p;
    return std::filesystem::path(where.file).parent_path() / p;
}

Field load_yaml_file(const std::filesystem::path& path, const SourceLocation& named_at) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(named_at, "file '" + path.string() + "' does not exist or is not a regular file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_yaml_bytes)
        throw InputError(named_at, "file '" + path.string() + "' is " + std::to_string(size) + " bytes; the limit on a YAML input is " +
                                       std::to_string(max_yaml_bytes) + " bytes (64 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(named_at, "cannot read '" + path.string() + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::string file = path.string();
    // yaml-cpp takes a NUL byte for the end of its input and reports whatever follows as a
    // bad escape or worse: say what it is, where it is.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        const std::size_t line_start = text.rfind('\n', nul);
        const auto line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
        const std::size_t column = nul - (line_start == std::string::npos ? 0 : line_start + 1);
        throw InputError({file, line + 1, column + 1}, "a NUL byte: YAML text cannot contain one (is this a binary file?)");
    }
    try {
        const YAML::Node root = YAML::Load(text);  // the first document only
        // One document per file: a second one (after ---) would otherwise be ignored silently.
        // Counted through the parser's events, two at most: yaml-cpp 0.7 leaves a ',' that
        // stands where a document should start unread, so LoadAll (and any loop over the
        // documents) would go on forever, yielding an empty document at the same place: three
        // document starts are enough to tell a second document from that.
        std::istringstream stream(text);
        YAML::Parser parser(stream);
        DocumentStarts starts;
        for (int k = 0; k < 3 && parser.HandleNextDocument(starts); ++k) {}
        const auto& m = starts.marks;
        // Two documents starting at the same place: the parser is stuck on that token.
        for (std::size_t k = 1; k < m.size(); ++k)
            if (m[k].pos == m[k - 1].pos) {
                const auto pos = static_cast<std::size_t>(std::max(m[k].pos, 0));
                throw InputError(at(file, m[k]), "YAML: unexpected '" + shown(text.substr(pos, 1)) + "' where a document should start");
            }
        if (m.size() > 1) throw InputError(at(file, m[1]), "expected one YAML document, found a second one here");
        if (!root.IsMap()) throw InputError({file, 1, 1}, "expected a mapping at the top of the file");
        return Field{root, {file, 1, 1}};
    } catch (const YAML::Exception& e) {
        throw InputError(at(file, e.mark), "YAML: " + e.msg);
    }
}

MapReader::MapReader(const Field& field, std::initializer_list<const char*> allowed) : self_(field) {
    if (!field.node.IsMap()) field.fail("expected a mapping");
    for (auto it = field.node.begin(); it != field.node.end(); ++it) {
        const SourceLocation where = at(field.file(), it->first.Mark());
        if (!it->first.IsScalar()) throw InputError(where, "keys must be plain names");
        const std::string key = it->first.Scalar();
        bool known = false;
        for (const char* a : allowed) known = known || key == a;
        if (!known) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            throw InputError(where, "unknown key '" + shown(key) + "' (expected one of: " + list + ")");
        }
        if (find(key.c_str())) throw InputError(where, "duplicate key '" + shown(key) + "'");
        entries_.push_back({key, Field{it->second, where}});
    }
}

const MapReader::Entry* MapReader::find(const char* key) const {
    for (const auto& e : entries_)
        if (e.key == key) return &e;
    return nullptr;
}

Field MapReader::required(const char* key) const {
    if (const Entry* e = find(key)) return e->field;
    self_.fail(std::string("missing required key '") + key + "'");
}

std::optional<Field> MapReader::optional(const char* key) const {
    if (const Entry* e = find(key)) return e->field;
    return std::nullopt;
}

std::string MapReader::exactly_one(std::initializer_list<const char*> keys) const {
    std::vector<const Entry*> present;
    std::string list;
    for (const char* k : keys) {
        list += std::string(list.empty() ? "" : " | ") + k;
        if (const Entry* e = find(k)) present.push_back(e);
    }
    if (present.empty()) self_.fail("expected exactly one of " + list);
    if (present.size() > 1)
        throw InputError(present[1]->field.where, "expected exactly one of " + list + ", found '" + present[0]->key +
                                                      "' and '" + present[1]->key + "'");
    return present[0]->key;
}

std::vector<NamedField> read_named_fields(const Field& f) {
    if (!f.node.IsMap()) f.fail("expected a mapping");
    std::vector<NamedField> out;
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
        const SourceLocation where = at(f.file(), it->first.Mark());
        if (!it->first.IsScalar()) throw InputError(where, "keys must be plain names");
        for (const auto& e : out)
            if (e.key == it->first.Scalar()) throw InputError(where, "duplicate key '" + shown(e.key) + "'");
        out.push_back({it->first.Scalar(), Field{it->second, where}});
    }
    return out;
}

static const std::string& scalar(const Field& f, const char* what) {
    if (!f.node.IsScalar()) f.fail(std::string("expected ") + what);
    return f.node.Scalar();
}

// A scalar of a typed value must be plain (tag "?") or carry its type's own tag: a quoted
// value (tag "!") or a `!!str` one is a string however it reads, and a custom tag is
// nothing this format knows.
static void check_tag(const Field& f, const char* what, std::initializer_list<const char*> own) {
    const std::string& tag = f.node.Tag();
    if (tag == "?") return;
    for (const char* t : own)
        if (tag == t) return;
    if (tag == "!" || tag == tag_str) f.fail(std::string("expected ") + what + ", got the string \"" + shown(f.node.Scalar()) + "\"");
    f.fail(std::string("expected ") + what + ", got a value tagged '" + shown(tag) + "'");
}

double read_number(const Field& f) {
    const std::string& s = scalar(f, "a number");
    check_tag(f, "a number", {tag_float, tag_int});
    // YAML 1.2's own spellings of the non-finite values (strtod does not read them).
    for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "-.inf",
                                "-.Inf", "-.INF"})
        if (s == special) f.fail("expected a finite number, got '" + s + "'");
    const char* begin = s.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    // end != begin + size also catches an embedded NUL ("1\0junk").
    if (end == begin || end != begin + s.size()) f.fail("expected a number, got '" + shown(s) + "'");
    // ERANGE also flags underflow (1e-400 reads as 0 or a subnormal): only overflow is refused.
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) == HUGE_VAL))
        f.fail("expected a finite number, got '" + shown(s) + "'");
    return v;
}

static std::string coordinate_limit() {
    return "at most " + std::to_string(static_cast<long long>(max_coordinate)) + " m (the limit on every coordinate and length)";
}

double read_coordinate(const Field& f) {
    const double v = read_number(f);
    if (std::abs(v) > max_coordinate)
        f.fail("expected a coordinate of " + coordinate_limit() + " in magnitude, got " + shown(f.node.Scalar()));
    return v;
}

double read_positive(const Field& f) {
    const double v = read_number(f);
    if (!(v > 0)) f.fail("expected a value above zero, got " + shown(f.node.Scalar()));
    if (v > max_coordinate) f.fail("expected a length of " + coordinate_limit() + ", got " + shown(f.node.Scalar()));
    return v;
}

double read_non_negative(const Field& f) {
    const double v = read_number(f);
    if (v < 0) f.fail("expected a value of zero or more, got " + shown(f.node.Scalar()));
    if (v > max_coordinate) f.fail("expected a length of " + coordinate_limit() + ", got " + shown(f.node.Scalar()));
    return v;
}

long long read_integer(const Field& f, long long min, long long max) {
    const std::string& s = scalar(f, "an integer");
    check_tag(f, "an integer", {tag_int});
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) f.fail("expected an integer, got '" + shown(s) + "'");
    if (v < min || v > max)
        f.fail("expected an integer from " + std::to_string(min) + " to " + std::to_string(max) + ", got " + shown(s));
    return v;
}

bool read_bool(const Field& f) {
    const std::string& s = scalar(f, "true or false");
    check_tag(f, "true or false", {tag_bool});
    // The YAML 1.2 core schema's spellings; 1.1's yes/no/on/off are not booleans there.
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    f.fail("expected true or false, got '" + shown(s) + "'");
}

std::string read_string(const Field& f) {
    const std::string& s = scalar(f, "a string");
    // A NUL (from a "\0" escape) would cut the string short wherever it becomes a path.
    if (s.find('\0') != std::string::npos) f.fail("a string must not contain a NUL character, got \"" + shown(s) + "\"");
    return s;
}

std::vector<Field> read_sequence(const Field& f, std::size_t min_items) {
    if (!f.node.IsSequence()) f.fail("expected a list");
    if (f.node.size() < min_items) f.fail("expected at least " + std::to_string(min_items) + " items, got " + std::to_string(f.node.size()));
    std::vector<Field> items;
    for (const auto& n : f.node) {
        const SourceLocation where = n.Mark().line >= 0 ? at(f.file(), n.Mark()) : f.where;
        items.push_back({n, where});
    }
    return items;
}

static std::vector<Field> three_numbers(const Field& f) {
    if (!f.node.IsSequence() || f.node.size() != 3) f.fail("expected a list of 3 numbers [x, y, z]");
    return read_sequence(f, 3);
}

Vec3 read_vec3(const Field& f) {
    const auto items = three_numbers(f);
    return {read_coordinate(items[0]), read_coordinate(items[1]), read_coordinate(items[2])};
}

// Any finite vector: only its direction is kept, so its scale needs no bound.
static Vec3 read_any_vec3(const Field& f) {
    const auto items = three_numbers(f);
    return {read_number(items[0]), read_number(items[1]), read_number(items[2])};
}

Vec3 read_direction(const Field& f) {
    const Vec3 v = read_any_vec3(f);
    // Scaled by the largest component first, so that neither 1e-200 nor 1e200 under- or overflows.
    const double scale = v.cwiseAbs().maxCoeff();
    if (scale == 0) f.fail("a direction must not have zero length");
    return (v / scale).normalized();
}

std::string read_choice(const Field& f, std::initializer_list<const char*> choices) {
    const std::string s = read_string(f);
    std::string list;
    for (const char* c : choices) {
        if (s == c) return s;
        list += std::string(list.empty() ? "" : ", ") + c;
    }
    f.fail("expected one of " + list + ", got '" + shown(s) + "'");
}

Pose read_pose(const Field& f) {
    const MapReader pose(f, {"position", "orientation"});
    Vec3 position = Vec3::Zero();
    if (auto p = pose.optional("position")) position = read_vec3(*p);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (auto o = pose.optional("orientation")) {
        const MapReader orientation(*o, {"xyzw", "rpy"});
        const std::string kind = orientation.exactly_one({"xyzw", "rpy"});
        const Field value = orientation.required(kind.c_str());
        if (kind == "xyzw") {
            if (!value.node.IsSequence() || value.node.size() != 4) value.fail("expected a list of 4 numbers [x, y, z, w]");
            const auto items = read_sequence(value, 4);
            const Eigen::Vector4d xyzw(read_number(items[0]), read_number(items[1]), read_number(items[2]), read_number(items[3]));
            const double scale = xyzw.cwiseAbs().maxCoeff();
            if (scale == 0) value.fail("a quaternion must not be zero");
            q = quaternion_from_xyzw(xyzw / scale);
        } else {
            // Angles in radians: any finite value is a rotation, so no length bound applies.
            const Vec3 rpy = read_any_vec3(value);
            q = quaternion_from_rpy(rpy.x(), rpy.y(), rpy.z());
        }
    }
    return make_pose(position, q);
}

void check_format(const Field& document, const char* expected) {
    const auto& root = document.node;
    const auto first = root.begin();
    if (first == root.end()) document.fail(std::string("the file is empty; its first key must be 'format: ") + expected + "'");
    if (first->first.Scalar() != "format")
        throw InputError(at(document.file(), first->first.Mark()), std::string("the first key must be 'format: ") + expected +
                                                                       "', not '" + shown(first->first.Scalar()) + "'");
    const Field value{first->second, at(document.file(), first->first.Mark())};
    const std::string got = read_string(value);
    if (got != expected) value.fail("expected 'format: " + std::string(expected) + "', got '" + shown(got) + "'");
}

}  // namespace visaccess
