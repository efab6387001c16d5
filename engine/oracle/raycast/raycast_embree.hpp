#pragma once
// The ray caster's Embree pieces: device errors, handles, and the callbacks its scenes are built with.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "visaccess/core/error.hpp"
#include "visaccess/core/mesh.hpp"
#include "visaccess/oracle/raycast/embree_api.hpp"
#include "visaccess/world/octree.hpp"
#include "visaccess/world/world.hpp"

namespace visaccess::raycast {

const char* embree_error_name(RTCError code);

// Errors reported by the device callback, from any thread; the oracle (and the range
// sensor) turns them into OracleFailure after each step, so no failed step reads as a count.
// `context` starts each message ("Embree error in ", "range sensor, "), the step follows.
class ErrorLog {
public:
    explicit ErrorLog(std::string context = "Embree error in ") : context_(std::move(context)) {}
    static void callback(void* log, RTCError code, const char* message) {
        static_cast<ErrorLog*>(log)->record(code, message);
    }
    void record(RTCError code, const char* message) {
        const std::lock_guard lock(mutex_);
        if (first_.empty()) first_ = std::string(embree_error_name(code)) + (message ? std::string(": ") + message : "");
    }
    void check(RTCDevice device, const char* step) {
        const RTCError code = embree().rtcGetDeviceError(device);
        std::string message;
        {
            const std::lock_guard lock(mutex_);
            message.swap(first_);
        }
        if (message.empty() && code != RTC_ERROR_NONE) message = embree_error_name(code);
        if (!message.empty()) throw OracleFailure(context_ + step + ": " + message);
    }

private:
    std::string context_;
    std::mutex mutex_;
    std::string first_;
};

struct DeviceRelease {
    void operator()(RTCDevice d) const { embree().rtcReleaseDevice(d); }
};
struct SceneRelease {
    void operator()(RTCScene s) const { embree().rtcReleaseScene(s); }
};
using DeviceHandle = std::unique_ptr<RTCDeviceTy, DeviceRelease>;
using SceneHandle = std::unique_ptr<RTCSceneTy, SceneRelease>;

struct Hit {
    float t;
    unsigned prim;
};

// One body ray: Embree hands the context back to the filter, which records the back-face
// hits there. The Embree context must stay the first member.
struct BodyRay {
    RTCIntersectContext embree;
    const Vec3* normals;  // per triangle, body frame, from the counter-clockwise winding
    Vec3 direction;       // body frame
    std::vector<Hit>* hits;
};
static_assert(std::is_standard_layout_v<BodyRay>);

// A mesh added to a cached environment (the target, for the gripper queries): kept in its
// BVH and switched on and off per prepare() instead of rebuilding the BVH.
struct SwitchableMesh {
    const Clip* clip;
    std::uint64_t fingerprint;
    unsigned geometry = RTC_INVALID_GEOMETRY_ID;
    bool on = false;  // written between queries only, read by every worker
};

// Octree cells as one Embree user geometry: float boxes built exactly as the GL vertex
// shader places a cell's cube (centre + edge * corner, corner in {-0.5, 0.5}^3).
struct CellBoxes {
    std::vector<float> lo, hi;  // 3 floats per box
    const Clip* clip = nullptr;
    void add(const Cell& c) {
        const float e = static_cast<float>(c.edge);
        for (int k = 0; k < 3; ++k) {
            const float centre = static_cast<float>(c.centre[k]);
            lo.push_back(centre + e * -0.5f);
            hi.push_back(centre + e * 0.5f);
        }
    }
    std::size_t size() const { return lo.size() / 3; }
};

// The callbacks (raycast_embree.cpp).
void collect_back_faces(const RTCFilterFunctionNArguments* args);
void keep_inside_clip(const RTCFilterFunctionNArguments* args);
void keep_if_switched_on(const RTCFilterFunctionNArguments* args);
void cell_bounds(const RTCBoundsFunctionArguments* args);
void cell_intersect(const RTCIntersectFunctionNArguments* args);

// A ray from `origin` along `direction`, from 0 to `tfar`, that has hit nothing yet.
inline RTCRayHit make_ray(const Vec3& origin, const Vec3& direction, float tfar) {
    RTCRayHit r{};
    r.ray.org_x = static_cast<float>(origin.x());
    r.ray.org_y = static_cast<float>(origin.y());
    r.ray.org_z = static_cast<float>(origin.z());
    r.ray.dir_x = static_cast<float>(direction.x());
    r.ray.dir_y = static_cast<float>(direction.y());
    r.ray.dir_z = static_cast<float>(direction.z());
    r.ray.tnear = 0.0f;
    r.ray.tfar = tfar;
    r.ray.mask = ~0u;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return r;
}

}  // namespace visaccess::raycast
