#include "visaccess/core/error.hpp"

#include <exception>
#include <iostream>

namespace visaccess {

static std::string format_location(const SourceLocation& w, const std::string& message) {
    return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": error: " + message;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(format_location(where, message)), where_(std::move(where)), message_(message) {}

int report_current_error(const char* program) {
    try {
        throw;
    } catch (const InputError& e) {
        std::cerr << e.what() << "\n";  // already FILE:LINE:COL: error: ...
        return 2;
    } catch (const UsageError& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return 2;
    } catch (const ContextUnavailable& e) {
        std::cerr << program << ": error: no GL context: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return 1;
    } catch (...) {
        std::cerr << program << ": error: unknown failure\n";
        return 1;
    }
}

}  // namespace visaccess
