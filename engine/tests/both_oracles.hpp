#pragma once
// The ray caster, then GL on OSMesa where a context can be made (a test then runs on the
// ray caster alone, and says so): for tests that check both oracles count alike.
#include <cstdio>
#include <memory>
#include <vector>

#include "visaccess/oracle/gl/gl_oracle.hpp"
#include "visaccess/oracle/raycast/raycast_oracle.hpp"

namespace visaccess::test {

inline std::vector<std::unique_ptr<Oracle>> both_oracles() {
    std::vector<std::unique_ptr<Oracle>> oracles;
    oracles.push_back(make_raycast_oracle(2));
    try {
        oracles.push_back(make_gl_oracle(GlBackend::osmesa));
    } catch (const ContextUnavailable& e) {
        std::printf("no osmesa context (%s): the ray caster alone\n", e.what());
    }
    return oracles;
}

}  // namespace visaccess::test
