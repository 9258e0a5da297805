#include "metrics/trace.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the columns besides the joints': t, p, n, and k_hat to status
constexpr int kOtherColumns = 1 + 3 + 3 + 8;

// the events in the order the status column lists them
struct EventName {
  StepEvent event;
  const char* name;
};
constexpr EventName kEventNames[] = {
    {kIterationLimit, "iteration_limit"},
    {kTimeLimit, "time_limit"},
    {kStalled, "stalled"},
    {kInfeasible, "infeasible"},
    {kFailed, "failed"},
    {kCommandLimited, "command_limited"},
    {kSensorInvalid, "sensor_invalid"},
    {kSensorNan, "sensor_nan"},
    {kQpLimit, "qp_limit"},
};
struct KindName {
  StepKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {StepKind::approach, "approach"},           {StepKind::ok, "ok"},
    {StepKind::fallback, "fallback"},           {StepKind::stopped, "stopped"},
    {StepKind::path_complete, "path_complete"},
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double number(const std::string& cell, const std::string& file, int line) {
  if (cell == "nan" || cell == "NaN" || cell.empty()) return std::nan("");
  try {
    size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw Error(file + ":" + std::to_string(line) + ": expected a number, found '" + cell + "'");
}

}  // namespace

StepKind step_kind(StepStatus status) {
  switch (status) {
    case StepStatus::ok:
      return StepKind::ok;
    case StepStatus::fallback:
      return StepKind::fallback;
    case StepStatus::stopped:
      return StepKind::stopped;
    case StepStatus::path_complete:
      return StepKind::path_complete;
  }
  return StepKind::stopped;
}

std::uint32_t solve_event(SolveStatus status) {
  switch (status) {
    case SolveStatus::converged:
      return 0;
    case SolveStatus::iteration_limit:
      return kIterationLimit;
    case SolveStatus::time_limit:
      return kTimeLimit;
    case SolveStatus::stalled:
      return kStalled;
    case SolveStatus::infeasible:
      return kInfeasible;
    case SolveStatus::failed:
      return kFailed;
    case SolveStatus::real_time:
      return 0;
    case SolveStatus::qp_limit:
      return kQpLimit;
  }
  return kFailed;
}

std::string status_text(const TraceStatus& status) {
  std::string text;
  for (const KindName& k : kKindNames) {
    if (k.kind == status.kind) text = k.name;
  }
  for (const EventName& e : kEventNames) {
    if (status.has(e.event)) text += std::string("|") + e.name;
  }
  return text;
}

TraceStatus parse_status(const std::string& text) {
  std::vector<std::string> words;
  std::stringstream s(text);
  for (std::string w; std::getline(s, w, '|');) words.push_back(w);
  TraceStatus out;
  bool known = false;
  for (const KindName& k : kKindNames) {
    if (!words.empty() && words[0] == k.name) out.kind = k.kind, known = true;
  }
  if (!known) throw Error("expected a step kind (approach, ok, ...), found '" + text + "'");
  for (std::size_t i = 1; i < words.size(); ++i) {
    std::uint32_t bit = 0;
    for (const EventName& e : kEventNames) {
      if (words[i] == e.name) bit = e.event;
    }
    if (bit == 0) throw Error("expected an event (iteration_limit, ...), found '" + words[i] + "'");
    out.events |= bit;
  }
  return out;
}

std::string trace_header(int dof) {
  std::ostringstream h;
  h << "t";
  for (int j = 1; j <= dof; ++j) h << ",q" << j;
  for (int j = 1; j <= dof; ++j) h << ",qd" << j;
  h << ",px,py,pz,nx,ny,nz,k_hat,lambda,h_measured,h_true,extruding,solve_us,feedback_us,status";
  return h.str();
}

// the shortest text that reads back as the same double (std::to_chars), a
// third of the time of an ostream at precision 17 and as exact
void write_trace_row(std::ostream& out, const TraceRow& r) {
  // 24 characters at most per number
  if (r.q.size() + r.qd.size() > 128) throw Error("trace row: more than 64 joints");
  std::array<char, 4096> buffer;
  char* p = buffer.data();
  char* const end = buffer.data() + buffer.size() - 64;
  const auto put = [&](double v) {
    if (p != buffer.data()) *p++ = ',';
    p = std::to_chars(p, end, v).ptr;
  };
  put(r.t);
  for (Eigen::Index j = 0; j < r.q.size(); ++j) put(r.q(j));
  for (Eigen::Index j = 0; j < r.qd.size(); ++j) put(r.qd(j));
  for (int j = 0; j < 3; ++j) put(r.p(j));
  for (int j = 0; j < 3; ++j) put(r.n(j));
  *p++ = ',';
  p = std::to_chars(p, end, r.k_hat).ptr;
  put(r.lambda);
  put(r.h_measured);
  put(r.h_true);
  *p++ = ',';
  *p++ = r.extruding ? '1' : '0';
  put(r.solve_us);
  put(r.feedback_us);
  *p++ = ',';
  out.write(buffer.data(), p - buffer.data());
  out << status_text(r.status) << '\n';
}

std::vector<TraceRow> read_trace(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open");
  std::string line;
  std::getline(in, line);
  const int columns = static_cast<int>(split(line).size());
  const int dof = (columns - kOtherColumns) / 2;
  if (dof < 1 || line != trace_header(dof)) {
    throw Error(file + ":1: expected a trace.csv header 't,q1..qn,qd1..qn,px,...,status', found '" +
                line + "'");
  }
  std::vector<TraceRow> rows;
  for (int number_of_line = 2; std::getline(in, line); ++number_of_line) {
    const std::vector<std::string> c = split(line);
    if (static_cast<int>(c.size()) != columns) {
      throw Error(file + ":" + std::to_string(number_of_line) + ": expected " +
                  std::to_string(columns) + " columns, found " + std::to_string(c.size()));
    }
    auto num = [&](int i) { return number(c[i], file, number_of_line); };
    TraceRow r;
    r.q.resize(dof);
    r.qd.resize(dof);
    int i = 0;
    r.t = num(i++);
    for (int j = 0; j < dof; ++j) r.q(j) = num(i++);
    for (int j = 0; j < dof; ++j) r.qd(j) = num(i++);
    for (int j = 0; j < 3; ++j) r.p(j) = num(i++);
    for (int j = 0; j < 3; ++j) r.n(j) = num(i++);
    r.k_hat = static_cast<int>(num(i++));
    r.lambda = num(i++);
    r.h_measured = num(i++);
    r.h_true = num(i++);
    r.extruding = num(i++) != 0.0;
    r.solve_us = num(i++);
    r.feedback_us = num(i++);
    try {
      r.status = parse_status(c[i]);
    } catch (const Error& e) {
      throw Error(file + ":" + std::to_string(number_of_line) + ": " + e.what());
    }
    rows.push_back(r);
  }
  return rows;
}

void write_path_csv(std::ostream& out, const Eigen::Matrix3Xd& points,
                    const Eigen::Matrix3Xd& normals) {
  out << "x,y,z,nx,ny,nz\n" << std::setprecision(17);
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    out << points(0, k) << ',' << points(1, k) << ',' << points(2, k) << ',' << normals(0, k) << ','
        << normals(1, k) << ',' << normals(2, k) << '\n';
  }
}

void read_path_csv(const std::string& file, Eigen::Matrix3Xd& points, Eigen::Matrix3Xd& normals) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line != "x,y,z,nx,ny,nz") {
    throw Error(file + ":1: expected the header 'x,y,z,nx,ny,nz'");
  }
  std::vector<Eigen::Matrix<double, 6, 1>> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> c = split(line);
    if (c.size() != 6) {
      throw Error(file + ":" + std::to_string(n) + ": expected 6 columns, found " +
                  std::to_string(c.size()));
    }
    Eigen::Matrix<double, 6, 1> r;
    for (int j = 0; j < 6; ++j) r(j) = number(c[j], file, n);
    rows.push_back(r);
  }
  points.resize(3, static_cast<Eigen::Index>(rows.size()));
  normals.resize(3, static_cast<Eigen::Index>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) {
    points.col(k) = rows[k].head<3>();
    normals.col(k) = rows[k].tail<3>();
  }
}

}  // namespace ppfc::app
