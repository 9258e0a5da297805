#include <memory>

#include "cli/command.hpp"
#include "cli/study_cli.hpp"
#include "cli/video_cli.hpp"
#include "compare/compare.hpp"
#include "compare/compare_videos.hpp"
#include "render/encoder.hpp"

namespace ppfc::app::cli {

namespace {

// ppfc-sim compare: controllers side by side over scenarios and seeds
struct CompareCommand {
  CompareOptions o;
  ScenarioFlags flags;
  bool videos = false;
  VideoCli video;

  CLI::App* add(CLI::App& app) {
    CLI::App* c =
        app.add_subcommand("compare", "controllers side by side over scenarios and seeds");
    c->add_option("scenarios", o.scenarios, "scenario YAML files")->required();
    c->add_option("--controllers", o.controllers,
                  "paper, plus, clik or overlay .yaml files, comma separated")
        ->required()
        ->delimiter(',');
    c->add_option("--seeds", o.seeds, "seeds 1..N of each pair")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    c->add_option("--jobs", o.jobs, "parallel runs (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--resume", o.resume, "keep the runs already in --out");
    c->add_flag("--restart", o.restart, "run every run again, the table in --out started over");
    c->add_option("--out", o.out_dir, "output folder")->required();
    add_scenario_flags(c, flags);
    c->add_flag("--video", videos,
                "a video per scenario and seed, the controllers side by side: DIR/videos/");
    video.options.width = 640;  // each tile's
    video.options.height = 480;
    video.add_options(c, "the videos' camera: closeup, wide or follow", "each tile's WxH pixels");
    return c;
  }

  int operator()() {
    const VideoOptions vo = video.checked();  // before the runs
    if (videos) find_encoder();
    prepare_controller_study(o, flags);
    const int code = end_controller_study("compare", run_compare(o), o.out_dir, kCompareCsv,
                                          kCompareMd, kComparePng, flags.quiet);
    if (videos) print_rendered(render_compare_videos(o, vo, flags.quiet));
    return code;
  }
};

}  // namespace

std::vector<Command> compare_commands(CLI::App& app) {
  const auto compare = std::make_shared<CompareCommand>();
  return {{compare->add(app), [compare] { return (*compare)(); }}};
}

}  // namespace ppfc::app::cli
