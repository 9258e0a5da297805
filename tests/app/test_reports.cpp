// What every study writes beside its journal: summary.md, made from the
// study's typed rows, whose numbers are the journal's (the CSV read back
// independently), and a picture of the asked size with real content; the
// sweep's limit drawn at the pixel column its value maps to.

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "check/check.hpp"
#include "check/check_report.hpp"
#include "common/csv.hpp"
#include "compare/compare.hpp"
#include "scenario/sweep_spec.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_report.hpp"
#include "temp_files.hpp"
#include "tune/tune.hpp"
#include "tune/tune_report.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::fresh_dir("reports", name); }

// a study's journal as this test reads it back (common/csv's reader), its columns by name
struct Csv : CsvTable {
  fs::path file;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << file << " has no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  }
};

Csv read_journal(const fs::path& file) {
  Csv c;
  static_cast<CsvTable&>(c) = read_csv(file);
  c.file = file;
  return c;
}

// a PNG's pixels, rows top-down
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

Image read_png(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, file.c_str()), 0) << file;
  image.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr), 0) << file;
  return out;
}

// the asked size, and more than a blank page: many pixels off white (a part `ink` of them),
// several colours
void expect_picture(const fs::path& file, std::array<int, 2> size, double ink = 1.0 / 50) {
  ASSERT_TRUE(fs::exists(file)) << file;
  const Image image = read_png(file);
  EXPECT_EQ(image.width, size[0]);
  EXPECT_EQ(image.height, size[1]);
  std::size_t inked = 0;
  std::set<int> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      inked += p[0] < 200 || p[1] < 200 || p[2] < 200;
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  }
  EXPECT_GT(inked, ink * image.width * image.height) << file;
  EXPECT_GT(colours.size(), 8u) << file;  // pane, grid, text, bars, lines at least
}

// the Markdown table of summary.md whose header starts with `first`, as cells
std::vector<std::vector<std::string>> md_table(const fs::path& file, const std::string& first) {
  std::istringstream in(test::read_text(file));
  std::vector<std::vector<std::string>> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|", 0) != 0) {
      if (inside) break;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream s(line.substr(1));
    for (std::string c; std::getline(s, c, '|');) {
      const std::size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
    }
    if (!inside && cells.at(0) != first) continue;
    inside = true;
    if (cells.at(0).rfind("---", 0) != 0) rows.push_back(cells);
  }
  return rows;
}

// a printed number against the exact one, to its 4 significant digits
void expect_printed(const std::string& text, double exact) {
  const double printed = std::stod(text);
  EXPECT_NEAR(printed, exact, 5e-4 * std::abs(exact) + 1e-12) << text << " against " << exact;
}

// the metric whose label a table prints (the label itself when none is)
std::string metric_key(const std::string& label) {
  for (const MetricFacts& m : metric_facts()) {
    if (metric_label(m.name) == label) return m.name;
  }
  return label;
}

// the numbers of one CSV column over its rows (empty cells left out); the
// column by its key, or by the label a summary prints for it
std::vector<double> csv_numbers(const Csv& t, const std::string& column,
                                const std::vector<std::size_t>& rows = {}) {
  std::vector<double> out;
  const std::size_t c = t.column(metric_key(column));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (!rows.empty() && std::find(rows.begin(), rows.end(), r) == rows.end()) continue;
    if (!t.rows[r][c].empty()) out.push_back(std::stod(t.rows[r][c]));
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

double population_std(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / v.size());
}

// the pixels of the limit colour in image row y (top-down) between the columns of the axis
int limit_pixels_in_row(const Image& image, int y, const PanelAxes& a) {
  int n = 0;
  for (int x = a.x_pixels[0]; x <= a.x_pixels[1]; ++x) {
    const unsigned char* p = image.at(x, y);
    n += p[0] > 180 && p[1] < 90 && p[2] < 90;
  }
  return n;
}

TEST(SweepReport, SummaryHoldsTheCsvsNumbersAndTheLimitIsDrawnAtItsValue) {
  const fs::path dir = temp_dir("sweep");
  const fs::path file = dir / "sweep.yaml";
  std::ofstream(file) << "name: probe\nbase: " << PPFC_SOURCE_DIR << "/scenarios/short.yaml\n"
                      << "seed: 11\ntrials: 4\nset:\n  path.area_mm2: 30\nparameters:\n"
                      << "  calibration.translation_mm: {distribution: ball, min: 1.0, max: 3.0}\n"
                      << "limits:\n  tracking_rms_mm: {max: 0.2}\n  path_coverage: {min: 0.95}\n";
  const SweepSpec spec = load_sweep(file.string());
  ASSERT_EQ(spec.limits.size(), 2u);
  SweepOptions o;
  o.out_dir = (dir / "out").string();
  o.jobs = 2;
  o.quiet = true;
  run_sweep(spec, o);

  // every row of summary.md against trials.csv
  const Csv trials = read_journal(dir / "out" / "trials.csv");
  ASSERT_EQ(trials.rows.size(), 4u);
  const auto rows = md_table(dir / "out" / kSummaryMd, "metric");
  ASSERT_EQ(rows.size(), 1 + sweep_metrics(spec.limits).size());
  EXPECT_EQ(rows[1][0], "tracking rms (mm)");  // the limits' metrics first
  EXPECT_EQ(rows[2][0], "path coverage");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<double> v = csv_numbers(trials, rows[r][0]);
    EXPECT_EQ(rows[r][1], std::to_string(v.size()));
    expect_printed(rows[r][2], mean(v));
    expect_printed(rows[r][3], population_std(v));
    expect_printed(rows[r][7], *std::max_element(v.begin(), v.end()));
  }
  const std::vector<double> tracking = csv_numbers(trials, "tracking_rms_mm");
  EXPECT_EQ(rows[1][8], "max 0.2");
  EXPECT_EQ(rows[1][9], std::to_string(std::count_if(tracking.begin(), tracking.end(),
                                                     [](double x) { return x > 0.2; })));
  EXPECT_EQ(rows[3][8], "-");

  // the picture: its size, a panel per metric that varies (one parameter: the
  // translation's magnitude), and each limit's line in the row its value maps to
  const StudyRows typed = study_rows(trials, trials.file);
  const SweepAnalysis analysis = analyse_sweep(typed, spec.limits);
  ASSERT_EQ(analysis.axes.size(), 4u);  // the magnitude and its 3 components
  EXPECT_EQ(analysis.axes[0].label, "registration translation error, magnitude (mm)");
  const Chart chart = sweep_chart(typed, spec.limits, "probe");
  ASSERT_EQ(chart.panels.size(), analysis.metrics.size());
  const fs::path png = dir / "out" / kSweepPng;
  expect_picture(png, chart_size(chart), 1.0 / 100);  // 4 trials: 4 points a panel
  const std::vector<PanelAxes> axes = write_chart(chart, dir / "again.png");
  const Image image = read_png(png);
  const auto expect_limit_row = [&](MetricId id, double value) {
    const auto at = std::find(analysis.metrics.begin(), analysis.metrics.end(), id);
    if (at == analysis.metrics.end()) return;  // the same in every trial: no panel
    const PanelAxes& a = axes[at - analysis.metrics.begin()];
    const int y = image.height - 1 - static_cast<int>(std::floor(a.pixel_y(value)));
    const int width = a.x_pixels[1] - a.x_pixels[0];
    int best = 0;
    for (int dy = -1; dy <= 1; ++dy) best = std::max(best, limit_pixels_in_row(image, y + dy, a));
    EXPECT_GT(best, width * 8 / 10) << metric(id).name << " row " << y;
    EXPECT_LT(limit_pixels_in_row(image, y + 25, a), width / 10) << metric(id).name;
  };
  ASSERT_FALSE(analysis.metrics.empty());
  EXPECT_EQ(analysis.metrics[0], MetricId::tracking_rms_mm);
  expect_limit_row(MetricId::tracking_rms_mm, 0.2);
  expect_limit_row(MetricId::path_coverage, 0.95);
}

TEST(CompareReport, SummaryHoldsEachGroupsMeanAndStdOfTheCsv) {
  const fs::path dir = temp_dir("compare");
  CompareOptions o;
  o.scenarios = {std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml"};
  o.controllers = {"paper", "clik"};
  o.seeds = 2;
  o.jobs = 2;
  o.out_dir = dir.string();
  o.data_dir = PPFC_SOURCE_DIR;
  run_compare(o);
  const Csv runs = read_journal(dir / kCompareCsv);
  ASSERT_EQ(runs.rows.size(), 4u);
  const auto rows = md_table(dir / kSummaryMd, "scenario");
  ASSERT_EQ(rows.size(), 3u);  // header, paper, clik
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][1], r == 1 ? "paper" : "clik");
    std::vector<std::size_t> group;
    for (std::size_t i = 0; i < runs.rows.size(); ++i) {
      if (runs.rows[i][runs.column("controller")] == rows[r][1]) group.push_back(i);
    }
    EXPECT_EQ(rows[r][2], "2");
    for (std::size_t c = 4; c < rows[0].size(); ++c) {
      const std::vector<double> v = csv_numbers(runs, rows[0][c], group);
      const std::string& cell = rows[r][c];
      const std::size_t pm = cell.find(" ± ");
      ASSERT_NE(pm, std::string::npos) << cell;
      expect_printed(cell.substr(0, pm), mean(v));
      expect_printed(cell.substr(pm + 4), population_std(v));
    }
  }
  expect_picture(dir / kComparePng,
                 chart_size(group_chart(study_rows(runs, runs.file), compare_report())));
}

TEST(TuneReport, SummaryHoldsTheHistorysFirstBestAndRange) {
  const fs::path dir = temp_dir("tune");
  std::ofstream(dir / "tune.yaml") << "name: toy\nscenarios: [" << PPFC_SOURCE_DIR
                                   << "/scenarios/short.yaml]\nseeds: [1]\nparameters:\n"
                                   << "  controller.k_d: {min: 1.0e2, max: 1.0e6, scale: log}\n"
                                   << "  controller.k_a: {min: 1.0e2, max: 1.0e6, scale: log}\n"
                                   << "objective:\n  tracking_rms_mm: {weight: 1.0, scale: 1}\n"
                                   << "limits:\n  nozzle_contacts: {max: 0}\nseed: 3\n";
  const TuneSpec spec = load_tune((dir / "tune.yaml").string());
  // a bowl in log10 of the gains, infeasible where k_d > 1e5
  const PointEvaluator bowl = [](const std::vector<double>& x) {
    PointResult p;
    const double a = std::log10(x[0]) - 4, b = std::log10(x[1]) - 3;
    p.evaluation.feasible = x[0] <= 1e5;
    p.evaluation.violation = p.evaluation.feasible ? 0 : 1;
    p.evaluation.objective = p.evaluation.feasible ? a * a + b * b : 1e6;
    p.evaluation.recorded = {a * a + b * b, 0, 0};
    return p;
  };
  TuneRunOptions o;
  o.out_dir = (dir / "out").string();
  o.max_evaluations = 12;
  o.quiet = true;
  tune_folder(spec, tune_bounds(spec), bowl, o);
  const Csv history = read_journal(dir / "out" / kHistoryFile);
  ASSERT_EQ(history.rows.size(), 12u);
  std::vector<std::size_t> feasible;
  for (std::size_t r = 0; r < history.rows.size(); ++r) {
    if (history.rows[r][history.column("feasible")] == "1") feasible.push_back(r);
  }
  ASSERT_FALSE(feasible.empty());
  const auto rows = md_table(dir / "out" / kSummaryMd, "quantity");
  bool objective_seen = false;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<double> v = csv_numbers(history, rows[r][0], feasible);
    expect_printed(rows[r][1], std::stod(history.rows[0][history.column(rows[r][0])]));
    expect_printed(rows[r][3], *std::min_element(v.begin(), v.end()));
    expect_printed(rows[r][4], *std::max_element(v.begin(), v.end()));
    if (rows[r][0] == "objective") {
      objective_seen = true;
      expect_printed(rows[r][2], *std::min_element(v.begin(), v.end()));
    }
  }
  EXPECT_TRUE(objective_seen);
  // the picture's size: one panel for the objective and one per parameter
  TuneHistory h{{"controller.k_d", "controller.k_a"}, recorded_metrics(spec), {}};
  h.records.resize(history.rows.size());
  expect_picture(dir / "out" / kTunePng, chart_size(tune_chart(h, "toy")));
}

TEST(CheckReport, FilesHoldTheTableTheTerminalShowsAndTheBandIsDrawnAtOne) {
  const fs::path dir = temp_dir("check");
  CheckResult result;
  result.rows = {{"a", "outcome", 0, 0, 0, true, "ok"},
                 {"a", "tracking_rms_mm", 0.25, 0.26, 0.0125, true, "ok"},
                 {"a", "angle_rms_deg", 0.3, 0.2, 0.015, false, "CHANGED (better)"},
                 {"b", "outcome", 0, 0, 0, true, "ok"},
                 {"b", "tracking_rms_mm", 0.5, 0.56, 0.025, false, "WORSE"},
                 {"b", "angle_rms_deg", 0.4, 0.4, 0.02, true, "ok"}};
  result.passed = false;
  write_check_files(result, dir.string());
  const std::string summary = test::read_text(dir / kSummaryMd);
  EXPECT_NE(summary.find(check_table(result)), std::string::npos) << summary;
  EXPECT_NE(summary.find("REGRESSION: 6 checks, 2 failed"), std::string::npos) << summary;
  const Csv checks = read_journal(dir / kCheckCsv);
  ASSERT_EQ(checks.rows.size(), result.rows.size());
  for (std::size_t r = 0; r < checks.rows.size(); ++r) {
    EXPECT_EQ(checks.rows[r][1], result.rows[r].metric);
    if (result.rows[r].metric == "outcome") continue;
    EXPECT_EQ(std::stod(checks.rows[r][3]), result.rows[r].now);
    EXPECT_EQ(checks.rows[r][5], result.rows[r].pass ? "1" : "0");
  }
  EXPECT_NEAR(tolerance_fraction(0.5, 0.56, 0.025), 2.4, 1e-12);
  EXPECT_EQ(tolerance_fraction(0, 0, 0), 0);
  EXPECT_TRUE(std::isinf(tolerance_fraction(0, 1, 0)));

  const Chart chart = check_chart(result, "check");
  ASSERT_EQ(chart.panels.size(), 2u);  // tracking, angle
  expect_picture(dir / kCheckPng, chart_size(chart));
  const std::vector<PanelAxes> axes = write_chart(chart, dir / "again.png");
  const Image image = read_png(dir / kCheckPng);
  // the +1 line across the pane: most of the row where y = 1 maps
  const int y = image.height - 1 - static_cast<int>(std::floor(axes[0].pixel_y(1.0)));
  int red = 0;
  for (int x = axes[0].x_pixels[0]; x <= axes[0].x_pixels[1]; ++x) {
    int here = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      const unsigned char* p = image.at(x, y + dy);
      here = here || (p[0] > 180 && p[1] < 90 && p[2] < 90);
    }
    red += here;
  }
  EXPECT_GT(red, (axes[0].x_pixels[1] - axes[0].x_pixels[0]) * 6 / 10);
}

}  // namespace
}  // namespace ppfc::app
