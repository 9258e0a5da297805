#include "folder/run_files.hpp"

#include <array>
#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// a file's columns by name, each found once
class Columns {
 public:
  explicit Columns(const CsvFile& file) : file_(file) {}
  int operator[](const std::string& name) const { return file_.column(name); }
  double number(std::size_t row, const std::string& name) const {
    return file_.number(row, file_.column(name));
  }
  // three columns prefix+x, y, z (or the names given)
  Eigen::Vector3d vector(std::size_t row, const std::array<const char*, 3>& names) const {
    return {number(row, names[0]), number(row, names[1]), number(row, names[2])};
  }

 private:
  const CsvFile& file_;
};

void put(CsvLine& line, const Eigen::Vector3d& v) {
  line.number(v.x()).number(v.y()).number(v.z());
}

// a whole number from a cell (k_hat, row), refused when it is not one
long whole(const CsvFile& file, std::size_t row, int column) {
  const double v = file.number(row, column);
  if (!(std::floor(v) == v)) {
    throw Error(file.where(row) + ": column '" + file.header()[column] +
                "': expected a whole number, found " + file.text(row, column));
  }
  return static_cast<long>(v);
}

// rows grouped by a column numbering the groups in order from 0 (region.csv's
// loop, pieces.csv's piece), groups so far before this row: whether the row
// starts the next group; refused when it is neither the current nor the next
// (what: the groups' name in the message)
bool starts_group(const CsvFile& file, std::size_t row, int column, std::size_t groups,
                  const char* what) {
  const long g = whole(file, row, column), n = static_cast<long>(groups);
  if (g < 0 || g > n || g + 1 < n) {
    throw Error(file.where(row) + ": column '" + file.header()[column] + "': expected the " + what +
                " in order from 0, found " + file.text(row, column));
  }
  return g == n;
}

Eigen::Matrix3Xd gather(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

const std::array<const char*, 3> kXyz = {"x", "y", "z"};
const std::array<const char*, 3> kNormal = {"nx", "ny", "nz"};

}  // namespace

std::string header(const std::vector<std::string>& columns) {
  CsvLine line;
  std::string out;
  line.texts(columns).append_to(out);
  return out;
}

std::vector<std::string> trace_file_columns(int dof) {
  std::vector<std::string> c = {"t"};
  for (int j = 1; j <= dof; ++j) c.push_back("q" + std::to_string(j));
  for (int j = 1; j <= dof; ++j) c.push_back("qd" + std::to_string(j));
  for (const char* name :
       {"px",          "py",      "pz",         "nx",      "ny",        "nz",
        "k_hat",       "lambda",  "h_measured", "h_true",  "extruding", "solve_us",
        "feedback_us", "true_px", "true_py",    "true_pz", "belief_x",  "belief_y",
        "belief_z",    "skin_dx", "skin_dy",    "skin_dz", "progress",  "status"}) {
    c.push_back(name);
  }
  return c;
}

void write_trace_row(const TraceRow& r, CsvLine& line) {
  line.number(r.t);
  for (Eigen::Index j = 0; j < r.q.size(); ++j) line.number(r.q(j));
  for (Eigen::Index j = 0; j < r.qd.size(); ++j) line.number(r.qd(j));
  put(line, r.p);
  put(line, r.n);
  line.integer(r.k_hat).number(r.lambda).number(r.h_measured).number(r.h_true);
  line.integer(r.extruding ? 1 : 0).number(r.solve_us).number(r.feedback_us);
  put(line, r.p_true);
  put(line, r.belief);
  put(line, r.skin_offset);
  line.number(r.progress).text(status_text(r.status));
}

std::vector<TraceRow> read_trace(const CsvFile& file, int dof) {
  if (file.header() != trace_file_columns(dof)) {
    throw Error(file.name() + ":1: expected the trace.csv header of " + std::to_string(dof) +
                " joints (t,q1..,qd1..,px,...,progress,status), found another");
  }
  std::vector<TraceRow> rows(file.rows());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    TraceRow& r = rows[i];
    int c = 0;
    const auto num = [&] { return file.number(i, c++); };
    const auto vec = [&] {
      const double x = num(), y = num();
      return Eigen::Vector3d(x, y, num());
    };
    r.t = num();
    r.q.resize(dof);
    r.qd.resize(dof);
    for (int j = 0; j < dof; ++j) r.q(j) = num();
    for (int j = 0; j < dof; ++j) r.qd(j) = num();
    r.p = vec();
    r.n = vec();
    r.k_hat = static_cast<int>(whole(file, i, c++));
    r.lambda = num();
    r.h_measured = num();
    r.h_true = num();
    r.extruding = whole(file, i, c++) != 0;
    r.solve_us = num();
    r.feedback_us = num();
    r.p_true = vec();
    r.belief = vec();
    r.skin_offset = vec();
    r.progress = num();
    try {
      r.status = parse_status(file.text(i, c));
    } catch (const Error& e) {
      throw Error(file.where(i) + ": column 'status': " + e.what());
    }
  }
  return rows;
}

std::string printed_csv(const std::vector<PrintedSample>& printed) {
  std::string out = header({"row", "t", "tracked_x", "tracked_y", "tracked_z", "tracking_mm",
                            "arc_mm", "speed_mm_s", "path_arc_mm", "angle_deg", "layer_error_mm",
                            "registered_x", "registered_y", "registered_z", "position_mm"});
  CsvLine line;
  for (const PrintedSample& s : printed) {
    line.integer(static_cast<long long>(s.row)).number(s.t);
    put(line, s.tracked);
    line.number(s.tracking_mm).number(s.arc_mm).number(s.speed_mm_s).number(s.path_arc_mm);
    line.number(s.angle_deg).number(s.layer_error_mm);
    put(line, s.registered);
    line.number(s.position_mm).append_to(out);
  }
  return out;
}

std::vector<PrintedSample> read_printed(const CsvFile& file) {
  const Columns c(file);
  std::vector<PrintedSample> out(file.rows());
  for (std::size_t i = 0; i < out.size(); ++i) {
    PrintedSample& s = out[i];
    s.row = static_cast<std::size_t>(whole(file, i, c["row"]));
    s.t = c.number(i, "t");
    s.tracked = c.vector(i, {"tracked_x", "tracked_y", "tracked_z"});
    s.tracking_mm = c.number(i, "tracking_mm");
    s.arc_mm = c.number(i, "arc_mm");
    s.speed_mm_s = c.number(i, "speed_mm_s");
    s.path_arc_mm = c.number(i, "path_arc_mm");
    s.angle_deg = c.number(i, "angle_deg");
    s.layer_error_mm = c.number(i, "layer_error_mm");
    s.registered = c.vector(i, {"registered_x", "registered_y", "registered_z"});
    s.position_mm = c.number(i, "position_mm");
  }
  return out;
}

std::string deposit_csv(const std::vector<DepositPoint>& deposit) {
  std::string out =
      header({"t", "x", "y", "z", "gap", "volume_per_mm_mm3", "placement_mm", "true_angle_deg"});
  CsvLine line;
  for (const DepositPoint& d : deposit) {
    line.number(d.t);
    put(line, d.point);
    line.number(d.gap).number(d.volume_per_mm).number(d.placement_mm).number(d.true_angle_deg);
    line.append_to(out);
  }
  return out;
}

std::vector<DepositPoint> read_deposit(const CsvFile& file) {
  const Columns c(file);
  std::vector<DepositPoint> out(file.rows());
  for (std::size_t i = 0; i < out.size(); ++i) {
    DepositPoint& d = out[i];
    d.t = c.number(i, "t");
    d.point = c.vector(i, kXyz);
    d.gap = c.number(i, "gap");
    d.volume_per_mm = c.number(i, "volume_per_mm_mm3");
    d.placement_mm = c.number(i, "placement_mm");
    d.true_angle_deg = c.number(i, "true_angle_deg");
  }
  return out;
}

std::string path_csv(const RunSetup& s) {
  std::string out = header({"x", "y", "z", "nx", "ny", "nz", "tool_x", "tool_y", "tool_z"});
  CsvLine line;
  for (Eigen::Index k = 0; k < s.path_points.cols(); ++k) {
    put(line, s.path_points.col(k));
    put(line, s.path_normals.col(k));
    put(line, s.desired_tool_path.col(k));
    line.append_to(out);
  }
  return out;
}

void read_path_csv(const CsvFile& file, RunSetup& s) {
  const Columns c(file);
  std::vector<Eigen::Vector3d> points, normals, tool;
  for (std::size_t i = 0; i < file.rows(); ++i) {
    points.push_back(c.vector(i, kXyz));
    normals.push_back(c.vector(i, kNormal));
    tool.push_back(c.vector(i, {"tool_x", "tool_y", "tool_z"}));
  }
  if (points.size() < 2) throw Error(file.name() + ": expected at least 2 path points");
  s.path_points = gather(points);
  s.path_normals = gather(normals);
  s.desired_tool_path = gather(tool);
}

std::string points_csv(const Eigen::Matrix3Xd& points) {
  std::string out = header({"x", "y", "z"});
  CsvLine line;
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    put(line, points.col(k));
    line.append_to(out);
  }
  return out;
}

Eigen::Matrix3Xd read_points(const CsvFile& file) {
  const Columns c(file);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < file.rows(); ++i) points.push_back(c.vector(i, kXyz));
  return gather(points);
}

std::string intended_csv(const IntendedPath& intended) {
  std::string out = header({"x", "y", "z", "nx", "ny", "nz"});
  CsvLine line;
  for (Eigen::Index k = 0; k < intended.points.cols(); ++k) {
    put(line, intended.points.col(k));
    put(line, intended.normals.col(k));
    line.append_to(out);
  }
  return out;
}

IntendedPath read_intended(const CsvFile& file) {
  const Columns c(file);
  std::vector<Eigen::Vector3d> points, normals;
  for (std::size_t i = 0; i < file.rows(); ++i) {
    points.push_back(c.vector(i, kXyz));
    normals.push_back(c.vector(i, kNormal));
  }
  return {gather(points), gather(normals)};
}

std::string region_csv(const std::vector<Eigen::Matrix3Xd>& edge) {
  std::string out = header({"loop", "x", "y", "z"});
  CsvLine line;
  for (std::size_t l = 0; l < edge.size(); ++l) {
    for (Eigen::Index k = 0; k < edge[l].cols(); ++k) {
      line.integer(static_cast<long long>(l));
      put(line, edge[l].col(k));
      line.append_to(out);
    }
  }
  return out;
}

std::string layers_csv(const std::vector<LayerRow>& layers) {
  std::string out =
      header({"layer", "target_mm", "thickness_mean_mm", "thickness_rms_error_mm", "coverage",
              "nodes", "tracking_rms_mm", "tracking_max_mm", "start_s", "end_s"});
  CsvLine line;
  for (const LayerRow& r : layers) {
    line.integer(r.layer).number(r.target_mm).number(r.thickness_mean_mm);
    line.number(r.thickness_rms_error_mm).number(r.coverage).integer(r.nodes);
    line.number(r.tracking_rms_mm).number(r.tracking_max_mm).number(r.start_s).number(r.end_s);
    line.append_to(out);
  }
  return out;
}

std::vector<Eigen::Matrix3Xd> read_region(const CsvFile& file) {
  const Columns c(file);
  std::vector<std::vector<Eigen::Vector3d>> loops;
  for (std::size_t i = 0; i < file.rows(); ++i) {
    if (starts_group(file, i, c["loop"], loops.size(), "loops")) loops.emplace_back();
    loops.back().push_back(c.vector(i, kXyz));
  }
  std::vector<Eigen::Matrix3Xd> out;
  for (const auto& loop : loops) out.push_back(gather(loop));
  return out;
}

std::string pieces_csv(const std::vector<PieceSpan>& pieces, const IntendedPath& intended) {
  std::string out = header({"piece", "kind", "closed", "x", "y", "z"});
  CsvLine line;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (int k = pieces[i].first; k < pieces[i].first + pieces[i].count; ++k) {
      line.integer(static_cast<long long>(i)).text(pieces[i].kind).integer(pieces[i].closed);
      put(line, intended.points.col(k));
      line.append_to(out);
    }
  }
  return out;
}

std::vector<PieceSpan> read_pieces(const CsvFile& file) {
  const Columns c(file);
  std::vector<PieceSpan> out;
  for (std::size_t i = 0; i < file.rows(); ++i) {
    if (starts_group(file, i, c["piece"], out.size(), "pieces")) {
      const int first = out.empty() ? 0 : out.back().first + out.back().count;
      out.push_back({first, 0, file.text(i, c["kind"]), whole(file, i, c["closed"]) != 0});
    }
    ++out.back().count;
  }
  return out;
}

}  // namespace ppfc::app
