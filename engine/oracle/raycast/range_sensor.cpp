#include "visaccess/oracle/raycast/range_sensor.hpp"


#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/raycast/embree_api.hpp"
#include "visaccess/oracle/raycast/raycast_embree.hpp"

namespace visaccess {
namespace {

constexpr int kMaxEdge = 8192;

// Every coordinate handed to Embree (camera position, vertices) stays within a thousand
// kilometres: far beyond any scene, far inside the range where Embree treats vertices as
// valid (about 1.8e18) and where float keeps sub-metre resolution.
constexpr double kMaxCoordinate = 1e6;

// A pose whose rotation is off by more than this is not rigid: points would be distorted.
constexpr double kRotationTolerance = 1e-6;

// A view whose direction is within this sine of vertical has no usable world-z "up".
constexpr double kVerticalSine = 1e-6;

// Each worker gets at least this many pixels: a thread costs tens of microseconds to start.
constexpr long long kPixelsPerWorker = 4096;

bool finite(const Vec3& v) { return v.allFinite(); }

void validate(const RangeCamera& c) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument("range camera: " + what); };
    if (c.width < 1 || c.width > kMaxEdge || c.height < 1 || c.height > kMaxEdge)
        fail("width and height must be in [1, " + std::to_string(kMaxEdge) + "], got " + std::to_string(c.width) +
             " x " + std::to_string(c.height));
    if (!(c.fov_deg > 0.0 && c.fov_deg < 180.0)) fail("fov_deg must be in (0, 180)");
    if (!(c.noise >= 0.0) || !std::isfinite(c.noise)) fail("noise must be finite and >= 0");
    if (!(c.max_range > 0.0)) fail("max_range must be > 0");  // +inf allowed: no range limit
    const auto& r = c.pose.linear();
    const Vec3 t = c.pose.translation();
    if (!r.allFinite() || !finite(t)) fail("pose must be finite");
    if (t.cwiseAbs().maxCoeff() > kMaxCoordinate) fail("pose translation beyond 1e6 m");
    if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kRotationTolerance ||
        r.determinant() <= 0.0)
        fail("pose rotation is not a rotation");
}

void validate(const TriangleMesh& mesh) {
    for (const Vec3& p : mesh.vertices)
        if (!finite(p) || p.cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw std::invalid_argument("range sensor: a mesh vertex is not finite or lies beyond 1e6 m");
    for (const auto& tri : mesh.triangles)
        for (const std::uint32_t i : tri)
            if (i >= mesh.vertices.size()) throw std::invalid_argument("range sensor: a triangle index is out of range");
}

// splitmix64's output function (Steele, Lea, Flood 2014): counter-based, so pixel i's draws
// are entries 2i and 2i+1 of the seed's stream, independent of which thread computes them.
std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ull;

// A standard normal draw for one pixel: Box-Muller in double on two 53-bit uniforms.
double gaussian(std::uint64_t stream, std::uint64_t pixel) {
    const std::uint64_t a = mix64(stream + (2 * pixel + 1) * kGamma);
    const std::uint64_t b = mix64(stream + (2 * pixel + 2) * kGamma);
    const double u1 = double((a >> 11) + 1) * 0x1.0p-53;  // (0, 1]: log stays finite
    const double u2 = double(b >> 11) * 0x1.0p-53;        // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

Pose look_at(const Vec3& eye, const Vec3& target) {
    if (!finite(eye) || !finite(target)) throw std::invalid_argument("look_at: eye and target must be finite");
    const Vec3 d = target - eye;
    if (d == Vec3::Zero()) throw std::invalid_argument("look_at: eye equals target");
    if (!finite(d)) throw std::invalid_argument("look_at: eye and target too far apart");
    const Vec3 z = d.stableNormalized();
    const Vec3 up = z.cross(Vec3::UnitZ()).norm() < kVerticalSine ? Vec3::UnitY() : Vec3::UnitZ();
    const Vec3 y = -(up - up.dot(z) * z).normalized();  // image down: minus "up" made orthogonal to z
    const Vec3 x = y.cross(z);                           // right-handed: x = y x z
    Pose pose = Pose::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = y;
    pose.linear().col(2) = z;
    pose.translation() = eye;
    return pose;
}

std::vector<Vec3> simulate_range_capture(const std::vector<const TriangleMesh*>& meshes_world, const RangeCamera& camera) {
    validate(camera);
    bool any_triangle = false;
    for (const TriangleMesh* mesh : meshes_world) {
        if (!mesh) throw std::invalid_argument("range sensor: a null mesh");
        validate(*mesh);
        any_triangle = any_triangle || !mesh->triangles.empty();
    }
    if (!any_triangle) return {};

    // Pinhole model: square pixels, principal point at the image centre.
    const double focal = 0.5 * camera.width / std::tan(0.5 * camera.fov_deg * std::numbers::pi / 180.0);
    if (!(focal > 0.0) || !std::isfinite(focal)) throw std::invalid_argument("range camera: fov_deg is not representable");
    const double cx = 0.5 * camera.width, cy = 0.5 * camera.height;

    raycast::ErrorLog errors("range sensor, ");  // before the device: the device reports into it until released
    const raycast::DeviceHandle device(embree().rtcNewDevice(nullptr));
    if (!device) throw OracleFailure("range sensor: Embree device creation failed (error " +
                                     std::to_string(int(embree().rtcGetDeviceError(nullptr))) + ")");
    embree().rtcSetDeviceErrorFunction(device.get(), &raycast::ErrorLog::callback, &errors);
    if (embree().rtcGetDeviceProperty(device.get(), RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED))
        throw OracleFailure("range sensor: this Embree build culls back faces");
    const raycast::SceneHandle scene(embree().rtcNewScene(device.get()));
    errors.check(device.get(), "scene creation");
    embree().rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);  // watertight: no ray slips between triangles

    // The geometry goes in the camera frame (in double, then float): every ray starts at the
    // exact origin, and float rounding of vertices is relative to their distance from the sensor.
    const Pose world_to_camera = camera.pose.inverse(Eigen::Isometry);
    for (const TriangleMesh* mesh : meshes_world) {
        if (mesh->triangles.empty()) continue;
        RTCGeometry g = embree().rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        errors.check(device.get(), "geometry creation");
        auto* v = static_cast<float*>(embree().rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), mesh->vertices.size()));
        auto* t = static_cast<unsigned*>(embree().rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh->triangles.size()));
        if (!v || !t) {
            embree().rtcReleaseGeometry(g);
            errors.check(device.get(), "geometry buffers");
            throw OracleFailure("range sensor: Embree returned no geometry buffer");
        }
        for (const Vec3& p : mesh->vertices) {
            const Vec3 q = world_to_camera * p;
            for (int k = 0; k < 3; ++k) *v++ = static_cast<float>(q[k]);
        }
        for (const auto& tri : mesh->triangles)
            for (int k = 0; k < 3; ++k) *t++ = tri[k];
        embree().rtcCommitGeometry(g);
        embree().rtcAttachGeometry(scene.get(), g);
        embree().rtcReleaseGeometry(g);  // the scene holds it now
        errors.check(device.get(), "geometry set-up");
    }
    embree().rtcCommitScene(scene.get());
    errors.check(device.get(), "the scene build");

    // Every vertex and the camera lie within kMaxCoordinate per axis, so no hit is farther than
    // 4 kMaxCoordinate; the ray is cast a little past the range (|dir| is 1 only to float
    // precision) and each hit's distance is then checked in double.
    const auto tfar = static_cast<float>(std::min(camera.max_range, 4.0 * kMaxCoordinate) * (1.0 + 1e-6));
    const std::uint64_t stream = mix64(camera.seed);
    const int width = camera.width, height = camera.height;

    std::vector<std::vector<Vec3>> rows(static_cast<std::size_t>(height));
    // The measured point of one pixel whose ray (float direction `dir`) hit at parameter t.
    const auto measure = [&](int row, int col, const Vec3& dir, float t, std::vector<Vec3>& out) {
        Vec3 p = double(t) * dir;  // the hit on the ray Embree cast, reconstructed in double
        double range = p.norm();
        if (camera.noise > 0.0) {
            const auto pixel = static_cast<std::uint64_t>(row) * static_cast<std::uint64_t>(width) +
                               static_cast<std::uint64_t>(col);
            const double error = camera.noise * gaussian(stream, pixel);
            p += error * dir.normalized();
            range += error;
        }
        // The limit applies to the measured range, as a sensor reports it; a noisy range at
        // or behind the sensor is no measurement.
        if (range > 0.0 && range <= camera.max_range) out.push_back(p);
    };
    // Coherent packets of 16 neighbouring pixels of a row; each lane's result is its own ray's
    // nearest hit, whatever the other lanes hold.
    constexpr int kPacket = 16;
    const auto cast_row = [&](int row) {
        std::vector<Vec3>& out = rows[static_cast<std::size_t>(row)];
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int col0 = 0; col0 < width; col0 += kPacket) {
            alignas(64) int valid[kPacket];
            RTCRayHit16 rh{};
            for (int k = 0; k < kPacket; ++k) {
                const int col = col0 + k;
                valid[k] = col < width ? -1 : 0;
                // Through the pixel's centre; image rows go down (+y), columns right (+x).
                const Vec3 ideal = Vec3((col + 0.5 - cx) / focal, (row + 0.5 - cy) / focal, 1.0).normalized();
                rh.ray.dir_x[k] = static_cast<float>(ideal.x());
                rh.ray.dir_y[k] = static_cast<float>(ideal.y());
                rh.ray.dir_z[k] = static_cast<float>(ideal.z());
                rh.ray.tfar[k] = tfar;
                rh.ray.mask[k] = ~0u;
                rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
            }
            embree().rtcIntersect16(valid, scene.get(), &context, &rh);
            for (int k = 0; k < kPacket && col0 + k < width; ++k)
                if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID)
                    measure(row, col0 + k, Vec3(rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]), rh.ray.tfar[k], out);
        }
    };

    // Rows in parallel, taken in turn; each row's points depend on nothing but the row, and are
    // gathered in row order, so the cloud is the same whatever the thread count.
    const long long pixels = static_cast<long long>(width) * height;
    const auto hardware = static_cast<long long>(std::max(1u, std::thread::hardware_concurrency()));
    const auto workers =
        static_cast<unsigned>(std::clamp<long long>(pixels / kPixelsPerWorker, 1, std::min<long long>(hardware, height)));
    std::atomic<int> next{0};
    std::vector<std::exception_ptr> failures(workers);
    const auto work = [&](unsigned w) {
        try {
            for (int row; (row = next.fetch_add(1)) < height;) cast_row(row);
        } catch (...) {
            failures[w] = std::current_exception();
            next = height;
        }
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
        work(0);
    }
    for (const auto& f : failures)
        if (f) std::rethrow_exception(f);
    errors.check(device.get(), "the capture");

    std::size_t total = 0;
    for (const auto& r : rows) total += r.size();
    std::vector<Vec3> cloud;
    cloud.reserve(total);
    for (const auto& r : rows) cloud.insert(cloud.end(), r.begin(), r.end());
    return cloud;
}

}  // namespace visaccess
