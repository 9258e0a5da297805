#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/command.hpp"
#include "cli/video_cli.hpp"
#include "cli/view_cli.hpp"
#include "metrics/metric_tables.hpp"
#include "metrics/metrics.hpp"
#include "metrics/print_region.hpp"
#include "render/render.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/scan_noise.hpp"

namespace ppfc::app::cli {

namespace {

// what building the world found worth saying (a misreading mount, ...)
void print_warnings(const World& w) {
  for (const std::string& warning : w.warnings) {
    std::fprintf(stderr, "%s: warning: %s\n", w.scenario.source_file.c_str(), warning.c_str());
  }
}

// what the plan of a print in pieces says (pieces merged or dropped, the
// G-code's machine commands skipped), and its pieces
void print_plan(const World& w) {
  if (!w.region) return;
  for (const std::string& note : w.region->notes) std::printf("%s\n", note.c_str());
  if (w.region->region) {
    std::printf("region: %.1f mm^2, perimeter %.1f mm on the skin the planner saw",
                w.region->measure.area * 1e6, w.region->measure.perimeter * 1e3);
    if (w.region->exact_region) {
      std::printf("; its edge %.3f mm rms from the exact skin's", w.region->edge_rms * 1e3);
    }
    std::printf("\n");
  }
  std::printf("pieces: %d extruding, %.1f mm, travel %.1f mm planned between them\n",
              w.region->pieces(), w.region->toolpath.extruding_length() * 1e3,
              w.region->toolpath.travel_length() * 1e3);
}

// what the scan saw, and the normal noise its plane fits should leave
// (surface/scan_noise.hpp)
void print_scan(const SkinScan& scan, const ScanSection& s) {
  const double n = samples_per_fit(s);
  const double tilt = estimated_normal_noise_deg(s);
  std::printf(
      "scan: %d samples of %d grid nodes (%d grazing, %d occluded); normals fitted over about "
      "%.0f samples each, about %.2f deg of noise from the depth noise (plane-fit estimate)\n",
      scan.samples, scan.grid_nodes, scan.grazing, scan.occluded, n, tilt);
}

// what run prints of a finished run
void print_run(const std::string& name, const RunMetrics& m, const std::string& out) {
  std::printf("%s: %s, path %.1f %% printed (coverage %.1f %%), %.1fx real time\n", name.c_str(),
              outcome_text(m.outcome), 100 * m.path_completion, 100 * m.path_coverage,
              m.realtime_factor);
  std::printf(
      "what the robot believes: tracking rms %.4f mm (max %.4f), position rms %.4f mm (floor "
      "%.4f), angle rms %.4f deg, layer height rms %.4f mm (max %.4f), speed along the path "
      "p50 %.2f / max %.2f mm/s, backtrack %.3f mm, solve %.3f ms mean / %.3f p99\n",
      m.tracking_rms_mm, m.tracking_max_mm, m.position_rms_mm, m.position_floor_rms_mm,
      m.angle_rms_deg, m.layer_height_rms_error_mm, m.layer_height_max_error_mm,
      m.speed_along_path_p50_mm_s, m.speed_along_path_max_mm_s, m.backtrack_mm,
      m.solve_time_mean_ms, m.solve_time_p99_ms);
  std::printf("%s\n", truth_text(m).c_str());
  if (std::isfinite(m.region_coverage) || m.pieces > 1) std::printf("%s\n", region_text(m).c_str());
  std::printf("%s\n", step_timing_text(m).c_str());
  std::printf("results in %s\n", out.c_str());
  std::fflush(stdout);
}

// ppfc-sim run: one scenario in closed loop
struct RunCommand {
  std::string scenario, out;
  ScenarioFlags flags;
  bool render = false, view = false;
  VideoCli video;
  ViewOptions view_options;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("run", "run a scenario in closed loop");
    c->add_option("scenario", scenario, "scenario YAML")->required();
    c->add_option("--out", out, "output folder")->required();
    add_scenario_flags(c, flags);
    c->add_flag("--render", render, "render the finished run (both cameras)");
    c->add_option("--video", video.file, "render the finished run's video (FILE.mp4)");
    video.add_options(c, "the video's camera: closeup, wide or follow", "the video's WxH pixels");
    CLI::Option* v =
        c->add_flag("--view", view, "show the run live in a window (as ppfc-sim view)");
    add_window_options(c, view_options, "s: the screenshot's moment (default: the run's end)");
    for (const char* o : {"--look", "--screenshot", "--at"}) c->get_option(o)->needs(v);
    c->get_option("--at")->needs(c->get_option("--screenshot"));
    return c;
  }

  int operator()() const {
    // a bad video option or a missing encoder stops before the run
    const VideoOptions vo = video.checked();
    if (!video.file.empty()) find_encoder();
    const Scenario s = compose_scenario(scenario, flags.overlays, flags.sets);
    const World w = build_world(s);
    print_warnings(w);
    print_plan(w);
    const RunOptions options{out, flags.quiet, false, {}};
    const auto report = [&](const RunResult& r) { print_run(s.name, r.metrics, out); };
    ViewOptions window = view_options;
    window.draft = video.options.draft;  // --draft: the video's and the window's frames
    const RunResult result = view ? run_viewed(w, options, window, report) : run_world(w, options);
    if (!view) report(result);
    if (!view_options.screenshot.empty())
      std::printf("saved %s\n", view_options.screenshot.c_str());
    if (render) print_rendered(render_stills(out, {}));
    if (!video.file.empty()) {
      VideoOptions o = vo;
      o.quiet = flags.quiet;
      render_video(out, video.file, o);
      print_rendered({video.file});
    }
    return exit_code(result.metrics);
  }
};

// ppfc-sim validate: build everything a run needs, as run builds it, run nothing
struct ValidateCommand {
  std::string scenario;
  ScenarioFlags flags;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("validate", "check a scenario without running it");
    c->add_option("scenario", scenario, "scenario YAML")->required();
    add_scenario_flags(c, flags);
    return c;
  }

  int operator()() const {
    const World w = build_world(compose_scenario(scenario, flags.overlays, flags.sets));
    if (!flags.quiet) print_warnings(w);
    if (w.scan) print_scan(*w.scan, w.scenario.scan);
    print_plan(w);
    std::printf("%s: valid; path of %d points, %.1f mm, normals vary by %.1f deg, %.0f mm^2\n",
                scenario.c_str(), w.path.size(), w.path.total_length() * 1e3,
                w.plan.max_normal_variation_deg, w.plan.area_mm2);
    return 0;
  }
};

// ppfc-sim metrics: the metric registry (metrics/metric_facts.hpp)
struct MetricsCommand {
  bool json = false, markdown = false, full = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand(
        "metrics", "list every metric with its unit, direction, gate tolerance and meaning");
    CLI::Option* j = c->add_flag("--json", json, "as JSON (what the scripts read)");
    CLI::Option* m = c->add_flag("--markdown", markdown, "README.md's metric table")->excludes(j);
    c->add_flag("--full", full, "with --markdown: docs/usage.md's table, a row per metric")
        ->needs(m);
    return c;
  }

  int operator()() const {
    if (json) {
      std::cout << metrics_json().dump(2) << "\n";
    } else if (markdown) {
      std::cout << (full ? metrics_full_markdown() : metrics_readme_markdown());
    } else {
      std::cout << metrics_text();
    }
    return 0;
  }
};

}  // namespace

std::vector<Command> scenario_commands(CLI::App& app) {
  const auto run = std::make_shared<RunCommand>();
  const auto validate = std::make_shared<ValidateCommand>();
  const auto render = std::make_shared<RenderCommand>();
  const auto view = std::make_shared<ViewCommand>();
  const auto metrics = std::make_shared<MetricsCommand>();
  return {{run->add(app), [run] { return (*run)(); }},
          {render->add(app), [render] { return (*render)(); }},
          {view->add(app), [view] { return (*view)(); }},
          {validate->add(app), [validate] { return (*validate)(); }},
          {app.add_subcommand("keys", "list every scenario key with its type and unit"),
           [] {
             std::cout << describe_schema();
             return 0;
           }},
          {metrics->add(app), [metrics] { return (*metrics)(); }}};
}

}  // namespace ppfc::app::cli
