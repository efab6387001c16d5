#include "visaccess/io/mesh_file.hpp"

// load_mesh_file: the limits on a mesh file, each format screened where assimp needs it
// (meshes/: one screen per format), then assimp's reading, checked, into one welded mesh.

#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "meshes/mesh_screens.hpp"
#include "visaccess/core/system_library.hpp"

namespace visaccess {
namespace fs = std::filesystem;

std::uint64_t limit_from_environment(const char* variable, std::uint64_t fallback) {
    const char* value = std::getenv(variable);
    if (!value || !*value) return fallback;
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(value, &end, 10);
    // strtoull accepts "-1" (as a huge number) and leading blanks: only digits are a limit.
    const bool digits = std::all_of(value, value + std::strlen(value), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || *end || errno == ERANGE || v == 0)
        throw UsageError(std::string(variable) + " must be a whole number above zero, got '" + shown(value) + "'");
    return v;
}

namespace {

// assimp's C API, from libassimp opened at run time (core/system_library.hpp): its loading
// (about 9 ms, for its 42k relocations) is paid by the scenes that name mesh files, not by
// every visaccess process. The C API wraps the same Importer as the C++ one.
[[noreturn]] void no_assimp(const std::string& message) { throw std::runtime_error(message); }

struct AssimpApi {
    SystemLibrary library{"mesh files", "libassimp.so.5", "VISACCESS_ASSIMP_LIBRARY", "install libassimp5", no_assimp};
    decltype(&aiImportFileExWithProperties) import_file = library.function<decltype(import_file)>("aiImportFileExWithProperties");
    decltype(&aiApplyPostProcessing) apply_post_processing =
        library.function<decltype(apply_post_processing)>("aiApplyPostProcessing");
    decltype(&aiReleaseImport) release_import = library.function<decltype(release_import)>("aiReleaseImport");
    decltype(&aiGetErrorString) get_error_string = library.function<decltype(get_error_string)>("aiGetErrorString");
    decltype(&aiCreatePropertyStore) create_property_store =
        library.function<decltype(create_property_store)>("aiCreatePropertyStore");
    decltype(&aiReleasePropertyStore) release_property_store =
        library.function<decltype(release_property_store)>("aiReleasePropertyStore");
    decltype(&aiSetImportPropertyInteger) set_import_property_integer =
        library.function<decltype(set_import_property_integer)>("aiSetImportPropertyInteger");
};

const AssimpApi& assimp() {
    static const AssimpApi api;  // a throw leaves it unmade: the next call tries again
    return api;
}

// An imported scene, released however the reading ends. A failed post-processing step
// releases the scene itself (aiApplyPostProcessing), which is then no longer held.
class ImportedScene {
public:
    ImportedScene(const AssimpApi& ai, const aiScene* scene) : ai_(ai), scene_(scene) {}
    ImportedScene(const ImportedScene&) = delete;
    ImportedScene& operator=(const ImportedScene&) = delete;
    ~ImportedScene() {
        if (scene_) ai_.release_import(scene_);
    }
    const aiScene* get() const { return scene_; }
    const aiScene* post_process(unsigned flags) { return scene_ = ai_.apply_post_processing(scene_, flags); }

private:
    const AssimpApi& ai_;
    const aiScene* scene_;
};

std::string bytes_text(std::uint64_t bytes) {
    std::string text = std::to_string(bytes) + " bytes";
    if (bytes >= (1u << 20)) {
        std::ostringstream s;
        s << " (" << static_cast<double>(bytes) / (1u << 20) << " MiB)";
        text += s.str();
    }
    return text;
}

std::string lower_extension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// A PLY file by its name or by its first bytes (assimp also recognises it by content).
bool looks_like_ply(const fs::path& path) {
    if (lower_extension(path) == ".ply") return true;
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::memcmp(magic, "ply", 3) == 0 && (magic[3] == '\n' || magic[3] == '\r');
}

}  // namespace

// Declared in meshes/mesh_screens.hpp: the screens end their messages with it too.
std::string detail::triangle_limit_text(std::uint64_t limit) {
    return "the limit is " + std::to_string(limit) + " triangles (raise it with the environment variable VISACCESS_MAX_TRIANGLES)";
}

MeshLimits mesh_limits() {
    MeshLimits limits;
    limits.max_bytes = limit_from_environment("VISACCESS_MAX_MESH_BYTES", limits.max_bytes);
    limits.max_triangles = limit_from_environment("VISACCESS_MAX_TRIANGLES", limits.max_triangles);
    return limits;
}

TriangleMesh load_mesh_file(const fs::path& path, const Field& named_at) {
    const MeshLimits limits = mesh_limits();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        named_at.fail("mesh file '" + path.string() + "' does not exist or is not a regular file");
    const std::uint64_t size = fs::file_size(path, ec);
    if (ec) named_at.fail("cannot read the size of mesh file '" + path.string() + "': " + ec.message());
    if (size > limits.max_bytes)
        named_at.fail("mesh file '" + path.string() + "' is " + bytes_text(size) + "; the limit is " + bytes_text(limits.max_bytes) +
                      " (raise it with the environment variable VISACCESS_MAX_MESH_BYTES)");
    if (looks_like_ply(path)) detail::screen_ply_mesh(path, size, limits);
    else if (lower_extension(path) == ".stl") detail::screen_stl_mesh(path, size, limits);
    else if (lower_extension(path) == ".obj") detail::screen_obj_mesh(path, limits);

    const AssimpApi& ai = assimp();
    // Points and lines are dropped; everything else becomes triangles in one frame.
    const std::unique_ptr<aiPropertyStore, void (*)(aiPropertyStore*)> properties(ai.create_property_store(),
                                                                                 ai.release_property_store);
    ai.set_import_property_integer(properties.get(), AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Read and validated first, checked here, and only then post-processed: assimp's
    // triangulation asserts on a face without indices and trusts every index it is given.
    ImportedScene imported(ai, ai.import_file(path.c_str(), aiProcess_ValidateDataStructure, nullptr, properties.get()));
    const aiScene* scene = imported.get();
    if (!scene) named_at.fail("cannot read mesh '" + path.string() + "': " + shown(ai.get_error_string()));
    std::uint64_t triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!am->mVertices && am->mNumVertices) named_at.fail("mesh '" + path.string() + "' has no vertex positions");
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices == 0 || !face.mIndices) named_at.fail("mesh '" + path.string() + "' has a face without vertices");
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                if (face.mIndices[k] >= am->mNumVertices)
                    named_at.fail("mesh '" + path.string() + "' has a face naming vertex " + std::to_string(face.mIndices[k]) +
                                  " of a mesh of " + std::to_string(am->mNumVertices) + " vertices");
            if (face.mNumIndices >= 3) triangles += face.mNumIndices - 2;
        }
        if (triangles > limits.max_triangles)
            named_at.fail("mesh '" + path.string() + "' has more than " + std::to_string(limits.max_triangles) + " triangles; " +
                          detail::triangle_limit_text(limits.max_triangles));
    }
    scene = imported.post_process(aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene) named_at.fail("cannot post-process mesh '" + path.string() + "'");

    TriangleMesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v)
            mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            // Checked again after post-processing, which rewrites the faces.
            for (unsigned k = 0; k < 3; ++k)
                if (face.mIndices[k] >= am->mNumVertices)
                    named_at.fail("mesh '" + path.string() + "' has a triangle naming vertex " + std::to_string(face.mIndices[k]) +
                                  " of a mesh of " + std::to_string(am->mNumVertices) + " vertices");
            mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    for (const auto& v : mesh.vertices) {
        if (!v.allFinite()) named_at.fail("mesh '" + path.string() + "' has a non-finite vertex");
        if (v.cwiseAbs().maxCoeff() > max_coordinate)
            named_at.fail("mesh '" + path.string() + "' has a vertex at (" + std::to_string(v.x()) + ", " + std::to_string(v.y()) +
                          ", " + std::to_string(v.z()) + "), beyond " + std::to_string(static_cast<long long>(max_coordinate)) +
                          " m, the limit on every coordinate");
    }
    TriangleMesh welded = weld_vertices(mesh);
    if (welded.triangles.empty()) named_at.fail("mesh '" + path.string() + "' has no triangles with area");
    return welded;
}

TriangleMesh load_closed_mesh_file(const fs::path& path, const Field& named_at) {
    TriangleMesh mesh = load_mesh_file(path, named_at);
    if (auto defect = closed_mesh_defect(mesh))
        named_at.fail("mesh '" + path.string() + "' must be closed and outward-wound, but " + *defect);
    return mesh;
}

}  // namespace visaccess
