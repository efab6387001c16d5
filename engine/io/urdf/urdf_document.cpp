#include "urdf_document.hpp"

// The URDF's text screened, indexed by TinyXML (where each element stands) and parsed by
// urdfdom, its messages caught and placed at the element they name.

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>

#include "urdf_common.hpp"
#include "visaccess/io/urdf_gripper.hpp"

namespace visaccess::detail {
namespace fs = std::filesystem;
namespace {

// Line and column (1-based, a tab one column) of byte `pos` of `text`.
SourceLocation location_of(const std::string& file, const std::string& text, std::size_t pos) {
    SourceLocation where{file, 1, 1};
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
        if (text[i] == '\n') ++where.line, where.column = 1;
        else ++where.column;
    }
    return where;
}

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

}  // namespace

std::string read_urdf_text(const fs::path& path, const Field& named_at) {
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

void screen_urdf_text(const std::string& file, const std::string& text) {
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

urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& text, const UrdfIndex& index) {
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

}  // namespace visaccess::detail
