// test_map_agreement SCENE [N] [full|fast]: the scene's accessibility map (N lattice
// directions, default 200) from the GL oracle (OSMesa) and from the ray caster, direction
// by direction, with full counts or (default) fast counts without the CPU proof: every
// direction reaches both oracles, a blocked one mostly on the 3x coarser grid (the same
// grid for both), a free one always on the fine grid, at a ninth of the ray caster's cost.
// The verdicts must agree. A verdict that differs is accepted only where the non-zero count
// lies within the oracle-agreement tolerance (compare/tolerance.hpp: a few samples, pixel
// centres within a hair of a silhouette edge, i.e. within a pixel of a surface, which the
// two rasterize by different rules); it is listed with its counts. Blocked directions whose
// counts differ beyond that tolerance are listed too, not failed: oblique views put many
// more pixel centres near edge-on and touching faces than the axis views the tolerance was
// sized on (about 1 % of a large count on touching_wall's block against its wall).
// Exit 0 when the verdicts agree, 1 when not, 77 without a GL context.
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
    if (argc < 2 || argc > 4 || (argc == 4 && std::string(argv[3]) != "full" && std::string(argv[3]) != "fast")) {
        std::fprintf(stderr, "usage: test_map_agreement SCENE [N] [full|fast]\n");
        return 2;
    }
    const std::size_t n = argc >= 3 ? std::size_t(std::strtoul(argv[2], nullptr, 10)) : 200;
    try {
        World world = load_scene(argv[1]);
        world.settings.counts = argc == 4 && std::string(argv[3]) == "full" ? Counts::full : Counts::fast;
        std::unique_ptr<Oracle> gl;
        try {
            gl = make_gl_oracle(GlBackend::osmesa);
        } catch (const ContextUnavailable& e) {
            std::printf("[skip] no osmesa context: %s\n", e.what());
            return 77;
        }
        const auto raycast = make_raycast_oracle();
        const std::vector<Vec3> directions = fibonacci_directions(n, false);
        MapOptions options;
        options.cpu_proofs = false;  // every direction asked of both oracles
        const AccessMap a = compute_access_map(world, *gl, directions, options);
        const AccessMap b = compute_access_map(world, *raycast, directions, options);
        std::size_t verdicts = 0, beyond = 0, counts = 0;
        for (std::size_t i = 0; i < directions.size(); ++i) {
            const std::uint64_t x = a.directions[i].occluded_samples, y = b.directions[i].occluded_samples;
            const bool same_verdict = (x == 0) == (y == 0), counts_agree = oracle_agreement.accepts(x, y);
            if (same_verdict && counts_agree) continue;
            const char* what = same_verdict ? "both blocked, counts differ beyond the tolerance (listed)"
                               : counts_agree ? "verdicts differ within the tolerance: a pixel centre on a silhouette edge"
                                              : "VERDICTS DIFFER beyond the tolerance";
            const Vec3& d = directions[i];
            std::printf("direction %zu (%.4f, %.4f, %.4f): gl %llu, raycast %llu (allowed %llu): %s\n", i, d.x(), d.y(), d.z(),
                        static_cast<unsigned long long>(x), static_cast<unsigned long long>(y),
                        static_cast<unsigned long long>(oracle_agreement.allowed(x, y)), what);
            verdicts += !same_verdict && counts_agree;
            beyond += !same_verdict && !counts_agree;
            counts += same_verdict;
        }
        std::printf("%s: %zu directions (%s counts), free %.1f %% (gl) / %.1f %% (raycast); %zu verdict(s) differ beyond the "
                    "tolerance, %zu within it; %zu blocked count(s) differ beyond it\n",
                    world.name.c_str(), directions.size(), world.settings.counts == Counts::fast ? "fast" : "full",
                    100 * a.free_fraction(), 100 * b.free_fraction(), beyond,
                    verdicts, counts);
        return beyond ? 1 : 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", argv[1], e.what());
        return 1;
    }
}
