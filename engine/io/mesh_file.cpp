#include "io/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace visaccess {

TriangleMesh load_mesh_file(const std::filesystem::path& path, const Field& named_at) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        named_at.fail("mesh file '" + path.string() + "' does not exist or is not a regular file");
    Assimp::Importer importer;
    // Points and lines are dropped; everything else becomes triangles in one frame.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        path.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene) named_at.fail("cannot read mesh '" + path.string() + "': " + importer.GetErrorString());
    TriangleMesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v)
            mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    for (const auto& v : mesh.vertices)
        if (!v.allFinite()) named_at.fail("mesh '" + path.string() + "' has a non-finite vertex");
    TriangleMesh welded = weld_vertices(mesh);
    if (welded.triangles.empty()) named_at.fail("mesh '" + path.string() + "' has no triangles with area");
    return welded;
}

TriangleMesh load_closed_mesh_file(const std::filesystem::path& path, const Field& named_at) {
    TriangleMesh mesh = load_mesh_file(path, named_at);
    if (auto defect = closed_mesh_defect(mesh))
        named_at.fail("mesh '" + path.string() + "' must be closed and outward-wound, but " + *defect);
    return mesh;
}

}  // namespace visaccess
