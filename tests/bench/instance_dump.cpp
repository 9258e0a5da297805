// The instance file of ppfc-bench: see instance_dump.hpp.

#include "instance_dump.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

namespace ppfc::bench {

namespace {

using nlohmann::json;

const char* const kFormat = "ppfc-bench instances";

json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json columns(const Eigen::Ref<const Eigen::Matrix3Xd>& m) {
  json out = json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(vec(m.col(c)));
  return out;
}

// the 4x4 transform from the DH flange frame to the tool frame: the flange
// is 0.107 m along the last joint's z (docs/panda.md)
Eigen::Matrix4d flange_to_tool(const RobotModel& model) {
  Eigen::Isometry3d last_to_flange = Eigen::Isometry3d::Identity();
  last_to_flange.translation().z() = 0.107;
  return (last_to_flange.inverse() * model.tool_offset()).matrix();
}

json rows(const Eigen::Matrix4d& T) {
  json out = json::array();
  for (int r = 0; r < 4; ++r) out.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return out;
}

json gains(const CostGains& g) {
  return {{"k_u", g.k_u}, {"k_du", g.k_du}, {"k_qd", g.k_qd},    {"k_d", g.k_d},
          {"k_a", g.k_a}, {"k_v", g.k_v},   {"pd_dot", g.pd_dot}};
}

const char* alignment_name(AlignmentNormal a) {
  return a == AlignmentNormal::reference ? "reference" : "predicted";
}

// the URDF's path relative to the source tree, "" when it is outside
std::string in_source(const RobotSource& robot) {
  if (!robot.in_source.empty()) return robot.in_source;
  const std::filesystem::path file = std::filesystem::path(robot.urdf).lexically_normal();
  const std::filesystem::path root = std::filesystem::path(PPFC_SOURCE_DIR).lexically_normal();
  const std::filesystem::path relative = file.lexically_relative(root);
  return relative.empty() || *relative.begin() == ".." ? "" : relative.string();
}

json header(const InstanceSet& set) {
  const Ocp& ocp = *set.ocp;
  const OcpConfig& c = ocp.config();
  return {{"format", kFormat},
          {"version", kDumpVersion},
          {"source", set.source},
          {"robot",
           {{"urdf", set.robot.urdf},
            {"urdf_in_source", in_source(set.robot)},
            {"base_link", set.robot.base_link},
            {"tool_link", set.robot.tool_link},
            {"q_min", vec(ocp.model().q_min())},
            {"q_max", vec(ocp.model().q_max())},
            {"qd_max", vec(ocp.model().qd_max())},
            {"flange_to_tool", rows(flange_to_tool(ocp.model()))}}},
          {"ocp",
           {{"horizon", c.horizon},
            {"dt", c.dt},
            {"gains", gains(c.gains)},
            {"alignment", alignment_name(c.alignment)},
            {"terminal_weight", c.terminal_weight}}},
          {"path",
           {{"points", columns(ocp.path().points())}, {"normals", columns(ocp.path().normals())}}},
          {"path_offset", set.path_offset},
          {"instances", set.instances.size()}};
}

json instance_line(const Ocp& ocp, const Instance& inst, size_t index, size_t recorded_index,
                   OcpWorkspace& ws) {
  const int k0 = inst.input.k0;
  const int last = std::min(inst.k_hat.maxCoeff() + 2, ocp.path().size() - 1);
  json points = json::array(), normals = json::array();
  for (int k = k0; k <= last; ++k) {
    points.push_back(vec(ocp.path().point(k)));
    normals.push_back(vec(ocp.path().normal(k)));
  }
  std::vector<int> k_hat;
  for (int i = 0; i < inst.k_hat.size(); ++i) k_hat.push_back(inst.k_hat(i) - k0);
  OcpInput in = inst.input;
  in.k_hat = inst.k_hat;
  return {{"index", index},
          {"recorded_index", recorded_index},
          {"path_k0", k0},
          {"hp", ocp.horizon()},
          {"dt", ocp.config().dt},
          {"q0", vec(inst.input.q0)},
          {"qd0", vec(inst.input.qd0)},
          {"u0", vec(inst.input.u0)},
          {"k0", 0},
          {"path", {{"points", points}, {"normals", normals}}},
          {"gains", gains(ocp.config().gains)},
          {"q_min", vec(ocp.model().q_min())},
          {"q_max", vec(ocp.model().q_max())},
          {"qd_max", vec(ocp.model().qd_max())},
          {"flange_to_tool", rows(flange_to_tool(ocp.model()))},
          {"k_hat", k_hat},
          {"warm_start", vec(inst.warm_start)},
          {"n_ref", columns(inst.input.n_ref)},
          {"mu", vec(inst.mu)},
          {"cost", ocp.cost(in, inst.mu, ws)}};
}

[[noreturn]] void refuse(const std::string& file, size_t line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

Eigen::VectorXd vector_of(const json& j, size_t size, const std::string& name,
                          const std::string& file, size_t line) {
  if (!j.is_array() || j.size() != size) {
    refuse(file, line, "'" + name + "': expected " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (size_t i = 0; i < size; ++i) v(static_cast<Eigen::Index>(i)) = j[i].get<double>();
  return v;
}

Eigen::Matrix3Xd columns_of(const json& j, const std::string& name, const std::string& file,
                            size_t line) {
  if (!j.is_array()) refuse(file, line, "'" + name + "': expected a list of 3-vectors");
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(j.size()));
  for (size_t c = 0; c < j.size(); ++c) {
    m.col(static_cast<Eigen::Index>(c)) = vector_of(j[c], 3, name, file, line);
  }
  return m;
}

const json& field(const json& j, const char* key, const std::string& file, size_t line) {
  if (!j.contains(key)) refuse(file, line, std::string("missing '") + key + "'");
  return j.at(key);
}

CostGains gains_of(const json& j) {
  CostGains g;
  g.k_u = j.at("k_u").get<double>();
  g.k_du = j.at("k_du").get<double>();
  g.k_qd = j.at("k_qd").get<double>();
  g.k_d = j.at("k_d").get<double>();
  g.k_a = j.at("k_a").get<double>();
  g.k_v = j.at("k_v").get<double>();
  g.pd_dot = j.at("pd_dot").get<double>();
  return g;
}

// the robot, the path and the OCP of the header
InstanceSet set_of_header(const json& h, const std::string& file) {
  if (!h.is_object() || !h.contains("format")) {
    if (h.is_object() && h.contains("hp") && h.contains("mu")) {
      refuse(file, 1,
             "an instance of a version-1 dump (no header line): it holds no warm start, no "
             "reference normals and only a slice of the path, so its instances cannot be "
             "solved as the controller solved them; record the set again with "
             "`ppfc-bench --dump FILE`");
    }
    refuse(file, 1, "not a ppfc-bench instance file (no 'format' in the first line)");
  }
  if (h.at("format") != kFormat)
    refuse(file, 1, "'format' is not \"" + std::string(kFormat) + "\"");
  const int version = h.at("version").get<int>();
  if (version != kDumpVersion) {
    refuse(file, 1,
           "version " + std::to_string(version) + "; this ppfc-bench reads version " +
               std::to_string(kDumpVersion));
  }
  InstanceSet set;
  set.source = h.value("source", "");
  const json& r = field(h, "robot", file, 1);
  set.robot = {r.at("urdf").get<std::string>(), r.at("base_link").get<std::string>(),
               r.at("tool_link").get<std::string>(), ""};
  // recorded in another checkout: the same file of this source tree
  set.robot.in_source = r.value("urdf_in_source", "");
  if (!std::ifstream(set.robot.urdf) && !set.robot.in_source.empty()) {
    set.robot.urdf = std::string(PPFC_SOURCE_DIR) + "/" + set.robot.in_source;
  }
  LimitOverrides limits;  // the recorded limits exactly, margin included
  const size_t n = r.at("q_min").size();
  limits.q_min = vector_of(r.at("q_min"), n, "robot.q_min", file, 1);
  limits.q_max = vector_of(r.at("q_max"), n, "robot.q_max", file, 1);
  limits.qd_max = vector_of(r.at("qd_max"), n, "robot.qd_max", file, 1);
  RobotModel model =
      RobotModel::from_urdf_file(set.robot.urdf, set.robot.base_link, set.robot.tool_link, limits);
  if (static_cast<size_t>(model.dof()) != n) {
    refuse(file, 1,
           set.robot.urdf + " has " + std::to_string(model.dof()) + " joints, the dump " +
               std::to_string(n));
  }
  const Eigen::Matrix4d T = flange_to_tool(model);
  const json& T_rows = r.at("flange_to_tool");
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < 4; ++c) {
      if (T(i, c) != T_rows.at(i).at(c).get<double>()) {
        refuse(file, 1,
               "the tool frame of " + set.robot.urdf +
                   " is not the recorded one (flange_to_tool differs): the URDF changed");
      }
    }
  }

  const json& o = field(h, "ocp", file, 1);
  OcpConfig config;
  config.horizon = o.at("horizon").get<int>();
  config.dt = o.at("dt").get<double>();
  config.gains = gains_of(o.at("gains"));
  const std::string alignment = o.at("alignment").get<std::string>();
  if (alignment != "predicted" && alignment != "reference") {
    refuse(file, 1, "ocp.alignment: expected predicted or reference, found " + alignment);
  }
  config.alignment =
      alignment == "reference" ? AlignmentNormal::reference : AlignmentNormal::predicted;
  config.terminal_weight = o.at("terminal_weight").get<double>();

  const json& p = field(h, "path", file, 1);
  Path path(columns_of(p.at("points"), "path.points", file, 1),
            columns_of(p.at("normals"), "path.normals", file, 1));
  set.ocp = std::make_unique<Ocp>(std::move(model), std::move(path), config);
  set.path_offset = h.value("path_offset", 0);
  return set;
}

Instance instance_of(const json& j, const Ocp& ocp, size_t expected_index, const std::string& file,
                     size_t line, OcpWorkspace& ws) {
  const int n = ocp.dof(), hp = ocp.horizon();
  const size_t nv = static_cast<size_t>(ocp.num_variables());
  if (field(j, "index", file, line).get<size_t>() != expected_index) {
    refuse(file, line, "expected instance " + std::to_string(expected_index));
  }
  if (field(j, "hp", file, line).get<int>() != hp) {
    refuse(file, line, "'hp' differs from the header's horizon");
  }
  Instance inst{OcpInput(n, hp), {}, {}, {}};
  OcpInput& in = inst.input;
  in.q0 = vector_of(field(j, "q0", file, line), n, "q0", file, line);
  in.qd0 = vector_of(field(j, "qd0", file, line), n, "qd0", file, line);
  in.u0 = vector_of(field(j, "u0", file, line), n, "u0", file, line);
  in.k0 = field(j, "path_k0", file, line).get<int>();
  const json& n_ref = field(j, "n_ref", file, line);
  in.n_ref = columns_of(n_ref, "n_ref", file, line);
  if (in.n_ref.cols() != hp) refuse(file, line, "'n_ref': expected one normal per stage");
  const json& k_hat = field(j, "k_hat", file, line);
  if (!k_hat.is_array() || k_hat.size() != static_cast<size_t>(hp)) {
    refuse(file, line, "'k_hat': expected one segment per stage");
  }
  inst.k_hat.resize(hp);
  for (int i = 0; i < hp; ++i) {
    inst.k_hat(i) = in.k0 + k_hat[static_cast<size_t>(i)].get<int>();
    if (inst.k_hat(i) < 0 || inst.k_hat(i) > ocp.path().last_segment()) {
      refuse(file, line, "'k_hat' leaves the header's path");
    }
  }
  in.k_hat = inst.k_hat;
  inst.warm_start = vector_of(field(j, "warm_start", file, line), nv, "warm_start", file, line);
  inst.mu = vector_of(field(j, "mu", file, line), nv, "mu", file, line);
  // the check that the robot, the path and the OCP are the recorded ones
  const double recorded = field(j, "cost", file, line).get<double>();
  const double cost = ocp.cost(in, inst.mu, ws);
  if (cost != recorded) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the cost at the recorded mu is %.17g, the dump says %.17g: the URDF or the "
                  "OCP (3) changed since the recording",
                  cost, recorded);
    refuse(file, line, text);
  }
  return inst;
}

}  // namespace

InstanceSet trimmed(const InstanceSet& set, int margin) {
  const Ocp& ocp = *set.ocp;
  int first = ocp.path().size() - 1, last = 0;
  for (const Instance& inst : set.instances) {
    first = std::min(first, inst.input.k0);
    last = std::max(last, inst.k_hat.maxCoeff() + 1 + margin);
  }
  last = std::min(last, ocp.path().size() - 1);
  const int count = last - first + 1;
  InstanceSet out;
  out.robot = set.robot;
  out.source = set.source;
  out.path_offset = set.path_offset + first;
  out.recorded_index = set.recorded_index;
  out.ocp = std::make_unique<Ocp>(ocp.model(),
                                  Path(ocp.path().points().middleCols(first, count),
                                       ocp.path().normals().middleCols(first, count)),
                                  ocp.config());
  for (Instance inst : set.instances) {
    inst.input.k0 -= first;
    inst.input.k_hat.array() -= first;
    inst.k_hat.array() -= first;
    out.instances.push_back(std::move(inst));
  }
  return out;
}

void write_dump(const std::string& file, const InstanceSet& set) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  const Ocp& ocp = *set.ocp;
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  out << header(set).dump() << "\n";
  for (size_t i = 0; i < set.instances.size(); ++i) {
    const size_t recorded = set.recorded_index.empty() ? i : set.recorded_index[i];
    out << instance_line(ocp, set.instances[i], i, recorded, ws).dump() << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + file);
}

InstanceSet read_dump(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::string text;
  size_t line = 0;
  InstanceSet set;
  std::optional<OcpWorkspace> ws;
  size_t expected = 0;
  try {
    while (std::getline(in, text)) {
      ++line;
      if (text.empty()) continue;
      const json j = json::parse(text);
      if (line == 1) {
        set = set_of_header(j, file);
        expected = j.at("instances").get<size_t>();
        set.instances.reserve(expected);
        ws.emplace(set.ocp->dof(), set.ocp->horizon());
        continue;
      }
      set.instances.push_back(instance_of(j, *set.ocp, set.instances.size(), file, line, *ws));
      set.recorded_index.push_back(j.value("recorded_index", set.instances.size() - 1));
    }
  } catch (const nlohmann::json::exception& e) {
    refuse(file, line, e.what());
  }
  if (line == 0) throw std::runtime_error(file + ": empty");
  if (set.instances.size() != expected) {
    throw std::runtime_error(file + ": the header announces " + std::to_string(expected) +
                             " instances, the file holds " + std::to_string(set.instances.size()) +
                             " (cut short?)");
  }
  return set;
}

}  // namespace ppfc::bench
