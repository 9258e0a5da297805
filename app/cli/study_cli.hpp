#pragma once

// ppfc-sim's command-line pieces shared by compare and budget: the options
// both take from the command line and the data folder, and the lines they
// print at their end.

#include <string>

#include "cli/command.hpp"
#include "compare/controller_runs.hpp"

namespace ppfc::app::cli {

// the data folder, --overlay, --set and (unless quiet) a progress line per run on stderr
void prepare_controller_study(ControllerStudyOptions& o, const ScenarioFlags& flags);

// the study's line ("compare: 6 runs, ...; DIR/compare.csv, ...") and its
// summary; the exit code: 0 when every run completed, else 1
int end_controller_study(const char* what, const StudyOutcome& r, const std::string& out_dir,
                         const char* csv, const char* md, const char* png, bool quiet);

}  // namespace ppfc::app::cli
