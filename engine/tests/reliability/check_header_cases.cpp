// Cases of the project's check header (check.hpp) whose outcome is the test: run one at a
// time by reliability.check_header_* (engine/tests/reliability/CMakeLists.txt), which expect
// their exit codes and closing lines. Not a test suite of its own: some of these fail on
// purpose.
#include "check.hpp"

TEST_CASE(skip_after_a_failed_check) {
    CHECK_EQ(1, 2);
    SKIP("no GL here");
}

TEST_CASE(skip_alone) { SKIP("no GL here"); }

TEST_CASE(skip_after_passed_checks) {
    CHECK_EQ(1, 1);
    SKIP("no GL here");
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
