// The ray caster's Embree callbacks: back faces collected, hits outside the clip rejected, octree cells as boxes.
#include "visaccess/oracle/raycast/raycast_embree.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace visaccess::raycast {

const char* embree_error_name(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "unknown Embree error";
}

// Every hit is rejected, so traversal visits them all; only back faces are kept.
void collect_back_faces(const RTCFilterFunctionNArguments* args) {
    // rtcIntersect1 filters one ray at a time (N == 1).
    const auto* ray = reinterpret_cast<const BodyRay*>(args->context);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, 0);
    if (ray->normals[prim].dot(ray->direction) > 0.0)
        ray->hits->push_back({RTCRayN_tfar(args->ray, args->N, 0), prim});
    args->valid[0] = 0;
}

// Environment hits outside the clip are rejected, so traversal goes on to the next one.
void keep_inside_clip(const RTCFilterFunctionNArguments* args) {
    const auto& clip = *static_cast<const Clip*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const double t = RTCRayN_tfar(args->ray, args->N, i);
        const Vec3 p(RTCRayN_org_x(args->ray, args->N, i) + t * RTCRayN_dir_x(args->ray, args->N, i),
                     RTCRayN_org_y(args->ray, args->N, i) + t * RTCRayN_dir_y(args->ray, args->N, i),
                     RTCRayN_org_z(args->ray, args->N, i) + t * RTCRayN_dir_z(args->ray, args->N, i));
        if (!clip.contains(p)) args->valid[i] = 0;
    }
}

void keep_if_switched_on(const RTCFilterFunctionNArguments* args) {
    const auto& mesh = *static_cast<const SwitchableMesh*>(args->geometryUserPtr);
    if (!mesh.on) {
        for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
        return;
    }
    RTCFilterFunctionNArguments clipped = *args;
    clipped.geometryUserPtr = const_cast<Clip*>(mesh.clip);
    keep_inside_clip(&clipped);
}

void cell_bounds(const RTCBoundsFunctionArguments* args) {
    const auto& boxes = *static_cast<const CellBoxes*>(args->geometryUserPtr);
    const std::size_t i = 3 * std::size_t{args->primID};
    RTCBounds& b = *args->bounds_o;
    b.lower_x = boxes.lo[i], b.lower_y = boxes.lo[i + 1], b.lower_z = boxes.lo[i + 2];
    b.upper_x = boxes.hi[i], b.upper_y = boxes.hi[i + 1], b.upper_z = boxes.hi[i + 2];
}

// The nearest of a box's entry and exit points that lies inside the clip: GL draws both
// faces of a cell and discards fragments outside the clip, so the one behind may show.
void cell_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto& boxes = *static_cast<const CellBoxes*>(args->geometryUserPtr);
    const std::size_t b = 3 * std::size_t{args->primID};
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const Vec3 o(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i));
        const Vec3 d(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i));
        double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
        int entry_axis = 0, exit_axis = 0;
        bool miss = false;
        for (int k = 0; k < 3 && !miss; ++k) {
            const double lo = boxes.lo[b + k], hi = boxes.hi[b + k];
            if (d[k] == 0.0) {
                miss = o[k] < lo || o[k] > hi;
                continue;
            }
            double near = (lo - o[k]) / d[k], far = (hi - o[k]) / d[k];
            if (near > far) std::swap(near, far);
            if (near > t0) t0 = near, entry_axis = k;
            if (far < t1) t1 = far, exit_axis = k;
        }
        if (miss || t0 > t1) continue;
        const double tnear = RTCRayN_tnear(ray, args->N, i);
        float& tfar = RTCRayN_tfar(ray, args->N, i);
        for (const auto& [t, axis] : {std::pair{t0, entry_axis}, std::pair{t1, exit_axis}}) {
            if (t < tnear || t > double(tfar) || !boxes.clip->contains(o + t * d)) continue;
            tfar = static_cast<float>(t);
            RTCHitN_Ng_x(hit, args->N, i) = axis == 0 ? 1.0f : 0.0f;
            RTCHitN_Ng_y(hit, args->N, i) = axis == 1 ? 1.0f : 0.0f;
            RTCHitN_Ng_z(hit, args->N, i) = axis == 2 ? 1.0f : 0.0f;
            RTCHitN_u(hit, args->N, i) = 0.0f;
            RTCHitN_v(hit, args->N, i) = 0.0f;
            RTCHitN_primID(hit, args->N, i) = args->primID;
            RTCHitN_geomID(hit, args->N, i) = args->geomID;
            RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
            break;
        }
    }
}

}  // namespace visaccess::raycast
