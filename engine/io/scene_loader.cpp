#include "visaccess/io/scene_loader.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

#include "visaccess/core/stopwatch.hpp"
#include "visaccess/core/timers.hpp"
#include "visaccess/io/mesh_file.hpp"
#include "visaccess/io/moveit_scene.hpp"
#include "visaccess/io/point_cloud.hpp"
#include "visaccess/io/urdf_gripper.hpp"
#include "visaccess/io/yaml_doc.hpp"
#include "visaccess/world/contact_curve.hpp"
#include "visaccess/world/polygon.hpp"
#include "visaccess/world/query_bodies.hpp"

namespace visaccess {
namespace {

// The whole load of a scene (core/timers.hpp); the world keeps it as its build_timing.load_ms.
Stage load_stage("scene.load");

// An object database entry, in its own frame.
struct ObjectModel {
    TriangleMesh mesh;
    std::vector<AccessInstance> access;  // object frame
};

// `box: {size: [x, y, z]}`, centred on its origin.
TriangleMesh read_box(const Field& value) {
    const MapReader box(value, {"size"});
    const Field size = box.required("size");
    const Vec3 s = read_vec3(size);
    if ((s.array() <= 0).any()) size.fail("box size must be above zero on every axis");
    return make_box(s);
}

TriangleMesh read_shape(const Field& f) {
    const MapReader shape(f, {"box", "cylinder", "mesh"});
    const std::string kind = shape.exactly_one({"box", "cylinder", "mesh"});
    const Field value = shape.required(kind.c_str());
    if (kind == "box") return read_box(value);
    if (kind == "cylinder") {
        const MapReader cyl(value, {"radius", "height", "segments"});
        const double r = read_positive(cyl.required("radius"));
        const double h = read_positive(cyl.required("height"));
        const int segments = cyl.has("segments") ? static_cast<int>(read_integer(cyl.required("segments"), 3, 4096)) : 48;
        return make_cylinder(r, h, segments);
    }
    return load_closed_mesh_file(value.resolve_path(read_string(value)), value);
}

// Contact samples of a whole scene, over every object: each takes memory while loading (and
// a query of the target's later, which the CLI's work limit bounds). Without this bound a
// 64 MiB file of curves of 10000 samples would need some 300 GB; 10 million take 0.5 GB.
struct SampleBudget {
    std::uint64_t limit = limit_from_environment("VISACCESS_MAX_CONTACT_SAMPLES", 10'000'000);
    std::uint64_t taken = 0;
    void take(std::uint64_t n, const Field& where) {
        if (n > limit - taken)
            where.fail("the scene's contact samples pass " + std::to_string(limit) + " here; the limit is " +
                       std::to_string(limit) +
                       " contact samples in a scene (raise it with the environment variable VISACCESS_MAX_CONTACT_SAMPLES)");
        taken += n;
    }
};

AccessInstance read_access(const Field& f, const std::set<std::string>& taken, SampleBudget& budget) {
    const MapReader a(f, {"name", "direction", "priority", "contact_curve"});
    AccessInstance inst;
    const Field name = a.required("name");
    inst.name = read_string(name);
    if (inst.name.empty()) name.fail("an access name must not be empty");
    if (taken.count(inst.name)) name.fail("duplicate access name '" + inst.name + "'");
    inst.direction = read_direction(a.required("direction"));
    inst.priority = a.has("priority") ? read_number(a.required("priority")) : 0.0;

    const MapReader curve(a.required("contact_curve"), {"points", "closing", "samples"});
    std::vector<Vec3> points;
    for (const Field& p : read_sequence(curve.required("points"), 1)) points.push_back(read_vec3(p));
    const Field closing_field = curve.required("closing");
    std::vector<Vec3> closing;
    if (closing_field.node.IsSequence() && closing_field.node.size() > 0 && closing_field.node[0].IsSequence()) {
        for (const Field& c : read_sequence(closing_field, 1)) closing.push_back(read_direction(c));
        if (closing.size() != points.size())
            closing_field.fail("expected one closing axis, or one per point (" + std::to_string(points.size()) + "), got " +
                               std::to_string(closing.size()));
    } else {
        closing.push_back(read_direction(closing_field));
    }
    int samples = 1;
    if (auto v = curve.optional("samples")) {
        samples = static_cast<int>(read_integer(*v, 1, 10000));
        if (points.size() == 1 && samples != 1) v->fail("a contact curve of one point is a single contact point: its samples must be 1");
    }
    budget.take(static_cast<std::uint64_t>(samples), curve.has("samples") ? curve.required("samples") : closing_field);
    auto sampled = sample_contact_curve(points, closing, samples);
    if (!sampled) closing_field.fail("the interpolated closing axis vanishes between two opposite closing vectors");
    for (const auto& s : *sampled)
        if (s.closing.cross(inst.direction).norm() < 1e-6)
            closing_field.fail("the closing axis is parallel to the access direction '" + inst.name + "'");
    inst.samples = std::move(*sampled);
    return inst;
}

ObjectModel read_object_file(const Field& named_at, SampleBudget& budget) {
    const Field doc = load_yaml_file(named_at.resolve_path(read_string(named_at)), named_at.where);
    check_format(doc, "visaccess/object-1");
    const MapReader obj(doc, {"format", "id", "shape", "accessibility"});
    read_string(obj.required("id"));
    ObjectModel model;
    model.mesh = read_shape(obj.required("shape"));
    std::set<std::string> names;
    for (const Field& a : read_sequence(obj.required("accessibility"), 1)) {
        model.access.push_back(read_access(a, names, budget));
        names.insert(model.access.back().name);
    }
    return model;
}

Gripper read_gripper_mapping(const Field& f) {
    const MapReader g(f, {"format", "id", "parallel_jaw", "mesh", "urdf"});
    if (g.has("format")) {
        const Field fmt = g.required("format");
        if (read_string(fmt) != "visaccess/gripper-1") fmt.fail("expected 'format: visaccess/gripper-1'");
    }
    Gripper gripper;
    gripper.id = read_string(g.required("id"));
    const std::string kind = g.exactly_one({"parallel_jaw", "mesh", "urdf"});
    if (kind == "parallel_jaw") {
        const MapReader jaw(g.required("parallel_jaw"), {"opening", "finger", "palm"});
        const double opening = read_positive(jaw.required("opening"));
        const MapReader finger(jaw.required("finger"), {"length", "width", "thickness"});
        const double length = read_positive(finger.required("length"));
        const double width = read_positive(finger.required("width"));
        const double thickness = read_positive(finger.required("thickness"));
        const MapReader palm(jaw.required("palm"), {"size"});
        const Field palm_size = palm.required("size");
        const Vec3 ps = read_vec3(palm_size);
        if ((ps.array() <= 0).any()) palm_size.fail("palm size must be above zero on every axis");
        // Fingers: thickness along x (inner faces at +-opening/2), width along y, z in [0, length].
        const double cx = 0.5 * opening + 0.5 * thickness;
        gripper.mesh = make_box({thickness, width, length}, {cx, 0, 0.5 * length});
        gripper.mesh.append(make_box({thickness, width, length}, {-cx, 0, 0.5 * length}));
        gripper.mesh.append(make_box(ps, {0, 0, -0.5 * ps.z()}));
        gripper.finger_length = length;
    } else if (kind == "urdf") {
        // Its robot description (io/urdf_gripper.hpp): the links under a root, placed by joint positions.
        UrdfGripper urdf = read_urdf_gripper(g.required("urdf"));
        gripper.mesh = std::move(urdf.mesh);
        gripper.finger_length = urdf.finger_length;
        gripper.urdf_root = urdf.root;
        gripper.urdf_root_pose = urdf.root_in_gripper;
    } else {
        const Field m = g.required("mesh");
        const MapReader mesh(m, {"path", "finger_length"});
        const Field path = mesh.required("path");
        gripper.mesh = load_closed_mesh_file(path.resolve_path(read_string(path)), path);
        gripper.finger_length = read_positive(mesh.required("finger_length"));
    }
    gripper.sideways = sideways_offsets(gripper.mesh);
    return gripper;
}

Gripper read_gripper(const Field& f) {
    if (f.node.IsMap()) return read_gripper_mapping(f);
    const Field doc = load_yaml_file(f.resolve_path(read_string(f)), f.where);
    check_format(doc, "visaccess/gripper-1");
    return read_gripper_mapping(doc);
}

AlignedBox read_workspace(const Field& f) {
    const MapReader ws(f, {"min", "max"});
    AlignedBox box;
    box.min = read_vec3(ws.required("min"));
    const Field max = ws.required("max");
    box.max = read_vec3(max);
    if ((box.max.array() <= box.min.array()).any()) max.fail("workspace max must be above min on every axis");
    return box;
}

// The grid must stay renderable: its edge is bounded for every direction at load time,
// and a pixel may not be larger than the workspace.
void check_grid_size(const AlignedBox& workspace, double resolution, const Field& where) {
    if (auto defect = grid_defect(workspace, resolution)) where.fail(*defect);
}

// What the conservative rule blocks that exact geometry lets pass (README, Conservative
// mode), said once, at the key that asks for it. Sideways: a pixel counts where its square
// (grown by 1/256 pixel on each side) holds both the environment and the body eroded by the
// side tolerance s, so a gap of more than the square's diagonal between the two is always
// free: an object resting on a table slides along it when s exceeds that diagonal. Along the
// view: a contact stays free while the rule's depth bounds spread less than the tolerance; a
// surface tilted by theta spreads them by up to resolution * sqrt(2) * tan(theta).
void warn_conservative_blocking(const AnalysisSettings& s, const SourceLocation& where) {
    const double tilt = std::atan(s.contact_tolerance / (std::sqrt(2.0) * s.resolution)) * 180.0 / M_PI;
    const double diagonal = std::sqrt(2.0) * (1.0 + 2.0 / 256.0) * s.resolution;
    const double side = side_tolerance(s);
    std::string sideways;
    if (side <= diagonal) {
        char text[320];
        std::snprintf(text, sizeof text,
                      "side_tolerance %g m is not above a pixel's diagonal (%g m): a body resting on or sliding "
                      "along a surface may be blocked (set side_tolerance above it); and ",
                      side, diagonal);
        sideways = text;
    }
    std::fprintf(stderr,
                 "%s:%zu:%zu: warning: conservative: %sa resting contact on a surface tilted more than %.1f degrees "
                 "to the view is blocked (the pixel's half-diagonal %g m against contact_tolerance %g m)\n",
                 where.file.c_str(), where.line, where.column, sideways.c_str(), tilt, s.resolution / std::sqrt(2.0),
                 s.contact_tolerance);
}

// `side_where`: the key the side tolerance comes from (its own, or `conservative` whose
// default it takes), for the erosion's check once the bodies are read.
AnalysisSettings read_analysis(const Field& f, const AlignedBox& workspace, std::vector<NamedField>* priorities,
                               SourceLocation* side_where) {
    const MapReader a(f, {"resolution", "contact_tolerance", "side_tolerance", "locality_radius", "mode",
                          "contact_order", "quality", "min_overlap", "priorities", "clearance", "min_clearance",
                          "conservative", "counts"});
    AnalysisSettings s;
    if (auto v = a.optional("resolution")) {
        s.resolution = read_positive(*v);
        check_grid_size(workspace, s.resolution, *v);
    }
    if (auto v = a.optional("contact_tolerance")) s.contact_tolerance = read_non_negative(*v);
    if (auto v = a.optional("side_tolerance")) {
        s.side_tolerance = read_non_negative(*v);
        *side_where = v->where;
    }
    if (auto v = a.optional("locality_radius")) {
        if (!(v->node.IsScalar() && v->node.Scalar() == "global")) s.locality_radius = read_positive(*v);
    }
    if (auto v = a.optional("mode")) s.mode = read_choice(*v, {"near", "far"}) == "near" ? Mode::near : Mode::far;
    if (auto v = a.optional("contact_order")) {
        const std::string o = read_choice(*v, {"center", "top", "listed"});
        s.contact_order = o == "center" ? ContactOrder::center : o == "top" ? ContactOrder::top : ContactOrder::listed;
    }
    if (auto v = a.optional("quality")) s.quality = read_bool(*v);
    if (auto v = a.optional("min_overlap")) {
        s.min_overlap = read_number(*v);
        if (s.min_overlap < 0 || s.min_overlap >= 1) v->fail("min_overlap must be in [0, 1)");
    }
    // Access names are the target's: checked once the objects are read (apply_priorities).
    if (auto v = a.optional("priorities")) *priorities = read_named_fields(*v);
    if (auto v = a.optional("clearance")) s.clearance = read_bool(*v);
    if (auto v = a.optional("min_clearance")) {
        s.min_clearance = read_non_negative(*v);
        if (s.min_clearance > max_clearance) v->fail("min_clearance must be at most 0.05 m (the largest clearance measured)");
    }
    if (auto v = a.optional("counts")) s.counts = read_choice(*v, {"full", "fast"}) == "full" ? Counts::full : Counts::fast;
    // Last: its warning and the side tolerance's default depend on the keys above.
    if (auto v = a.optional("conservative")) {
        s.conservative = read_bool(*v);
        if (s.conservative) {
            warn_conservative_blocking(s, v->where);
            if (!s.side_tolerance) *side_where = v->where;
        }
    }
    return s;
}

// `analysis.priorities` replaces the stored priorities of the target's access instances.
void apply_priorities(const std::vector<NamedField>& priorities, World& world) {
    for (const NamedField& p : priorities)
        if (!set_priority(world, p.key, read_number(p.value)))
            throw InputError(p.value.where, "priorities names access '" + shown(p.key) + "', which the target '" +
                                                world.target_object().id + "' has not");
}

// Emitted cells beyond this are refused: each costs a cube in every pass that sees it.
constexpr std::size_t max_cells = 20'000'000;

OctreeSettings read_octree(const Field& f) {
    const MapReader o(f, {"resolution", "levels"});
    OctreeSettings settings;
    settings.resolution = read_positive(o.required("resolution"));
    const Field levels_field = o.required("levels");
    const auto levels = read_sequence(levels_field, 1);
    // Cells are resolution * 2^k with k <= 16 and `within` grows: more levels cannot differ.
    if (levels.size() > 17) levels_field.fail("at most 17 octree levels (cells resolution * 2^0 to 2^16)");
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const MapReader level(levels[i], {"within", "cell"});
        if (level.has("within") == (i + 1 == levels.size()))
            levels[i].fail(i + 1 == levels.size() ? "the last octree level has no 'within'" : "every octree level but the last needs 'within'");
        OctreeLevel l;
        if (level.has("within")) {
            const Field within = level.required("within");
            l.within = read_positive(within);
            if (i > 0 && *l.within <= *settings.levels.back().within)
                within.fail("octree levels go nearest first: 'within' must grow from level to level");
        }
        const Field cell = level.required("cell");
        l.cell = read_positive(cell);
        const double k = std::log2(l.cell / settings.resolution);
        if (std::abs(k - std::round(k)) > 1e-9 || k < -1e-9) cell.fail("a cell must be resolution * 2^k");
        // OctoMap's tree is 16 levels deep: no node is larger than resolution * 2^16.
        if (std::round(k) > 16) cell.fail("a cell may be at most resolution * 2^16 (OctoMap's tree depth)");
        l.cell = settings.resolution * std::exp2(std::round(k));  // exactly resolution * 2^k
        settings.levels.push_back(l);
    }
    return settings;
}

// The points of a cloud file, moved into the world by `pose`.
std::vector<Vec3> read_cloud_in_world(const Field& path_field, const Pose& pose) {
    PointCloud cloud = read_point_cloud(path_field.resolve_path(read_string(path_field)), path_field.where);
    for (Vec3& p : cloud.points) p = pose * p;
    return std::move(cloud.points);
}

// Gives `role` to the points of `cloud` that `kept` (a subsequence of them, among those of a
// later stage than plane) still holds.
void mark_kept(CapturedCloud& cloud, const std::vector<Vec3>& kept, CapturedPointRole role) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < cloud.points.size() && k < kept.size(); ++i) {
        if (role == CapturedPointRole::obstacle && cloud.roles[i] != CapturedPointRole::object) continue;
        if (cloud.points[i] == kept[k]) cloud.roles[i] = role, ++k;
    }
}

// The `capture` block (paper III): planes extracted and objects' points removed; what is
// left are obstacle points for the octree.
std::vector<Vec3> read_capture(const Field& f, World& world) {
    const MapReader c(f, {"cloud", "pose", "planes", "object_margin"});
    const Pose pose = c.has("pose") ? read_pose(c.required("pose")) : Pose::Identity();
    std::vector<Vec3> points = read_cloud_in_world(c.required("cloud"), pose);
    CapturedCloud cloud{pose, points, std::vector<CapturedPointRole>(points.size(), CapturedPointRole::plane)};
    CaptureSummary summary;
    summary.points = points.size();
    if (auto planes_field = c.optional("planes")) {
        const MapReader p(*planes_field, {"max", "distance", "min_points"});
        PlaneExtractionSettings settings;
        settings.max = static_cast<int>(read_integer(p.required("max"), 0, 64));
        settings.distance = read_positive(p.required("distance"));
        settings.min_points = static_cast<std::size_t>(read_integer(p.required("min_points"), 3, 1LL << 40));
        settings.sensor = pose.translation();
        const Stopwatch t;
        summary.planes = extract_planes(points, settings);
        world.build_timing.planes_ms = t.elapsed_ms();
        for (std::size_t i = 0; i < summary.planes.size(); ++i) {
            PolygonResult r = triangulate_polygon(summary.planes[i].polygon);
            if (r.error) planes_field->fail("extracted plane " + std::to_string(i) + " has no usable outline: " + *r.error);
            world.planes.push_back(std::move(r.mesh));
        }
    }
    const double margin = c.has("object_margin") ? read_non_negative(c.required("object_margin")) : 0.0;
    std::vector<const TriangleMesh*> objects;
    for (const Object& o : world.objects) objects.push_back(&o.world);
    // What became of each point: the pipeline keeps the order of the points it leaves, so
    // those left after planes (then objects) are a subsequence of the cloud.
    std::vector<Vec3> after_planes = points;
    const Stopwatch t;
    summary.object_points = remove_object_points(points, objects, margin);
    world.build_timing.objects_ms = t.elapsed_ms();
    mark_kept(cloud, after_planes, CapturedPointRole::object);
    mark_kept(cloud, points, CapturedPointRole::obstacle);
    summary.octree_points = points.size();
    world.capture = std::move(summary);
    world.captured_cloud = std::move(cloud);
    return points;
}

// Every obstacle point into one octree; the emitted cells are the world's.
void build_cells(const Field& octree_field, const std::vector<Vec3>& points, World& world) {
    if (auto defect = octree_range_defect(points, world.octree->resolution)) octree_field.fail(*defect);
    const Stopwatch t;
    world.cells = build_octree_cells(points, *world.octree, world.target_object().centre, world.workspace);
    world.build_timing.octree_ms = t.elapsed_ms();
    if (world.cells->cells.size() > max_cells)
        octree_field.fail("the octree emits " + std::to_string(world.cells->cells.size()) + " cells; the limit is " +
                          std::to_string(max_cells) + " (use coarser levels)");
}

// `[min, max]`, min <= max: an overlap or a clearance that bisection finds to within a pixel.
ValueRange read_range(const Field& f) {
    const std::vector<Field> v = read_sequence(f, 2);
    if (v.size() != 2) f.fail("expected [min, max]");
    const ValueRange r{read_number(v[0]), read_number(v[1])};
    if (r.min > r.max) f.fail("expected [min, max] with min <= max");
    return r;
}

Expectation read_expect(const Field& f) {
    const MapReader e(f, {"accessible", "direction", "sample_index", "overlap", "clearance", "direction_overlap",
                          "retrievable", "direction_accessible", "evaluated", "occluded_samples",
                          "gripper_occluded_samples", "occluded_tolerance"});
    Expectation x;
    x.where = f.where;
    if (auto v = e.optional("accessible")) x.accessible = read_bool(*v);
    if (auto v = e.optional("direction")) x.direction = read_string(*v), x.direction_where = v->where;
    if (auto v = e.optional("sample_index")) x.sample_index = static_cast<int>(read_integer(*v, 0, 1 << 30));
    const auto bool_map = [](const Field& m) {
        std::vector<NamedExpectation> out;
        for (const NamedField& n : read_named_fields(m)) out.push_back({n.key, read_bool(n.value), n.value.where});
        return out;
    };
    if (auto v = e.optional("overlap")) x.overlap = read_range(*v);
    if (auto v = e.optional("clearance")) x.clearance = read_range(*v);
    if (auto v = e.optional("direction_overlap"))
        for (const NamedField& n : read_named_fields(*v)) x.direction_overlap.push_back({n.key, read_range(n.value), n.value.where});
    if (auto v = e.optional("retrievable")) x.retrievable = bool_map(*v);
    if (auto v = e.optional("direction_accessible")) x.direction_accessible = bool_map(*v);
    if (auto v = e.optional("evaluated")) x.evaluated = bool_map(*v);
    constexpr long long max_count = 1LL << 40;
    if (auto v = e.optional("occluded_samples"))
        for (const NamedField& n : read_named_fields(*v))
            x.occluded.push_back({n.key, std::nullopt, static_cast<std::uint64_t>(read_integer(n.value, 0, max_count)), n.value.where});
    if (auto v = e.optional("gripper_occluded_samples"))
        for (const NamedField& n : read_named_fields(*v))
            for (const NamedField& k : read_named_fields(n.value)) {
                char* end = nullptr;
                const unsigned long long index = std::strtoull(k.key.c_str(), &end, 10);
                if (k.key.empty() || *end || index > (1u << 30))
                    throw InputError(k.value.where, "gripper_occluded_samples of '" + shown(n.key) +
                                                        "' takes sample indices as keys, not '" + shown(k.key) + "'");
                x.occluded.push_back({n.key, static_cast<std::size_t>(index),
                                      static_cast<std::uint64_t>(read_integer(k.value, 0, max_count)), k.value.where});
            }
    if (auto v = e.optional("occluded_tolerance")) x.occluded_tolerance = static_cast<std::uint64_t>(read_integer(*v, 0, max_count));
    return x;
}

void check_expect_names(const Expectation& x, const Object& target) {
    const auto known = [&](const std::string& n) {
        for (const auto& a : target.access)
            if (a.name == n) return true;
        return false;
    };
    const auto check = [&](const std::string& n, const SourceLocation& where) {
        if (!known(n)) throw InputError(where, "expect names access '" + n + "', which the target '" + target.id + "' has not");
    };
    if (x.direction) check(*x.direction, x.direction_where);
    for (const auto* m : {&x.retrievable, &x.direction_accessible, &x.evaluated})
        for (const auto& e : *m) check(e.name, e.where);
    for (const auto& e : x.direction_overlap) check(e.name, e.where);
    for (const auto& e : x.occluded) {
        check(e.name, e.where);
        if (!e.sample) continue;
        for (const auto& a : target.access)
            if (a.name == e.name && *e.sample >= a.samples.size())
                throw InputError(e.where, "expect names sample " + std::to_string(*e.sample) + " of access '" + e.name +
                                              "', which has " + std::to_string(a.samples.size()));
    }
}

}  // namespace

World load_scene(const std::filesystem::path& scene_file) {
    Stage::Scope load(load_stage);
    const Field doc = load_yaml_file(scene_file, {scene_file.string(), 1, 1});
    check_format(doc, "visaccess/scene-1");
    const MapReader scene(doc, {"format", "name", "workspace", "analysis", "gripper", "target", "objects", "planes",
                                "obstacles", "octree", "expect", "capture"});
    World world;
    world.source = scene_file.string();
    world.name = scene.has("name") ? read_string(scene.required("name")) : scene_file.stem().string();
    world.workspace = read_workspace(scene.required("workspace"));
    std::vector<NamedField> priorities;
    SourceLocation side_where;
    if (auto a = scene.optional("analysis")) world.settings = read_analysis(*a, world.workspace, &priorities, &side_where);
    check_grid_size(world.workspace, world.settings.resolution, scene.required("workspace"));
    world.gripper = read_gripper(scene.required("gripper"));

    std::set<std::string> ids;
    SampleBudget sample_budget;
    for (const Field& o : read_sequence(scene.required("objects"), 1)) {
        const MapReader entry(o, {"id", "model", "pose"});
        const Field id = entry.required("id");
        Object obj;
        obj.id = read_string(id);
        if (!ids.insert(obj.id).second) id.fail("duplicate object id '" + obj.id + "'");
        ObjectModel model = read_object_file(entry.required("model"), sample_budget);
        if (auto p = entry.optional("pose")) obj.pose = read_pose(*p);
        obj.local = std::move(model.mesh);
        obj.world = obj.local.transformed(obj.pose);
        obj.centre = obj.pose * obj.local.bounds().centre();
        for (auto& a : model.access) {
            a.direction = obj.pose.linear() * a.direction;
            for (auto& s : a.samples) {
                s.point = obj.pose * s.point;
                s.closing = obj.pose.linear() * s.closing;
            }
            obj.access.push_back(std::move(a));
        }
        world.objects.push_back(std::move(obj));
    }
    const Field target = scene.required("target");
    const std::string target_id = read_string(target);
    bool found = false;
    for (std::size_t i = 0; i < world.objects.size(); ++i)
        if (world.objects[i].id == target_id) world.target = i, found = true;
    if (!found) target.fail("target '" + target_id + "' is not the id of any entry of 'objects'");
    apply_priorities(priorities, world);
    if (auto defect = side_erosion_defect(world)) throw InputError(side_where, *defect);
    // The grid and its depth range are the workspace's: a target reaching outside would be
    // cut by them, and its answer would be wrong.
    Clip workspace_only;
    workspace_only.workspace = world.workspace;
    for (const Vec3& c : world.target_object().world.bounds().corners())
        if (!workspace_only.contains(c))
            target.fail("target '" + target_id + "' does not lie inside the workspace (a corner of its bounds is at (" +
                        std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " + std::to_string(c.z()) + "))");

    if (auto planes = scene.optional("planes")) {
        for (const Field& p : read_sequence(*planes, 0)) {
            const MapReader plane(p, {"id", "polygon"});
            world.plane_ids.push_back(plane.has("id") ? read_string(plane.required("id")) : "");
            const Field polygon = plane.required("polygon");
            std::vector<Vec3> pts;
            for (const Field& q : read_sequence(polygon, 3)) pts.push_back(read_vec3(q));
            PolygonResult r = triangulate_polygon(pts);
            if (r.error) polygon.fail(*r.error);
            world.planes.push_back(std::move(r.mesh));
        }
    }
    const std::optional<Field> octree_field = scene.optional("octree");
    if (octree_field) world.octree = read_octree(*octree_field);
    // Obstacle points of the scene, world frame: from `points` obstacles and the capture.
    std::vector<Vec3> points;
    bool any_points = false;  // a capture or a `points` obstacle: the octree is built, even when empty
    if (auto c = scene.optional("capture")) {
        if (!octree_field) c->fail("a 'capture' needs the scene's 'octree' block (its leftover points go into the octree)");
        points = read_capture(*c, world);
        any_points = true;
    }
    if (auto obstacles = scene.optional("obstacles")) {
        for (const Field& o : read_sequence(*obstacles, 0)) {
            const MapReader ob(o, {"id", "box", "mesh", "points", "moveit_scene", "exclude", "pose"});
            const std::string kind = ob.exactly_one({"box", "mesh", "points", "moveit_scene"});
            const Field value = ob.required(kind.c_str());
            const Pose pose = ob.has("pose") ? read_pose(ob.required("pose")) : Pose::Identity();
            if (kind == "moveit_scene") {
                add_moveit_scene_obstacles(ob, pose, world);
                continue;
            }
            if (auto ex = ob.optional("exclude")) ex->fail("'exclude' goes with a 'moveit_scene' obstacle only");
            const std::string id = ob.has("id") ? read_string(ob.required("id")) : "";
            if (kind == "points") {
                if (!octree_field) value.fail("a 'points' obstacle needs the scene's 'octree' block");
                const std::vector<Vec3> cloud = read_cloud_in_world(value, pose);
                points.insert(points.end(), cloud.begin(), cloud.end());
                any_points = true;
                continue;
            }
            const TriangleMesh mesh =
                kind == "box" ? read_box(value) : load_mesh_file(value.resolve_path(read_string(value)), value);
            world.obstacles.push_back(mesh.transformed(pose));
            world.obstacle_ids.resize(world.obstacles.size() - 1);
            world.obstacle_ids.push_back(id);
        }
    }
    if (any_points) build_cells(*octree_field, points, world);

    if (auto e = scene.optional("expect")) {
        world.expect = read_expect(*e);
        check_expect_names(*world.expect, world.target_object());
        world.expect->counted_resolution = world.settings.resolution;
        world.expect->counted_conservative = world.settings.conservative;
        world.expect->counted_side_tolerance = side_tolerance(world.settings);
    }
    seal_meshes(world);
    world.build_timing.load_ms = load.stop();
    return world;
}

}  // namespace visaccess
