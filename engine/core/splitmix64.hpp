#pragma once
// splitmix64: a seeded generator whose output is fixed on every platform and library,
// unlike the std distributions; what RANSAC and the benches' generated scenes draw from.
#include <cstddef>
#include <cstdint>

namespace visaccess {

struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, n): multiply-shift on the high 32 bits (a modulo past 2^32).
    std::size_t below(std::size_t n) {
        if (n > 0xffffffffull) return static_cast<std::size_t>(next() % n);
        return static_cast<std::size_t>(((next() >> 32) * std::uint64_t{n}) >> 32);
    }
    // Uniform in [lo, hi), from the top 53 bits.
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }
};

}  // namespace visaccess
