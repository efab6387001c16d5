// Every oracle against one table of cases with sample counts worked out by hand, as
// piglit's occlusion_query test: "samples = N, expected = M".
//
// The grid: workspace [0, 0.1]^3 m at 1 mm, looking down (-z): pixel (i, j) has its centre
// at x = (i + 0.5) mm, y = (j + 0.5) mm. The body is a 20 x 30 x 10 mm box at
// x 40-60, y 35-65, z 20-30 mm: its footprint holds 600 pixel centres, its one back face
// (the bottom, z = 20 mm) one layer per pixel.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

using namespace visaccess;

namespace {

constexpr double mm = 0.001;

TriangleMesh box_mm(Vec3 lo, Vec3 hi) { return make_box((hi - lo) * mm, 0.5 * (lo + hi) * mm); }

// The body every case queries unless it says otherwise.
const TriangleMesh the_body = box_mm({40, 35, 20}, {60, 65, 30});
// Samples: pixels of the body's footprint (x 40-60 mm, y 35-65 mm), one back-face layer each.
constexpr std::uint64_t footprint = 20 * 30;

struct Case {
    const char* name;
    std::vector<TriangleMesh> environment = {};  // prepared
    std::vector<TriangleMesh> added = {};        // add_to_environment after prepare
    TriangleMesh body = the_body;
    double tolerance = 0.5 * mm;
    std::optional<double> sphere_radius = {};  // around the body's centre
    double workspace_top = 100 * mm;
    std::uint64_t expected;
};

std::vector<Case> cases() {
    TriangleMesh two_layers = the_body;
    two_layers.append(box_mm({40, 35, 40}, {60, 65, 50}));
    const TriangleMesh plate_above = box_mm({10, 10, 80}, {90, 90, 82});
    const TriangleMesh surface_inside = box_mm({10, 10, 19}, {90, 90, 20.2});  // 0.2 mm into the body's bottom
    return {
        {.name = "plate above: whole footprint occluded", .environment = {plate_above}, .expected = footprint},
        {.name = "plate below: nothing in front", .environment = {box_mm({10, 10, 5}, {90, 90, 7})}, .expected = 0},
        {.name = "plate over half the body (x < 50 mm)", .environment = {box_mm({10, 10, 80}, {50, 90, 82})},
         .expected = 10 * 30},
        {.name = "surface 0.2 mm inside, tolerance 0.5 mm: contact", .environment = {surface_inside}, .expected = 0},
        {.name = "surface 0.2 mm inside, tolerance 0.1 mm: occluded", .environment = {surface_inside},
         .tolerance = 0.1 * mm, .expected = footprint},
        {.name = "plate outside the workspace (top at 70 mm): clipped", .environment = {plate_above},
         .workspace_top = 70 * mm, .expected = 0},
        {.name = "plate outside the locality sphere (r = 40 mm): clipped", .environment = {plate_above},
         .sphere_radius = 40 * mm, .expected = 0},
        {.name = "plate inside the locality sphere (r = 60 mm): kept", .environment = {plate_above},
         .sphere_radius = 60 * mm, .expected = footprint},
        {.name = "non-convex body, plate above: two back-face layers", .environment = {plate_above}, .body = two_layers,
         .expected = 2 * footprint},
        {.name = "plate between the layers: only the lower one", .environment = {box_mm({10, 10, 34}, {90, 90, 36})},
         .body = two_layers, .expected = footprint},
        // Pixel centres at x = 49.5 and 50.5 mm lie under the rod: two columns of 30 rows.
        {.name = "rod 1.5 pixels wide over x 49.3-50.8 mm: two columns", .environment = {box_mm({49.3, 0, 80}, {50.8, 100, 81})},
         .expected = 2 * 30},
        {.name = "rod 0.6 pixel wide between centres: missed (no conservative raster)",
         .environment = {box_mm({49.6, 0, 80}, {50.2, 100, 81})}, .expected = 0},
        {.name = "added to the environment after prepare", .added = {plate_above}, .expected = footprint},
        {.name = "open environment mesh seen from behind (a single triangle)",
         .environment = {[] {
             TriangleMesh t;
             t.vertices = {{0, 0, 0.09}, {0, 0.2, 0.09}, {0.2, 0, 0.09}};  // facing down: seen from its back
             t.triangles = {{0, 1, 2}};
             return t;
         }()},
         .expected = footprint},
    };
}

// The same grid with the conservative rule (oracle/conservative_rule.hpp): a triangle counts
// at every pixel whose square (grown by 1/256 pixel) it overlaps. The body's bottom is two
// triangles split along its diagonal from (40, 35) to (60, 65) mm, y = 35 + 1.5 (x - 40):
// T1 above it, T2 below. In column 49 (x in [49, 50]) the diagonal runs from y = 48.5 to 50:
// T1 touches rows 48-65 (18), T2 rows 34-50 (17); in column 50 (y 50 to 51.5) T1 rows 49-65
// (17), T2 rows 34-51 (18): 70 samples for an obstacle over those two columns. In column 60
// (x in [60, 61], the body's edge x = 60 on its left side) T2 touches rows 34-65 (32), T1
// only its corner's rows 64-65 (2): 34.
std::vector<Case> conservative_cases() {
    constexpr std::uint64_t columns_49_and_50 = (18 + 17) + (17 + 18);
    constexpr std::uint64_t column_60 = 32 + 2;
    const TriangleMesh thin_rod = box_mm({49.6, 0, 80}, {50.2, 100, 81});  // 0.6 pixel, between centres
    return {
        {.name = "conservative: rod 0.6 pixel wide between centres: both columns", .environment = {thin_rod},
         .expected = columns_49_and_50},
        {.name = "conservative: rod 1.5 pixels wide over x 49.3-50.8 mm: the same columns",
         .environment = {box_mm({49.3, 0, 80}, {50.8, 100, 81})}, .expected = columns_49_and_50},
        {.name = "conservative: rod 0.4 mm beside the body (x 60.4-61): blocked within a pixel",
         .environment = {box_mm({60.4, 0, 80}, {61, 100, 81})}, .expected = column_60},
        {.name = "conservative: rod 1.4 mm beside the body (x 61.4-62): free", .environment = {box_mm({61.4, 0, 80}, {62, 100, 81})},
         .expected = 0},
        {.name = "conservative: surface 0.2 mm inside, tolerance 0.5 mm: flat contact",
         .environment = {box_mm({10, 10, 19}, {90, 90, 20.2})}, .expected = 0},
        {.name = "conservative: plate below: nothing in front", .environment = {box_mm({10, 10, 5}, {90, 90, 7})}, .expected = 0},
        {.name = "conservative: rod outside the workspace (top at 70 mm): clipped", .environment = {thin_rod},
         .workspace_top = 70 * mm, .expected = 0},
        // The rod lies 55 mm and more from the body's centre (50, 50, 25): within 60 mm for
        // |y - 50| <= 24 mm, over every row of the body.
        {.name = "conservative: rod outside the locality sphere (r = 40 mm): cut", .environment = {thin_rod},
         .sphere_radius = 40 * mm, .expected = 0},
        {.name = "conservative: rod crossing the locality sphere (r = 60 mm): kept", .environment = {thin_rod},
         .sphere_radius = 60 * mm, .expected = columns_49_and_50},
        {.name = "conservative: rod added after prepare", .added = {thin_rod}, .expected = columns_49_and_50},
    };
}

using Factory = std::function<std::unique_ptr<Oracle>()>;

void run_cases(const char* oracle_name, const Factory& make) {
    std::unique_ptr<Oracle> oracle = make();
    std::vector<Case> all = cases();
    const std::size_t plain = all.size();
    for (Case& c : conservative_cases()) all.push_back(std::move(c));
    for (std::size_t k = 0; k < all.size(); ++k) {
        const Case& c = all[k];
        oracle->set_conservative(k >= plain);
        AlignedBox ws;
        ws.min = Vec3::Zero();
        ws.max = Vec3(0.1, 0.1, c.workspace_top);
        const View view(-Vec3::UnitZ(), ws, mm, 0.05);
        Environment env;
        env.clip.workspace = ws;
        if (c.sphere_radius) {
            env.clip.sphere_centre = c.body.bounds().centre();
            env.clip.sphere_radius = *c.sphere_radius;
        }
        for (const auto& m : c.environment) env.meshes.push_back(&m);
        oracle->prepare(view, env, c.tolerance);
        for (const auto& m : c.added) oracle->add_to_environment(m);
        QueryPicture picture;
        const std::uint64_t n = oracle->occluded_samples(c.body, Pose::Identity(), &picture);
        std::printf("  %-8s %-70s samples = %llu, expected = %llu\n", oracle_name, c.name,
                    static_cast<unsigned long long>(n), static_cast<unsigned long long>(c.expected));
        CHECK_EQ(n, c.expected);
        std::uint64_t per_pixel = 0;
        for (auto v : picture.occluded) per_pixel += v;
        CHECK_EQ(per_pixel, n);  // the picture shows exactly what was counted
    }
}

// One oracle serves one world after another: a mesh built where a freed one was (the same
// address) must not get the freed one's cached buffers.
void run_reuse(const char* oracle_name, const Factory& make) {
    std::unique_ptr<Oracle> oracle = make();
    AlignedBox ws;
    ws.min = Vec3::Zero();
    ws.max = Vec3(0.1, 0.1, 0.1);
    const View view(-Vec3::UnitZ(), ws, mm, 0.05);
    std::optional<TriangleMesh> plate, body;  // same storage, new contents
    const auto count = [&] {
        Environment env;
        env.clip.workspace = ws;
        env.meshes = {&*plate};
        oracle->prepare(view, env, 0.5 * mm);
        return oracle->occluded_samples(*body, Pose::Identity());
    };
    plate.emplace(box_mm({10, 10, 80}, {90, 90, 82}));
    body.emplace(the_body);
    CHECK_EQ(count(), footprint);
    plate.emplace(box_mm({10, 10, 80}, {50, 90, 82}));  // covers half the body now (x < 50 mm)
    body.emplace(box_mm({40, 35, 20}, {60, 45, 30}));   // and the body is a third as deep (y 35-45 mm)
    const std::uint64_t n = count();
    constexpr std::uint64_t expected = 10 * 10;
    std::printf("  %-8s reused oracle, meshes rebuilt in place: samples = %llu, expected = %llu\n", oracle_name,
                static_cast<unsigned long long>(n), static_cast<unsigned long long>(expected));
    CHECK_EQ(n, expected);
}

// A machine without this GL context skips its cases (with the reason), it does not fail them.
void require_context(GlBackend b) {
    try {
        make_gl_oracle(b);
    } catch (const ContextUnavailable& e) {
        SKIP(std::string("no ") + to_string(b) + " context: " + e.what());
    }
}

}  // namespace

TEST_CASE(gl_osmesa_matches_hand_counts) {
    require_context(GlBackend::osmesa);
    run_cases("osmesa", [] { return make_gl_oracle(GlBackend::osmesa); });
    run_reuse("osmesa", [] { return make_gl_oracle(GlBackend::osmesa); });
}

// Failures are errors, never "0 samples".
TEST_CASE(gl_osmesa_failures_throw) {
    require_context(GlBackend::osmesa);
    auto oracle = make_gl_oracle(GlBackend::osmesa);
    const TriangleMesh& body = the_body;
    AlignedBox huge;  // 20 m at 1 mm: 20000 pixels per edge, beyond any GL renderbuffer here
    huge.min = Vec3::Zero();
    huge.max = Vec3(20, 20, 0.1);
    const View too_big(-Vec3::UnitZ(), huge, mm, 0.05);
    Environment env;
    env.clip.workspace = huge;
    CHECK_THROWS(OracleFailure, oracle->prepare(too_big, env, 0.0));

    AlignedBox ws;
    ws.min = Vec3::Zero();
    ws.max = Vec3(0.1, 0.1, 0.1);
    View narrowed(-Vec3::UnitZ(), ws, mm, 0.05);
    AlignedBox corner;
    corner.min = Vec3::Zero();
    corner.max = Vec3(0.01, 0.01, 0.01);
    narrowed.narrow_region(narrowed.footprint(corner));  // the body lies outside this region
    env.clip.workspace = ws;
    oracle->prepare(narrowed, env, 0.0);
    CHECK_THROWS(OracleFailure, oracle->occluded_samples(body, Pose::Identity()));
}

// A separate process from OSMesa's (ctest runs this case alone): GL entry points are global.
TEST_CASE(gl_egl_matches_hand_counts) {
    require_context(GlBackend::egl);
    run_cases("egl", [] { return make_gl_oracle(GlBackend::egl); });
    run_reuse("egl", [] { return make_gl_oracle(GlBackend::egl); });
}

TEST_CASE(raycast_matches_hand_counts) {
    run_cases("raycast", [] { return make_raycast_oracle(2); });
    run_reuse("raycast", [] { return make_raycast_oracle(2); });
}

TEST_CASE(raycast_single_thread_matches_hand_counts) {
    run_cases("raycast1", [] { return make_raycast_oracle(1); });
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
