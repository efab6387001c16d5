/* A fault injector for the GL robustness tests, loaded with LD_PRELOAD into the real
 * visaccess on the real Mesa. visaccess resolves every GL entry point through the context's
 * own OSMesaGetProcAddress / eglGetProcAddress (glad); this library defines both, forwards
 * them to Mesa's, and for the one call that VISACCESS_GL_FAULT names hands back a wrapper:
 *
 *   framebuffer_incomplete  glCheckFramebufferStatus answers GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
 *   query_begin_fails       glBeginQuery is made on query 0: GL raises GL_INVALID_OPERATION,
 *                           no query runs, and the result variable keeps its 0
 *   query_read_fails        glGetQueryObjectui64v reads a name that is no query: GL raises
 *                           GL_INVALID_OPERATION and writes nothing (the 0 stays)
 *
 * Everything else, the oracle's code and the driver included, is the product's own path;
 * the errors in the query cases are raised by Mesa itself. Without VISACCESS_GL_FAULT the
 * library changes nothing (a test checks that too). Built only by the tests. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef void (*proc)(void);
typedef unsigned int GLenum;
typedef unsigned int GLuint;
typedef uint64_t GLuint64;

#define GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT 0x8CD6

static GLenum (*real_check_framebuffer_status)(GLenum);
static void (*real_begin_query)(GLenum, GLuint);
static void (*real_get_query_object_ui64v)(GLuint, GLenum, GLuint64*);

static GLenum check_framebuffer_status(GLenum target) {
    real_check_framebuffer_status(target);
    return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
}
static void begin_query(GLenum target, GLuint id) {
    (void)id;
    real_begin_query(target, 0);
}
static void get_query_object_ui64v(GLuint id, GLenum pname, GLuint64* params) {
    real_get_query_object_ui64v(id + 0x7fff0000u, pname, params);
}

static int fault_is(const char* name) {
    const char* f = getenv("VISACCESS_GL_FAULT");
    return f && strcmp(f, name) == 0;
}

/* The wrapper for `name` when its fault is asked for, else Mesa's own entry point. */
static proc inject(const char* name, proc real) {
    if (!real) return real;
    if (strcmp(name, "glCheckFramebufferStatus") == 0 && fault_is("framebuffer_incomplete")) {
        real_check_framebuffer_status = (GLenum(*)(GLenum))real;
        return (proc)check_framebuffer_status;
    }
    if (strcmp(name, "glBeginQuery") == 0 && fault_is("query_begin_fails")) {
        real_begin_query = (void (*)(GLenum, GLuint))real;
        return (proc)begin_query;
    }
    if (strcmp(name, "glGetQueryObjectui64v") == 0 && fault_is("query_read_fails")) {
        real_get_query_object_ui64v = (void (*)(GLuint, GLenum, GLuint64*))real;
        return (proc)get_query_object_ui64v;
    }
    return real;
}

proc OSMesaGetProcAddress(const char* name) {
    proc (*next)(const char*) = (proc(*)(const char*))dlsym(RTLD_NEXT, "OSMesaGetProcAddress");
    return next ? inject(name, next(name)) : 0;
}

proc eglGetProcAddress(const char* name) {
    proc (*next)(const char*) = (proc(*)(const char*))dlsym(RTLD_NEXT, "eglGetProcAddress");
    return next ? inject(name, next(name)) : 0;
}
