#pragma once

// Each file of a run folder in its format: its name, its columns, its writer
// and its reader (run_folder.hpp has what each holds). Internal to
// ppfc_folder; the folder is written and read through run_folder.hpp.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "folder/csv_file.hpp"
#include "folder/run_folder.hpp"

namespace ppfc::app {

namespace run_files {
inline constexpr const char* kTrace = "trace.csv";
inline constexpr const char* kPrinted = "printed.csv";
inline constexpr const char* kPath = "path.csv";
inline constexpr const char* kAchievable = "achievable_path.csv";
inline constexpr const char* kIntended = "intended_path.csv";
inline constexpr const char* kDeposit = "deposit.csv";
inline constexpr const char* kSkin = "skin.stl";
inline constexpr const char* kRun = "run.json";
inline constexpr const char* kRegistration = "registration.json";
inline constexpr const char* kScenario = "scenario.yaml";
inline constexpr const char* kMetrics = "metrics.json";
inline constexpr const char* kRegion = "region.csv";
inline constexpr const char* kPieces = "pieces.csv";
inline constexpr const char* kLayers = "layers.csv";
inline constexpr const char* kFill = "fill.csv";
inline constexpr const char* kFillSection = "fill_section.csv";
}  // namespace run_files

// a file's header line
std::string header(const std::vector<std::string>& columns);

std::vector<std::string> trace_file_columns(int dof);
void write_trace_row(const TraceRow& row, CsvLine& line);
std::vector<TraceRow> read_trace(const CsvFile& file, int dof);

std::string printed_csv(const std::vector<PrintedSample>& printed);
std::vector<PrintedSample> read_printed(const CsvFile& file);

std::string deposit_csv(const std::vector<DepositPoint>& deposit);
std::vector<DepositPoint> read_deposit(const CsvFile& file);

std::string path_csv(const RunSetup& setup);
void read_path_csv(const CsvFile& file, RunSetup& setup);
std::string points_csv(const Eigen::Matrix3Xd& points);
Eigen::Matrix3Xd read_points(const CsvFile& file);
std::string intended_csv(const IntendedPath& intended);
IntendedPath read_intended(const CsvFile& file);

std::string region_csv(const std::vector<Eigen::Matrix3Xd>& edge);
std::vector<Eigen::Matrix3Xd> read_region(const CsvFile& file);
std::string pieces_csv(const std::vector<PieceSpan>& pieces, const IntendedPath& intended);
std::string layers_csv(const std::vector<LayerRow>& layers);
std::vector<PieceSpan> read_pieces(const CsvFile& file);

// fill.csv and fill_section.csv (fill_files.cpp)
std::string fill_csv(const FillMap& fill);
std::string fill_section_csv(const FillSection& section);
// fill.csv and fill_section.csv read back; throws ppfc::Error naming the
// file, line and column of a bad cell, or a grid that is not regular
FillMap read_fill(const CsvFile& nodes, const CsvFile& section);

nlohmann::json run_json(const RunSetup& setup);
void read_run_json(const nlohmann::json& j, const std::string& file, RunSetup& setup);
nlohmann::json registration_json(const Eigen::Matrix4d& registration, double target_height);
Eigen::Matrix4d read_registration(const nlohmann::json& j, const std::string& file);

}  // namespace ppfc::app
