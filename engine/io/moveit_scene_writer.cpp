// A world as a MoveIt .scene text (the newer format, as PlanningScene::saveGeometryToStream
// writes it): one object per line of `* ID`, its pose, its shapes (each with its pose and a
// colour line "0 0 0 0", MoveIt's "no colour"), no subframes; "." at the end.
#include <charconv>
#include <set>

#include "visaccess/io/moveit_scene.hpp"

namespace visaccess {
namespace {

class Writer {
public:
    std::string text;

    void line(std::initializer_list<double> values) {
        bool first = true;
        for (const double v : values) {
            // The shortest decimal that reads back to the same double (std::to_chars).
            char buffer[32];
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, v == 0.0 ? 0.0 : v).ptr;  // no "-0"
            if (!first) text += ' ';
            text.append(buffer, end);
            first = false;
        }
        text += '\n';
    }
    void pose(const Pose& p) {
        const Eigen::Quaterniond q(p.linear());
        line({p.translation().x(), p.translation().y(), p.translation().z()});
        line({q.x(), q.y(), q.z(), q.w()});
    }
    void shape_end(const Pose& p) {
        pose(p);
        text += "0 0 0 0\n";
    }
    void mesh(const TriangleMesh& m) {
        text += "mesh\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.triangles.size()) + "\n";
        for (const Vec3& v : m.vertices) line({v.x(), v.y(), v.z()});
        for (const auto& t : m.triangles)
            text += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
        shape_end(Pose::Identity());
    }
};

// MoveIt reads an id as the rest of its line, trimmed: no line breaks, no white space at
// either end. Other white space and control characters become '_' too, so that ids stay
// one token where MoveIt's tools print them.
std::string id_text(const std::string& id) {
    std::string out;
    for (const char c : id) out += static_cast<unsigned char>(c) <= ' ' || c == 0x7F ? '_' : c;
    return out;
}

}  // namespace

std::string moveit_scene_text(const World& world) {
    Writer w;
    std::set<std::string> taken;
    // An id once: the scene's own where it gives one (objects' are unique; planes' and
    // obstacles' need not be), else KIND_INDEX, with _INDEX added while it is taken.
    const auto unique = [&taken](const std::string& given, const char* kind, std::size_t i) {
        std::string id = given.empty() ? std::string(kind) + "_" + std::to_string(i) : id_text(given);
        while (!taken.insert(id).second) id += "_" + std::to_string(i);
        return id;
    };
    w.text = id_text(world.name.empty() ? "visaccess" : world.name) + "\n";
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
        const Object& o = world.objects[i];
        w.text += "* " + unique(o.id, "object", i) + "\n";
        w.pose(o.pose);
        w.text += "1\n";
        w.mesh(o.local);
        w.text += "0\n";
    }
    const auto one_mesh = [&](const std::vector<TriangleMesh>& meshes, const std::vector<std::string>& ids, const char* kind) {
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            w.text += "* " + unique(i < ids.size() ? ids[i] : "", kind, i) + "\n";
            w.pose(Pose::Identity());
            w.text += "1\n";
            w.mesh(meshes[i]);
            w.text += "0\n";
        }
    };
    one_mesh(world.planes, world.plane_ids, "plane");
    one_mesh(world.obstacles, world.obstacle_ids, "obstacle");
    if (world.cells && !world.cells->cells.empty()) {
        w.text += "* " + unique("octree_cells", "octree_cells", 0) + "\n";
        w.pose(Pose::Identity());
        w.text += std::to_string(world.cells->cells.size()) + "\n";
        for (const Cell& c : world.cells->cells) {
            w.text += "box\n";
            w.line({c.edge, c.edge, c.edge});
            Pose p = Pose::Identity();
            p.translation() = c.centre;
            w.shape_end(p);
        }
        w.text += "0\n";
    }
    w.text += ".\n";
    return w.text;
}

}  // namespace visaccess
