#include "visaccess/world/octree.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

#include "visaccess/core/timers.hpp"

namespace visaccess {

namespace {

// OctoMap's fixed tree: 16 levels, keys 0..2^16-1 centred on 2^15.
constexpr unsigned tree_depth = 16;
constexpr double half_key_range = 32768.0;

std::string point_text(const Vec3& p) {
    std::ostringstream s;
    s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return s.str();
}

// The emission visit of formats.md: nodes in OctoMap's child order 0..7 (bit 0 x, bit 1 y,
// bit 2 z), depth first, so the output order depends only on the set of occupied leaves.
class Emitter {
public:
    Emitter(const octomap::OcTree& tree, const OctreeSettings& settings, const Vec3& target,
            const AlignedBox& workspace, std::vector<Cell>& out)
        : tree_(tree), settings_(settings), target_(target), workspace_(workspace), out_(out) {}

    // `node` is null for a virtual child of a pruned node: it is occupied, and childless too.
    void visit(const octomap::OcTreeNode* node, const octomap::OcTreeKey& key, unsigned depth) {
        if (node != nullptr && !tree_.isNodeOccupied(node)) return;  // inner occupancy is the max of its children
        const double edge = tree_.getNodeSize(depth);  // resolution * 2^(16 - depth), exact
        const Vec3 centre(tree_.keyToCoord(key[0], depth), tree_.keyToCoord(key[1], depth),
                          tree_.keyToCoord(key[2], depth));
        const double h = 0.5 * edge;
        // Strictly disjoint from the workspace: so is every cell inside it.
        if ((centre.array() + h < workspace_.min.array()).any() || (centre.array() - h > workspace_.max.array()).any())
            return;
        const std::size_t level = level_of((centre - target_).norm());
        // The relative slack only absorbs a `cell` written in decimal that is a hair below
        // resolution * 2^k; a valid cell is that product exactly.
        const double allowed = settings_.levels.empty() ? settings_.resolution : settings_.levels[level].cell;
        if (depth == tree_depth || edge <= allowed * (1.0 + 1e-9)) {
            out_.push_back({centre, edge, static_cast<std::uint8_t>(level)});
            return;
        }
        const auto offset = static_cast<octomap::key_type>(1u << (tree_depth - 1)) >> (depth + 1);
        const bool real_children = node != nullptr && tree_.nodeHasChildren(node);
        for (unsigned i = 0; i < 8; ++i) {
            octomap::OcTreeKey child_key;
            octomap::computeChildKey(i, static_cast<octomap::key_type>(offset), key, child_key);
            if (!real_children) {
                visit(nullptr, child_key, depth + 1);  // a pruned node stands for 8 equal children
            } else if (tree_.nodeChildExists(node, i)) {
                visit(tree_.getNodeChild(node, i), child_key, depth + 1);
            }
        }
    }

private:
    // The first level whose `within` reaches the distance (distance <= within: a distance
    // exactly at a boundary belongs to the nearer, finer level); else the last.
    std::size_t level_of(double distance) const {
        const auto& levels = settings_.levels;
        for (std::size_t i = 0; i < levels.size(); ++i)
            if (!levels[i].within || distance <= *levels[i].within) return i;
        return levels.empty() ? 0 : levels.size() - 1;
    }

    const octomap::OcTree& tree_;
    const OctreeSettings& settings_;
    Vec3 target_;
    AlignedBox workspace_;
    std::vector<Cell>& out_;
};

// A key's Morton code: bit 3b + a is bit b of axis a's key, so codes sort as OctoMap's child
// index (bit 0 x, bit 1 y, bit 2 z) orders a depth-first visit.
std::uint64_t spread16(std::uint64_t v) {
    v &= 0xffffull;
    v = (v | (v << 16)) & 0x0000ff0000ffull;
    v = (v | (v << 8)) & 0x00f00f00f00full;
    v = (v | (v << 4)) & 0x0c30c30c30c3ull;
    v = (v | (v << 2)) & 0x249249249249ull;
    return v;
}

octomap::key_type unmorton(std::uint64_t v) {
    v &= 0x249249249249ull;
    v = (v | (v >> 2)) & 0x0c30c30c30c3ull;
    v = (v | (v >> 4)) & 0x00f00f00f00full;
    v = (v | (v >> 8)) & 0x0000ff0000ffull;
    v = (v | (v >> 16)) & 0xffffull;
    return static_cast<octomap::key_type>(v);
}

std::uint64_t morton(const octomap::OcTreeKey& key) {
    return spread16(key[0]) | (spread16(key[1]) << 1) | (spread16(key[2]) << 2);
}

// LSD radix sort of 48-bit codes, 6 byte-wide passes (all histograms in one read).
void radix_sort_48(std::vector<std::uint64_t>& codes) {
    std::vector<std::uint64_t> tmp(codes.size());
    std::size_t count[6][256] = {};
    for (const std::uint64_t c : codes)
        for (int pass = 0; pass < 6; ++pass) ++count[pass][(c >> (8 * pass)) & 0xff];
    for (int pass = 0; pass < 6; ++pass) {
        std::size_t start = 0;
        for (std::size_t& n : count[pass]) {
            const std::size_t here = n;
            n = start;
            start += here;
        }
        for (const std::uint64_t c : codes) tmp[count[pass][(c >> (8 * pass)) & 0xff]++] = c;
        codes.swap(tmp);
    }
}

}  // namespace

std::uint64_t cells_fingerprint(const std::vector<Cell>& cells) {
    // FNV-1a over 32-bit words with the final avalanche, as core's mesh fingerprint.
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i + 4 <= n; i += 4) {
            std::uint32_t w;
            std::memcpy(&w, p + i, 4);
            h = (h ^ w) * 1099511628211ull;
        }
    };
    const std::uint64_t count = cells.size();
    mix(&count, sizeof count);
    for (const Cell& c : cells) {
        const double words[4] = {c.centre.x(), c.centre.y(), c.centre.z(), c.edge};
        mix(words, sizeof words);
        const std::uint32_t level = c.level;
        mix(&level, sizeof level);
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

std::optional<std::string> octree_range_defect(const std::vector<Vec3>& points_world, double resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution)) {
        std::ostringstream s;
        s << "the octree resolution must be a positive number of metres, got " << resolution;
        return s.str();
    }
    const double limit = resolution * half_key_range;
    octomap::OcTree tree(resolution);
    for (std::size_t i = 0; i < points_world.size(); ++i) {
        const Vec3& p = points_world[i];
        octomap::OcTreeKey key;
        // The finiteness and magnitude test first: OctoMap casts floor(coordinate / resolution)
        // to int, undefined far beyond the range.
        const bool ok = p.allFinite() && p.cwiseAbs().maxCoeff() <= 2.0 * limit &&
                        tree.coordToKeyChecked(p.x(), p.y(), p.z(), key);
        if (!ok) {
            std::ostringstream s;
            s << "point " << i << " " << point_text(p) << " is outside the octree's range at resolution "
              << resolution << " m: every coordinate must lie in [-" << limit << ", " << limit << ") m";
            return s.str();
        }
    }
    return std::nullopt;
}

// Registered where they happen (core/timers.hpp).
static Stage octree_stage("world.octree");
static Counter cells_emitted("octree.cells_emitted");

std::vector<std::size_t> CellSet::count_per_level(std::size_t levels) const {
    if (per_level.size() == levels && std::accumulate(per_level.begin(), per_level.end(), std::size_t{0}) == cells.size())
        return per_level;
    std::vector<std::size_t> n(levels, 0);
    for (const Cell& c : cells) ++n[c.level];
    return n;
}

CellSet build_octree_cells(const std::vector<Vec3>& points_world, const OctreeSettings& settings,
                           const Vec3& target_centre, const AlignedBox& workspace) {
    const Stage::Scope timed(octree_stage);
    CellSet out;
    out.points = points_world.size();
    octomap::OcTree tree(settings.resolution);
    // Each distinct leaf once, in Morton order (the visit's order): consecutive insertions
    // share their path from the root and nodes are allocated in tree order, which makes the
    // insertion, the inner update and the tree's destruction cache-friendly (several times
    // faster than the points' own order on 300k points).
    std::vector<std::uint64_t> codes;
    codes.reserve(points_world.size());
    const double limit = 2.0 * settings.resolution * half_key_range;  // keeps OctoMap's int cast defined
    for (const Vec3& p : points_world) {
        octomap::OcTreeKey key;
        if (p.allFinite() && p.cwiseAbs().maxCoeff() <= limit && tree.coordToKeyChecked(p.x(), p.y(), p.z(), key))
            codes.push_back(morton(key));
    }
    radix_sort_48(codes);
    codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
    out.leaves = codes.size();
    // Every leaf gets the same value (the clamping maximum), so 8 full siblings are equal,
    // as pruning needs.
    const float occupied = tree.getClampingThresMaxLog();
    for (const std::uint64_t code : codes)
        tree.setNodeValue(octomap::OcTreeKey(unmorton(code), unmorton(code >> 1), unmorton(code >> 2)), occupied,
                          /*lazy_eval=*/true);
    tree.updateInnerOccupancy();
    // Collapses full blocks: fewer nodes to visit; the visit splits them back as needed.
    tree.prune();
    if (const octomap::OcTreeNode* root = tree.getRoot()) {
        const auto mid = static_cast<octomap::key_type>(1u << (tree_depth - 1));
        Emitter(tree, settings, target_centre, workspace, out.cells).visit(root, octomap::OcTreeKey(mid, mid, mid), 0);
    }
    out.per_level.assign(settings.levels.size(), 0);
    for (const Cell& c : out.cells) {
        out.bounds.extend(c.centre - Vec3::Constant(0.5 * c.edge));
        out.bounds.extend(c.centre + Vec3::Constant(0.5 * c.edge));
        ++out.per_level[c.level];
    }
    out.fingerprint = cells_fingerprint(out.cells);
    cells_emitted.add(out.cells.size());
    return out;
}

TriangleMesh cell_mesh(const Cell& cell) { return make_box(Vec3::Constant(cell.edge), cell.centre); }

}  // namespace visaccess
