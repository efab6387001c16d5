#include "cli/moveit_commands.hpp"

#include <filesystem>
#include <iostream>
#include <optional>

#include "visaccess/core/error.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/io/moveit_scene.hpp"
#include "visaccess/io/scene_loader.hpp"

namespace visaccess {

const char* const export_moveit_help = R"(usage: visaccess export-moveit SCENE --out FILE.scene

Writes the scene's world as a MoveIt planning-scene text file (the newer format, with
object poses, as PlanningScene::saveGeometryToStream writes it and RViz's "Scene Objects"
panel imports it), in the world frame:
  objects      each as its id (the target too), at its pose, one mesh shape in its own frame
  planes       each an object of one flat mesh (its triangulated polygon, zero thickness):
               MoveIt's plane shape is infinite, so it cannot stand for a bounded polygon
  obstacles    each an object of one mesh (boxes too, as their 12 triangles), world frame
  octree       the emitted cells as one object `octree_cells`, one box shape per cell
Ids are the scene's own; a plane or obstacle without one is plane_K / obstacle_K (K its
index). White space and control characters in an id become '_'. Numbers are the
shortest decimals that read back to the same doubles. Nothing is clipped to the
workspace. Read back as a `moveit_scene:` obstacle (exclude the target), it gives the same
verdicts as the scene itself.
)";

int cmd_export_moveit(const std::vector<std::string>& args) {
    std::string scene;
    std::optional<std::string> out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--out") {
            if (i + 1 >= args.size()) throw UsageError("--out needs a value");
            if (out) throw UsageError("--out given twice");
            out = args[++i];
        } else if (!a.empty() && a[0] == '-') {
            throw UsageError("unknown option '" + a + "' for export-moveit (try --help)");
        } else if (scene.empty()) {
            scene = a;
        } else {
            throw UsageError("unexpected argument '" + a + "'");
        }
    }
    if (scene.empty()) throw UsageError("export-moveit needs a SCENE file");
    if (!out) throw UsageError("export-moveit needs --out FILE.scene");
    if (std::filesystem::path(*out).extension() != ".scene")
        throw UsageError("--out writes a MoveIt .scene file: name a .scene file, got '" + *out + "'");
    const World world = load_scene(scene);
    const std::string text = moveit_scene_text(world);
    write_file_atomically(*out, text);
    std::size_t cells = world.cells ? world.cells->cells.size() : 0;
    std::cout << "wrote " << *out << ": " << world.objects.size() << " object(s), " << world.planes.size() << " plane(s), "
              << world.obstacles.size() << " obstacle(s), " << cells << " octree cell(s)\n";
    return 0;
}

}  // namespace visaccess
