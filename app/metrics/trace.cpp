#include "metrics/trace.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

constexpr int kTraceColumns = 1 + 7 + 7 + 3 + 3 + 7;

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

std::string trace_header() {
  std::ostringstream h;
  h << "t";
  for (int j = 1; j <= 7; ++j) h << ",q" << j;
  for (int j = 1; j <= 7; ++j) h << ",qd" << j;
  h << ",px,py,pz,nx,ny,nz,k_hat,lambda,h_measured,h_true,extruding,solve_us,status";
  return h.str();
}

void write_trace_row(std::ostream& out, const TraceRow& r) {
  out << std::setprecision(17) << r.t;
  for (int j = 0; j < 7; ++j) out << ',' << r.q(j);
  for (int j = 0; j < 7; ++j) out << ',' << r.qd(j);
  for (int j = 0; j < 3; ++j) out << ',' << r.p(j);
  for (int j = 0; j < 3; ++j) out << ',' << r.n(j);
  out << ',' << r.k_hat << ',' << r.lambda << ',' << r.h_measured << ',' << r.h_true << ','
      << (r.extruding ? 1 : 0) << ',' << r.solve_us << ',' << r.status << '\n';
}

std::vector<TraceRow> read_trace(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line != trace_header()) {
    throw Error(file + ":1: expected the header '" + trace_header() + "'");
  }
  std::vector<TraceRow> rows;
  for (int number_of_line = 2; std::getline(in, line); ++number_of_line) {
    const std::vector<std::string> c = split(line);
    if (static_cast<int>(c.size()) != kTraceColumns) {
      throw Error(file + ":" + std::to_string(number_of_line) + ": expected " +
                  std::to_string(kTraceColumns) + " columns, found " + std::to_string(c.size()));
    }
    auto num = [&](int i) { return number(c[i], file, number_of_line); };
    TraceRow r;
    int i = 0;
    r.t = num(i++);
    for (int j = 0; j < 7; ++j) r.q(j) = num(i++);
    for (int j = 0; j < 7; ++j) r.qd(j) = num(i++);
    for (int j = 0; j < 3; ++j) r.p(j) = num(i++);
    for (int j = 0; j < 3; ++j) r.n(j) = num(i++);
    r.k_hat = static_cast<int>(num(i++));
    r.lambda = num(i++);
    r.h_measured = num(i++);
    r.h_true = num(i++);
    r.extruding = num(i++) != 0.0;
    r.solve_us = num(i++);
    r.status = c[i];
    rows.push_back(r);
  }
  return rows;
}

void write_path_csv(std::ostream& out, const Eigen::Matrix3Xd& points,
                    const Eigen::Matrix3Xd& normals) {
  out << "x,y,z,nx,ny,nz\n" << std::setprecision(17);
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    out << points(0, k) << ',' << points(1, k) << ',' << points(2, k) << ',' << normals(0, k)
        << ',' << normals(1, k) << ',' << normals(2, k) << '\n';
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
