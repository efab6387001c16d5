#include "report_writers.hpp"

#include <cstdio>
#include <sstream>

namespace visaccess::bench {
namespace {

std::string ms(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", v);
    return buf;
}

std::string ratio(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, v >= 10 ? "%.0fx" : v >= 1 ? "%.1fx" : "%.2fx", v);
    return buf;
}

std::string thousands(std::uint64_t n) {
    char buf[32];
    if (n >= 10'000'000) std::snprintf(buf, sizeof buf, "%.0fM", double(n) / 1e6);
    else if (n >= 10'000) std::snprintf(buf, sizeof buf, "%.0fk", double(n) / 1e3);
    else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
    return buf;
}

// "5.41 / 6.02" (median / p95), or the cell's reason.
std::string cell_text(const Json& cell) {
    if (cell.contains("text")) return cell["text"].get<std::string>();
    return ms(cell["median"].get<double>()) + " / " + ms(cell["p95"].get<double>());
}

// What a cell's run did, in a few words: "13 queries, 5 passes, 1.4k triangles".
std::string counters_text(const Json& cell) {
    if (!cell.contains("counters")) return "";
    std::string out;
    const auto add = [&](const char* key, const char* what) {
        const auto n = cell["counters"].value(key, std::uint64_t{0});
        if (n) out += (out.empty() ? "" : ", ") + thousands(n) + " " + what;
    };
    add("analysis.queries", "queries");
    add("analysis.environment_passes", "passes");
    add("gl.triangles_drawn", "triangles");
    add("raycast.rays_cast", "rays");
    add("octree.cells_emitted", "cells");
    return out;
}

// "2 missed, 1 false reject": an FCL column's disagreements with the exact check.
std::string misses_text(const Json& column) {
    const auto fa = column["false_accepts"].get<std::size_t>(), fr = column["false_rejects"].get<std::size_t>();
    std::string s = fa ? std::to_string(fa) + " missed" : "";
    if (fr) s += (s.empty() ? "" : ", ") + std::to_string(fr) + " false reject" + (fr > 1 ? "s" : "");
    return s;
}

// The first three places of a column's disagreements, and how many more.
std::string where_text(const Json& where) {
    std::string out;
    std::size_t shown = 0;
    for (const Json& w : where) {
        if (shown++ == 3) {
            out += "; and " + std::to_string(where.size() - 3) + " more";
            break;
        }
        out += (out.empty() ? "" : "; ") + w.get<std::string>();
    }
    return out;
}

std::string md_escape(std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

Json timing_cell(const Summary& s, const StatsSnapshot& counted) {
    Json counters = Json::object();
    for (const auto& [name, n] : counted.counters)
        if (n) counters[name] = n;
    return {{"runs", s.runs}, {"min", s.min}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"counters", counters}};
}

Json text_cell(const std::string& why) { return {{"text", why}}; }

Json fcl_goal_entry(const std::string& scene, const std::string& source, double gl_fast_ms, std::size_t gl_fast_runs,
                    const std::vector<FclColumnResult>& columns) {
    Json cols = Json::array();
    const FclColumnResult* fastest = nullptr;
    for (const FclColumnResult& c : columns) {
        cols.push_back({{"key", c.key}, {"title", c.title}, {"ms", c.ms}, {"runs", c.runs}, {"over_gl_fast", c.ms / gl_fast_ms},
                        {"queries", c.queries}, {"false_accepts", c.false_accepts}, {"false_rejects", c.false_rejects},
                        {"where", c.where}});
        if (c.false_accepts + c.false_rejects == 0 && (!fastest || c.ms < fastest->ms)) fastest = &c;
    }
    Json e = {{"scene", scene}, {"source", source}, {"gl_fast_ms", gl_fast_ms}, {"gl_fast_runs", gl_fast_runs},
              {"fcl_columns", cols}};
    if (fastest) {
        e["fastest_clean_fcl"] = fastest->key;
        e["fastest_clean_fcl_title"] = fastest->title;
        e["fastest_clean_fcl_ms"] = fastest->ms;
        e["gl_fast_over_fastest_clean_fcl"] = gl_fast_ms / fastest->ms;
    }
    return e;
}

std::string report_markdown(const Json& r) {
    std::ostringstream o;
    const Json& m = r["machine"];
    const Json& s = r["settings"];
    o << "# visaccess: Table I of the paper, reproduced and extended\n\n";
    o << "| | |\n| --- | --- |\n";
    o << "| CPU | " << m["cpu"].get<std::string>() << ", " << m["cores"].get<unsigned>() << " hardware threads |\n";
    o << "| Mesa / LLVM | " << m["mesa"].get<std::string>() << " / " << m["llvm"].get<std::string>() << " |\n";
    o << "| LP_NUM_THREADS | " << m["lp_num_threads"].get<std::string>() << " |\n";
    for (const auto& [key, text] : r["renderers"].items()) o << "| " << key << " | " << md_escape(text.get<std::string>()) << " |\n";
    o << "| scene, resolution | " << s["scene"].get<std::string>() << ", " << s["resolution_cm"].get<double>() << " cm ("
      << s["grid"][0].get<int>() << " x " << s["grid"][1].get<int>() << " pixels over the workspace) |\n";
    o << "| runs | " << s["warmup"].get<int>() << " warm-up, then " << s["repeat"].get<int>()
      << " timed runs of each column, interleaved" << (s["quick"].get<bool>() ? " (--quick)" : "") << " |\n";
    o << "| commit | " << m["commit"].get<std::string>() << " |\n\n";
    o << "Times in ms, **median / p95**. The paper's figures are from a Pentium 4 2.8 GHz with a GeForce 6600GT.\n\n";

    o << "## Table I\n\n| row |";
    for (const Json& c : r["columns"]) o << " " << c["title"].get<std::string>() << " |";
    o << " paper | ratios |\n| --- |";
    for (std::size_t i = 0; i < r["columns"].size(); ++i) o << " ---: |";
    o << " ---: | --- |\n";
    for (const Json& row : r["rows"]) {
        o << "| " << md_escape(row["label"].get<std::string>()) << " |";
        for (const Json& c : r["columns"]) {
            const std::string key = c["key"].get<std::string>();
            o << " " << (row["cells"].contains(key) ? md_escape(cell_text(row["cells"][key])) : "") << " |";
        }
        o << " " << (row["paper_ms"].is_null() ? "" : ms(row["paper_ms"].get<double>())) << " | "
          << md_escape(row.value("ratios", "")) << " |\n";
    }
    o << "\n";
    for (const Json& row : r["rows"])
        if (row.contains("note")) o << "- **" << row["label"].get<std::string>() << "**: " << row["note"].get<std::string>() << "\n";
    o << "\nWhat one run of each column did (the timers' counters):\n\n";
    for (const Json& row : r["rows"])
        for (const Json& c : r["columns"]) {
            const std::string key = c["key"].get<std::string>();
            if (!row["cells"].contains(key)) continue;
            const std::string t = counters_text(row["cells"][key]);
            if (!t.empty()) o << "- " << row["label"].get<std::string>() << ", " << c["title"].get<std::string>() << ": " << t << "\n";
        }

    o << "\n## Figures to reach\n\nGL (OSMesa) analysis time on each scene, and how the others compare with it "
         "(ratios of medians; > 1: slower than GL). The floor is one environment pass and one query of the "
         "target per direction, nothing else. GL with fast counts gives the same verdicts as full counts "
         "(only blocked counts may come from a coarser grid), so it is the GL to set beside FCL, which "
         "answers verdicts only.\n\n";
    o << "| scene | grid | GL median | GL / paper 13 ms | GL / paper 20 ms | EGL / GL | ray caster / GL | FCL continuous / GL "
         "| FCL discrete / GL | GL analysis / floor | ray caster analysis / floor | GL fast counts | FCL continuous / GL fast |\n";
    o << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Json& f : r["figures"]) {
        const auto cell = [&](const char* key) {
            return f.contains(key) && f[key].is_number() ? ratio(f[key].get<double>()) : f.value(key, Json("")).is_string() ? f.value(key, std::string()) : std::string();
        };
        o << "| " << f["scene"].get<std::string>() << " | " << f["grid"].get<std::string>() << " | "
          << ms(f["gl_ms"].get<double>()) << " | " << cell("gl_over_13") << " | " << cell("gl_over_20") << " | "
          << cell("egl_over_gl") << " | " << cell("raycast_over_gl") << " | " << cell("fcl_continuous_over_gl") << " | "
          << cell("fcl_discrete_over_gl") << " | " << cell("gl_over_floor") << " | " << cell("raycast_over_floor") << " | "
          << (f.contains("gl_fast_ms") ? ms(f["gl_fast_ms"].get<double>()) : std::string()) << " | "
          << cell("fcl_continuous_over_gl_fast") << " |\n";
    }

    if (r.contains("fcl_against_gl_fast")) {
        const Json& goal = r["fcl_against_gl_fast"];
        o << "\n## Every FCL column against GL fast counts, with its misses\n\nThe goal: GL with fast counts no slower "
             "than the fastest FCL column without misses, on every scene. Each FCL column's analysis time (median), over "
             "GL's with fast counts (< 1: FCL faster), and its verdicts against the exact check (FCL, continuous: its own "
             "prisms) on every query its own analysis asks: missed = blocked by the exact check, free by the column "
             "(false accepts); false rejects the other way. What each column is: the renderers above. "
          << goal.value("note", "") << ".\n\n";
        o << "| scene | measured | GL fast | fastest FCL without misses | its median | GL fast / it | FCL columns with misses |\n";
        o << "| --- | --- | ---: | --- | ---: | ---: | --- |\n";
        for (const Json& f : goal["scenes"]) {
            std::string missing;
            for (const Json& c : f["fcl_columns"])
                if (c["false_accepts"].get<std::size_t>() + c["false_rejects"].get<std::size_t>() > 0)
                    missing += (missing.empty() ? "" : "; ") + c["title"].get<std::string>() + ": " + misses_text(c);
            const bool clean = f.contains("fastest_clean_fcl");
            o << "| " << md_escape(f["scene"].get<std::string>()) << " | " << f["source"].get<std::string>() << ", "
              << f["gl_fast_runs"] << (f["gl_fast_runs"].get<std::size_t>() == 1 ? " run | " : " runs | ")
              << ms(f["gl_fast_ms"].get<double>()) << " | "
              << (clean ? f["fastest_clean_fcl_title"].get<std::string>() : std::string("none without misses")) << " | "
              << (clean ? ms(f["fastest_clean_fcl_ms"].get<double>()) : std::string()) << " | "
              << (clean ? ratio(f["gl_fast_over_fastest_clean_fcl"].get<double>()) : std::string()) << " | "
              << md_escape(missing.empty() ? "none" : missing) << " |\n";
        }
        o << "\n| scene | FCL column | median | runs | / GL fast | queries | missed | false rejects | where |\n";
        o << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
        for (const Json& f : goal["scenes"]) {
            const std::string scene = md_escape(f["scene"].get<std::string>());
            for (const Json& c : f["fcl_columns"])
                o << "| " << scene << " | " << c["title"].get<std::string>() << " | " << ms(c["ms"].get<double>()) << " | "
                  << c["runs"] << " | " << ratio(c["over_gl_fast"].get<double>()) << " | " << c["queries"] << " | "
                  << c["false_accepts"] << " | " << c["false_rejects"] << " | " << md_escape(where_text(c["where"])) << " |\n";
            if (f.contains("fastest_clean_fcl"))
                o << "| " << scene << " | **GL fast (" << ms(f["gl_fast_ms"].get<double>())
                  << " ms) / fastest FCL without misses (" << f["fastest_clean_fcl_title"].get<std::string>() << ")** | | | "
                  << ratio(f["gl_fast_over_fastest_clean_fcl"].get<double>()) << " | | | | |\n";
        }
    }

    o << "\n## FCL's verdicts beside ours\n\nEvery query of the GL analysis decided again on exact geometry (FCL, "
         "GST_INDEP), continuously and as discrete poses every resolution step. FCL sees exact geometry: a "
         "disagreement is a sub-pixel miss of ours (we say free, the continuous check collides) or a step too coarse "
         "of its discrete poses (we and the continuous check say blocked).\n\n";
    o << "| scene | queries | all agree | sub-pixel misses of ours | discrete step too coarse | other |\n";
    o << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Json& v : r["verdicts"])
        o << "| " << v["scene"].get<std::string>() << " | " << v["queries"] << " | " << v["agree"] << " | "
          << v["subpixel_misses"] << " | " << v["coarse_steps"] << " | " << v["other"] << " |\n";
    for (const Json& v : r["verdicts"])
        for (const Json& d : v["details"]) o << "- " << v["scene"].get<std::string>() << ": " << d.get<std::string>() << "\n";

    if (r.contains("fixtures") && !r["fixtures"].empty()) {
        o << "\n## Bundled fixtures\n\nEvery scene in `scenes/`, analysed once by `visaccess analyze` (GL, OSMesa, "
             "each scene's own resolution; one process each, so the times include no warm-up).\n\n";
        o << "| scene | grid | accessible | direction | sample | queries | analysis (ms) |\n";
        o << "| --- | --- | --- | --- | ---: | ---: | ---: |\n";
        for (const Json& f : r["fixtures"])
            o << "| " << f["scene"].get<std::string>() << " | " << f["grid"].get<std::string>() << " | "
              << (f["accessible"].get<bool>() ? "yes" : "no") << " | " << f["direction"].get<std::string>() << " | "
              << f["sample"].get<std::string>() << " | " << f["queries"] << " | " << ms(f["analysis_ms"].get<double>()) << " |\n";
    }
    if (r.contains("plots") && !r["plots"].empty()) {
        o << "\n## Sweeps\n\n";
        for (const Json& p : r["plots"])
            o << "### " << p["title"].get<std::string>() << "\n\n![" << p["title"].get<std::string>() << "]("
              << p["file"].get<std::string>() << ")\n\n" << p["caption"].get<std::string>() << "\n\n";
    }
    if (r.contains("overviews") && !r["overviews"].empty()) {
        o << "## Overviews (as the paper's Figs. 4 and 5)\n\nEach direction's environment seen along it, the target "
             "outlined in yellow, its verdict beneath.\n\n";
        for (const Json& p : r["overviews"])
            o << "- [" << p["scene"].get<std::string>() << "](" << p["file"].get<std::string>() << ")\n";
        o << "\n";
        for (const Json& p : r["overviews"])
            o << "![" << p["scene"].get<std::string>() << "](" << p["file"].get<std::string>() << ")\n\n";
    }
    return o.str();
}

std::string report_headlines(const Json& r) {
    std::ostringstream o;
    const auto cell = [&](const Json& row, const char* key) {
        return row["cells"].contains(key) ? cell_text(row["cells"][key]) : std::string("-");
    };
    o << "Table I (ms, median / p95; " << r["settings"]["scene"].get<std::string>() << " at "
      << r["settings"]["resolution_cm"].get<double>() << " cm):\n";
    for (const Json& row : r["rows"]) {
        const std::string key = row["key"].get<std::string>();
        if (key != "analysis" && key != "quality" && key != "fast" && key != "planes" && key != "octree" && key != "floor") continue;
        o << "  " << row["label"].get<std::string>() << ":";
        if (key == "planes" || key == "octree") o << " " << cell(row, "cpu");
        else
            o << " GL/OSMesa " << cell(row, "gl_osmesa") << ", GL/EGL " << cell(row, "gl_egl") << ", ray caster "
              << cell(row, "raycast") << ", FCL continuous " << cell(row, "fcl_continuous") << ", discrete "
              << cell(row, "fcl_discrete");
        if (!row["paper_ms"].is_null()) o << " (paper: " << ms(row["paper_ms"].get<double>()) << ")";
        o << "\n";
    }
    for (const Json& f : r["figures"]) {
        o << "  " << f["scene"].get<std::string>() << ": GL " << ms(f["gl_ms"].get<double>()) << " ms";
        for (const auto& [key, what] : {std::pair{"raycast_over_gl", "ray caster/GL"}, std::pair{"fcl_continuous_over_gl", "FCL-c/GL"},
                                        std::pair{"fcl_discrete_over_gl", "FCL-d/GL"}, std::pair{"gl_over_floor", "GL/floor"}})
            o << ", " << what << " " << ratio(f[key].get<double>());
        if (f.contains("gl_fast_ms"))
            o << "; fast counts: GL " << ms(f["gl_fast_ms"].get<double>()) << " ms, FCL-c/GL "
              << ratio(f["fcl_continuous_over_gl_fast"].get<double>());
        o << "\n";
    }
    if (r.contains("fcl_against_gl_fast"))
        for (const Json& f : r["fcl_against_gl_fast"]["scenes"]) {
            o << "  " << f["scene"].get<std::string>() << ": GL fast " << ms(f["gl_fast_ms"].get<double>()) << " ms";
            if (f.contains("fastest_clean_fcl"))
                o << " / fastest FCL without misses (" << f["fastest_clean_fcl_title"].get<std::string>() << ", "
                  << ms(f["fastest_clean_fcl_ms"].get<double>()) << " ms) "
                  << ratio(f["gl_fast_over_fastest_clean_fcl"].get<double>());
            else
                o << ", every FCL column has misses";
            std::string missing;
            for (const Json& c : f["fcl_columns"])
                if (c["false_accepts"].get<std::size_t>() + c["false_rejects"].get<std::size_t>() > 0)
                    missing += (missing.empty() ? "" : ", ") + c["key"].get<std::string>() + " " + misses_text(c);
            if (!missing.empty()) o << "; misses: " << missing;
            o << "\n";
        }
    for (const Json& v : r["verdicts"])
        o << "  FCL verdicts on " << v["scene"].get<std::string>() << ": " << v["agree"] << " of " << v["queries"]
          << " agree, " << v["subpixel_misses"] << " sub-pixel misses of ours, " << v["coarse_steps"]
          << " discrete steps too coarse, " << v["other"] << " other\n";
    return o.str();
}

std::string report_csv(const Json& r) {
    std::ostringstream o;
    o << "row,column,median_ms,p95_ms,min_ms,max_ms,runs,paper_ms,text\n";
    for (const Json& row : r["rows"])
        for (const Json& c : r["columns"]) {
            const std::string key = c["key"].get<std::string>();
            if (!row["cells"].contains(key)) continue;
            const Json& cell = row["cells"][key];
            o << csv_field(row["label"].get<std::string>()) << "," << csv_field(c["title"].get<std::string>()) << ",";
            if (cell.contains("text")) o << ",,,,,";
            else
                o << cell["median"].get<double>() << "," << cell["p95"].get<double>() << "," << cell["min"].get<double>() << ","
                  << cell["max"].get<double>() << "," << cell["runs"].get<std::size_t>() << ",";
            if (!row["paper_ms"].is_null()) o << row["paper_ms"].get<double>();
            o << ","
              << csv_field(cell.value("text", "")) << "\n";
        }
    return o.str();
}

std::string report_fcl_csv(const Json& r) {
    std::ostringstream o;
    o << "scene,measured,gl_fast_ms,gl_fast_runs,column,median_ms,runs,over_gl_fast,queries,false_accepts,false_rejects,where\n";
    if (!r.contains("fcl_against_gl_fast")) return o.str();
    for (const Json& f : r["fcl_against_gl_fast"]["scenes"])
        for (const Json& c : f["fcl_columns"]) {
            std::string where;
            for (const Json& w : c["where"]) where += (where.empty() ? "" : "; ") + w.get<std::string>();
            o << csv_field(f["scene"].get<std::string>()) << "," << csv_field(f["source"].get<std::string>()) << ","
              << f["gl_fast_ms"].get<double>() << "," << f["gl_fast_runs"] << "," << csv_field(c["title"].get<std::string>()) << ","
              << c["ms"].get<double>() << "," << c["runs"] << "," << c["over_gl_fast"].get<double>() << "," << c["queries"] << ","
              << c["false_accepts"] << "," << c["false_rejects"] << "," << csv_field(where) << "\n";
        }
    return o.str();
}

}  // namespace visaccess::bench
