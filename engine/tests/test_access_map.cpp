// Accessibility maps (analysis/access_map.hpp): the direction set, the erosion for any
// direction, the two closed-form fixtures (scenes/map_box_on_plane.yaml,
// scenes/map_box_in_well.yaml) on both oracles, and the picture.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <tuple>

#include "check.hpp"
#include "visaccess/analysis/access_map.hpp"
#include "visaccess/io/scene_loader.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"
#include "visaccess/report/drawing.hpp"
#include "visaccess/report/map_picture.hpp"
#include "visaccess/world/query_bodies.hpp"
#include "visaccess/world/side_erosion.hpp"

using namespace visaccess;

namespace {

std::string scene(const std::string& name) { return std::string(VISACCESS_SCENES) + "/" + name + ".yaml"; }

std::unique_ptr<Oracle> gl_or_skip() {
    try {
        return make_gl_oracle(GlBackend::osmesa);
    } catch (const ContextUnavailable& e) {
        SKIP(std::string("no osmesa context: ") + e.what());
    }
}

constexpr double degree = std::numbers::pi / 180;

// A closed form of the free set, over ways out w = -d.
using FreeSet = std::function<bool(const Vec3& w)>;

// Whether every direction within `angle` of w (rings at angle and angle / 2, 48 around
// each) has w's verdict: then w lies more than about `angle` from the boundary.
bool far_from_boundary(const FreeSet& free, const Vec3& w, double angle) {
    const bool v = free(w);
    const Vec3 a = std::abs(w.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 u = w.cross(a).normalized(), t = w.cross(u);
    for (const double r : {angle, angle / 2})
        for (int k = 0; k < 48; ++k) {
            const double phi = 2 * std::numbers::pi * k / 48;
            const Vec3 p = std::cos(r) * w + std::sin(r) * (std::cos(phi) * u + std::sin(phi) * t);
            if (free(p.normalized()) != v) return false;
        }
    return true;
}

// scenes/map_box_on_plane.yaml's formula (its header works it out).
bool box_on_plane_free(const Vec3& w) {
    if (w.z() >= 0) return true;
    const double s = 0.004, half = 0.03, height = 0.12, clip = 0.1;
    const double rx = half - s * std::sqrt(1 - w.x() * w.x()), ry = half - s * std::sqrt(1 - w.y() * w.y());
    const double z0 = s * std::sqrt(1 - w.z() * w.z()), z1 = height - z0;
    // The shadow's offset for height z is z * (w_x, w_y) / |w_z|: a segment from z0 to z1.
    // It meets Q = [-clip - rx, clip + rx] x [-clip - ry, clip + ry] (C minus R) where both
    // coordinates' intervals of z overlap.
    double lo = z0, hi = z1;
    const auto slab = [&](double rate, double bound) {
        // |z rate| <= bound
        if (rate == 0) return;
        hi = std::min(hi, bound / std::abs(rate));
    };
    slab(w.x() / -w.z(), clip + rx);
    slab(w.y() / -w.z(), clip + ry);
    return !(lo <= hi);
}

// scenes/map_box_in_well.yaml's formula.
bool box_in_well_free(const Vec3& w) {
    const double g = 0.04, H = 0.2;
    return w.z() > 0 && std::abs(w.x()) < g / H * w.z() && std::abs(w.y()) < g / H * w.z();
}

// The lattice, and rings of directions across the boundary where the lattice is sparse.
std::vector<Vec3> closed_form_directions(const std::vector<std::pair<double, double>>& bands, double step) {
    std::vector<Vec3> d = fibonacci_directions(300, false);
    // Ways out at elevation e (degrees above the horizon) and 24 azimuths, for each band.
    for (const auto& [from, to] : bands)
        for (double e = from; e <= to + 1e-9; e += step)
            for (int k = 0; k < 24; ++k) {
                const double az = (k * 15 + 7.5) * degree, el = e * degree;
                d.push_back(-Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)));
            }
    return d;
}

void check_closed_form(Oracle& oracle, const std::string& name, const FreeSet& free,
                       const std::vector<Vec3>& directions, std::size_t min_checked, std::size_t min_free,
                       std::size_t min_blocked) {
    const World world = load_scene(scene(name));
    const AccessMap map = compute_access_map(world, oracle, directions);
    REQUIRE(map.directions.size() == directions.size());
    std::size_t checked = 0, free_checked = 0, wrong = 0;
    for (const MapDirection& m : map.directions) {
        const Vec3 w = -m.direction;
        if (!far_from_boundary(free, w, 0.5 * degree)) continue;
        ++checked;
        free_checked += free(w);
        if (m.retrievable != free(w)) {
            ++wrong;
            std::cerr << name << " " << oracle.name() << ": way out (" << w.transpose() << "): map "
                      << (m.retrievable ? "free" : "blocked") << " (" << m.occluded_samples << "), formula "
                      << (free(w) ? "free" : "blocked") << "\n";
        }
    }
    std::cerr << name << " " << oracle.name() << ": " << checked << " of " << map.directions.size()
              << " directions checked, " << free_checked << " free\n";
    CHECK_EQ(wrong, 0u);
    CHECK(checked >= min_checked);
    CHECK(free_checked >= min_free);
    CHECK(checked - free_checked >= min_blocked);
}

// The box-on-plane band: 6 deg below the horizon to 1 deg above, every half degree.
const std::vector<std::pair<double, double>> plane_bands{{-6.0, 1.0}};
// The well's cone edge: 72 to 82 deg above the horizon, every degree (atan(5) = 78.7 along
// the axes, 74.2 toward the corners).
const std::vector<std::pair<double, double>> well_bands{{72.0, 82.0}};

}  // namespace

TEST_CASE(fibonacci_lattice_is_formats_md_s) {
    const std::vector<Vec3> d = fibonacci_directions(1000, false);
    REQUIRE(d.size() == 1000u);
    for (std::size_t k = 0; k < d.size(); ++k) {
        CHECK_NEAR(d[k].norm(), 1.0, 1e-12);
        CHECK_NEAR(d[k].z(), 1.0 - (2.0 * double(k) + 1.0) / 1000.0, 1e-12);
    }
    // Azimuth of direction 1: one golden angle (2.39996 rad).
    CHECK_NEAR(std::atan2(d[1].y(), d[1].x()), std::numbers::pi * (3 - std::sqrt(5.0)) - 0.0, 1e-12);
    // The hemisphere keeps z <= 0: half of them, in lattice order.
    const std::vector<Vec3> h = fibonacci_directions(1000, true);
    CHECK_EQ(h.size(), 500u);
    CHECK_NEAR(h.front().z(), 1.0 - 1001.0 / 1000.0, 1e-12);
    // Evenly spread: every direction's nearest neighbour within 1.2 times the mean spacing.
    const double spacing = std::sqrt(4 * std::numbers::pi / 1000.0);
    double worst = 0;
    for (std::size_t i = 0; i < d.size(); i += 7) {
        double nearest = 4;
        for (std::size_t j = 0; j < d.size(); ++j)
            if (j != i) nearest = std::min(nearest, std::acos(std::clamp(d[i].dot(d[j]), -1.0, 1.0)));
        worst = std::max(worst, nearest);
    }
    CHECK(worst < 1.2 * spacing);
    CHECK(worst > 0.5 * spacing);
}

TEST_CASE(erosion_along_any_direction_is_the_accesss_own) {
    // touching_wall_side_tolerance erodes by 2 mm: object_along(d) of a stored direction is
    // that access's eroded mesh, vertex for vertex; and any direction's SideErosion equals
    // side_erosion_offsets to the last bit.
    const World world = load_scene(scene("touching_wall_side_tolerance"));
    QueryBodies bodies(world);
    REQUIRE(bodies.erodes());
    for (const AccessInstance& a : world.target_object().access) {
        const auto along = bodies.object_along(a.direction);
        const TriangleMesh& own = bodies.object(a);
        REQUIRE(along->vertices.size() == own.vertices.size());
        for (std::size_t v = 0; v < own.vertices.size(); ++v) CHECK(along->vertices[v] == own.vertices[v]);
    }
    const TriangleMesh& mesh = world.target_object().local;
    const SideErosion erosion(mesh);
    for (const Vec3& d : fibonacci_directions(40, false)) {
        const std::vector<Vec3> a = erosion.offsets(d), b = side_erosion_offsets(mesh, d);
        for (std::size_t v = 0; v < a.size(); ++v) CHECK(a[v] == b[v]);
    }
    // A box eroded across d: its x faces move by s sqrt(1 - d_x^2) (the header's rule).
    const Vec3 d = Vec3(1, 2, 3).normalized();
    const TriangleMesh e = erosion.eroded(d, 0.002);
    CHECK_NEAR(e.bounds().max.x(), mesh.bounds().max.x() - 0.002 * std::sqrt(1 - d.x() * d.x()), 1e-12);
    CHECK_NEAR(e.bounds().min.z(), mesh.bounds().min.z() + 0.002 * std::sqrt(1 - d.z() * d.z()), 1e-12);
}

TEST_CASE(map_views_keep_the_analysis_pixel_centres) {
    // A map view is the analysis's grid cut to the target's footprint: pixel (i, j) of it is
    // pixel (x0 + i, y0 + j) of the full grid, to a nanometre.
    const World world = load_scene(scene("paper_cereal_box"));
    const Vec3 d = Vec3(0.3, -0.5, -0.8).normalized();
    View full(d, world.workspace, world.settings.resolution, 0.5);
    const View map = map_view(world, d);
    const AlignedBox box = world.target_object().local.bounds();
    full.narrow_region(full.footprint(box, world.target_object().pose));
    const PixelRect r = full.region();
    CHECK_EQ(map.width(), r.width());
    CHECK_EQ(map.height(), r.height());
    CHECK(map.region() == map.full());
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{17, 5}, std::pair{r.width() - 1, r.height() - 1}}) {
        const Vec3 a = map.pixel_ray_origin(i, j), b = full.pixel_ray_origin(r.x0 + i, r.y0 + j);
        // The two views' near planes differ (their depth margins): compare across the view.
        const Vec3 diff = a - b;
        CHECK((diff - diff.dot(d) * d).norm() < 1e-9);
    }
    CHECK(map.width() < full.width() / 2);
}

TEST_CASE(box_on_plane_matches_its_closed_form_on_the_ray_caster) {
    auto oracle = make_raycast_oracle();
    check_closed_form(*oracle, "map_box_on_plane", box_on_plane_free, closed_form_directions(plane_bands, 0.5), 400, 200, 100);
}

TEST_CASE(box_on_plane_matches_its_closed_form_on_gl) {
    auto oracle = gl_or_skip();
    check_closed_form(*oracle, "map_box_on_plane", box_on_plane_free, closed_form_directions(plane_bands, 0.5), 400, 200, 100);
}

TEST_CASE(box_on_plane_free_band_reaches_below_the_horizon) {
    // The formula's band (the header's 1.8 deg): free 1 deg below the horizon along +x, blocked at 4 deg.
    const auto way = [](double el) { return Vec3(std::cos(el * degree), 0, std::sin(el * degree)); };
    CHECK(box_on_plane_free(way(-1.0)));
    CHECK(!box_on_plane_free(way(-4.0)));
    auto oracle = make_raycast_oracle();
    const World world = load_scene(scene("map_box_on_plane"));
    const std::vector<Vec3> d{-way(-1.0), -way(-4.0), -way(0.0), -way(-90.0)};
    const AccessMap map = compute_access_map(world, *oracle, d);
    CHECK(map.directions[0].retrievable);
    CHECK(!map.directions[1].retrievable);
    CHECK(map.directions[2].retrievable);  // horizontal: the eroded bottom passes 4 mm above the plane
    CHECK(!map.directions[3].retrievable);
    CHECK_NEAR(map.free_fraction(), 0.5, 1e-12);
}

TEST_CASE(box_in_well_matches_its_closed_form_on_the_ray_caster) {
    // Rings every 2 degrees (GL's case has every degree): the ray caster's 0.5 mm grid costs.
    auto oracle = make_raycast_oracle();
    check_closed_form(*oracle, "map_box_in_well", box_in_well_free, closed_form_directions(well_bands, 2.0), 380, 50, 250);
}

TEST_CASE(box_in_well_matches_its_closed_form_on_gl) {
    auto oracle = gl_or_skip();
    check_closed_form(*oracle, "map_box_in_well", box_in_well_free, closed_form_directions(well_bands, 1.0), 400, 100, 300);
}

TEST_CASE(fast_counts_give_the_full_counts_verdicts) {
    // Fast counts on the paper fixture (its 0.05 cm grid: every view's region is large
    // enough for the coarse grid), without the CPU proofs: the same verdicts, most blocked
    // directions decided on the coarse grid, each of those asked once there and never on
    // the fine grid.
    auto oracle = gl_or_skip();
    World world = load_scene(scene("paper_cereal_box"));
    const std::vector<Vec3> d = fibonacci_directions(100, false);
    const AccessMap full = compute_access_map(world, *oracle, d);
    world.settings.counts = Counts::fast;
    MapOptions no_proofs;
    no_proofs.cpu_proofs = false;
    const AccessMap fast = compute_access_map(world, *oracle, d, no_proofs);
    std::size_t blocked = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        CHECK_EQ(full.directions[i].retrievable, fast.directions[i].retrievable);
        blocked += !full.directions[i].retrievable;
        if (fast.directions[i].counted == MapCount::coarse) CHECK(fast.directions[i].occluded_samples > 0u);
    }
    // Full counts prove free directions only (a blocked count is drawn whole): all 7 free
    // ones, the box's contact with its table and its sides seen within 5 degrees of
    // edge-on included (QueryProof::plane_margin).
    CHECK_EQ(full.timing.proved_free, 7u);
    CHECK_EQ(full.timing.proved_blocked, 0u);
    CHECK_EQ(full.timing.oracle_queries, 100u - full.timing.proved_free);
    CHECK(blocked > 80u);
    CHECK(fast.timing.coarse_decided > 80u);
    // Each direction asked on the probe (9x), then on the 3x grid and on the fine one only
    // while undecided: once per level reached, the fine grid only for those left.
    std::size_t fine = 0;
    for (const MapDirection& m : fast.directions) fine += m.counted == MapCount::fine;
    CHECK_EQ(fine, 100u - fast.timing.coarse_decided - fast.timing.proved_free);
    CHECK(fast.timing.oracle_queries >= 100u - fast.timing.proved_free + fine);
    CHECK(fast.timing.oracle_queries <= 300u - 2 * fast.timing.proved_free - fast.timing.coarse_decided);
    CHECK_EQ(fast.timing.environment_passes, fast.timing.oracle_queries);
    CHECK_EQ(fast.timing.proved_free + fast.timing.proved_blocked, 0u);

    // With them: most blocked directions proved blocked on the CPU, by at most their full
    // counts, the rest as above, and the same verdicts.
    const AccessMap proved = compute_access_map(world, *oracle, d);
    std::size_t proved_blocked = 0, proved_free = 0, asked = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        const MapDirection& m = proved.directions[i];
        CHECK_EQ(full.directions[i].retrievable, m.retrievable);
        if (m.counted == MapCount::proved_blocked) {
            ++proved_blocked;
            CHECK(m.occluded_samples > 0u && m.occluded_samples <= full.directions[i].occluded_samples);
        }
        if (m.counted == MapCount::proved_free) {
            ++proved_free;
            CHECK_EQ(m.occluded_samples, 0u);
        }
        asked += m.counted == MapCount::fine || m.counted == MapCount::coarse;
    }
    std::printf("  proved blocked %zu, proved free %zu, asked %zu of 100\n", proved_blocked, proved_free, asked);
    CHECK(proved_blocked > 75u);
    CHECK_EQ(proved_free, full.timing.proved_free);
    CHECK_EQ(proved_blocked, proved.timing.proved_blocked);
    CHECK_EQ(proved_free, proved.timing.proved_free);
    CHECK_EQ(asked, 100u - proved_blocked - proved_free);
    CHECK(proved.timing.environment_passes <= 3 * asked);
}

TEST_CASE(proved_free_directions_count_as_the_oracle_does_over_whole_maps) {
    // Full counts with and without the CPU proofs, count for count, over 300 directions of
    // each fixture whose target rests on a surface (the contact the free proof's planes
    // show, seen from every side): a direction proved free is one the oracle counts 0, and
    // no other count moves. The numbers proved pin how much the proof shows (by hand over
    // 600 directions of six fixtures, the real captures among them: 682 proved, none moved).
    auto oracle = gl_or_skip();
    MapOptions no_proofs;
    no_proofs.cpu_proofs = false;
    const std::vector<Vec3> d = fibonacci_directions(300, false);
    for (const auto& [name, free, proved] : {std::tuple{"paper_cereal_box", 23u, 22u}, std::tuple{"map_box_on_plane", 155u, 152u}}) {
        World world = load_scene(scene(name));
        const AccessMap with = compute_access_map(world, *oracle, d), without = compute_access_map(world, *oracle, d, no_proofs);
        std::size_t zero = 0, shown = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
            CHECK_EQ(with.directions[i].occluded_samples, without.directions[i].occluded_samples);
            zero += without.directions[i].occluded_samples == 0;
            shown += with.directions[i].counted == MapCount::proved_free;
        }
        std::printf("  %s: %zu of %zu directions free, %zu proved free\n", name, zero, d.size(), shown);
        CHECK_EQ(zero, std::size_t(free));
        CHECK_EQ(shown, std::size_t(proved));
        CHECK_EQ(without.timing.proved_free, 0u);
    }
}

TEST_CASE(stored_access_agrees_with_the_nearest_direction) {
    auto oracle = make_raycast_oracle();
    World world = load_scene(scene("map_box_in_well"));
    world.settings.resolution = 0.001;
    const AnalysisResult analysis = analyse(world, *oracle);
    const AccessMap map = compute_access_map(world, *oracle, fibonacci_directions(200, false));
    const auto access = stored_access_verdicts(map, analysis);
    REQUIRE(access.size() == 1u);
    CHECK_EQ(access[0].name, std::string("-z"));
    CHECK(access[0].retrievable);
    CHECK(access[0].agrees);
    CHECK(map.directions[access[0].nearest].direction.z() < -0.99);
    CHECK(access[0].angle_deg < 8.0);
}

TEST_CASE(projection_is_equal_area_and_inverts) {
    for (const Vec3& w : fibonacci_directions(500, false)) {
        const DiscPoint p = project_way_out(w);
        const auto back = unproject_way_out(p.disc, p.x, p.y);
        REQUIRE(back.has_value());
        CHECK((*back - w).norm() < 1e-9);
        CHECK(p.x * p.x + p.y * p.y <= 1 + 1e-12);
    }
    // Equal area: the lattice's upper half spreads evenly, a quarter of the disc's area
    // (radius 1/sqrt 2) holds a quarter of its points.
    std::size_t inner = 0, upper = 0;
    for (const Vec3& w : fibonacci_directions(4000, false)) {
        const DiscPoint p = project_way_out(w);
        if (p.disc != 0) continue;
        ++upper;
        inner += p.x * p.x + p.y * p.y < 0.25;
    }
    CHECK_EQ(upper, 2000u);
    CHECK(std::abs(double(inner) / double(upper) - 0.25) < 0.01);
}

TEST_CASE(map_picture_colours_and_caption) {
    auto oracle = make_raycast_oracle();
    World world = load_scene(scene("map_box_in_well"));
    world.settings.resolution = 0.002;  // the picture, not the counts, is tested
    const AccessMap map = compute_access_map(world, *oracle, fibonacci_directions(1000, false));
    const AnalysisResult analysis = analyse(world, *oracle);
    const auto access = stored_access_verdicts(map, analysis);
    const auto caption = map_caption(map, access);
    REQUIRE(caption.size() == 3u);
    char expected[128];
    std::snprintf(expected, sizeof expected, "free %.1f %%, oracle raycast, %.0f ms, grid 2.00 mm",
                  100 * map.free_fraction(), map.timing.total_ms);
    CHECK_EQ(caption[0], std::string("map_box_in_well, target block: 1000 directions"));
    CHECK_EQ(caption[1], std::string(expected));
    CHECK_EQ(caption[2], std::string("stored access: 1 of 1 as the nearest map direction"));
    const RgbImage img = render_map_picture(map, access);
    const MapPictureLayout l = map_picture_layout(caption.size());
    REQUIRE(img.width == l.width);
    REQUIRE(img.height == l.height);
    const auto pixel = [&](int x, int y) {
        const std::size_t i = (std::size_t(y) * img.width + x) * 3;
        return Rgb{img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
    };
    // Every 4th pixel inside either disc (off the pole's marks and the stored access's
    // ring and label) has the colour of the map direction nearest its way out.
    std::size_t green = 0, red = 0, wrong = 0;
    for (int disc = 0; disc < 2; ++disc) {
        const int cx = l.cx(disc), cy = l.cy();
        for (int dy = -160; dy <= 160; dy += 4)
            for (int dx = -160; dx <= 160; dx += 4) {
                if (dx >= -30 && dx <= 5 && dy >= -5 && dy <= 22) continue;          // the pole's cross and name
                if (disc == 0 && dx >= -10 && std::abs(dy) <= 12) continue;          // the ring and its label
                const auto w = unproject_way_out(disc, dx / double(l.radius), -dy / double(l.radius));
                if (!w || dx * dx + dy * dy > 160 * 160) continue;
                std::size_t nearest = 0;
                for (std::size_t i = 0; i < map.directions.size(); ++i)
                    if ((-map.directions[i].direction).dot(*w) > (-map.directions[nearest].direction).dot(*w)) nearest = i;
                const Rgb c = pixel(cx + dx, cy + dy);
                const bool free = map.directions[nearest].retrievable;
                const bool is_green = c.r == 120 && c.g == 200 && c.b == 120, is_red = c.r == 220 && c.g == 110 && c.b == 100;
                green += is_green, red += is_red;
                wrong += free ? !is_green : !is_red;
            }
    }
    CHECK_EQ(wrong, 0u);
    CHECK(green > 20u);
    CHECK(red > 2000u);
    // The stored access's ring (black: the verdicts agree) 6 pixels right of disc 0's centre.
    const Rgb ring = pixel(l.cx(0) + 6, l.cy());
    CHECK_EQ(int(ring.r) + ring.g + ring.b, 0);
    const std::string svg = render_map_svg(map, access);
    CHECK(svg.find("-z: free") != std::string::npos);
    CHECK_EQ(std::size_t(std::count(svg.begin(), svg.end(), '\n')) > 200u, true);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
