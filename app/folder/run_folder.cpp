#include "folder/run_folder.hpp"

#include <sstream>

#include "common/atomic_write.hpp"
#include "folder/run_files.hpp"
#include "ppfc/error.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

// a file of the folder, or an error naming the folder and the file
fs::path required(const fs::path& dir, const char* name) {
  const fs::path file = dir / name;
  if (!fs::exists(file)) {
    throw Error(dir.string() + " is not a finished ppfc-sim run: " + file.string() + " is missing");
  }
  return file;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error(file.string() + ": expected a JSON object");
  return j;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  if (!in || !(bytes << in.rdbuf())) throw Error("cannot read " + file.string());
  return bytes.str();
}

}  // namespace

std::vector<std::string> trace_columns(int dof) { return trace_file_columns(dof); }

RunFolderWriter::RunFolderWriter(const std::string& dir, int dof)
    : dir_(dir), lock_(std::make_unique<FolderLock>(dir)) {
  trace_.open(fs::path(dir) / run_files::kTrace);
  if (!trace_) throw Error("cannot write " + (fs::path(dir) / run_files::kTrace).string());
  line_.texts(trace_columns(dof)).write(trace_);
}

RunFolderWriter::~RunFolderWriter() = default;

void RunFolderWriter::append(const TraceRow& row) {
  if (!trace_.is_open()) return;
  write_trace_row(row, line_);
  line_.write(trace_);
}

void RunFolderWriter::close_trace() { trace_.close(); }

void RunFolderWriter::write_files(const RunSetup& setup, const std::vector<DepositPoint>& deposit,
                                  const std::vector<PrintedSample>& printed,
                                  const Eigen::Matrix4d& registration, const Scenario& scenario) {
  close_trace();
  write(run_files::kPath, path_csv(setup));
  write(run_files::kAchievable, points_csv(setup.achievable));
  write(run_files::kIntended, intended_csv(setup.intended));
  write(run_files::kDeposit, deposit_csv(deposit));
  write(run_files::kPrinted, printed_csv(printed));
  write(run_files::kSkin, setup.skin_stl);
  write(run_files::kRun, run_json(setup).dump(2) + "\n");
  write(run_files::kRegistration,
        registration_json(registration, setup.target_height).dump(2) + "\n");
  write(run_files::kScenario, to_yaml(scenario));
  if (!setup.pieces.empty()) write(run_files::kPieces, pieces_csv(setup.pieces, setup.intended));
  if (!setup.region_edge.empty()) write(run_files::kRegion, region_csv(setup.region_edge));
}

void RunFolderWriter::write_layers(const std::vector<LayerRow>& layers) {
  write(run_files::kLayers, layers_csv(layers));
}

void RunFolderWriter::write_fill(const FillMap& fill) {
  write(run_files::kFill, fill_csv(fill));
  write(run_files::kFillSection, fill_section_csv(fill.section));
}

void RunFolderWriter::write_metrics(const RunMetrics& metrics) {
  write(run_files::kMetrics, to_json(metrics).dump(2) + "\n");
}

void RunFolderWriter::write(const char* name, const std::string& text) const {
  write_file_atomically((fs::path(dir_) / name).string(), text);
}

RunFolder load_run(const fs::path& dir) {
  RunFolder f;
  f.dir = dir;
  f.metrics = load_metrics(dir);
  read_run_json(read_json(required(dir, run_files::kRun)), required(dir, run_files::kRun).string(),
                f.setup);
  f.setup.skin_stl = read_bytes(required(dir, run_files::kSkin));
  read_path_csv(CsvFile(required(dir, run_files::kPath)), f.setup);
  f.setup.achievable = read_points(CsvFile(required(dir, run_files::kAchievable)));
  f.setup.intended = read_intended(CsvFile(required(dir, run_files::kIntended)));
  if (fs::exists(dir / run_files::kPieces)) {
    f.setup.pieces = read_pieces(CsvFile(dir / run_files::kPieces));
    const int points =
        f.setup.pieces.empty() ? 0 : f.setup.pieces.back().first + f.setup.pieces.back().count;
    if (points != f.setup.intended.points.cols()) {
      throw Error((dir / run_files::kPieces).string() + ": expected the " +
                  std::to_string(f.setup.intended.points.cols()) +
                  " points of intended_path.csv in its pieces, found " + std::to_string(points));
    }
  }
  if (fs::exists(dir / run_files::kRegion)) {
    f.setup.region_edge = read_region(CsvFile(dir / run_files::kRegion));
  }
  f.fill = load_fill(dir);
  f.record.trace = read_trace(CsvFile(required(dir, run_files::kTrace)), f.setup.dof);
  if (f.record.trace.empty()) throw Error((dir / run_files::kTrace).string() + ": no rows");
  f.record.deposit = read_deposit(CsvFile(required(dir, run_files::kDeposit)));
  f.record.printed = read_printed(CsvFile(required(dir, run_files::kPrinted)));
  f.record.registration = read_registration(read_json(required(dir, run_files::kRegistration)),
                                            required(dir, run_files::kRegistration).string());
  return f;
}

RunMetrics load_metrics(const fs::path& dir) {
  const fs::path metrics = required(dir, run_files::kMetrics);
  return metrics_from_json(read_json(metrics), metrics.string());
}

std::optional<FillMap> load_fill(const fs::path& dir) {
  if (!fs::exists(dir / run_files::kFill)) return std::nullopt;
  return read_fill(CsvFile(dir / run_files::kFill),
                   CsvFile(required(dir, run_files::kFillSection)));
}

}  // namespace ppfc::app
