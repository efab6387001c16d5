// Quality, clearance and the choice (paper VII-A, IX): the CPU measures, the one-pixel
// bisection, and the analysis driven by a scripted oracle whose answers are known exactly.
#include <set>

#include "visaccess/analysis/analysis.hpp"
#include "visaccess/analysis/quality.hpp"
#include "check.hpp"

using namespace visaccess;

namespace {

// Gripper queries: free when the gripper's origin is at least `free_z` high (the approach is
// -z, so a stand-off raises it) and the body is at most `free_width` wide along world x.
// Object queries: always free. Remembers every gripper query.
class ScriptedOracle final : public Oracle {
public:
    double free_z = 0, free_width = 1;
    const TriangleMesh* target = nullptr;  // the mesh of the object queries
    std::vector<std::pair<double, double>> asked;  // (origin z, width)
    std::string name() const override { return "scripted"; }
    void prepare(const View&, const Environment&, double) override {}
    void add_to_environment(const TriangleMesh&) override {}
    std::uint64_t occluded_samples(const TriangleMesh& body, const Pose& pose, QueryPicture*) override {
        if (&body == target) return 0;
        const AlignedBox b = body.transformed(pose).bounds();
        const double z = pose.translation().z(), width = b.max.x() - b.min.x();
        asked.emplace_back(z, width);
        return z >= free_z - 1e-12 && width <= free_width + 1e-12 ? 0 : 7;
    }
};

// The scripted oracle's answers are not the geometry's: no CPU proof may answer for it.
AnalysisOptions scripted() {
    AnalysisOptions o;
    o.cpu_proofs = false;
    return o;
}

// A 4 cm cube on z in [0, 0.04] reached from the top at two samples; a gripper of one
// 2 x 2 x 6 cm finger, closing along world x.
World cube_world() {
    World w;
    w.workspace.min = Vec3(-0.2, -0.2, -0.1);
    w.workspace.max = Vec3(0.2, 0.2, 0.3);
    w.settings.resolution = 0.001;
    Object cube;
    cube.id = "cube";
    cube.local = make_box({0.04, 0.04, 0.04});
    cube.pose = Pose(Eigen::Translation3d(0, 0, 0.02));
    cube.world = cube.local.transformed(cube.pose);
    AccessInstance top;
    top.name = "-z";
    top.direction = Vec3(0, 0, -1);
    top.samples = {{Vec3(-0.01, 0, 0.04), Vec3(1, 0, 0)}, {Vec3(0.01, 0, 0.04), Vec3(1, 0, 0)}};
    cube.access = {top};
    w.objects = {cube};
    w.gripper.mesh = make_box({0.02, 0.02, 0.06}, {0, 0, 0.03});
    w.gripper.finger_length = 0.06;
    w.gripper.sideways = sideways_offsets(w.gripper.mesh);
    return w;
}

}  // namespace

TEST_CASE(object_depth_is_the_way_through_the_target_along_the_approach) {
    const TriangleMesh box = make_box({0.1, 0.2, 0.3}, {0, 0, 0.15});
    CHECK_NEAR(object_depth(box, Vec3(0.01, 0.02, 0.3), Vec3(0, 0, -1)), 0.3, 1e-12);
    CHECK_NEAR(object_depth(box, Vec3(0.05, 0, 0.1), Vec3(-1, 0, 0)), 0.1, 1e-12);
    CHECK_NEAR(object_depth(box, Vec3(0.5, 0, 0.1), Vec3(0, 0, -1)), 0.0, 0.0);  // off the target
}

TEST_CASE(overlap_is_the_share_of_the_fingers_alongside_the_object) {
    CHECK_NEAR(gripper_overlap(0.06, 0.0, 0.3), 1.0, 1e-12);
    CHECK_NEAR(gripper_overlap(0.06, 0.03, 0.3), 0.5, 1e-12);
    CHECK_NEAR(gripper_overlap(0.06, 0.0, 0.009), 0.15, 1e-12);  // a thin object: D limits it
    CHECK_NEAR(gripper_overlap(0.06, 0.06, 0.3), 0.0, 0.0);
}

TEST_CASE(bisection_asks_each_value_once_and_ends_free_within_a_step) {
    for (const double boundary : {0.0001, 0.0213, 0.03, 0.0599}) {
        std::set<double> asked;
        const double s = bisect_to_step(0, 0.06, 0.0005, [&](double v) {
            CHECK(asked.insert(v).second);
            return v >= boundary;
        });
        CHECK(s >= boundary && s - boundary <= 0.0005);
        CHECK_EQ(asked.size(), 7u);  // 0.06 / 2^7 < 0.0005 <= 0.06 / 2^6
    }
    // The other way round (a clearance): free below, blocked above.
    const double c = bisect_to_step(0.05, 0, 0.001, [](double v) { return v <= 0.0123; });
    CHECK(c <= 0.0123 && 0.0123 - c <= 0.001);
}

TEST_CASE(a_grown_box_gripper_is_the_box_grown_sideways_only) {
    const World w = cube_world();
    const AlignedBox b = w.gripper.grown(0.005).bounds();
    CHECK_NEAR(b.min.x(), -0.015, 1e-12);
    CHECK_NEAR(b.max.y(), 0.015, 1e-12);
    CHECK_NEAR(b.min.z(), 0.0, 1e-12);
    CHECK_NEAR(b.max.z(), 0.06, 1e-12);
    // A hexagonal prism: every side face moves out by c.
    const TriangleMesh hex = make_cylinder(0.02, 0.05, 6);
    const auto o = sideways_offsets(hex);
    for (std::size_t i = 0; i < hex.vertices.size(); ++i) {
        const Vec3& v = hex.vertices[i];
        const double r = std::hypot(v.x(), v.y());
        if (r < 1e-9) continue;  // a cap's centre, if any: no side face
        CHECK_NEAR(o[i].norm(), 1 / std::cos(M_PI / 6), 1e-9);
        CHECK_NEAR(o[i].z(), 0.0, 0.0);
    }
}

TEST_CASE(quality_bisects_the_stand_off_and_reports_the_overlap) {
    World w = cube_world();
    w.settings.quality = true;
    ScriptedOracle oracle;
    oracle.target = &w.objects[0].local;
    oracle.free_z = 0.04 + 0.0213;  // free from a stand-off of 21.3 mm
    const AnalysisResult r = analyse(w, oracle, scripted());
    const auto& trials = r.directions[0].gripper;
    CHECK_EQ(trials.size(), 2u);
    for (const auto& t : trials) {
        CHECK(t.accessible);
        CHECK(*t.stand_off >= 0.0213 && *t.stand_off - 0.0213 <= 0.001);
        // D is the cube's 4 cm: min(L - s, D) / L.
        CHECK_NEAR(*t.overlap, std::min(0.06 - *t.stand_off, 0.04) / 0.06, 1e-12);
        CHECK(!t.clearance);
    }
    // Per sample: the contact point, a finger length back, then 6 steps (0.06 / 2^6 < 0.001).
    CHECK_EQ(oracle.asked.size(), 2u * (2 + 6));
    CHECK(r.choice && r.choice->trial == 0);  // equal overlaps: the first tried
}

TEST_CASE(min_overlap_rejects_and_a_free_contact_point_asks_no_more) {
    World w = cube_world();
    w.settings.quality = true;
    w.settings.min_overlap = 0.7;
    ScriptedOracle oracle;
    oracle.target = &w.objects[0].local;
    oracle.free_z = 0.04 + 0.03;  // overlap 0.5 at best
    AnalysisResult r = analyse(w, oracle, scripted());
    CHECK(!r.choice);
    CHECK(!r.directions[0].gripper[0].accessible);
    CHECK_NEAR(*r.directions[0].gripper[0].overlap, 0.5, 0.001 / 0.06);
    oracle.free_z = 0;
    oracle.asked.clear();
    r = analyse(w, oracle, scripted());
    CHECK_EQ(oracle.asked.size(), 2u);  // free at the contact point: nothing to bisect
    CHECK_NEAR(*r.directions[0].gripper[0].overlap, 0.04 / 0.06, 1e-12);
    // Blocked even a finger length back: no stand-off, overlap 0, two queries.
    oracle.free_z = 1;
    oracle.asked.clear();
    r = analyse(w, oracle, scripted());
    CHECK_EQ(oracle.asked.size(), 4u);
    CHECK(!r.directions[0].gripper[0].stand_off);
    CHECK_NEAR(*r.directions[0].gripper[0].overlap, 0.0, 0.0);
}

TEST_CASE(clearance_is_the_largest_free_growth_and_min_clearance_rejects) {
    World w = cube_world();
    w.settings.clearance = true;
    ScriptedOracle oracle;
    oracle.target = &w.objects[0].local;
    oracle.free_width = 0.02 + 2 * 0.0123;  // free up to 12.3 mm on each side
    AnalysisResult r = analyse(w, oracle, scripted());
    const GripperTrial& t = r.directions[0].gripper[0];
    CHECK(t.accessible);
    CHECK_EQ(oracle.asked.size(), 2u * (1 + 6));  // 5 cm is never asked: a step below it was blocked
    CHECK(*t.clearance <= 0.0123 && 0.0123 - *t.clearance <= 0.001);
    CHECK(!t.overlap);
    w.settings.min_clearance = 0.02;
    r = analyse(w, oracle, scripted());
    CHECK(!r.choice);
    oracle.free_width = 1;
    oracle.asked.clear();
    r = analyse(w, oracle, scripted());
    CHECK_NEAR(*r.directions[0].gripper[0].clearance, max_clearance, 0.0);
    CHECK_EQ(oracle.asked.size(), 2u * (1 + 6 + 1));  // per sample: as it is, 6 steps, then 5 cm itself
}

TEST_CASE(with_quality_equal_priorities_compete_by_overlap) {
    World w = cube_world();
    w.settings.quality = true;
    // Tried first (file order, same priority): contact points 1 cm lower, so the same free
    // height leaves a 1 cm larger stand-off and a smaller overlap.
    AccessInstance low = w.objects[0].access[0];
    low.name = "-z low";
    for (auto& s : low.samples) s.point.z() = 0.03;
    w.objects[0].access.insert(w.objects[0].access.begin(), low);
    ScriptedOracle oracle;
    oracle.target = &w.objects[0].local;
    oracle.free_z = 0.04 + 0.0213;
    AnalysisResult r = analyse(w, oracle, scripted());
    CHECK_EQ(r.directions[0].name, std::string("-z low"));
    CHECK(r.directions[0].accessible);
    CHECK_EQ(r.directions[r.choice->direction].name, std::string("-z"));
    CHECK(*r.directions[0].gripper[0].overlap < *r.directions[1].gripper[0].overlap);
    // A higher priority wins over a higher overlap.
    w.objects[0].access[0].priority = 1;
    r = analyse(w, oracle, scripted());
    CHECK_EQ(r.directions[r.choice->direction].name, std::string("-z low"));
    // Far mode stops at the first accessible sample, overlap measured but not compared.
    w.objects[0].access[0].priority = 0;
    w.settings.mode = Mode::far;
    r = analyse(w, oracle, scripted());
    CHECK_EQ(r.directions[r.choice->direction].name, std::string("-z low"));
    CHECK(!r.directions[1].evaluated);
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
