#pragma once
// Internal to the URDF gripper reader (not installed): the URDF file read, its text checked
// before any XML parser sees it, then read twice: by TinyXML for where each element stands
// (UrdfIndex: urdfdom reports no line numbers) and by urdfdom for its meaning, its errors
// reported at the element they name.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <urdf_world/types.h>

#include "visaccess/core/error.hpp"
#include "visaccess/io/yaml_doc.hpp"

namespace visaccess::detail {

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

// The URDF file's text, within max_urdf_bytes; errors at `named_at` (the gripper file's key).
std::string read_urdf_text(const std::filesystem::path& path, const Field& named_at);

// TinyXML reads a C string and parses and frees elements recursively: a NUL byte would end
// the text unseen, and deep nesting would overflow the stack. Both are refused here, on a
// scan that reads tags as TinyXML 2.6 does (comments, CDATA, declarations and <!...> skipped;
// an attribute value quoted only right after its '=').
void screen_urdf_text(const std::string& file, const std::string& text);

// Where the robot, its links (and their geometries' shape elements) and its joints stand;
// refuses XML that is not well-formed, a root other than <robot>, and xacro.
UrdfIndex index_urdf(const std::string& file, const std::string& text);

// urdfdom's model, its messages caught (console_bridge) instead of printed: a warning is
// printed at the element it names, any error refuses the file there.
urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& text, const UrdfIndex& index);

}  // namespace visaccess::detail
