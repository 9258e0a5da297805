#include "cli/study_cli.hpp"

#include <cstdio>

#include "common/data_dir.hpp"
#include "report/table.hpp"

namespace ppfc::app::cli {

void prepare_controller_study(ControllerStudyOptions& o, const ScenarioFlags& flags) {
  o.data_dir = data_dir();
  o.overlays = flags.overlays;
  o.sets = flags.sets;
  if (!flags.quiet) {
    o.on_run = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  }
}

int end_controller_study(const char* what, const StudyOutcome& r, const std::string& out_dir,
                         const char* csv, const char* md, const char* png, bool quiet) {
  const char* dir = out_dir.c_str();
  std::printf(
      "%s: %d runs, %d already done, %d not completed, %.1f s; %s/%s, %s/%s, %s/%s, %s/%s\n", what,
      r.runs, r.skipped, r.failures, r.wall_time_s, dir, csv, dir, md, dir, kSummaryMd, dir, png);
  print_summary(r.summary, quiet);
  return r.failures == 0 ? 0 : 1;
}

}  // namespace ppfc::app::cli
