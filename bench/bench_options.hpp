#pragma once
// The benches' command lines, on CLI11 as the visaccess command line is (engine/cli/main.cpp):
// each bench declares its options on a CLI::App, these add the ones several share (--repeat,
// --backend, and the paper fixture's benches' --repeat --quick --scene), and
// parse_command_line runs it. Help is generated (-h, --help: exit 0); bad usage is a
// UsageError (report_current_error: exit 2) with the message the option gives.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "visaccess/core/error.hpp"
#include "visaccess/oracle/gl/gl_oracle.hpp"

namespace visaccess::bench {

// A whole number from lo to hi, or a UsageError "NAME must be a whole number from LO to HI".
inline long whole_number(const std::string& name, const std::string& text, long lo, long hi) {
    char* end = nullptr;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || n < lo || n > hi)
        throw UsageError(name + " must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return n;
}

// NAME N into `value`, a whole number from lo to hi (checked when parsed, with the message above).
template <typename Int>
CLI::Option* add_whole_number(CLI::App& app, const std::string& name, Int& value, long lo, long hi, const std::string& what) {
    return app
        .add_option_function<std::string>(
            name, [&value, name, lo, hi](const std::string& text) { value = static_cast<Int>(whole_number(name, text, lo, hi)); },
            what + " (" + std::to_string(lo) + " to " + std::to_string(hi) + ", default " + std::to_string(value) + ")")
        ->type_name("N");
}

inline CLI::Option* add_repeat(CLI::App& app, int& repeat, long most) {
    return add_whole_number(app, "--repeat", repeat, 1, most, "timed runs of each measurement, after one warm-up");
}

// --backend osmesa|egl.
inline CLI::Option* add_backend(CLI::App& app, GlBackend& backend) {
    return app
        .add_option_function<std::string>(
            "--backend",
            [&backend](const std::string& b) {
                if (b != "osmesa" && b != "egl") throw UsageError("--backend must be osmesa or egl");
                backend = b == "osmesa" ? GlBackend::osmesa : GlBackend::egl;
            },
            "the GL context (default osmesa when built; egl uses a GPU device when present)")
        ->type_name("osmesa|egl");
}

// The bench's name in its generated usage line: argv[0] without its folder.
inline std::string program_name(int argc, char** argv) {
    return argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "";
}

// Parses; false when help was asked for and printed.
inline bool parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return false;
    } catch (const CLI::ParseError& e) {
        // An unknown option, a missing value, an extra argument: bad usage, exit 2.
        throw UsageError(std::string(e.what()) + " (try --help)");
    }
    return true;
}

// The benches built on the paper fixture (visaccess-bench-world, visaccess-bench-speed):
// [--repeat N] [--quick] [--scene PAPER_SCENE].
struct PaperBenchOptions {
    int repeat = 5;
    bool quick = false;
    std::string scene;
};

// The options (the scene `paper_scene` unless --scene), or nothing when --help printed the
// generated help, with `description` above the options. Bad usage throws UsageError.
inline std::optional<PaperBenchOptions> parse_paper_bench_options(int argc, char** argv, const char* description,
                                                                  std::string paper_scene) {
    PaperBenchOptions o;
    o.scene = std::move(paper_scene);
    CLI::App app(description, program_name(argc, argv));
    add_repeat(app, o.repeat, 1000);
    app.add_flag("--quick", o.quick, "fewer sizes and repeats");
    app.add_option("--scene", o.scene, "the paper fixture (default scenes/paper_cereal_box.yaml)")->type_name("PAPER_SCENE");
    if (!parse_command_line(app, argc, argv)) return std::nullopt;
    return o;
}

}  // namespace visaccess::bench
