#pragma once
// A mesh's parts for tests that look at a gripper's fingers and palm: its connected
// components by shared vertices, each as its vertex indices, ordered by their lowest index.
#include <cstdint>
#include <map>
#include <numeric>
#include <vector>

#include "visaccess/core/mesh.hpp"

namespace visaccess::test {

inline std::vector<std::vector<std::uint32_t>> mesh_parts(const TriangleMesh& m) {
    std::vector<std::uint32_t> parent(m.vertices.size());
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& t : m.triangles) {
        parent[find(t[1])] = find(t[0]);
        parent[find(t[2])] = find(t[0]);
    }
    std::map<std::uint32_t, std::vector<std::uint32_t>> by_root;
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v) by_root[find(v)].push_back(v);
    std::vector<std::vector<std::uint32_t>> out;
    for (auto& [root, vs] : by_root) out.push_back(std::move(vs));
    return out;
}

}  // namespace visaccess::test
