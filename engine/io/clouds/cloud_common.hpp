#pragma once
// Internal to the cloud readers and writers (not installed): what every format shares, the
// points limit, errors at a line or at a byte offset, and point arrays reserved so that
// filling them is cheap.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace visaccess::detail {

constexpr std::uint64_t kMaxPoints = 50'000'000;

std::string points_limit_text();

std::string errno_text(int error);

[[noreturn]] void fail_at(const std::string& file, std::size_t line, std::size_t column, const std::string& message);

// A binary body has no lines: its errors carry line 0 and say the byte offset.
[[noreturn]] void fail_in_body(const std::string& file, const std::string& message);

// Filling a fresh array of millions of points costs one page fault per 4 KiB page, and on a
// virtual machine each can take 10 us: more than decoding. A hint for transparent huge pages
// on the untouched array cuts that 512-fold; where THP is off it changes nothing.
void advise_huge_pages(const void* data, std::size_t bytes);

template <typename T>
void reserve_points(std::vector<T>& points, std::size_t count) {
    points.reserve(count);
    advise_huge_pages(points.data(), count * sizeof(T));
}

}  // namespace visaccess::detail
