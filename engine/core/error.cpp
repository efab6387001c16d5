#include "core/error.hpp"

namespace visaccess {

static std::string format_location(const SourceLocation& w, const std::string& message) {
    return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": error: " + message;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(format_location(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace visaccess
