#include "visaccess/oracle/raycast/embree_api.hpp"

#include <string>

#include "visaccess/core/error.hpp"
#include "visaccess/core/system_library.hpp"

namespace visaccess {
namespace {

void no_embree(const std::string& message) { throw OracleFailure(message); }

}  // namespace

EmbreeApi::EmbreeApi() {
    const SystemLibrary library("the ray caster", "libembree3.so.3", "VISACCESS_EMBREE_LIBRARY", "install libembree3-3",
                                no_embree);
#define VISACCESS_EMBREE_LOAD(name) name = library.function<decltype(name)>(#name);
    VISACCESS_EMBREE_FUNCTIONS(VISACCESS_EMBREE_LOAD)
#undef VISACCESS_EMBREE_LOAD
}

const EmbreeApi& embree() {
    static const EmbreeApi api;  // a throw leaves it unmade: the next call tries again
    return api;
}

}  // namespace visaccess
