#pragma once
// Embree 3's entry points, from libembree3 opened at run time (core/system_library.hpp):
// its loading (about 4 ms with TBB's) is paid by the commands that cast rays, not by every
// visaccess process. The members carry the C API's names, so a call reads
// embree().rtcCommitScene(scene) where it read rtcCommitScene(scene); rtcInitIntersectContext
// is inline in Embree's header and stays as it is.
#include <embree3/rtcore.h>

// Every Embree function visaccess calls.
#define VISACCESS_EMBREE_FUNCTIONS(F)                                                                                  \
    F(rtcNewDevice) F(rtcReleaseDevice) F(rtcGetDeviceError) F(rtcGetDeviceProperty) F(rtcSetDeviceErrorFunction)     \
    F(rtcNewScene) F(rtcReleaseScene) F(rtcSetSceneFlags) F(rtcCommitScene) F(rtcAttachGeometry) F(rtcDetachGeometry) \
    F(rtcNewGeometry) F(rtcReleaseGeometry) F(rtcCommitGeometry) F(rtcSetNewGeometryBuffer) F(rtcSetGeometryUserData)  \
    F(rtcSetGeometryUserPrimitiveCount) F(rtcSetGeometryBoundsFunction) F(rtcSetGeometryIntersectFunction)            \
    F(rtcSetGeometryIntersectFilterFunction) F(rtcIntersect1) F(rtcIntersect16)

namespace visaccess {

struct EmbreeApi {
    EmbreeApi();
#define VISACCESS_EMBREE_MEMBER(name) decltype(&::name) name = nullptr;
    VISACCESS_EMBREE_FUNCTIONS(VISACCESS_EMBREE_MEMBER)
#undef VISACCESS_EMBREE_MEMBER
};

// Opened on first use; throws OracleFailure naming the library when it cannot be (and
// tries again on the next call).
const EmbreeApi& embree();

}  // namespace visaccess
