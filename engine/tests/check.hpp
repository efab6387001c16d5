#pragma once
// visaccess's own small test header: named cases, checks that print FILE:LINE and both
// sides, a closing "N passed, M failed" line, non-zero exit on any failure.
//
//   TEST_CASE(box_has_twelve_triangles) { CHECK_EQ(make_box({1, 1, 1}).triangles.size(), 12u); }
//   int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
//
// How ctest runs them (cmake/CheckCases.cmake): `--list` prints every case name, one a
// line; `--case NAME` runs that case alone, so that each case is its own ctest entry.
// By hand, a word given on the command line runs the cases whose names contain it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace visaccess::test {

struct Case {
    std::string name;
    std::function<void()> body;
};

inline std::vector<Case>& registry() {
    static std::vector<Case> cases;
    return cases;
}

inline int& failures_in_case() {
    static int n = 0;
    return n;
}

// TEST_CASE registers through this; a table of cases registers each row with add_case.
inline void add_case(std::string name, std::function<void()> body) {
    registry().push_back({std::move(name), std::move(body)});
}

struct Register {
    Register(const char* name, std::function<void()> body) { add_case(name, std::move(body)); }
};

inline void fail(const char* file, int line, const std::string& what) {
    std::cerr << file << ":" << line << ": check failed: " << what << "\n";
    ++failures_in_case();
}

template <typename T>
std::string show(const T& v) {
    std::ostringstream s;
    if constexpr (requires { s << v; }) s << v;
    else s << "(unprintable)";
    return s.str();
}

// Thrown by REQUIRE to stop a case whose later checks would be meaningless.
struct Abort {};

// Thrown by SKIP: the case cannot run here (no GL context), which is not a failure, unless
// a check of the case failed before it (then the case fails). When every case that ran was
// skipped, the exit code is skip_exit_code (ctest's SKIP_RETURN_CODE: the test shows as
// skipped, with the reason in its output).
struct Skip {
    std::string reason;
};
inline constexpr int skip_exit_code = 77;

// A case name becomes part of a ctest name and a command-line argument: letters, digits
// and underscores only, and no two alike.
inline std::string registry_defect() {
    std::vector<std::string> names;
    for (const Case& c : registry()) {
        const bool plain = !c.name.empty() && std::all_of(c.name.begin(), c.name.end(), [](char ch) {
            return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
        });
        if (!plain) return "case name '" + c.name + "' must be letters, digits and underscores";
        names.push_back(c.name);
    }
    std::sort(names.begin(), names.end());
    const auto twice = std::adjacent_find(names.begin(), names.end());
    return twice == names.end() ? "" : "two cases are named '" + *twice + "'";
}

inline int run_all(int argc, char** argv) {
    if (const std::string defect = registry_defect(); !defect.empty()) {
        std::cerr << defect << "\n";
        return 1;
    }
    const std::string first = argc > 1 ? argv[1] : "";
    if (first == "--list") {
        for (const Case& c : registry()) std::cout << c.name << "\n";
        return 0;
    }
    const bool exact = first == "--case";
    if (exact && argc != 3) {
        std::cerr << "usage: " << argv[0] << " [--list | --case NAME | WORD]\n";
        return 1;
    }
    const std::string filter = exact ? argv[2] : first;
    int passed = 0, failed = 0, skipped = 0;
    for (const Case& c : registry()) {
        if (exact ? c.name != filter : c.name.find(filter) == std::string::npos) continue;
        failures_in_case() = 0;
        try {
            c.body();
        } catch (const Abort&) {
        } catch (const Skip& s) {
            // A skip after failed checks is a failure: what was checked before it counts.
            if (failures_in_case() == 0) {
                std::cout << "[skip] " << c.name << ": " << s.reason << "\n";
                ++skipped;
                continue;
            }
            std::cerr << c.name << ": skipped (" << s.reason << ") after " << failures_in_case() << " failed check(s)\n";
        } catch (const std::exception& e) {
            std::cerr << c.name << ": unexpected exception: " << e.what() << "\n";
            ++failures_in_case();
        }
        const bool ok = failures_in_case() == 0;
        std::cout << (ok ? "[pass] " : "[FAIL] ") << c.name << "\n";
        (ok ? passed : failed)++;
    }
    if (passed + failed + skipped == 0) {
        std::cout << (exact ? "no case named '" : "no case matches '") << filter << "'\n";
        return 1;
    }
    std::cout << passed << " passed, " << failed << " failed, " << skipped << " skipped\n";
    if (failed) return 1;
    return passed == 0 ? skip_exit_code : 0;
}

}  // namespace visaccess::test

#define VA_CAT2(a, b) a##b
#define VA_CAT(a, b) VA_CAT2(a, b)
#define TEST_CASE(name)                                                                       \
    static void VA_CAT(test_, name)();                                                        \
    static const visaccess::test::Register VA_CAT(register_, name)(#name, VA_CAT(test_, name)); \
    static void VA_CAT(test_, name)()

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) visaccess::test::fail(__FILE__, __LINE__, #cond);    \
    } while (0)

#define SKIP(reason) throw visaccess::test::Skip{reason}

#define REQUIRE(cond)                                                      \
    do {                                                                   \
        if (!(cond)) {                                                     \
            visaccess::test::fail(__FILE__, __LINE__, #cond);             \
            throw visaccess::test::Abort{};                                \
        }                                                                  \
    } while (0)

#define CHECK_EQ(a, b)                                                                              \
    do {                                                                                            \
        const auto& va_a = (a);                                                                     \
        const auto& va_b = (b);                                                                     \
        if (!(va_a == va_b))                                                                        \
            visaccess::test::fail(__FILE__, __LINE__,                                               \
                                  std::string(#a " == " #b ": ") + visaccess::test::show(va_a) +    \
                                      " vs " + visaccess::test::show(va_b));                        \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                                                       \
    do {                                                                                            \
        const double va_a = (a), va_b = (b);                                                        \
        if (!(std::abs(va_a - va_b) <= (tol)))                                                      \
            visaccess::test::fail(__FILE__, __LINE__,                                               \
                                  std::string(#a " ~ " #b ": ") + std::to_string(va_a) + " vs " +   \
                                      std::to_string(va_b) + " (tolerance " + std::to_string(tol) + ")"); \
    } while (0)

// Matrix/vector comparison, element-wise (as FCL's eigen_matrix_compare): prints both sides.
#define CHECK_MATRIX_NEAR(a, b, tol)                                                                \
    do {                                                                                            \
        const auto va_a = (a).eval();                                                               \
        const auto va_b = (b).eval();                                                               \
        if (!((va_a - va_b).cwiseAbs().maxCoeff() <= (tol))) {                                      \
            std::ostringstream va_s;                                                                \
            va_s << #a " ~ " #b ":\n" << va_a << "\nvs\n" << va_b << "\n(tolerance " << (tol) << ")"; \
            visaccess::test::fail(__FILE__, __LINE__, va_s.str());                                  \
        }                                                                                           \
    } while (0)

// The statement must throw E.
#define CHECK_THROWS(E, stmt)                                                                       \
    do {                                                                                            \
        bool va_threw = false;                                                                      \
        try {                                                                                       \
            stmt;                                                                                   \
        } catch (const E&) {                                                                        \
            va_threw = true;                                                                        \
        }                                                                                           \
        if (!va_threw) visaccess::test::fail(__FILE__, __LINE__, #stmt " did not throw " #E);      \
    } while (0)
