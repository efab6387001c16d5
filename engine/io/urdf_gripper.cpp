#include "visaccess/io/urdf_gripper.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "visaccess/io/mesh_file.hpp"

namespace visaccess {
namespace fs = std::filesystem;
namespace {

// ---------------------------------------------------------------------------------------
// The text, checked before any XML parser sees it.

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string read_text(const fs::path& path, const Field& named_at) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) named_at.fail("URDF file '" + path.string() + "' does not exist or is not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) named_at.fail("cannot read the size of URDF file '" + path.string() + "': " + ec.message());
    if (size > max_urdf_bytes)
        named_at.fail("URDF file '" + path.string() + "' is " + std::to_string(size) + " bytes; the limit on a URDF file is " +
                      std::to_string(max_urdf_bytes) + " bytes (64 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) named_at.fail("cannot read URDF file '" + path.string() + "'");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) named_at.fail("cannot read URDF file '" + path.string() + "'");
    return text;
}

// Line and column (1-based, a tab one column) of byte `pos` of `text`.
SourceLocation location_of(const std::string& file, const std::string& text, std::size_t pos) {
    SourceLocation where{file, 1, 1};
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
        if (text[i] == '\n') ++where.line, where.column = 1;
        else ++where.column;
    }
    return where;
}

// TinyXML reads a C string and parses and frees elements recursively: a NUL byte would end
// the text unseen, and deep nesting would overflow the stack. Both are refused here, on a
// scan that reads tags as TinyXML 2.6 does (comments, CDATA, declarations and <!...> skipped;
// an attribute value quoted only right after its '=').
void screen_text(const std::string& file, const std::string& text) {
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
        throw InputError(location_of(file, text, nul), "the URDF file holds a NUL byte (it is not XML text)");
    std::size_t depth = 0;
    const std::size_t n = text.size();
    const auto skip_past = [&](std::size_t from, const char* end) {
        const std::size_t at = text.find(end, from);
        return at == std::string::npos ? n : at + std::char_traits<char>::length(end);
    };
    for (std::size_t i = 0; i < n;) {
        if (text[i] != '<') {
            ++i;
            continue;
        }
        if (text.compare(i, 4, "<!--") == 0) i = skip_past(i + 4, "-->");
        else if (text.compare(i, 9, "<![CDATA[") == 0) i = skip_past(i + 9, "]]>");
        else if (text.compare(i, 2, "<?") == 0) i = skip_past(i + 2, ">");
        else if (text.compare(i, 2, "<!") == 0) i = skip_past(i + 2, ">");
        else if (text.compare(i, 2, "</") == 0) {
            if (depth > 0) --depth;
            i = skip_past(i + 2, ">");
        } else {
            const std::size_t start = i;
            char previous = 0;
            bool closed = false;
            for (++i; i < n; ++i) {
                const char c = text[i];
                if (c == '>') {
                    closed = previous == '/';
                    ++i;
                    break;
                }
                if (c == '=') {
                    std::size_t j = i + 1;
                    while (j < n && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
                    if (j < n && (text[j] == '"' || text[j] == '\'')) {
                        const std::size_t end = text.find(text[j], j + 1);
                        i = end == std::string::npos ? n : end;
                        previous = text[j];
                        continue;
                    }
                }
                if (!std::isspace(static_cast<unsigned char>(c))) previous = c;
            }
            if (!closed && ++depth > max_urdf_depth)
                throw InputError(location_of(file, text, start), "the URDF's elements nest deeper than " +
                                                                     std::to_string(max_urdf_depth) + " levels (a URDF nests 4 deep)");
        }
    }
}

// ---------------------------------------------------------------------------------------
// Where each element stands (TinyXML's rows and columns): urdfdom says what is wrong,
// this says where.

struct LinkAt {
    SourceLocation where;
    std::vector<SourceLocation> collision, visual;  // each one's shape element (<box>, <mesh>...), in file order
};
struct JointAt {
    SourceLocation where, mimic;
};
struct UrdfIndex {
    SourceLocation robot;
    std::map<std::string, LinkAt> links;
    std::map<std::string, JointAt> joints;
};

SourceLocation at(const std::string& file, const TiXmlNode* node) {
    return {file, static_cast<std::size_t>(std::max(node->Row(), 1)), static_cast<std::size_t>(std::max(node->Column(), 1))};
}

std::string attribute(const TiXmlElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? v : "";
}

[[noreturn]] void refuse_xacro(const SourceLocation& where, const std::string& what) {
    throw InputError(where, "this is a xacro file (" + what + "), not a URDF: expand it first with ROS's xacro "
                            "('xacro FILE.urdf.xacro > FILE.urdf') and name the .urdf");
}

// xacro's own elements and expressions (<xacro:...>, ${...}, $(...)) anywhere in the tree. Its
// namespace alone is no sign: URDFs that xacro wrote keep the declaration (the Panda's does).
void check_no_xacro(const std::string& file, const TiXmlElement* e) {
    const std::string name = e->Value();
    if (name.rfind("xacro:", 0) == 0) refuse_xacro(at(file, e), "it has the element <" + shown(name) + ">");
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string key = a->Name(), value = a->Value();
        if (value.find("${") != std::string::npos || value.find("$(") != std::string::npos)
            refuse_xacro(at(file, e), "the attribute " + shown(key) + "=\"" + shown(value) + "\" is a xacro expression");
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) check_no_xacro(file, c);
}

// The shape element of each <collision> or <visual> of a link: what a geometry error names.
std::vector<SourceLocation> shapes(const std::string& file, const TiXmlElement* link, const char* kind) {
    std::vector<SourceLocation> out;
    for (const TiXmlElement* g = link->FirstChildElement(kind); g; g = g->NextSiblingElement(kind)) {
        const TiXmlElement* geometry = g->FirstChildElement("geometry");
        const TiXmlElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
        out.push_back(at(file, shape ? shape : geometry ? geometry : g));
    }
    return out;
}

UrdfIndex index_urdf(const std::string& file, const std::string& text) {
    TiXmlDocument doc;
    doc.SetTabSize(1);
    doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc.Error())
        throw InputError({file, static_cast<std::size_t>(std::max(doc.ErrorRow(), 1)), static_cast<std::size_t>(std::max(doc.ErrorCol(), 1))},
                         std::string("the URDF is not well-formed XML: ") + doc.ErrorDesc());
    const TiXmlElement* robot = doc.RootElement();
    if (!robot) throw InputError({file, 1, 1}, "the URDF file has no root element");
    check_no_xacro(file, robot);
    if (std::string(robot->Value()) != "robot")
        throw InputError(at(file, robot), "a URDF's root element is <robot>, not <" + shown(robot->Value()) + ">");
    UrdfIndex index;
    index.robot = at(file, robot);
    for (const TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
        index.links.emplace(attribute(e, "name"), LinkAt{at(file, e), shapes(file, e, "collision"), shapes(file, e, "visual")});
    for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
        JointAt j{at(file, e), at(file, e)};
        if (const TiXmlElement* m = e->FirstChildElement("mimic")) j.mimic = at(file, m);
        index.joints.emplace(attribute(e, "name"), j);
    }
    return index;
}

// ---------------------------------------------------------------------------------------
// urdfdom, its messages caught (console_bridge) instead of printed.

class CaughtMessages : public console_bridge::OutputHandler {
public:
    struct Message {
        console_bridge::LogLevel level;
        std::string text;
    };
    std::vector<Message> messages;
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override { messages.push_back({level, text}); }
};

// The element an urdfdom message names ("Joint [j] ...", "link 'a' ..."), else the robot.
SourceLocation named_in(const std::string& text, const UrdfIndex& index) {
    const auto name_after = [&](const std::string& marker) -> std::optional<std::string> {
        const std::string low = lower(text);
        for (std::size_t at = low.find(marker); at != std::string::npos; at = low.find(marker, at + 1)) {
            const std::size_t open = at + marker.size() - 1;
            const char close = text[open] == '[' ? ']' : '\'';
            const std::size_t end = text.find(close, open + 1);
            if (end != std::string::npos) return text.substr(open + 1, end - open - 1);
        }
        return std::nullopt;
    };
    for (const char* marker : {"joint [", "joint '"})
        if (auto name = name_after(marker); name && index.joints.count(*name)) return index.joints.at(*name).where;
    for (const char* marker : {"link [", "link '"})
        if (auto name = name_after(marker); name && index.links.count(*name)) return index.links.at(*name).where;
    return index.robot;
}

urdf::ModelInterfaceSharedPtr parse_model(const std::string& text, const UrdfIndex& index) {
    CaughtMessages caught;
    const console_bridge::LogLevel level = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(&caught);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
    urdf::ModelInterfaceSharedPtr model;
    std::string thrown;
    try {
        model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
        thrown = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(level);

    // urdfdom logs an error and goes on where it cannot read a <collision> or a link's name
    // (the element is dropped, a model still comes back): any error refuses the file.
    std::vector<std::string> errors;
    std::optional<SourceLocation> where;
    for (const auto& m : caught.messages) {
        if (m.level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
            const SourceLocation w = named_in(m.text, index);
            std::fprintf(stderr, "%s:%zu:%zu: warning: urdfdom: %s\n", w.file.c_str(), w.line, w.column, m.text.c_str());
            continue;
        }
        errors.push_back(m.text);
        const SourceLocation w = named_in(m.text, index);
        if (!where || (where->line == index.robot.line && where->column == index.robot.column)) where = w;
    }
    if (!thrown.empty()) errors.push_back(thrown);
    if (!errors.empty() || !model) {
        std::string message = "urdfdom cannot read the URDF";
        for (std::size_t i = 0; i < errors.size(); ++i) message += (i ? "; " : ": ") + errors[i];
        throw InputError(where.value_or(index.robot), message);
    }
    return model;
}

// ---------------------------------------------------------------------------------------
// Numbers and poses as urdfdom gives them, checked.

bool finite_within(double v) { return std::isfinite(v) && std::abs(v) <= max_coordinate; }

Pose pose_of(const urdf::Pose& p, const SourceLocation& where, const std::string& what) {
    const Vec3 t(p.position.x, p.position.y, p.position.z);
    const Eigen::Vector4d q(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w);
    if (!finite_within(t.x()) || !finite_within(t.y()) || !finite_within(t.z()))
        throw InputError(where, what + "'s origin xyz must be finite and at most " +
                                    std::to_string(static_cast<long long>(max_coordinate)) + " m in magnitude");
    if (!q.allFinite() || q.norm() < 1e-9) throw InputError(where, what + "'s origin rpy is not a rotation");
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
    pose.translation() = t;
    return pose;
}

const char* joint_type_name(int type) {
    switch (type) {
        case urdf::Joint::REVOLUTE: return "revolute";
        case urdf::Joint::CONTINUOUS: return "continuous";
        case urdf::Joint::PRISMATIC: return "prismatic";
        case urdf::Joint::FLOATING: return "floating";
        case urdf::Joint::PLANAR: return "planar";
        case urdf::Joint::FIXED: return "fixed";
        default: return "unknown";
    }
}

bool moves(const urdf::Joint& j) {
    return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

// A URI or name from the URDF as a message shows it: whole when it is printable and of a
// sane length (a package:// URI often passes shown()'s 60 characters), else shown()'s cut.
std::string uri_text(const std::string& uri) {
    const bool printable = std::all_of(uri.begin(), uri.end(), [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
    return printable && uri.size() <= 256 ? uri : shown(uri);
}

std::string number_text(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

// ---------------------------------------------------------------------------------------
// Shapes: URDF primitives as closed meshes no smaller than the shape.

// `m` (around the origin) scaled so that every face plane lies at least `radius` from it.
TriangleMesh circumscribed(TriangleMesh m, double radius) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : m.triangles) {
        const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        nearest = std::min(nearest, std::abs(n.dot(m.vertices[t[0]])));
    }
    for (Vec3& v : m.vertices) v *= radius / nearest;
    return m;
}

// A UV sphere of unit radius (vertices on it), outward-wound, closed.
TriangleMesh unit_sphere(int slices) {
    const int stacks = slices / 2;
    TriangleMesh m;
    m.vertices.emplace_back(0, 0, -1);
    for (int i = 1; i < stacks; ++i) {
        const double polar = M_PI * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double a = 2 * M_PI * j / slices;
            m.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
        }
    }
    m.vertices.emplace_back(0, 0, 1);
    const auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
    const auto top = static_cast<std::uint32_t>(m.vertices.size() - 1);
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
        m.triangles.push_back({top, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i) {
            m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    }
    return m;
}

class GripperBuilder {
public:
    GripperBuilder(const fs::path& urdf_path, std::vector<std::pair<std::string, fs::path>> packages)
        : urdf_path_(urdf_path), packages_(std::move(packages)), budget_(mesh_limits().max_triangles) {}

    // One geometry of link `link`, placed in the root frame by `link_pose`.
    void add(const urdf::Geometry& g, const Pose& placed, const SourceLocation& where, const std::string& link) {
        TriangleMesh mesh;
        const std::string of = " of link '" + link + "'";
        switch (g.type) {
            case urdf::Geometry::BOX: {
                const auto& box = static_cast<const urdf::Box&>(g);
                const Vec3 size(box.dim.x, box.dim.y, box.dim.z);
                for (int k = 0; k < 3; ++k)
                    if (!finite_within(size[k]) || size[k] <= 0)
                        throw InputError(where, "the box" + of + " must have a size above zero and at most 10000 m on every axis, got " +
                                                    number_text(size.x()) + " " + number_text(size.y()) + " " + number_text(size.z()));
                mesh = make_box(size);
                break;
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(g);
                if (!finite_within(c.radius) || c.radius <= 0 || !finite_within(c.length) || c.length <= 0)
                    throw InputError(where, "the cylinder" + of + " must have a radius and a length above zero and at most 10000 m, got radius " +
                                                number_text(c.radius) + ", length " + number_text(c.length));
                // Its vertices at r / cos(pi / n): every side face touches the cylinder.
                mesh = make_cylinder(c.radius / std::cos(M_PI / urdf_cylinder_segments), c.length, urdf_cylinder_segments);
                break;
            }
            case urdf::Geometry::SPHERE: {
                const auto& s = static_cast<const urdf::Sphere&>(g);
                if (!finite_within(s.radius) || s.radius <= 0)
                    throw InputError(where, "the sphere" + of + " must have a radius above zero and at most 10000 m, got " + number_text(s.radius));
                mesh = circumscribed(unit_sphere(urdf_sphere_slices), s.radius);
                break;
            }
            case urdf::Geometry::MESH: mesh = mesh_part(static_cast<const urdf::Mesh&>(g), where, of); break;
        }
        if (mesh.triangles.size() > budget_)
            throw InputError(where, "the gripper's geometries pass " + std::to_string(mesh_limits().max_triangles) +
                                        " triangles here; the limit is " + std::to_string(mesh_limits().max_triangles) +
                                        " triangles (raise it with the environment variable VISACCESS_MAX_TRIANGLES)");
        budget_ -= mesh.triangles.size();
        gripper_.append(mesh.transformed(placed));
        ++parts_;
    }

    TriangleMesh& mesh() { return gripper_; }
    std::size_t parts() const { return parts_; }

private:
    // The file a mesh's filename names: package://NAME/PATH through the gripper's `packages`,
    // then ROS_PACKAGE_PATH; file:///PATH; any other name relative to the URDF's folder.
    fs::path resolve(const std::string& uri, const SourceLocation& where, const std::string& of) const {
        const std::string package_scheme = "package://", file_scheme = "file://";
        if (uri.rfind(package_scheme, 0) == 0) {
            const std::string rest = uri.substr(package_scheme.size());
            const std::size_t slash = rest.find('/');
            if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
                throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": expected package://PACKAGE/PATH");
            const std::string name = rest.substr(0, slash), path = rest.substr(slash + 1);
            for (const auto& [package, root] : packages_)
                if (package == name) return root / path;
            if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
                std::stringstream folders(ros);
                for (std::string folder; std::getline(folders, folder, ':');) {
                    if (folder.empty()) continue;
                    std::error_code ec;
                    if (fs::path(folder).filename() == name && fs::is_directory(folder, ec)) return fs::path(folder) / path;
                    if (fs::is_directory(fs::path(folder) / name, ec)) return fs::path(folder) / name / path;
                }
            }
            throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": package '" + shown(name) +
                                        "' is neither in the gripper's 'packages' nor in a folder of ROS_PACKAGE_PATH (" +
                                        (std::getenv("ROS_PACKAGE_PATH") ? "'" + shown(std::getenv("ROS_PACKAGE_PATH")) + "'" : std::string("not set")) +
                                        "); add it to 'packages'");
        }
        if (uri.rfind(file_scheme, 0) == 0) return fs::path(uri.substr(file_scheme.size()));
        if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos)
            throw InputError(where, "mesh '" + uri_text(uri) + "'" + of + ": only package:// and file:// URIs and paths are read");
        const fs::path p(uri);
        return p.is_absolute() ? p : urdf_path_.parent_path() / p;
    }

    TriangleMesh mesh_part(const urdf::Mesh& m, const SourceLocation& where, const std::string& of) {
        const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(scale[k]) || scale[k] == 0 || std::abs(scale[k]) > max_coordinate)
                throw InputError(where, "the mesh scale" + of + " must be finite and non-zero on every axis, got " + number_text(scale.x()) +
                                            " " + number_text(scale.y()) + " " + number_text(scale.z()));
        const fs::path path = resolve(m.filename, where, of).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(path, ec))
            throw InputError(where, "mesh '" + uri_text(m.filename) + "'" + of + " is missing: '" + path.string() + "' does not exist or is not a regular file");
        auto cached = meshes_.find(path.string());
        if (cached == meshes_.end()) cached = meshes_.emplace(path.string(), load_mesh_file(path, Field{YAML::Node(), where})).first;
        TriangleMesh mesh = cached->second;
        for (Vec3& v : mesh.vertices) v = v.cwiseProduct(scale);
        // A mirroring scale turns the winding inside out: turned back.
        if (scale.x() * scale.y() * scale.z() < 0)
            for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
        for (const Vec3& v : mesh.vertices)
            if (!finite_within(v.x()) || !finite_within(v.y()) || !finite_within(v.z()))
                throw InputError(where, "mesh '" + path.string() + "'" + of + ", scaled, has a vertex beyond 10000 m, the limit on every coordinate");
        // The gripper test sweeps the back faces of a closed body: through a hole in it, or
        // past a face wound the wrong way, the sweep would go unseen.
        if (auto defect = closed_mesh_defect(mesh))
            throw InputError(where, "mesh '" + path.string() + "'" + of +
                                        " must be closed and outward-wound (the gripper test sweeps a closed body's back faces), but " + *defect);
        return mesh;
    }

    fs::path urdf_path_;
    std::vector<std::pair<std::string, fs::path>> packages_;
    std::uint64_t budget_;
    std::map<std::string, TriangleMesh> meshes_;
    TriangleMesh gripper_;
    std::size_t parts_ = 0;
};

// A joint position the gripper file gives, and where.
struct GivenPosition {
    double value;
    SourceLocation where;
};

}  // namespace

UrdfGripper read_urdf_gripper(const Field& f) {
    // The gripper file's own keys first, so that a missing one is said before any file is read.
    const MapReader u(f, {"file", "packages", "root", "joints", "geometry", "frame", "finger_length"});
    const Field file_field = u.required("file");
    const fs::path path = file_field.resolve_path(read_string(file_field));
    if (lower(path.extension().string()) == ".xacro") {
        const std::string stem = path.stem().string();
        file_field.fail("'" + path.string() + "' is a xacro file: expand it first with ROS's xacro ('xacro " + path.filename().string() +
                        " > " + stem + (lower(fs::path(stem).extension().string()) == ".urdf" ? "" : ".urdf") + "') and name the .urdf");
    }
    std::vector<std::pair<std::string, fs::path>> packages;
    if (auto p = u.optional("packages"))
        for (const NamedField& n : read_named_fields(*p)) {
            const fs::path folder = n.value.resolve_path(read_string(n.value));
            std::error_code ec;
            if (!fs::is_directory(folder, ec)) n.value.fail("package '" + shown(n.key) + "': '" + folder.string() + "' is not a folder");
            packages.emplace_back(n.key, folder);
        }
    const Field root_field = u.required("root");
    const std::string root = read_string(root_field);
    bool visual = false;
    if (auto g = u.optional("geometry")) visual = read_choice(*g, {"collision", "visual"}) == "visual";
    // The gripper frame in the root link's frame: z the approach, x the closing axis made
    // orthogonal to it.
    const MapReader frame(u.required("frame"), {"origin", "approach", "closing"});
    const Vec3 origin = read_vec3(frame.required("origin"));
    const Vec3 z = read_direction(frame.required("approach"));
    const Field closing_field = frame.required("closing");
    const Vec3 closing = read_direction(closing_field);
    const Vec3 x_raw = closing - closing.dot(z) * z;
    if (x_raw.norm() < 1e-6) closing_field.fail("the closing axis is parallel to the approach: the gripper frame needs them apart");
    const Vec3 x = x_raw.normalized();
    Pose gripper_in_root = Pose::Identity();
    gripper_in_root.linear().col(0) = x;
    gripper_in_root.linear().col(1) = z.cross(x);
    gripper_in_root.linear().col(2) = z;
    gripper_in_root.translation() = origin;
    const double finger_length = read_positive(u.required("finger_length"));
    const std::optional<Field> joints_field = u.optional("joints");

    const std::string urdf_file = path.lexically_normal().string();
    const std::string text = read_text(path, file_field);
    screen_text(urdf_file, text);
    const UrdfIndex index = index_urdf(urdf_file, text);
    const urdf::ModelInterfaceSharedPtr model = parse_model(text, index);
    const auto joint_at = [&](const std::string& name) { return index.joints.count(name) ? index.joints.at(name).where : index.robot; };

    const urdf::LinkConstSharedPtr root_link = model->getLink(root);
    if (!root_link) {
        std::string names;
        std::size_t k = 0;
        for (const auto& entry : model->links_) {
            if (k++ == 8) {
                names += ", ...";
                break;
            }
            names += (names.empty() ? "" : ", ") + entry.first;
        }
        root_field.fail("the URDF '" + urdf_file + "' has no link '" + shown(root) + "' (its links: " + names + ")");
    }

    // The links and joints under the root, parents before children (a loop, not recursion: a
    // chain of a million links must not overflow the stack).
    struct Step {
        urdf::JointConstSharedPtr joint;  // the joint leading to links[i + 1]
        std::size_t parent;               // its parent link, an index into links
    };
    std::vector<urdf::LinkConstSharedPtr> links{root_link};
    std::vector<Step> steps;
    std::set<std::string> reached{root};
    for (std::size_t i = 0; i < links.size(); ++i)
        for (const urdf::JointSharedPtr& j : links[i]->child_joints) {
            const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
            if (!child) throw InputError(joint_at(j->name), "joint '" + j->name + "' leads to no link");
            if (!reached.insert(child->name).second)
                throw InputError(joint_at(j->name), "joint '" + j->name + "' leads to link '" + child->name +
                                                        "', reached already: the URDF's links are no tree");
            steps.push_back({j, i});
            links.push_back(child);
        }
    std::set<std::string> below;
    for (const Step& s : steps) below.insert(s.joint->name);

    // Joint positions given: each a joint that moves the gripper (below the root, or led by a
    // mimic joint that is), of a moving type, and not itself a mimic.
    std::map<std::string, GivenPosition> given;
    if (joints_field)
        for (const NamedField& n : read_named_fields(*joints_field)) {
            const urdf::JointConstSharedPtr j = model->getJoint(n.key);
            if (!j) n.value.fail("the URDF '" + urdf_file + "' has no joint '" + shown(n.key) + "'");
            bool leads = false;
            for (const Step& s : steps)
                if (s.joint->mimic && s.joint->mimic->joint_name == n.key) leads = true;
            if (!below.count(n.key) && !leads)
                n.value.fail("joint '" + n.key + "' does not move the gripper: it is not below the root link '" + root + "'");
            if (j->mimic)
                n.value.fail("joint '" + n.key + "' mimics '" + j->mimic->joint_name + "': give the position of '" + j->mimic->joint_name + "' instead");
            if (!moves(*j))
                n.value.fail("joint '" + n.key + "' is " + joint_type_name(j->type) + ": only revolute, continuous and prismatic joints take a position");
            const double value = j->type == urdf::Joint::PRISMATIC ? read_coordinate(n.value) : read_number(n.value);
            given.emplace(n.key, GivenPosition{value, n.value.where});
        }

    // A leader given above the root (its mimic below it moves the gripper) is within its own limits too.
    for (const auto& [name, g] : given) {
        const urdf::JointConstSharedPtr j = model->getJoint(name);
        if (below.count(name) || j->type == urdf::Joint::CONTINUOUS || !j->limits) continue;
        if (!(g.value >= j->limits->lower && g.value <= j->limits->upper))
            throw InputError(g.where, "joint '" + name + "' at " + number_text(g.value) + " is beyond its limits [" +
                                          number_text(j->limits->lower) + ", " + number_text(j->limits->upper) + "] (" +
                                          joint_at(name).file + ":" + std::to_string(joint_at(name).line) + ")");
    }

    // A joint's position: given, a mimic's (multiplier * leader + offset, followed along a
    // chain of mimics), or 0; and the joint whose position decides it.
    const auto position = [&](const urdf::Joint& joint) {
        double scale = 1, offset = 0;
        const urdf::Joint* j = &joint;
        std::set<std::string> seen{j->name};
        while (j->mimic) {
            const SourceLocation mimic_at = index.joints.count(j->name) ? index.joints.at(j->name).mimic : index.robot;
            const urdf::JointConstSharedPtr leader = model->getJoint(j->mimic->joint_name);
            if (!leader) throw InputError(mimic_at, "joint '" + j->name + "' mimics joint '" + shown(j->mimic->joint_name) + "', which the URDF has not");
            if (!std::isfinite(j->mimic->multiplier) || !std::isfinite(j->mimic->offset))
                throw InputError(mimic_at, "joint '" + j->name + "': its mimic multiplier and offset must be finite");
            offset += scale * j->mimic->offset;
            scale *= j->mimic->multiplier;
            if (!seen.insert(leader->name).second)
                throw InputError(mimic_at, "joint '" + j->name + "' mimics '" + leader->name + "', which follows it back: a cycle of mimic joints");
            j = leader.get();
        }
        const auto g = given.find(j->name);
        const double q = scale * (g == given.end() ? 0.0 : g->second.value) + offset;
        if (!finite_within(q))
            throw InputError(joint_at(joint.name), "joint '" + joint.name + "' would be at " + number_text(q) + ", beyond 10000");
        return std::pair{q, j};
    };
    std::vector<Pose> link_pose{Pose::Identity()};
    for (const Step& s : steps) {
        const urdf::Joint& j = *s.joint;
        const SourceLocation where = joint_at(j.name);
        const auto [q, leader] = position(j);
        if (moves(j) && j.type != urdf::Joint::CONTINUOUS && j.limits) {
            const double lo = j.limits->lower, hi = j.limits->upper;
            const double slack = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
            if (!(q >= lo - slack && q <= hi + slack)) {
                const std::string limits = "[" + number_text(lo) + ", " + number_text(hi) + "] (" + where.file + ":" +
                                           std::to_string(where.line) + ")";
                const auto g = given.find(leader->name);
                if (leader == &j && g != given.end())
                    throw InputError(g->second.where, "joint '" + j.name + "' at " + number_text(q) + " is beyond its limits " + limits);
                if (g != given.end())
                    throw InputError(g->second.where, "joint '" + leader->name + "' at " + number_text(g->second.value) + " puts its mimic joint '" +
                                                          j.name + "' at " + number_text(q) + ", beyond its limits " + limits);
                throw InputError(joints_field ? joints_field->where : f.where,
                                 "joint '" + j.name + "' is not given in 'joints', and its position " + number_text(q) +
                                     (leader == &j ? " (the default)" : " (its mimic leader '" + leader->name + "' at 0)") +
                                     " is beyond its limits " + limits + ": give its position");
            }
        }
        Pose motion = Pose::Identity();
        if (moves(j)) {
            const Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
            if (!axis.allFinite() || axis.norm() < 1e-9) throw InputError(where, "joint '" + j.name + "' has no axis (its <axis xyz> is zero)");
            if (j.type == urdf::Joint::PRISMATIC) motion.translation() = q * axis.normalized();
            else motion.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
        }
        link_pose.push_back(link_pose[s.parent] * pose_of(j.parent_to_joint_origin_transform, where, "joint '" + j.name + "'") * motion);
    }

    GripperBuilder builder(path, std::move(packages));
    for (std::size_t i = 0; i < links.size(); ++i) {
        const urdf::Link& link = *links[i];
        const LinkAt* link_at = index.links.count(link.name) ? &index.links.at(link.name) : nullptr;
        const std::vector<SourceLocation>* located = link_at ? (visual ? &link_at->visual : &link_at->collision) : nullptr;
        const std::size_t count = visual ? link.visual_array.size() : link.collision_array.size();
        for (std::size_t k = 0; k < count; ++k) {
            const urdf::GeometrySharedPtr geometry = visual ? link.visual_array[k]->geometry : link.collision_array[k]->geometry;
            const urdf::Pose& placed = visual ? link.visual_array[k]->origin : link.collision_array[k]->origin;
            const SourceLocation where = located && k < located->size() ? (*located)[k] : link_at ? link_at->where : index.robot;
            if (!geometry) throw InputError(where, "a geometry of link '" + link.name + "' has no shape");
            const std::string what = std::string(visual ? "a <visual>" : "a <collision>") + " of link '" + link.name + "'";
            builder.add(*geometry, link_pose[i] * pose_of(placed, where, what), where, link.name);
        }
    }
    if (builder.parts() == 0)
        root_field.fail("no link from '" + root + "' down has a <" + (visual ? "visual" : "collision") + "> geometry in '" + urdf_file + "'");

    UrdfGripper out;
    out.root = root;
    out.root_in_gripper = gripper_in_root.inverse();
    out.mesh = builder.mesh().transformed(out.root_in_gripper);
    out.finger_length = finger_length;
    out.parts = builder.parts();
    return out;
}

}  // namespace visaccess
