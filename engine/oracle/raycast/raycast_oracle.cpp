// The ray caster's set-up and its scene pictures: the Embree device, one ray per picture pixel.
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/raycast/raycast_oracle_impl.hpp"

namespace visaccess {
namespace raycast {

RaycastOracle::RaycastOracle(unsigned threads)
    : threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())),
      arena_(static_cast<int>(threads_)) {
    // Embree's builders use the same number of threads as the queries.
    device_.reset(embree().rtcNewDevice(("threads=" + std::to_string(threads_)).c_str()));
    if (!device_)
        throw OracleFailure(std::string("Embree device creation failed: ") +
                            embree_error_name(embree().rtcGetDeviceError(nullptr)));
    embree().rtcSetDeviceErrorFunction(device_.get(), &ErrorLog::callback, &errors_);
    const auto property = [&](RTCDeviceProperty p) { return embree().rtcGetDeviceProperty(device_.get(), p); };
    if (!property(RTC_DEVICE_PROPERTY_TRIANGLE_GEOMETRY_SUPPORTED) ||
        !property(RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) ||
        property(RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED))
        throw OracleFailure("this Embree build lacks triangles or filter functions, or culls back faces");
    errors_.check(device_.get(), "device set-up");
}

// A scene picture by one ray per pixel centre: the nearest triangle's colour, both sides.
RenderedFrame RaycastOracle::render(const ShadedScene& shaded, const PerspectiveCamera& camera) {
    TriangleMesh mesh;
    mesh.vertices.reserve(shaded.triangles.size() * 3);
    for (const auto& t : shaded.triangles) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (const Vec3& p : t) mesh.vertices.push_back(p - camera.eye);  // float near the eye, as GL
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    SceneHandle scene = new_scene();
    attach(scene.get(), mesh, nullptr, nullptr);
    embree().rtcCommitScene(scene.get());
    errors_.check(device_.get(), "scene picture build");
    RenderedFrame frame;
    frame.width = camera.width;
    frame.height = camera.height;
    frame.rgb.assign(static_cast<std::size_t>(camera.width) * camera.height * 3, 0);
    frame.depth.assign(static_cast<std::size_t>(camera.width) * camera.height, RenderedFrame::nothing);
    const Vec3 forward = camera.forward();
    arena_.execute([&] {
        tbb::parallel_for(0, camera.height, [&](int y) {
            for (int x = 0; x < camera.width; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * camera.width + x;
                const Vec3 d = camera.ray(x, y);
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                RTCRayHit rh = make_ray(Vec3::Zero(), d, static_cast<float>(camera.far / d.dot(forward)));
                rh.ray.tnear = static_cast<float>(camera.near / d.dot(forward));
                embree().rtcIntersect1(scene.get(), &context, &rh);
                const Rgb8 c = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? shaded.background : shaded.colours[rh.hit.primID];
                std::copy(c.begin(), c.end(), frame.rgb.begin() + i * 3);
                if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) frame.depth[i] = static_cast<float>(rh.ray.tfar * d.dot(forward));
            }
        });
    });
    errors_.check(device_.get(), "scene picture rays");
    return frame;
}

}  // namespace raycast

std::unique_ptr<Oracle> make_raycast_oracle(unsigned threads) { return std::make_unique<raycast::RaycastOracle>(threads); }

}  // namespace visaccess
