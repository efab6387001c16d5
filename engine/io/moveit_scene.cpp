#include "visaccess/io/moveit_scene.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "visaccess/core/pose.hpp"
#include "visaccess/io/mesh_file.hpp"
#include "visaccess/io/yaml_doc.hpp"

namespace visaccess {
namespace {

// What MoveIt's stream reading skips between tokens (operator>>, boost::trim).
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

struct Token {
    std::string_view text;
    SourceLocation where;
};

// The file as MoveIt's istream sees it: whitespace-separated tokens (operator>>) and, for the
// scene name and an object's id, the rest of a line (std::getline), each with its place.
class Cursor {
public:
    Cursor(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

    SourceLocation here() const { return {file_, line_, column_}; }
    std::size_t remaining() const { return text_.size() - pos_; }

    std::string_view rest_of_line() {
        const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
        const std::string_view line = text_.substr(pos_, end - pos_);
        advance(end - pos_);
        if (pos_ < text_.size()) advance(1);  // the '\n'
        return line;
    }

    std::optional<Token> next() {
        while (pos_ < text_.size() && is_space(text_[pos_])) advance(1);
        if (pos_ == text_.size()) return std::nullopt;
        const SourceLocation where = here();
        std::size_t end = pos_;
        while (end < text_.size() && !is_space(text_[end])) ++end;
        const std::string_view t = text_.substr(pos_, end - pos_);
        advance(end - pos_);
        return Token{t, where};
    }

private:
    void advance(std::size_t n) {
        for (std::size_t i = 0; i < n; ++i, ++pos_) {
            if (text_[pos_] == '\n') ++line_, column_ = 1;
            else ++column_;
        }
    }
    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0, line_ = 1, column_ = 1;
};

// How loadGeometryFromStream tells the formats apart: it skips to the first line that begins
// with '*' and looks at the line after it; a space there (a pose "x y z") means the newer
// format, none (a shape count) the older. One decision for the whole file, as MoveIt's.
struct FormatDecision {
    bool newer = false;
    std::size_t line = 0;  // the line looked at (0: the file has no object line)
};

FormatDecision decide_format(std::string_view text) {
    std::size_t pos = text.find('\n');  // past the scene name
    std::size_t line = 2;
    while (pos != std::string_view::npos && pos + 1 < text.size()) {
        const std::size_t start = pos + 1;
        pos = text.find('\n', start);
        const std::string_view l = text.substr(start, (pos == std::string_view::npos ? text.size() : pos) - start);
        if (!l.empty() && l[0] == '*') {
            if (pos == std::string_view::npos) return {false, line + 1};
            const std::size_t next_start = pos + 1;
            const std::size_t next_end = std::min(text.find('\n', next_start), text.size());
            return {trimmed(text.substr(next_start, next_end - next_start)).find(' ') != std::string_view::npos, line + 1};
        }
        ++line;
    }
    return {};
}

class Parser {
public:
    Parser(std::string_view text, const std::string& file) : cursor_(text, file), file_(file) {
        const MeshLimits limits = mesh_limits();
        triangle_budget_ = limits.max_triangles;
        format_ = decide_format(text);
    }

    MoveItScene run() {
        MoveItScene scene;
        scene.newer_format = format_.newer;
        if (cursor_.remaining() == 0) fail(cursor_.here(), "an empty file: a MoveIt scene starts with its name's line");
        std::string_view name = cursor_.rest_of_line();
        if (!name.empty() && name.back() == '\r') name.remove_suffix(1);
        scene.name = std::string(name);
        std::set<std::string> ids;
        while (true) {
            const auto marker = cursor_.next();
            if (!marker) fail(cursor_.here(), "the file ends without the '.' line that closes a MoveIt scene");
            if (marker->text == ".") {
                if (const auto extra = cursor_.next())
                    fail(extra->where, "text after the '.' that ends the scene ('" + shown(std::string(extra->text)) + "')");
                return scene;
            }
            if (marker->text != "*")
                fail(marker->where, "expected '* ID' (an object) or '.' (the end of the scene), got '" +
                                        shown(std::string(marker->text)) + "'" + format_note());
            MoveItObject object = read_object(*marker);
            if (!ids.insert(object.id).second) fail(object.where, "a second object with the id '" + shown(object.id) + "'");
            scene.objects.push_back(std::move(object));
        }
    }

private:
    [[noreturn]] void fail(const SourceLocation& where, const std::string& message) const { throw InputError(where, message); }

    // Said with errors where a number or a marker was expected: the format decides what comes.
    std::string format_note() const {
        if (!format_.line) return "";
        return std::string(" (read in the ") + (format_.newer ? "newer" : "older") + " format, " +
               (format_.newer ? "with" : "without") + " object pose lines, because line " + std::to_string(format_.line) +
               (format_.newer ? " holds a" : " holds no") + " space, as MoveIt decides)";
    }

    Token token(const std::string& what) {
        auto t = cursor_.next();
        if (!t) fail(cursor_.here(), "the file ends where " + what + " was expected");
        return *t;
    }

    double number(const std::string& what, Token* where = nullptr) {
        const Token t = token(what);
        if (where) *where = t;
        std::string_view s = t.text;
        if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);  // operator>> takes a '+'
        double v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        const std::string shown_text = shown(std::string(t.text));
        if (ec == std::errc::result_out_of_range) fail(t.where, what + " is out of range: '" + shown_text + "'");
        if (ec != std::errc() || end != s.data() + s.size())
            fail(t.where, "expected " + what + " (a number), got '" + shown_text + "'" + format_note());
        if (!std::isfinite(v)) fail(t.where, what + " must be a finite number, got '" + shown_text + "'");
        return v;
    }

    double coordinate(const std::string& what) {
        Token t;
        const double v = number(what, &t);
        if (std::abs(v) > max_coordinate)
            fail(t.where, what + " is " + shown(std::string(t.text)) + ", beyond " +
                              std::to_string(static_cast<long long>(max_coordinate)) + " m");
        return v;
    }

    double length(const std::string& what) {
        Token t;
        const double v = number(what, &t);
        if (!(v > 0) || v > max_coordinate)
            fail(t.where, what + " must be above zero and at most " + std::to_string(static_cast<long long>(max_coordinate)) +
                              " m, got " + shown(std::string(t.text)));
        return v;
    }

    // A count as operator>> into unsigned int reads it, but only digits: "-1" (which the
    // stream would wrap to 4294967295) is refused. `per_item`: the fewest bytes each item
    // takes, so that a count the rest of the file cannot hold is refused here.
    std::uint64_t whole(const std::string& what, Token* where) {
        const Token t = token(what);
        *where = t;
        std::string_view s = t.text;
        if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || v > std::numeric_limits<std::uint32_t>::max())
            fail(t.where, "expected " + what + " (a whole number from 0 to 4294967295), got '" + shown(std::string(t.text)) +
                              "'" + format_note());
        return v;
    }

    std::uint64_t count(const std::string& what, std::size_t per_item, Token* where = nullptr) {
        Token t;
        const std::uint64_t v = whole(what, &t);
        if (where) *where = t;
        if (v > cursor_.remaining() / per_item + 1)
            fail(t.where, what + " is " + std::to_string(v) + ", more than the " + std::to_string(cursor_.remaining()) +
                              " bytes left in the file can hold");
        return v;
    }

    // x y z, then the quaternion x y z w (as writePoseToText writes them).
    Pose pose(const std::string& of) {
        Vec3 p;
        p.x() = coordinate("the x of " + of);
        p.y() = coordinate("the y of " + of);
        p.z() = coordinate("the z of " + of);
        Eigen::Vector4d q;
        Token first;
        q[0] = number("the quaternion x of " + of, &first);
        q[1] = number("the quaternion y of " + of);
        q[2] = number("the quaternion z of " + of);
        q[3] = number("the quaternion w of " + of);
        // MoveIt builds Eigen::Quaterniond(w, x, y, z) as written, unnormalised: a rotation
        // only when its norm is 1. Its writer's 6 digits stay within 1e-6 of that; 1e-3 is
        // MoveIt's own isometry check (CHECK_ISOMETRY_PRECISION).
        const double norm = q.norm();
        if (std::abs(norm - 1.0) > 1e-3) {
            std::ostringstream s;
            s << "the quaternion (x y z w) of " << of << " has norm " << norm
              << "; MoveIt takes it as written, which is a rotation only at norm 1 (within 1e-3)";
            fail(first.where, s.str());
        }
        return make_pose(p, quaternion_from_xyzw(q));
    }

    MoveItObject read_object(const Token& star) {
        MoveItObject object;
        object.where = star.where;
        object.id = std::string(trimmed(cursor_.rest_of_line()));
        if (object.id.empty()) fail(star.where, "an object's '*' line names no id");
        const std::string of = "object '" + shown(object.id) + "'";
        if (format_.newer) object.pose = pose("the pose of " + of);
        // The shortest shape ("sphere 1 0 0 0 0 0 0 1 0 0 0 0") is 25 bytes.
        const std::uint64_t shapes = count("the shape count of " + of, 25);
        for (std::uint64_t k = 0; k < shapes; ++k) object.shapes.push_back(read_shape(object, k));
        if (format_.newer) {
            const std::uint64_t subframes = count("the subframe count of " + of, 16);
            for (std::uint64_t k = 0; k < subframes; ++k) {
                const Token name = token("the name of subframe " + std::to_string(k) + " of " + of);
                object.subframes.emplace_back(name.text);
                pose("subframe '" + shown(std::string(name.text)) + "' of " + of);
            }
        }
        return object;
    }

    MoveItShape read_shape(const MoveItObject& object, std::uint64_t k) {
        const std::string of = "shape " + std::to_string(k) + " of object '" + shown(object.id) + "'";
        const Token type = token("the type of " + of);
        MoveItShape shape;
        shape.where = type.where;
        shape.type = std::string(type.text);
        TriangleMesh mesh;
        if (type.text == "box") {
            const double x = length("the box x size of " + of);
            const double y = length("the box y size of " + of);
            const double z = length("the box z size of " + of);
            mesh = make_box({x, y, z});
        } else if (type.text == "sphere") {
            mesh = moveit_sphere_mesh(length("the sphere radius of " + of));
        } else if (type.text == "cylinder" || type.text == "cone") {
            const double r = length("the " + shape.type + " radius of " + of);
            const double l = length("the " + shape.type + " length of " + of);
            mesh = type.text == "cylinder" ? moveit_cylinder_mesh(r, l) : moveit_cone_mesh(r, l);
        } else if (type.text == "mesh") {
            mesh = read_mesh(of);
        } else if (type.text == "plane") {
            fail(type.where, "a plane shape (" + of +
                                 ") is infinite, a x + b y + c z + d = 0: visaccess reads bounded geometry only; "
                                 "give it as a thin box or a mesh");
        } else {
            fail(type.where, "unknown shape type '" + shown(shape.type) + "' for " + of +
                                 " (MoveIt writes box, cylinder, sphere, cone, mesh and plane)" + format_note());
        }
        const Pose placed = object.pose * pose("the pose of " + of);
        for (int c = 0; c < 4; ++c) {
            static const char* const channel[] = {"red", "green", "blue", "alpha"};
            Token t;
            const double v = number(std::string("the colour's ") + channel[c] + " of " + of, &t);
            if (std::abs(v) > std::numeric_limits<float>::max())  // MoveIt reads a float
                fail(t.where, std::string("the colour's ") + channel[c] + " of " + of + " is out of a float's range");
        }
        shape.mesh = mesh.transformed(placed);
        for (const Vec3& v : shape.mesh.vertices)
            if (v.cwiseAbs().maxCoeff() > max_coordinate) {
                std::ostringstream s;
                s << of << ", placed by its poses, reaches (" << v.x() << ", " << v.y() << ", " << v.z() << "), beyond "
                  << max_coordinate << " m";
                fail(type.where, s.str());
            }
        return shape;
    }

    // `V T`, V vertices `x y z`, T triangles `a b c` (0-based vertex indices).
    TriangleMesh read_mesh(const std::string& of) {
        Token vertex_token, triangle_token;
        const std::uint64_t vertices = count("the vertex count of " + of, 6, &vertex_token);
        const std::uint64_t triangles = count("the triangle count of " + of, 6, &triangle_token);
        if (vertices < 3) fail(vertex_token.where, "a mesh needs at least 3 vertices (" + of + " has " + std::to_string(vertices) + ")");
        if (triangles == 0) fail(triangle_token.where, "a mesh needs at least 1 triangle (" + of + " has none)");
        if (triangles > triangle_budget_)
            fail(triangle_token.where, "the file's meshes pass " + std::to_string(mesh_limits().max_triangles) +
                                           " triangles here (raise the limit with the environment variable VISACCESS_MAX_TRIANGLES)");
        triangle_budget_ -= triangles;
        TriangleMesh mesh;
        mesh.vertices.reserve(vertices);
        for (std::uint64_t i = 0; i < vertices; ++i) {
            const std::string v = "vertex " + std::to_string(i) + " of " + of;
            const double x = coordinate("the x of " + v), y = coordinate("the y of " + v), z = coordinate("the z of " + v);
            mesh.vertices.emplace_back(x, y, z);
        }
        mesh.triangles.reserve(triangles);
        for (std::uint64_t i = 0; i < triangles; ++i) {
            std::array<std::uint32_t, 3> t{};
            for (int c = 0; c < 3; ++c) {
                Token at;
                const std::string what = "corner " + std::to_string(c) + " of triangle " + std::to_string(i) + " of " + of;
                const std::uint64_t index = whole(what, &at);
                if (index >= vertices)
                    fail(at.where, what + " names vertex " + std::to_string(index) + ", but the mesh has " +
                                       std::to_string(vertices) + " vertices (0 to " + std::to_string(vertices - 1) + ")");
                t[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(index);
            }
            mesh.triangles.push_back(t);
        }
        return mesh;
    }

    Cursor cursor_;
    std::string file_;
    FormatDecision format_;
    std::uint64_t triangle_budget_ = 0;
};

// A polygon of n sides whose edges touch the circle of `radius`: its corners' radius.
double circumscribed(double radius, int n) { return radius / std::cos(M_PI / n); }

}  // namespace

MoveItScene parse_moveit_scene(std::string_view text, const std::string& file) { return Parser(text, file).run(); }

MoveItScene read_moveit_scene(const std::filesystem::path& path, const SourceLocation& named_at) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(named_at, "MoveIt scene '" + path.string() + "' does not exist or is not a regular file");
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    const std::uint64_t limit = mesh_limits().max_bytes;
    if (ec) throw InputError(named_at, "cannot read the size of '" + path.string() + "': " + ec.message());
    if (size > limit)
        throw InputError(named_at, "MoveIt scene '" + path.string() + "' is " + std::to_string(size) + " bytes; the limit is " +
                                       std::to_string(limit) + " (raise it with the environment variable VISACCESS_MAX_MESH_BYTES)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(named_at, "cannot read '" + path.string() + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse_moveit_scene(buffer.str(), path.string());
}

void add_moveit_scene_obstacles(const MapReader& entry, const Pose& pose, World& world) {
    const Field path = entry.required("moveit_scene");
    if (entry.has("id"))
        entry.required("id").fail("a moveit_scene obstacle takes its ids from the file (ID/k: shape k of object ID); no 'id' here");
    const MoveItScene scene = read_moveit_scene(path.resolve_path(read_string(path)), path.where);
    std::set<std::string> excluded;
    if (auto ex = entry.optional("exclude")) {
        for (const Field& f : read_sequence(*ex, 0)) {
            const std::string id = read_string(f);
            bool found = false;
            for (const MoveItObject& o : scene.objects) found = found || o.id == id;
            if (!found) f.fail("exclude names '" + shown(id) + "', which is not an object of '" + read_string(path) + "'");
            if (!excluded.insert(id).second) f.fail("exclude names '" + shown(id) + "' twice");
        }
    }
    for (const MoveItObject& o : scene.objects) {
        if (excluded.count(o.id)) continue;
        for (std::size_t k = 0; k < o.shapes.size(); ++k) {
            world.obstacles.push_back(o.shapes[k].mesh.transformed(pose));
            world.obstacle_ids.resize(world.obstacles.size() - 1);
            world.obstacle_ids.push_back(o.id + "/" + std::to_string(k));
        }
    }
}

TriangleMesh moveit_cylinder_mesh(double radius, double length) {
    return make_cylinder(circumscribed(radius, moveit_round_segments), length, moveit_round_segments);
}

TriangleMesh moveit_cone_mesh(double radius, double length) {
    const int n = moveit_round_segments;
    const double r = circumscribed(radius, n), hz = 0.5 * length;
    TriangleMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), -hz);
    }
    const auto tip = static_cast<std::uint32_t>(n), base = tip + 1;
    m.vertices.emplace_back(0, 0, hz);
    m.vertices.emplace_back(0, 0, -hz);
    for (std::uint32_t i = 0; i < tip; ++i) {
        const std::uint32_t j = (i + 1) % tip;
        m.triangles.push_back({i, j, tip});
        m.triangles.push_back({base, j, i});
    }
    return m;
}

TriangleMesh moveit_sphere_mesh(double radius) {
    const int n = moveit_round_segments, bands = n / 2;
    TriangleMesh m;
    m.vertices.emplace_back(0, 0, 1);
    for (int k = 1; k < bands; ++k) {
        const double polar = M_PI * k / bands;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * i / n;
            m.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
        }
    }
    m.vertices.emplace_back(0, 0, -1);
    const auto ring = [n](int k, int i) { return static_cast<std::uint32_t>(1 + (k - 1) * n + (i % n)); };
    const auto bottom = static_cast<std::uint32_t>(m.vertices.size() - 1);
    for (int i = 0; i < n; ++i) {
        m.triangles.push_back({0, ring(1, i), ring(1, i + 1)});
        for (int k = 1; k + 1 < bands; ++k) {
            m.triangles.push_back({ring(k, i), ring(k + 1, i), ring(k + 1, i + 1)});
            m.triangles.push_back({ring(k, i), ring(k + 1, i + 1), ring(k, i + 1)});
        }
        m.triangles.push_back({bottom, ring(bands - 1, i + 1), ring(bands - 1, i)});
    }
    // The mesh is convex and holds the centre: it holds the ball as large as its nearest face
    // plane is from the centre. Scaled so that this is `radius`, it holds the sphere.
    double nearest = 1.0;
    for (const auto& t : m.triangles) {
        const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        nearest = std::min(nearest, std::abs((b - a).cross(c - a).normalized().dot(a)));
    }
    for (Vec3& v : m.vertices) v *= radius / nearest;
    return m;
}

}  // namespace visaccess
