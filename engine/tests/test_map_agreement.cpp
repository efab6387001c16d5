// test_map_agreement SCENE [N]: the scene's accessibility map (N lattice directions,
// default 200) from the GL oracle (OSMesa) and from the ray caster, direction by direction.
// Counts must agree within the oracle-agreement tolerance (compare/tolerance.hpp), as
// `visaccess compare` asks of the analysis's queries. A verdict that differs is accepted
// only within that tolerance (a few samples: pixel centres within a hair of a silhouette
// edge, i.e. within a pixel of a surface, which the two rasterize by different rules) and
// is listed with its counts. Exit 0 when they agree, 1 when not, 77 without a GL context.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "visaccess/analysis/access_map.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: test_map_agreement SCENE [N]\n");
        return 2;
    }
    const std::size_t n = argc == 3 ? std::size_t(std::strtoul(argv[2], nullptr, 10)) : 200;
    try {
        const World world = load_scene(argv[1]);
        std::unique_ptr<Oracle> gl;
        try {
            gl = make_gl_oracle(GlBackend::osmesa);
        } catch (const ContextUnavailable& e) {
            std::printf("[skip] no osmesa context: %s\n", e.what());
            return 77;
        }
        const auto raycast = make_raycast_oracle();
        const std::vector<Vec3> directions = fibonacci_directions(n, false);
        const AccessMap a = compute_access_map(world, *gl, directions), b = compute_access_map(world, *raycast, directions);
        std::size_t verdicts = 0, beyond = 0;
        for (std::size_t i = 0; i < directions.size(); ++i) {
            const std::uint64_t x = a.directions[i].occluded_samples, y = b.directions[i].occluded_samples;
            const bool same_verdict = (x == 0) == (y == 0), counts_agree = oracle_agreement.accepts(x, y);
            if (same_verdict && counts_agree) continue;
            const Vec3& d = directions[i];
            std::printf("direction %zu (%.4f, %.4f, %.4f): gl %llu, raycast %llu (allowed %llu): %s\n", i, d.x(), d.y(), d.z(),
                        static_cast<unsigned long long>(x), static_cast<unsigned long long>(y),
                        static_cast<unsigned long long>(oracle_agreement.allowed(x, y)),
                        !counts_agree ? "COUNTS DIFFER beyond the tolerance"
                                      : "verdicts differ within the tolerance: a pixel centre on a silhouette edge");
            verdicts += !same_verdict;
            beyond += !counts_agree;
        }
        std::printf("%s: %zu directions, free %.1f %% (gl) / %.1f %% (raycast); %zu verdict(s) differ within the "
                    "tolerance, %zu count(s) beyond it\n",
                    world.name.c_str(), directions.size(), 100 * a.free_fraction(), 100 * b.free_fraction(), verdicts, beyond);
        return beyond ? 1 : 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", argv[1], e.what());
        return 1;
    }
}
