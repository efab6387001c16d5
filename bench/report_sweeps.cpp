#include "report_sweeps.hpp"

#include <algorithm>

#include "bench_scenes.hpp"
#include "visaccess/analysis/analysis.hpp"
#include "visaccess/core/safe_write.hpp"
#include "visaccess/exact/query_judge.hpp"

namespace visaccess::bench {
namespace fs = std::filesystem;

namespace {

// "2 missed", "1 false reject", "2 missed, 1 false reject".
std::string misses_label(const MethodMisses& m) {
    std::string s;
    if (m.false_accepts) s = std::to_string(m.false_accepts) + " missed";
    if (m.false_rejects)
        s += (s.empty() ? "" : ", ") + std::to_string(m.false_rejects) + " false reject" + (m.false_rejects > 1 ? "s" : "");
    return s;
}

// "10k", "1M", "1000": the x of a sweep point as its caption says it.
std::string count_label(std::size_t n) {
    char buf[32];
    if (n >= 1'000'000 && n % 1'000'000 == 0) std::snprintf(buf, sizeof buf, "%zuM", n / 1'000'000);
    else if (n >= 10'000 && n % 1'000 == 0) std::snprintf(buf, sizeof buf, "%zuk", n / 1'000);
    else std::snprintf(buf, sizeof buf, "%zu", n);
    return buf;
}

bool listed(const std::vector<std::size_t>& list, std::size_t n) { return std::find(list.begin(), list.end(), n) != list.end(); }

}  // namespace

World with_fast_counts(const World& w) {
    World fast = w;
    fast.settings.counts = Counts::fast;
    seal_meshes(fast);  // a copied world's meshes start unsealed
    return fast;
}

std::vector<PointTimes> measure_points(const std::vector<Contender>& contenders, std::vector<std::unique_ptr<Oracle>>& oracles,
                                       const std::vector<SweepPoint>& points, const SweepPlan& plan, Progress& progress,
                                       const std::string& what) {
    std::vector<PointTimes> out;
    for (const SweepPoint& p : points) {
        progress(what + " " + p.label);
        const World fast = with_fast_counts(p.world);
        std::vector<std::function<void()>> runs;
        for (auto& o : oracles) runs.push_back([&o, &p] { analyse(p.world, *o); });
        runs.push_back([&oracles, &fast] { analyse(fast, *oracles[0]); });
        PointTimes t{p.x, p.label, p.world.name, {}, {}, {}};
        for (int i = 0; i < plan.plan.warmup; ++i)
            for (auto& run : runs) run();
        // A contender whose analyses take long is timed in the first rounds only: each run
        // after the first must fit in the budget beside the runs before it.
        std::vector<std::vector<double>> ms(runs.size());
        for (int r = 0; r < plan.plan.repeat; ++r)
            for (std::size_t k = 0; k < runs.size(); ++k) {
                double spent = 0;
                for (const double m : ms[k]) spent += m;
                if (r > 0 && spent + ms[k].back() > plan.budget_ms) continue;
                const Stopwatch w;
                runs[k]();
                ms[k].push_back(w.elapsed_ms());
            }
        for (const auto& m : ms) t.first_ms.push_back(m.front());
        for (const auto& m : ms) t.times.push_back(summarize(m));
        // Each FCL column's verdicts against the exact check (one judge: it keeps its verdicts).
        QueryJudge judge(p.world, SweepMethod::continuous);
        for (std::size_t k = 0; k < contenders.size(); ++k)
            t.misses.push_back(is_fcl(contenders[k].key) ? std::optional(misses_against_exact(p.world, *oracles[k], judge))
                                                          : std::nullopt);
        out.push_back(std::move(t));
    }
    return out;
}

std::vector<Series> sweep_series(const std::vector<Contender>& contenders, const std::vector<PointTimes>& points) {
    std::vector<Series> series;
    for (const Contender& c : contenders) series.push_back({c.title, {}});
    series.push_back({contenders[0].title + ", fast counts", {}});  // oracles[0] is GL
    std::vector<std::string> notes(contenders.size());
    for (const PointTimes& p : points) {
        for (std::size_t k = 0; k < series.size(); ++k) series[k].points.push_back({p.x, p.times[k].median});
        for (std::size_t k = 0; k < contenders.size(); ++k) {
            if (!p.misses[k] || p.misses[k]->false_accepts + p.misses[k]->false_rejects == 0) continue;
            const std::string label = misses_label(*p.misses[k]);
            series[k].marks.push_back({p.x, p.times[k].median, label});
            notes[k] += (notes[k].empty() ? "" : ", ") + label + " at " + p.label;
        }
    }
    for (std::size_t k = 0; k < contenders.size(); ++k)
        if (!notes[k].empty()) series[k].name += " (" + notes[k] + ")";
    return series;
}

std::string fewer_runs_note(const std::vector<Contender>& contenders, const std::vector<PointTimes>& points,
                            const SweepPlan& plan) {
    std::string note;
    for (std::size_t k = 0; k <= contenders.size(); ++k) {
        std::string at;
        for (const PointTimes& p : points) {
            const std::size_t runs = p.times[k].runs;
            if (runs >= static_cast<std::size_t>(plan.plan.repeat)) continue;
            char buf[128];
            std::snprintf(buf, sizeof buf, "%zu run%s at %s (its first %.0f ms)", runs, runs > 1 ? "s" : "", p.label.c_str(),
                          p.first_ms[k]);
            at += (at.empty() ? "" : ", ") + std::string(buf);
        }
        if (!at.empty())
            note += (note.empty() ? "" : "; ") +
                    (k < contenders.size() ? contenders[k].title : contenders[0].title + ", fast counts") + " " + at;
    }
    if (note.empty()) return note;
    char budget[96];
    std::snprintf(budget, sizeof budget, "Fewer runs where analyses take long (a run only while its runs fit in %.0f ms): ",
                  plan.budget_ms);
    return " " + (budget + note) + ".";
}

Json plot_entry(const fs::path& out, const std::string& file, const Plot& plot, const std::string& caption,
                const std::vector<PointTimes>& points, const std::vector<Contender>& contenders) {
    fs::create_directories(out / "plots");
    write_file_atomically(out / "plots" / file, render_svg(plot));
    Json series = Json::array();
    for (std::size_t k = 0; k < plot.series.size(); ++k) {
        const Series& s = plot.series[k];
        Json marks = Json::array();
        for (const PointMark& m : s.marks) marks.push_back({{"x", m.x}, {"y", m.y}, {"label", m.label}});
        Json entry = {{"name", s.name}, {"points", s.points}, {"marks", marks}};
        if (!points.empty()) {
            Json runs = Json::array();
            for (const PointTimes& p : points) runs.push_back(p.times[k].runs);
            entry["runs"] = runs;
            if (k < contenders.size()) entry["key"] = contenders[k].key;
        }
        series.push_back(entry);
    }
    Json x_points = Json::array();
    for (const PointTimes& p : points) x_points.push_back({{"x", p.x}, {"label", p.label}, {"scene", p.scene}});
    return {{"title", plot.title}, {"file", "plots/" + file}, {"caption", caption}, {"series", series}, {"x_points", x_points}};
}

Json fcl_goal_entry(const std::vector<Contender>& contenders, const PointTimes& point, const std::string& source) {
    std::vector<FclColumnResult> columns;
    for (std::size_t k = 0; k < contenders.size(); ++k)
        if (point.misses[k])
            columns.push_back({contenders[k].key, contenders[k].title, point.times[k].median, point.times[k].runs,
                               point.misses[k]->queries, point.misses[k]->false_accepts, point.misses[k]->false_rejects,
                               point.misses[k]->where});
    const Summary& fast = point.times[contenders.size()];
    return fcl_goal_entry(point.scene, source, fast.median, fast.runs, columns);
}

SweepsOut run_sweeps(const SweepSettings& s, const std::vector<Contender>& contenders,
                     std::vector<std::unique_ptr<Oracle>>& oracles, const World& paper, const fs::path& out,
                     const std::string& runs_note, Progress& progress) {
    SweepsOut r;
    const std::string marks_note = "; rings: an FCL column's misses against the exact check";
    {
        std::vector<SweepPoint> points;
        for (const double cm : s.resolutions_cm) {
            World x = paper;
            x.settings.resolution = cm / 100;
            char label[32];
            std::snprintf(label, sizeof label, "%g", cm);
            points.push_back({cm, label, std::move(x)});
        }
        const auto times = measure_points(contenders, oracles, points, s.plan, progress, "resolution (cm)");
        const Plot p{"Analysis time against resolution (paper fixture)", "resolution (cm per pixel)", "analysis time (ms)",
                     true, true, sweep_series(contenders, times), runs_note + marks_note};
        r.plots.push_back(plot_entry(out, "resolution.svg", p,
                                     "0.2 cm (300 x 300 pixels) down to 0.025 cm (2400 x 2400); the paper ran 0.05 cm. "
                                     "FCL's discrete poses are one resolution step apart." +
                                         fewer_runs_note(contenders, times, s.plan),
                                     times, contenders));
    }
    for (const Placement placement : {Placement::in_sweeps, Placement::out_of_sweeps}) {
        const bool in = placement == Placement::in_sweeps;
        const std::string where = in ? "in the sweeps" : "out of the sweeps";
        std::vector<SweepPoint> points;
        for (const std::size_t n : s.box_counts) {
            World x = with_boxes(paper, n, placement, 20 + n);
            x.name = paper.name + " + " + std::to_string(n) + " boxes " + where;
            points.push_back({double(n), count_label(n), std::move(x)});
        }
        const auto times = measure_points(contenders, oracles, points, s.plan, progress, "boxes " + where);
        const Plot p{"Analysis time against obstacles " + std::string(in ? "in" : "out of") + " the sweeps",
                     "box obstacles added to the paper fixture (12 triangles each)", "analysis time (ms)", true, true,
                     sweep_series(contenders, times), runs_note + marks_note};
        r.plots.push_back(plot_entry(out, in ? "boxes_in_sweeps.svg" : "boxes_out_of_sweeps.svg", p,
                                     (in ? "Boxes of 1-4 cm placed where some access view's region sees them (clear of the target)."
                                         : "Boxes placed where no access view's region reaches: what nothing draws should cost nothing.") +
                                         fewer_runs_note(contenders, times, s.plan),
                                     times, contenders));
        for (const PointTimes& t : times)
            if (listed(s.goal_box_counts, static_cast<std::size_t>(t.x)))
                r.goal_rows.push_back(fcl_goal_entry(contenders, t, "sweep: boxes " + where));
    }
    {
        std::vector<SweepPoint> points;
        std::string cells;
        for (const std::size_t n : s.cloud_points) {
            World x = with_points(paper, clutter_points(n, {-0.3, -0.3, 0.0}, {0.3, 0.3, 0.58}, 5), octree_levels(0.004));
            const std::size_t emitted = x.cells->cells.size();
            x.name = paper.name + " + " + count_label(n) + " cloud points (" + std::to_string(emitted) + " cells)";
            cells += (cells.empty() ? "" : ", ") + count_label(n) + " points: " + std::to_string(emitted) + " cells";
            points.push_back({double(n), count_label(n), std::move(x)});
        }
        const auto times = measure_points(contenders, oracles, points, s.plan, progress, "cloud points");
        const Plot p{"Analysis time against cloud points", "clutter points added to the paper fixture (octree cells: caption)",
                     "analysis time (ms)", true, true, sweep_series(contenders, times), runs_note + marks_note};
        Json entry = plot_entry(out, "cloud_points.svg", p,
                                "Clutter points all over the paper fixture's workspace, part of them in the sweeps, as octree "
                                "cells of 4 / 8 / 16 mm by distance from the target (" + cells + ")." +
                                    fewer_runs_note(contenders, times, s.plan),
                                times, contenders);
        for (std::size_t i = 0; i < points.size(); ++i) entry["x_points"][i]["cells"] = points[i].world.cells->cells.size();
        r.plots.push_back(entry);
        for (const PointTimes& t : times)
            if (listed(s.goal_cloud_points, static_cast<std::size_t>(t.x)))
                r.goal_rows.push_back(fcl_goal_entry(contenders, t, "sweep: cloud points"));
    }
    return r;
}

}  // namespace visaccess::bench
