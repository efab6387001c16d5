#pragma once
// Named, typed thresholds for comparing sample counts (as dEQP's and piglit's
// comparators): |a - b| <= absolute + relative * max(a, b). Verdicts (zero vs non-zero)
// are compared exactly, always: a tolerance never turns a blocked way into a free one.
#include <algorithm>
#include <cstdint>

namespace visaccess {

struct CountTolerance {
    const char* name;
    std::uint64_t absolute;  // samples
    double relative;         // fraction of the larger count
    bool verdicts_only = false;  // any two non-zero counts agree (and of any grid: settings.counts not compared)
    std::uint64_t allowed(std::uint64_t a, std::uint64_t b) const {
        return absolute + static_cast<std::uint64_t>(relative * static_cast<double>(std::max(a, b)));
    }
    bool accepts(std::uint64_t a, std::uint64_t b) const {
        if (verdicts_only) return (a == 0) == (b == 0);
        const std::uint64_t d = a > b ? a - b : b - a;
        return d <= allowed(a, b);
    }
};

// GL rasterization against the ray caster on the same pixel centres. Both use float
// vertices and count a shared edge once, so they differ only at pixel centres that lie
// almost exactly on a silhouette edge: GL snaps vertices to its subpixel grid (llvmpipe:
// 8 bits, 1/256 pixel, ~2 um at 0.5 mm) and applies the top-left fill rule, the ray
// caster takes exact float edges and keeps a centre on an edge. Such centres come along
// an edge, never as a region: 4 samples absolute covers the corners of tiny bodies, 0.5 %
// a grazing row along the silhouette of a large one. Geometry narrower than 1/128 pixel
// over a pixel centre can flip a verdict; `compare` reports it (README, Known limits).
inline constexpr CountTolerance oracle_agreement{"oracle-agreement", 4, 0.005};

// A fresh GL result against its golden (same oracle, possibly another Mesa or GPU):
// the same reasons, with room for another rasterizer's rounding.
inline constexpr CountTolerance golden_counts{"golden-counts", 4, 0.005};

// The same rasterizer through two context backends (OSMesa and EGL on llvmpipe): exact.
inline constexpr CountTolerance exact_counts{"exact", 0, 0.0};

// Fast counts against full ones (analysis.counts): a blocked query's count may come from the
// coarse grid, so only zero against non-zero is compared; verdicts, samples tried and
// bisected values must be the same.
inline constexpr CountTolerance verdicts_only{"verdicts", 0, 0.0, true};

// Bisected values: stand-offs and clearances are found by bisection to one pixel (the
// resolution), overlaps are made of stand-offs. Where two runs answer one borderline query
// differently (a verdict within oracle-agreement's reach, above), the bisections part there
// and end within one step of each other: one pixel for a length, one pixel over the finger
// length for an overlap. Verdicts (accessible or not) are still compared exactly.
struct BisectionTolerance {
    const char* name;
    double pixels;
    // The most two lengths (metres) may differ at this resolution; a hair more for rounding.
    double length(double resolution) const { return pixels * resolution * (1 + 1e-9) + 1e-12; }
    double overlap(double resolution, double finger_length) const { return length(resolution) / finger_length; }
};

inline constexpr BisectionTolerance one_pixel{"one-pixel", 1.0};
inline constexpr BisectionTolerance exact_bisection{"exact", 0.0};

}  // namespace visaccess
