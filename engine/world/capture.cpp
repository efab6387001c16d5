#include "visaccess/world/capture.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <utility>

#include "visaccess/core/splitmix64.hpp"
#include "visaccess/core/timers.hpp"

namespace visaccess {

namespace {

// ---------------------------------------------------------------------------------------
// Plane extraction

// Hypotheses are scored on at most this many points drawn from the cloud; the kept plane's
// inliers are then counted exactly over every point.
constexpr std::size_t score_sample = 8192;
constexpr int min_iterations = 50;
constexpr int max_iterations = 1000;
constexpr double confidence_miss = 0.001;  // 1 - 99.9 %

// Hypotheses needed so that one of them is all inliers with 99.9 % probability when a
// share w of the points are inliers: the least N with (1 - w^3)^N <= 0.001, by repeated
// multiplication (IEEE basic operations only: the same N on every platform), clamped.
int iterations_for(double share) {
    const double miss = 1.0 - share * share * share;
    double p = 1.0;
    int n = 0;
    while (p > confidence_miss && n < max_iterations) {
        p *= miss;
        ++n;
    }
    return std::clamp(n, min_iterations, max_iterations);
}

struct Sample {
    std::vector<double> x, y, z;
};

std::size_t count_within(const Sample& s, const Vec3& n, double offset, double distance) {
    std::size_t count = 0;
    const std::size_t size = s.x.size();
    for (std::size_t i = 0; i < size; ++i)
        count += std::abs(n.x() * s.x[i] + n.y() * s.y[i] + n.z() * s.z[i] - offset) <= distance;
    return count;
}

// formats.md's sign: z non-negative; where z is 0, y; where both are, x.
Vec3 canonical_sign(const Vec3& n) {
    const double key = n.z() != 0.0 ? n.z() : n.y() != 0.0 ? n.y() : n.x();
    return key < 0.0 ? Vec3(-n) : n;
}

using Point2 = std::array<std::int64_t, 2>;

// Exact in int64: coordinates are below 2^31, so each product is below 2^62.
std::int64_t orient(const Point2& o, const Point2& a, const Point2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain, counter-clockwise, collinear and repeated points dropped.
std::vector<Point2> monotone_chain(std::vector<Point2> p) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Point2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && orient(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && orient(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);  // the last point is the first
    return h;
}

struct Hull {
    std::size_t inliers = 0;
    std::vector<Vec3> polygon;  // empty when the inliers span no area
};

// The inliers (|n.p - offset| <= distance) and their convex hull projected on the plane,
// counter-clockwise about n. The projections are snapped to a grid of extent / 2^30 (about
// a nanometre on a metre-wide plane) so that every orientation test is exact integer
// arithmetic; vertices within max(0.1 um, 4 grid steps) of the line through their
// neighbours are dropped too, since a snapped straight edge may otherwise keep nanometre
// bumps. Two passes over the cloud, no copy of the inliers: 300k points stay cheap.
Hull hull_of_inliers(const std::vector<Vec3>& points, const Vec3& n, double offset, double distance) {
    Hull out;
    const Vec3 u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 v = n.cross(u);  // (u, v, n) is right-handed: counter-clockwise in (u, v) is about n
    const auto inlier = [&](const Vec3& p) { return std::abs(n.dot(p) - offset) <= distance; };
    // Pass 1: the inliers' extent on the plane, and their extremes in 8 directions.
    constexpr double dirs[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    std::array<std::array<double, 2>, 8> extremes{};
    double reach[8];
    std::fill(std::begin(reach), std::end(reach), -INFINITY);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const Vec3& p : points) {
        if (!inlier(p)) continue;
        ++out.inliers;
        const std::array<double, 2> c = {p.dot(u), p.dot(v)};
        for (int a = 0; a < 2; ++a) {
            lo[a] = std::min(lo[a], c[a]);
            hi[a] = std::max(hi[a], c[a]);
        }
        for (int k = 0; k < 8; ++k) {
            const double r = dirs[k][0] * c[0] + dirs[k][1] * c[1];
            if (r > reach[k]) {
                reach[k] = r;
                extremes[k] = c;
            }
        }
    }
    const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    if (!(extent > 0.0)) return out;
    const double step = extent / 1073741824.0;  // 2^30
    const double inverse = 1073741824.0 / extent;
    // Non-negative by construction, so truncating x + 0.5 rounds to nearest.
    const auto snap = [&](const std::array<double, 2>& c) {
        return Point2{static_cast<std::int64_t>((c[0] - lo[0]) * inverse + 0.5),
                      static_cast<std::int64_t>((c[1] - lo[1]) * inverse + 0.5)};
    };

    // Akl-Toussaint: points strictly inside the hull of some of the points (here the
    // extremes) are no hull vertices, which spares sorting nearly all of them.
    std::vector<Point2> seeds;
    for (const auto& c : extremes) seeds.push_back(snap(c));
    const std::vector<Point2> core = monotone_chain(seeds);
    std::vector<Point2> candidates = core;
    // The core's edges as (start, direction), so that each point's test is two products an
    // edge, with no index arithmetic (the test runs on every inlier: 194k on the milk capture).
    struct Edge {
        Point2 from, along;
    };
    std::vector<Edge> edges;
    if (core.size() >= 3)
        for (std::size_t k = 0; k < core.size(); ++k) {
            const Point2& to = core[(k + 1) % core.size()];
            edges.push_back({core[k], {to[0] - core[k][0], to[1] - core[k][1]}});
        }
    for (const Vec3& p : points) {
        if (!inlier(p)) continue;
        const Point2 g = snap({p.dot(u), p.dot(v)});
        bool inside = !edges.empty();
        for (const Edge& e : edges)  // orient(from, from + along, g) > 0, exactly as orient()
            if (!(e.along[0] * (g[1] - e.from[1]) - e.along[1] * (g[0] - e.from[0]) > 0)) {
                inside = false;
                break;
            }
        if (!inside) candidates.push_back(g);
    }
    std::vector<Point2> hull = monotone_chain(std::move(candidates));

    const double tolerance = std::max(1e-7 / step, 4.0);  // in grid steps
    for (bool dropped = true; dropped && hull.size() > 3;) {
        dropped = false;
        for (std::size_t k = 0; k < hull.size() && hull.size() > 3; ++k) {
            const Point2& a = hull[(k + hull.size() - 1) % hull.size()];
            const Point2& c = hull[(k + 1) % hull.size()];
            const double chord = std::hypot(static_cast<double>(c[0] - a[0]), static_cast<double>(c[1] - a[1]));
            if (static_cast<double>(orient(a, hull[k], c)) <= tolerance * chord) {
                hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(k));
                dropped = true;
                --k;
            }
        }
    }
    if (hull.size() < 3) return out;
    out.polygon.reserve(hull.size());
    for (const Point2& p : hull)
        out.polygon.push_back(offset * n + (lo[0] + static_cast<double>(p[0]) * step) * u +
                              (lo[1] + static_cast<double>(p[1]) * step) * v);
    return out;
}

// ---------------------------------------------------------------------------------------
// Object points

double squared_distance(const AlignedBox& b, const Vec3& p) {
    return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).squaredNorm();
}

bool contains(const AlignedBox& b, const Vec3& p) {
    return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

using Triangle = std::array<Vec3, 3>;

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

// Ericson, Real-Time Collision Detection 5.1.5: exact Voronoi-region test.
Vec3 closest_on_triangle(const Vec3& p, const Triangle& t) {
    const Vec3 &a = t[0], &b = t[1], &c = t[2];
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    if (ab.cross(ac).squaredNorm() <= 1e-30 * ab.squaredNorm() * ac.squaredNorm()) {
        // Degenerate (a segment or a point): the nearest of its edges.
        Vec3 best = closest_on_segment(p, a, b);
        for (const Vec3& q : {closest_on_segment(p, b, c), closest_on_segment(p, c, a)})
            if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
        return best;
    }
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// A bounding-volume hierarchy over one mesh's triangles (median splits, leaves of <= 4).
class TriangleBvh {
public:
    explicit TriangleBvh(const TriangleMesh& mesh) {
        tris_.reserve(mesh.triangles.size());
        for (const auto& t : mesh.triangles)
            tris_.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
        if (tris_.empty()) return;
        nodes_.emplace_back();
        fill(0, 0, static_cast<std::uint32_t>(tris_.size()));
    }

    // Whether some triangle is within sqrt(r2) of p.
    bool within(const Vec3& p, double r2) const {
        if (nodes_.empty()) return false;
        std::uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            if (squared_distance(node.box, p) > r2) continue;
            if (node.count > 0) {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                    if ((closest_on_triangle(p, tris_[i]) - p).squaredNorm() <= r2) return true;
            } else {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
            }
        }
        return false;
    }

    // Crossings of the ray p + t d (t > 0) with the surface; nullopt when the ray passes
    // within rounding of an edge, a vertex or a face's plane, where a count may be off.
    std::optional<std::size_t> crossings(const Vec3& p, const Vec3& d) const {
        if (nodes_.empty()) return 0;
        const Vec3 inv = d.cwiseInverse();
        std::size_t count = 0;
        std::uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            if (!ray_meets(node.box, p, inv)) continue;
            if (node.count > 0) {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                    const Triangle& t = tris_[i];
                    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
                    const Vec3 pv = d.cross(e2);
                    const double det = e1.dot(pv);
                    const double scale = e1.norm() * e2.norm();
                    if (std::abs(det) <= 1e-12 * scale) {
                        // Parallel to the face: it only matters when the ray lies in its plane.
                        if (std::abs((p - t[0]).dot(e1.cross(e2))) <= 1e-12 * scale * (p - t[0]).norm() + 1e-300)
                            return std::nullopt;
                        continue;
                    }
                    const Vec3 s = p - t[0];
                    const double a = s.dot(pv) / det;
                    const Vec3 qv = s.cross(e1);
                    const double b = d.dot(qv) / det;
                    constexpr double eps = 1e-9;
                    if (a < -eps || b < -eps || a + b > 1.0 + eps) continue;
                    const double dist = e2.dot(qv) / det;
                    if (dist < 0.0) continue;
                    if (a < eps || b < eps || a + b > 1.0 - eps || dist <= 1e-12) return std::nullopt;
                    ++count;
                }
            } else {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
            }
        }
        return count;
    }

    // Parity of the crossings along a few fixed directions, none along an axis or in a
    // coordinate plane (boxes and extruded shapes have edges there); the first ray that
    // passes clear of every edge decides. Were all of them ambiguous, the majority does.
    bool inside(const Vec3& p) const {
        static const Vec3 dirs[5] = {Vec3(0.5773, 0.6188, 0.5327).normalized(), Vec3(-0.7071, 0.3127, 0.6342).normalized(),
                                     Vec3(0.2113, -0.8165, 0.5376).normalized(), Vec3(-0.4142, -0.5559, -0.7208).normalized(),
                                     Vec3(0.8090, 0.1324, -0.5727).normalized()};
        int odd = 0;
        for (const Vec3& d : dirs) {
            if (const auto n = crossings(p, d)) return *n % 2 == 1;
            odd += static_cast<int>(crossings_loose(p, d) % 2);
        }
        return 2 * odd > 5;
    }

    AlignedBox bounds() const { return nodes_.empty() ? AlignedBox{} : nodes_[0].box; }

private:
    struct Node {
        AlignedBox box;
        std::uint32_t first = 0;  // leaf: first triangle; inner: left child (right is first + 1)
        std::uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
    };

    static bool ray_meets(const AlignedBox& b, const Vec3& p, const Vec3& inv) {
        double t0 = 0.0, t1 = INFINITY;
        for (int a = 0; a < 3; ++a) {
            double lo = (b.min[a] - p[a]) * inv[a], hi = (b.max[a] - p[a]) * inv[a];
            if (lo > hi) std::swap(lo, hi);
            t0 = std::max(t0, lo);
            t1 = std::min(t1, hi);
        }
        return t0 <= t1 * (1.0 + 1e-12) + 1e-12;  // slack: never miss a box the ray grazes
    }

    // Crossings counting every hit, ties included (used only when every ray is ambiguous).
    std::size_t crossings_loose(const Vec3& p, const Vec3& d) const {
        std::size_t count = 0;
        for (const Triangle& t : tris_) {
            const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
            const Vec3 pv = d.cross(e2);
            const double det = e1.dot(pv);
            if (det == 0.0) continue;
            const Vec3 s = p - t[0];
            const double a = s.dot(pv) / det;
            const Vec3 qv = s.cross(e1);
            const double b = d.dot(qv) / det;
            if (a >= 0 && b >= 0 && a + b <= 1 && e2.dot(qv) / det > 0) ++count;
        }
        return count;
    }

    // Builds the subtree over [first, end) into the already allocated node `at`.
    void fill(std::uint32_t at, std::uint32_t first, std::uint32_t end) {
        AlignedBox box, centres;
        for (std::uint32_t i = first; i < end; ++i) {
            for (const Vec3& v : tris_[i]) box.extend(v);
            centres.extend((tris_[i][0] + tris_[i][1] + tris_[i][2]) / 3.0);
        }
        nodes_[at].box = box;
        if (end - first <= 4) {
            nodes_[at].first = first;
            nodes_[at].count = end - first;
            return;
        }
        int axis = 0;
        (centres.max - centres.min).maxCoeff(&axis);
        const std::uint32_t mid = first + (end - first) / 2;
        std::nth_element(tris_.begin() + first, tris_.begin() + mid, tris_.begin() + end,
                         [axis](const Triangle& x, const Triangle& y) {
                             return x[0][axis] + x[1][axis] + x[2][axis] < y[0][axis] + y[1][axis] + y[2][axis];
                         });
        // Children are allocated together so the right one is always left + 1.
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        nodes_.emplace_back();
        fill(left, first, mid);
        fill(left + 1, mid, end);
        nodes_[at].first = left;
        nodes_[at].count = 0;
    }

    std::vector<Triangle> tris_;
    std::vector<Node> nodes_;
};

}  // namespace

// Registered where it happens (core/timers.hpp).
static Stage planes_stage("world.planes");

std::vector<ExtractedPlane> extract_planes(std::vector<Vec3>& points, const PlaneExtractionSettings& settings) {
    const Stage::Scope timed(planes_stage);
    std::vector<ExtractedPlane> planes;
    const std::size_t needed = std::max<std::size_t>(settings.min_points, 3);
    for (int index = 0; index < settings.max; ++index) {
        const std::size_t n = points.size();
        if (n < needed) break;
        SplitMix64 rng{settings.seed ^ (0xd1b54a32d192ed03ull * static_cast<std::uint64_t>(index + 1))};

        // The scoring sample: every point of a small cloud, else a uniform draw.
        Sample sample;
        const std::size_t m = std::min(n, score_sample);
        sample.x.resize(m);
        sample.y.resize(m);
        sample.z.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const Vec3& p = points[n <= score_sample ? i : rng.below(n)];
            sample.x[i] = p.x();
            sample.y[i] = p.y();
            sample.z[i] = p.z();
        }

        // RANSAC: the hypothesis with the most sampled inliers, the first of equals.
        Vec3 best_normal = Vec3::Zero(), best_anchor = Vec3::Zero();
        double best_offset = 0.0;
        std::size_t best_count = 0;
        int limit = settings.iterations > 0 ? settings.iterations : max_iterations;
        for (int it = 0; it < limit; ++it) {
            const std::size_t i0 = rng.below(n);
            std::size_t i1 = rng.below(n), i2 = rng.below(n);
            while (i1 == i0) i1 = rng.below(n);
            while (i2 == i0 || i2 == i1) i2 = rng.below(n);
            const Vec3 e1 = points[i1] - points[i0], e2 = points[i2] - points[i0];
            const Vec3 cross = e1.cross(e2);
            const double len = cross.norm();
            if (!(len > 1e-12 * e1.norm() * e2.norm())) continue;  // collinear: a spent hypothesis
            const Vec3 normal = cross / len;
            const double offset = normal.dot(points[i0]);
            const std::size_t count = count_within(sample, normal, offset, settings.distance);
            if (count > best_count) {
                best_count = count;
                best_normal = normal;
                best_offset = offset;
                best_anchor = points[i0];
                if (settings.iterations <= 0)
                    limit = iterations_for(static_cast<double>(count) / static_cast<double>(m));
            }
        }
        if (best_count == 0) break;

        // Least squares on the hypothesis's inliers over the whole cloud: the plane through
        // their centroid normal to the direction of least variance. One pass, the moments
        // taken about a point of the hypothesis (near the data, so no cancellation to speak of).
        Vec3 first = Vec3::Zero();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
        std::size_t count = 0;
        for (const Vec3& p : points)
            if (std::abs(best_normal.dot(p) - best_offset) <= settings.distance) {
                const Vec3 q = p - best_anchor;
                first += q;
                second.noalias() += q * q.transpose();
                ++count;
            }
        if (count < 3) break;
        const Vec3 mean = first / static_cast<double>(count);
        const Eigen::Matrix3d cov = second - static_cast<double>(count) * mean * mean.transpose();
        const Vec3 centroid = best_anchor + mean;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
        // Toward the sensor (formats.md): a plane seen from above points up, a wall seen from
        // its front points at the sensor, however its fit tilts. A plane through the sensor's
        // origin (it sees the plane edge-on: no real capture) keeps the old fixed sign.
        Vec3 normal = canonical_sign(eigen.eigenvectors().col(0).normalized());
        const double side = normal.dot(settings.sensor - centroid);
        if (std::abs(side) > 1e-9) normal = side > 0 ? normal : Vec3(-normal);
        const double offset = normal.dot(centroid);

        // The refined plane's inliers, exact over every point, and their hull.
        Hull hull = hull_of_inliers(points, normal, offset, settings.distance);
        if (hull.inliers < needed) break;
        if (hull.polygon.size() < 3) break;  // the inliers have no area: no plane there
        planes.push_back({normal, offset, hull.inliers, std::move(hull.polygon)});
        const auto inlier = [&](const Vec3& p) { return std::abs(normal.dot(p) - offset) <= settings.distance; };
        points.erase(std::remove_if(points.begin(), points.end(), inlier), points.end());  // stable
    }
    return planes;
}

std::size_t remove_object_points(std::vector<Vec3>& points, const std::vector<const TriangleMesh*>& objects_world,
                                 double margin) {
    const double r = std::max(margin, 0.0);
    std::vector<char> gone(points.size(), 0);
    for (const TriangleMesh* mesh : objects_world) {
        if (mesh == nullptr || mesh->triangles.empty()) continue;
        const TriangleBvh bvh(*mesh);
        AlignedBox grown = bvh.bounds();
        grown.min -= Vec3::Constant(r);
        grown.max += Vec3::Constant(r);
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (gone[i] || !contains(grown, points[i])) continue;
            if (bvh.within(points[i], r * r) || bvh.inside(points[i])) gone[i] = 1;
        }
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!gone[i]) points[kept++] = points[i];
    const std::size_t removed = points.size() - kept;
    points.resize(kept);
    return removed;
}

}  // namespace visaccess
