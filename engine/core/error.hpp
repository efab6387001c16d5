#pragma once
// Error kinds that map to the CLI's exit codes: bad input (2), no GL (3), anything else (1).
#include <cstddef>
#include <stdexcept>
#include <string>

namespace visaccess {

// A position in an input file; line and column are 1-based.
struct SourceLocation {
    std::string file;
    std::size_t line = 0;
    std::size_t column = 0;
};

// Bad user input. what() is "FILE:LINE:COL: error: MESSAGE".
class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

// A bad command line (exit 2, like any other bad input).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A rendering context could not be created (no OSMesa, no EGL display, no GL 3.3).
class ContextUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A GL or Embree call failed mid-analysis: never reported as a sample count.
class OracleFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Prints the error being handled as `program` reports it and returns its exit code:
// 2 bad input or usage, 3 no GL context, 1 anything else. Call from a catch block.
int report_current_error(const char* program);

}  // namespace visaccess
