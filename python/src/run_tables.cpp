#include "run_tables.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "metrics/outcome.hpp"
#include "ppfc/error.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// a table being filled column by column: numpy arrays of one length
class Columns {
 public:
  explicit Columns(py::ssize_t rows) : rows_(rows) {}

  template <typename T, typename F>
  void add(const std::string& name, F&& value) {
    py::array_t<T> a(rows_);
    auto v = a.template mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < rows_; ++i) v(i) = value(i);
    out_[name.c_str()] = a;
    names_.push_back(name);
  }
  void add_object(const std::string& name, py::object column) {
    out_[name.c_str()] = column;
    names_.push_back(name);
  }
  const std::vector<std::string>& names() const { return names_; }
  py::dict dict() const { return out_; }

 private:
  py::ssize_t rows_;
  py::dict out_;
  std::vector<std::string> names_;
};

std::vector<std::string> split_header(const std::string& header) {
  std::vector<std::string> names;
  std::stringstream s(header);
  for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  return names;
}

}  // namespace

py::dict metrics_dict(const app::RunMetrics& m) {
  py::dict d;
#define PPFC_PY_METRIC(owner, member, ...) d[#member] = m.member;
  PPFC_METRICS(PPFC_PY_METRIC)
#undef PPFC_PY_METRIC
  return d;
}

py::dict trace_table(const std::vector<app::TraceRow>& rows, int dof) {
  Columns c(static_cast<py::ssize_t>(rows.size()));
  const auto& r = rows;
  c.add<double>("t", [&](py::ssize_t i) { return r[i].t; });
  for (int j = 0; j < dof; ++j)
    c.add<double>("q" + std::to_string(j + 1), [&](py::ssize_t i) { return r[i].q(j); });
  for (int j = 0; j < dof; ++j)
    c.add<double>("qd" + std::to_string(j + 1), [&](py::ssize_t i) { return r[i].qd(j); });
  for (int j = 0; j < 3; ++j)
    c.add<double>(std::string("p") + "xyz"[j], [&](py::ssize_t i) { return r[i].p(j); });
  for (int j = 0; j < 3; ++j)
    c.add<double>(std::string("n") + "xyz"[j], [&](py::ssize_t i) { return r[i].n(j); });
  c.add<std::int64_t>("k_hat", [&](py::ssize_t i) { return r[i].k_hat; });
  c.add<double>("lambda", [&](py::ssize_t i) { return r[i].lambda; });
  c.add<double>("h_measured", [&](py::ssize_t i) { return r[i].h_measured; });
  c.add<double>("h_true", [&](py::ssize_t i) { return r[i].h_true; });
  c.add<bool>("extruding", [&](py::ssize_t i) { return r[i].extruding; });
  c.add<double>("solve_us", [&](py::ssize_t i) { return r[i].solve_us; });
  std::vector<std::string> status;
  status.reserve(rows.size());
  for (const app::TraceRow& row : rows) status.push_back(app::status_text(row.status));
  c.add_object("status", py::module_::import("numpy").attr("array")(status, "U"));
  // the columns trace.csv's writer names, in its order
  if (c.names() != split_header(app::trace_header(dof)))
    throw Error("ppfc._core: the trace's columns differ from trace.csv's header " +
                app::trace_header(dof));
  return c.dict();
}

py::dict path_table(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals) {
  Columns c(points.cols());
  for (int j = 0; j < 3; ++j)
    c.add<double>(std::string(1, "xyz"[j]), [&](py::ssize_t k) { return points(j, k); });
  for (int j = 0; j < 3; ++j)
    c.add<double>(std::string("n") + "xyz"[j], [&](py::ssize_t k) { return normals(j, k); });
  return c.dict();
}

py::dict deposit_table(const std::vector<app::DepositPoint>& deposit) {
  Columns c(static_cast<py::ssize_t>(deposit.size()));
  const auto& d = deposit;
  c.add<double>("t", [&](py::ssize_t i) { return d[i].t; });
  for (int j = 0; j < 3; ++j)
    c.add<double>(std::string(1, "xyz"[j]), [&](py::ssize_t i) { return d[i].point(j); });
  c.add<double>("gap", [&](py::ssize_t i) { return d[i].gap; });
  c.add<double>("volume_per_mm_mm3", [&](py::ssize_t i) { return d[i].volume_per_mm; });
  return c.dict();
}

py::dict run_dict(const app::RunMetrics& m, const std::vector<app::TraceRow>& trace, int dof,
                  const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
                  const std::vector<app::DepositPoint>& deposit) {
  py::dict d;
  d["metrics"] = metrics_dict(m);
  d["outcome"] = std::string(app::outcome_text(m.outcome));
  d["seed"] = m.seed;
  d["scenario"] = m.scenario;
  d["scenario_hash"] = m.scenario_hash;
  d["trace"] = trace_table(trace, dof);
  d["path"] = path_table(points, normals);
  d["deposit"] = deposit_table(deposit);
  return d;
}

}  // namespace ppfc::python
