#pragma once
// GL error checks and shader compiling, shared by the oracle's passes and the scene
// pictures: every failure is an OracleFailure, never a silent zero.
#include <glad/gl.h>

#include <string>

namespace visaccess::gl {

// Checked after every step in every build: a failed step must never read as "0 samples".
// Debug builds also report the driver's own words, through KHR_debug where it is offered.
void check_gl(const char* step);
// Debug builds: the driver's error messages collected for check_gl (KHR_debug).
void enable_debug_output();
// A compiled shader; throws OracleFailure with the driver's log.
GLuint compile(GLenum type, const std::string& text);
// Forgets the debug message a refused call left (a refused program binary is no failure).
void clear_debug_message();

}  // namespace visaccess::gl
