#pragma once

// A run folder (ppfc-sim run --out DIR): its one writer and its one reader.
// Lengths are in metres, in the robot's base frame, unless a column's name
// says otherwise (_mm, _deg, _us, ...); docs/usage.md has every column.
//
//   trace.csv            one row per control step, written as the run goes
//                        (columns: trace_columns): the joint angles and
//                        velocities the controller read (measured: encoders,
//                        the side elasticity.measured names, joint offsets
//                        removed), the tool pose its forward kinematics give,
//                        the plant's own nozzle (true_p*), how far the robot's
//                        own view puts it (belief_*), the skin's displacement
//                        from its rest place (skin_d*), the gaps and the step
//   printed.csv          one row per printing step: the samples the robot-view
//                        metrics are statistics of, the tool position in
//                        achievable_path.csv's frame (tracked_*) among them
//   path.csv             P_d, N_d, and the desired tool path P_d - h_d N_d (tool_*)
//   achievable_path.csv  the tool path a perfect controller prints, at rest
//   intended_path.csv    where the plan meant to print, in the skin's frame
//   deposit.csv          the bead where it landed (skin frame), with the truth
//                        metrics' samples (placement_mm, true_angle_deg)
//   skin.stl             the true skin at rest, base frame (binary STL, float)
//   run.json             the run's constants and its scene (what the pictures
//                        compile), and a line on each file
//   registration.json    the ICP transform of the position metrics and h_d
//   scenario.yaml        the resolved scenario
//   pieces.csv           a print in pieces only: each piece's intended points
//                        (piece, kind, closed; as intended_path.csv)
//   region.csv           a print over a region only: its edge on the true
//                        skin, a loop each (loop 0 the outer edge, the others
//                        holes), in deposit.csv's frame
//   layers.csv           a print in layers only: a row per layer (LayerRow)
//   fill.csv             a wound filled in layers on a generated skin: the
//                        deposited surface's nodes over the wound (FillMap)
//   fill_section.csv     ... and a section through its centre, every layer's top
//   metrics.json         the metrics, written last: a folder with it is finished

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/folder_lock.hpp"
#include "folder/csv_file.hpp"
#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// what the pictures of a run compile (run.json's "scene"): the MJCF with the
// skin of skin.stl in the base frame, the skin a mocap body when it moved,
// and the rangefinder where the run put it (tool frame)
struct RunScene {
  std::string mjcf;  // absolute
  bool movable_skin = false;
  Eigen::Vector3d rangefinder_offset = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d rangefinder_direction = Eigen::Vector3d::UnitZ();  // unit
};

// one piece of a print in pieces (run/region_plan.hpp): its points in the
// path (path_points' columns first to first + count - 1), what it is
// (perimeter, infill, gcode) and whether it closes on itself. The segment
// between two pieces is a link: the nozzle travels there, extruder off.
struct PieceSpan {
  int first = 0, count = 0;
  std::string kind;
  bool closed = false;
};

// what a run is set up with, fixed before its loop starts
struct RunSetup {
  std::string scenario;  // its name
  std::uint64_t seed = 0;
  int dof = 0;
  double target_height = 0.0;  // h_d, m
  double path_speed = 0.0;     // pdot_d, m/s
  RunScene scene;
  std::string skin_stl;                        // skin.stl's bytes
  Eigen::Matrix3Xd path_points, path_normals;  // P_d, N_d
  Eigen::Matrix3Xd desired_tool_path;          // P_d - h_d N_d
  Eigen::Matrix3Xd achievable;                 // World::achievable_tool_path
  IntendedPath intended;
  // a print in pieces; empty for a single pattern
  std::vector<PieceSpan> pieces;
  // a print over a region: its edge on the true skin, a loop each (loop 0
  // the outer edge), deposit.csv's frame; empty otherwise
  std::vector<Eigen::Matrix3Xd> region_edge;
};

// one layer of a print in layers (layers.csv): its thickness against its
// target over its region, the part of the region it covered with more than
// half the target, and how its pieces were tracked
struct LayerRow {
  int layer = 0;  // 1 first
  double target_mm = 0.0, thickness_mean_mm = 0.0, thickness_rms_error_mm = 0.0;
  double coverage = 0.0;  // 0 to 1
  int nodes = 0;          // of the deposited surface's grid in the region
  double tracking_rms_mm = 0.0, tracking_max_mm = 0.0;  // to the layer's achievable path
  double start_s = 0.0, end_s = 0.0;                    // its first and last extruding row
};

// A wound filled in layers (layers.fill on a generated skin, whose intact
// surface is known): the deposited surface's grid (deposit/height_grid.hpp,
// the skin frame at rest, "local" coordinates) over the wound and a margin
// around it. Heights are local z, m; NaN where there is none.
struct FillNode {
  double x = 0.0, y = 0.0;  // local, m
  double skin = 0.0, intact = 0.0, top = 0.0;
  // the top over the intact skin along its normal (the fill_* metrics'
  // error), m; NaN outside the wound
  double error = 0.0;
};
// the grid's row through the wound's centre, along local x: the skin, the
// intact skin and the top after each layer
struct FillSection {
  double y = 0.0;  // local, m
  std::vector<double> x, skin, intact;
  std::vector<std::vector<double>> tops;  // [layer][node], layer 1 first
};
struct FillMap {
  double spacing = 0.0;  // m between the nodes
  std::vector<FillNode> nodes;
  FillSection section;
};

// what the run did: its rows, its bead, the metrics' samples and transform
struct RunRecord {
  std::vector<TraceRow> trace;
  std::vector<DepositPoint> deposit;
  std::vector<PrintedSample> printed;
  Eigen::Matrix4d registration = Eigen::Matrix4d::Identity();  // desired -> printed
};

// a finished run folder, read back
struct RunFolder {
  std::filesystem::path dir;
  RunSetup setup;
  RunRecord record;
  RunMetrics metrics;           // metrics.json (metrics_from_json)
  std::optional<FillMap> fill;  // fill.csv and fill_section.csv, when the run wrote them
};

// trace.csv's header for dof joints
std::vector<std::string> trace_columns(int dof);

class RunFolderWriter {
 public:
  // locks dir against a second writer (common/folder_lock.hpp) and starts
  // trace.csv; throws ppfc::Error when the folder is another process's
  RunFolderWriter(const std::string& dir, int dof);
  ~RunFolderWriter();
  RunFolderWriter(const RunFolderWriter&) = delete;
  RunFolderWriter& operator=(const RunFolderWriter&) = delete;

  // one row of trace.csv; allocates nothing
  void append(const TraceRow& row);
  // closes trace.csv (a run cut short keeps it)
  void close_trace();
  // every other file but metrics.json, each written atomically
  void write_files(const RunSetup& setup, const std::vector<DepositPoint>& deposit,
                   const std::vector<PrintedSample>& printed, const Eigen::Matrix4d& registration,
                   const Scenario& scenario);
  // layers.csv, a print in layers only
  void write_layers(const std::vector<LayerRow>& layers);
  // fill.csv and fill_section.csv, a wound filled in layers only
  void write_fill(const FillMap& fill);
  // metrics.json, last: a folder with it is finished
  void write_metrics(const RunMetrics& metrics);

 private:
  void write(const char* name, const std::string& text) const;

  std::string dir_;
  std::unique_ptr<FolderLock> lock_;
  std::ofstream trace_;
  CsvLine line_;
};

// Reads a finished run folder (metrics.json there). Throws ppfc::Error
// naming the folder and the missing file, or the file, line and column of
// a bad cell.
RunFolder load_run(const std::filesystem::path& dir);
// a finished run folder's metrics.json alone, and its fill (none when the
// run wrote no fill.csv); the same errors
RunMetrics load_metrics(const std::filesystem::path& dir);
std::optional<FillMap> load_fill(const std::filesystem::path& dir);

}  // namespace ppfc::app
