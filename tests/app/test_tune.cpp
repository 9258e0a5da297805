// ppfc-sim tune: tune files refused with their line and key, the score of
// an evaluation's runs, the folder's files and their resume (the toy
// objective of tune_test_support.hpp as the evaluator), and one tiny tune
// with the simulator. The optimiser itself: test_tune_optimizer.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ppfc/error.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"
#include "tune/optimizer.hpp"
#include "tune/tune.hpp"
#include "tune/tune_spec.hpp"
#include "tune_test_support.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::fresh_dir("tune", name); }

using test::read;
using test::toy;

// ---- tune files

fs::path write_tune(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "tune.yaml";
  std::ofstream(file) << "scenarios: [" << PPFC_SOURCE_DIR << "/scenarios/short.yaml]\n"
                      << "seeds: [1]\n"
                      << body;
  return file;
}

const char* kObjective =
    "objective:\n"
    "  tracking_rms_mm: {weight: 1.0, scale: 0.05}\n"
    "limits:\n"
    "  outcome: completed\n"
    "  nozzle_contacts: {max: 0}\n";

// the error of a tune file: its line and key, and a part of its message
void expect_refused(const std::string& body, int line, const std::string& key,
                    const std::string& detail) {
  const fs::path file = write_tune(temp_dir("refused"), body);
  try {
    load_tune(file.string());
    FAIL() << "accepted:\n" << body;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), file.string()) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.detail().find(detail), std::string::npos) << e.what();
  }
}

TEST(TuneSpec, AnUnknownKeyIsRefusedWithTheClosestOne) {
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.kd: {min: 1.0e4, max: 1.0e9, scale: log}\n") +
                     kObjective,
                 5, "parameters.controller.kd", "did you mean 'controller.k_d'?");
}

TEST(TuneSpec, MinAboveMaxIsRefusedNamingMax) {
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.k_d: {min: 1.0e9, max: 1.0e4, scale: log}\n") +
                     kObjective,
                 5, "parameters.controller.k_d.max", "expected more than min");
}

TEST(TuneSpec, AnUnknownScaleIsRefused) {
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.k_d: {min: 1.0e4, max: 1.0e9, scale: cubic}\n") +
                     kObjective,
                 5, "parameters.controller.k_d.scale", "one of linear, log");
}

TEST(TuneSpec, AStartOutsideTheBoundsIsRefused) {
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.k_d: {min: 1.0e4, max: 1.0e9, scale: log, start: 5}\n") +
                     kObjective,
                 5, "parameters.controller.k_d.start", "expected a start within [10000, 1e+09]");
}

TEST(TuneSpec, OtherMistakesAreRefusedWithTheirLineAndKey) {
  // a key that is not a real number
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.horizon: {min: 4, max: 20}\n") +
                     kObjective,
                 5, "parameters.controller.horizon", "real type");
  // a log scale needs positive bounds
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.k_du: {min: 0, max: 10, scale: log}\n") +
                     kObjective,
                 5, "parameters.controller.k_du.min", "positive min");
  // outside the key's own range
  expect_refused(std::string("algorithm: sbplx\nparameters:\n"
                             "  controller.k_d: {min: -1, max: 10}\n") +
                     kObjective,
                 5, "parameters.controller.k_d.min", "a number >= 0");
  // a metric that does not exist
  expect_refused(
      "algorithm: sbplx\nparameters:\n  layer_height.gain: {min: 1, max: 8}\n"
      "objective:\n  tracking_rms: {weight: 1}\n",
      7, "objective.tracking_rms", "did you mean 'tracking_rms_mm'?");
  // bobyqa on one parameter
  expect_refused(std::string("algorithm: bobyqa\nparameters:\n"
                             "  layer_height.gain: {min: 1, max: 8}\n") +
                     kObjective,
                 3, "algorithm", "at least 2 parameters");
  // a top-level key that does not exist
  expect_refused(std::string("algoritm: sbplx\nparameters:\n"
                             "  layer_height.gain: {min: 1, max: 8}\n") +
                     kObjective,
                 3, "algoritm", "did you mean 'algorithm'?");
}

TEST(TuneSpec, TheShippedTuneFilesLoad) {
  // PPFC+: its own starts, the switches fixed by set:
  const TuneSpec plus = load_tune(std::string(PPFC_SOURCE_DIR) + "/scenarios/tune/plus.yaml");
  ASSERT_EQ(plus.parameters.size(), 5u);
  EXPECT_EQ(plus.parameters[0].key, "controller.k_d");
  EXPECT_EQ(tune_bounds(plus)[0].start, 8.0e7);
  EXPECT_EQ(tune_bounds(plus)[4].start, 16.0);
  EXPECT_EQ(
      tune_scenario(plus, plus.scenarios[0], 1, {1e7, 1e5, 1e5, 1.0, 10.0}).controller.projection,
      Projection::task);

  const TuneSpec spec =
      load_tune(std::string(PPFC_SOURCE_DIR) + "/scenarios/tune/paper_gains.yaml");
  EXPECT_EQ(spec.parameters.size(), 6u);
  EXPECT_EQ(spec.scenarios.size(), 2u);
  EXPECT_EQ(spec.seeds.size(), 2u);
  EXPECT_EQ(spec.required_outcome, Outcome::completed);
  // the start is the first scenario's value: nominal.yaml's k_d (the paper's 80000)
  const Bounds b = tune_bounds(spec);
  EXPECT_EQ(spec.parameters[0].key, "controller.k_d");
  EXPECT_EQ(b[0].start,
            load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml").controller.k_d);
  EXPECT_GT(b[0].start, b[0].min);
  EXPECT_LT(b[0].start, b[0].max);
  EXPECT_TRUE(b[0].log);
}

// ---- the score of an evaluation's runs

TuneRun fake_run(double tracking, int contacts, Outcome outcome, double completion) {
  RunMetrics m;
  m.tracking_rms_mm = tracking;
  m.nozzle_contacts = contacts;
  m.outcome = outcome;
  m.path_completion = completion;
  return {"s", 1, m, ""};
}

TEST(TuneScore, TheObjectiveAggregatesAndEveryRunMustKeepTheLimits) {
  const fs::path dir = temp_dir("score");
  TuneSpec spec = load_tune(write_tune(dir,
                                       "algorithm: sbplx\nparameters:\n"
                                       "  layer_height.gain: {min: 1, max: 8}\n" +
                                           std::string(kObjective))
                                .string());
  const std::vector<TuneRun> good = {fake_run(0.1, 0, Outcome::completed, 1.0),
                                     fake_run(0.3, 0, Outcome::completed, 1.0)};
  Evaluation e = score_runs(spec, good);
  EXPECT_TRUE(e.feasible);
  EXPECT_NEAR(e.objective, 0.2 / 0.05, 1e-12);  // the mean over its scale
  ASSERT_EQ(e.recorded.size(), 3u);             // tracking, contacts, runs not completed
  EXPECT_NEAR(e.recorded[0], 0.2, 1e-15);
  spec.aggregate = Aggregate::max;
  EXPECT_NEAR(score_runs(spec, good).objective, 0.3 / 0.05, 1e-12);

  // one run touching the skin twice: infeasible, by 2 contacts over the bound 0
  const std::vector<TuneRun> touched = {fake_run(0.1, 0, Outcome::completed, 1.0),
                                        fake_run(0.1, 2, Outcome::completed, 1.0)};
  e = score_runs(spec, touched);
  EXPECT_FALSE(e.feasible);
  EXPECT_DOUBLE_EQ(e.violation, 2.0);
  EXPECT_DOUBLE_EQ(e.objective, infeasible_objective(2.0));
  EXPECT_EQ(e.recorded[1], 2.0);  // the worst run's contacts

  // a lost path: 1 + the part not printed, so printing more is less bad
  const double lost_early = score_runs(spec, {fake_run(0.1, 0, Outcome::lost_path, 0.2)}).objective;
  const double lost_late = score_runs(spec, {fake_run(0.1, 0, Outcome::lost_path, 0.9)}).objective;
  EXPECT_DOUBLE_EQ(lost_late, infeasible_objective(1.1));
  EXPECT_GT(lost_early, lost_late);
  // a run that could not run at all
  e = score_runs(spec, {TuneRun{"s", 1, std::nullopt, "unreachable"}});
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.recorded[2], 1.0);
}

// ---- the folder: history.csv, tuned.yaml, tune.json, --resume (toy evaluator)

const char* kToyTune =
    "name: toy\n"
    "set: {controller.horizon: 6}\n"
    "parameters:\n"
    "  controller.k_d: {min: 1.0e-2, max: 1.0e4, scale: log}\n"
    "  controller.k_a: {min: 1.0e-2, max: 1.0e4, scale: log}\n"
    "  layer_height.gain: {min: 1.0e-2, max: 1.0e4, scale: log}\n"
    "algorithm: bobyqa\n"
    "seed: 3\n";

// the toy as an evaluator of tune points, counting its calls
struct ToyEvaluator {
  int calls = 0;
  PointResult operator()(const std::vector<double>& x) {
    ++calls;
    PointResult p;
    p.evaluation = toy(x);
    p.evaluation.recorded = {p.evaluation.objective, 0.0, 0.0};
    p.runs = {TuneRun{"toy", 1, std::nullopt, "a toy: no run"}};
    return p;
  }
};

TuneOutcome toy_folder(const TuneSpec& spec, const fs::path& dir, int evaluations, bool resume,
                       ToyEvaluator& evaluator) {
  TuneRunOptions o;
  o.out_dir = dir.string();
  o.max_evaluations = evaluations;
  o.resume = resume;
  o.quiet = true;
  Bounds b = tune_bounds(spec);
  for (ParameterBound& p : b) p.start = 1.0;
  return tune_folder(spec, b, std::ref(evaluator), o);
}

TEST(TuneFolder, AnInterruptedTuneResumesToTheSameFiles) {
  const fs::path root = temp_dir("resume");
  const TuneSpec spec = load_tune(write_tune(root, std::string(kToyTune) + kObjective).string());
  ToyEvaluator whole_eval, first_eval, resumed_eval;
  const TuneOutcome whole = toy_folder(spec, root / "whole", 20, false, whole_eval);
  ASSERT_EQ(whole.evaluations, 20);
  EXPECT_EQ(whole_eval.calls, 20);

  toy_folder(spec, root / "parts", 10, false, first_eval);
  // a crash while the eleventh row was written
  std::ofstream(root / "parts" / kHistoryFile, std::ios::app) << "10,1.25,0.7";
  EXPECT_THROW(toy_folder(spec, root / "parts", 20, false, resumed_eval), Error);  // no --resume
  const TuneOutcome resumed = toy_folder(spec, root / "parts", 20, true, resumed_eval);
  EXPECT_EQ(resumed.replayed, 10);
  EXPECT_EQ(resumed_eval.calls, 10);
  const std::string history = read(root / "whole" / kHistoryFile);
  EXPECT_EQ(read(root / "parts" / kHistoryFile), history);
  EXPECT_EQ(read(root / "parts" / kTunedFile), read(root / "whole" / kTunedFile));
  // a header and a row per evaluation
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 21);
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "evaluation,controller.k_d,controller.k_a,layer_height.gain,objective,feasible,"
            "violation,tracking_rms_mm,nozzle_contacts,runs_not_completed");
}

TEST(TuneFolder, AnotherTuneOrAnEditedHistoryIsRefused) {
  const fs::path root = temp_dir("refuse");
  const TuneSpec spec = load_tune(write_tune(root, std::string(kToyTune) + kObjective).string());
  ToyEvaluator e;
  toy_folder(spec, root / "out", 8, false, e);

  // other bounds: another tune
  TuneSpec other = spec;
  other.parameters[1].max = 1e5;
  try {
    toy_folder(other, root / "out", 12, true, e);
    FAIL() << "resumed another tune";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("holds another tune"), std::string::npos)
        << error.what();
  }

  // a point of the history changed: the replay stops at it
  const fs::path file = root / "out" / kHistoryFile;
  std::string text = read(file);
  std::size_t row = 0;
  for (int i = 0; i < 4; ++i) row = text.find('\n', row) + 1;  // the header, evaluations 0-2
  const std::size_t cell = text.find(',', text.find(',', row) + 1) + 1;  // k_a of evaluation 3
  text.insert(cell, "1");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  try {
    toy_folder(spec, root / "out", 12, true, e);
    FAIL() << "replayed an edited history";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("evaluation 3, controller.k_a"), std::string::npos)
        << error.what();
  }
}

TEST(TuneFolder, TunedYamlIsTheBestPointAsAnOverlay) {
  const fs::path root = temp_dir("overlay");
  const TuneSpec spec = load_tune(write_tune(root, std::string(kToyTune) + kObjective).string());
  ToyEvaluator e;
  const TuneOutcome r = toy_folder(spec, root / "out", 40, false, e);
  ASSERT_TRUE(r.best_feasible);
  std::ifstream in(root / "out" / kTuneJsonFile);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("evaluations").get<int>(), 40);
  EXPECT_EQ(j.at("best").at("evaluation").get<int>(), r.best);
  EXPECT_EQ(j.at("best_objective").get<double>(), r.best_objective);

  Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml");
  apply_overlay(s, (root / "out" / kTunedFile).string());
  // the values exactly, and the set: key
  EXPECT_EQ(s.controller.k_d, j["best"]["parameters"]["controller.k_d"].get<double>());
  EXPECT_EQ(s.controller.k_a, j["best"]["parameters"]["controller.k_a"].get<double>());
  EXPECT_EQ(s.layer_height.gain, j["best"]["parameters"]["layer_height.gain"].get<double>());
  EXPECT_EQ(s.controller.horizon, 6);
  EXPECT_NEAR(std::log10(s.controller.k_d), 1.0, 0.05);
}

// ---- the simulator: a tiny tune of the layer-height gain on the short scenario

TEST(TuneRun, ATinyTuneOnTheShortScenarioWritesItsFiles) {
  const fs::path root = temp_dir("short");
  const TuneSpec spec = load_tune(
      write_tune(root,
                 "name: tiny\nparameters:\n  layer_height.gain: {min: 2, max: 8, scale: linear}\n"
                 "objective:\n  layer_height_rms_error_mm: {weight: 1.0, scale: 0.03}\n"
                 "limits:\n  outcome: completed\n  nozzle_contacts: {max: 0}\n"
                 "algorithm: sbplx\nmax_evaluations: 3\ninitial_step: 0.25\n")
          .string());
  TuneRunOptions o;
  o.out_dir = (root / "out").string();
  o.quiet = true;
  o.jobs = 2;
  const TuneOutcome r = run_tune(spec, o);
  EXPECT_EQ(r.evaluations, 3);
  ASSERT_TRUE(r.best_feasible);

  const std::string history = read(root / "out" / kHistoryFile);
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 4);
  // the first evaluation is the scenario's own gain (4 1/s)
  const std::size_t row = history.find('\n') + 1;
  EXPECT_EQ(history.substr(row, 4), "0,4,");

  std::ifstream in(root / "out" / kTuneJsonFile);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("evaluations").get<int>(), 3);
  const nlohmann::json& best = j.at("best");
  ASSERT_EQ(best.at("runs").size(), 1u);
  const nlohmann::json& run = best["runs"][0]["metrics"];
  EXPECT_EQ(run.at("outcome").get<std::string>(), "completed");
  // the recorded metric is the run's, and the objective is it over its scale
  const double lh = run.at("layer_height_rms_error_mm").get<double>();
  EXPECT_EQ(best.at("metrics").at("layer_height_rms_error_mm").get<double>(), lh);
  EXPECT_NEAR(best.at("objective").get<double>(), lh / 0.03, 1e-12);
  RecordProperty("best_layer_height_rms_error_mm", std::to_string(lh));
  EXPECT_GT(lh, 0.0023);  // measured 0.00336 mm; within 1.5 times
  EXPECT_LT(lh, 0.005);

  Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml");
  apply_overlay(s, (root / "out" / kTunedFile).string());
  EXPECT_EQ(s.layer_height.gain, best.at("parameters").at("layer_height.gain").get<double>());
}

}  // namespace
}  // namespace ppfc::app
