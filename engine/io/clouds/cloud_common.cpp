#include "cloud_common.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <system_error>

#include "visaccess/core/error.hpp"

namespace visaccess::detail {

std::string points_limit_text() { return "the limit is " + std::to_string(kMaxPoints) + " points"; }

std::string errno_text(int error) { return std::generic_category().message(error); }

void fail_at(const std::string& file, std::size_t line, std::size_t column, const std::string& message) {
    throw InputError(SourceLocation{file, line, column}, message);
}

void fail_in_body(const std::string& file, const std::string& message) { fail_at(file, 0, 0, message); }

void advise_huge_pages(const void* data, std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (bytes < 4 * kHugePage) return;
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace visaccess::detail
