#include "ppfc/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw Error(source + ": " + what);
}

// collects urdfdom's errors (it reports them through console_bridge and
// returns null) so that the thrown message can say what went wrong
class ParserLog : public console_bridge::OutputHandler {
 public:
  ParserLog() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~ParserLog() override { console_bridge::useOutputHandler(previous_); }
  ParserLog(const ParserLog&) = delete;
  ParserLog& operator=(const ParserLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_ += (errors_.empty() ? "" : "; ") + text;
    } else if (previous_ != nullptr) {
      previous_->log(text, level, filename, line);
    }
  }
  const std::string& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string errors_;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  std::string errors;
  {
    ParserLog log;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      errors = e.what();
    }
    if (errors.empty()) errors = log.errors();
  }
  if (!model)
    fail(source, "not a valid URDF: " + (errors.empty() ? "urdfdom gave no reason" : errors));
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// joints from base_link down to tool_link, in that order
std::vector<urdf::JointConstSharedPtr> chain_between(const urdf::ModelInterface& model,
                                                     const std::string& base_link,
                                                     const std::string& tool_link,
                                                     const std::string& source) {
  if (!model.getLink(base_link)) fail(source, "base link '" + base_link + "' not found");
  urdf::LinkConstSharedPtr link = model.getLink(tool_link);
  if (!link) fail(source, "tool link '" + tool_link + "' not found");
  std::vector<urdf::JointConstSharedPtr> chain;
  while (link->name != base_link) {
    if (!link->parent_joint) {
      fail(source, "tool link '" + tool_link + "' is not below base link '" + base_link +
                       "': walking up from the tool ends at root link '" + link->name + "'");
    }
    chain.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
    if (!link) fail(source, "joint '" + chain.back()->name + "' has no parent link");
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// a rotation taking z onto the unit axis a
Eigen::Matrix3d z_onto(const Eigen::Vector3d& a) {
  if (a == Eigen::Vector3d::UnitZ()) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
}

void apply_override(const std::optional<Eigen::VectorXd>& value, const char* what,
                    const std::vector<std::string>& joints, const std::string& source,
                    Eigen::VectorXd& target) {
  if (!value) return;
  const int dof = static_cast<int>(joints.size());
  if (value->size() != dof) {
    fail(source, std::string(what) + " override has " + std::to_string(value->size()) +
                     " entries, expected " + std::to_string(dof) + " (one per joint, '" +
                     joints.front() + "' to '" + joints.back() + "')");
  }
  target = *value;
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path, const std::string& base_link,
                                      const std::string& tool_link,
                                      const LimitOverrides& overrides) {
  std::ifstream file(path);
  if (!file) fail(path, "cannot open the URDF file");
  std::ostringstream xml;
  xml << file.rdbuf();
  return from_urdf_string(xml.str(), base_link, tool_link, overrides, path);
}

// the URDF limits of the movable joints, in chain order (NaN: no velocity limit)
struct RobotModel::ChainLimits {
  std::vector<double> lower, upper, velocity;
};

// collapse fixed joints into the next joint's offset (or the tool offset)
void RobotModel::add_joints(const std::vector<urdf::JointConstSharedPtr>& chain,
                            const std::string& src, ChainLimits& limits) {
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const urdf::JointConstSharedPtr& joint : chain) {
    const std::string name = "joint '" + joint->name + "'";
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (!origin.matrix().allFinite()) fail(src, name + ": origin is not finite");
    pending = pending * origin;
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      fail(src, name + ": expected a revolute, continuous or fixed joint, found " +
                    type_name(joint->type));
    }
    if (joint->mimic) fail(src, name + ": mimic joints are not supported");

    // axis, normalised
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    const double norm = axis.norm();
    if (!(norm > 1e-9) || !std::isfinite(norm)) {
      fail(src, name + ": expected a non-zero finite axis, found (" + num(axis.x()) + " " +
                    num(axis.y()) + " " + num(axis.z()) + ")");
    }

    // continuous joints have no position limits; velocity may come from overrides
    const urdf::JointLimitsSharedPtr& l = joint->limits;
    const bool continuous = joint->type == urdf::Joint::CONTINUOUS;
    if (!l && !continuous) fail(src, name + ": expected a <limit> element, found none");
    limits.lower.push_back(continuous ? -kInf : l->lower);
    limits.upper.push_back(continuous ? kInf : l->upper);
    limits.velocity.push_back(l ? l->velocity : kNaN);

    joint_names_.push_back(joint->name);
    joint_offsets_.push_back(pending);
    joint_axes_.push_back(axis / norm);
    pending = Eigen::Isometry3d::Identity();
  }
  tool_offset_ = pending;
}

// every joint frame turned by c_i (c_i z = axis_i): stage_i = c_{i-1}^T offset_i c_i
void RobotModel::turn_frames_onto_axes() {
  Eigen::Matrix3d c_prev = Eigen::Matrix3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Matrix3d c = z_onto(joint_axes_[i]);
    stage_rotations_.push_back(c_prev.transpose() * joint_offsets_[i].linear() * c);
    stage_translations_.push_back(c_prev.transpose() * joint_offsets_[i].translation());
    c_prev = c;
  }
  tool_rotation_ = c_prev.transpose() * tool_offset_.linear();
  tool_translation_ = c_prev.transpose() * tool_offset_.translation();
}

// limits: URDF, then overrides, then the margin; each joint's checked
void RobotModel::set_limits(const ChainLimits& limits, const LimitOverrides& overrides,
                            const std::string& src) {
  const int n = dof();
  q_min_ = Eigen::Map<const Eigen::VectorXd>(limits.lower.data(), n);
  q_max_ = Eigen::Map<const Eigen::VectorXd>(limits.upper.data(), n);
  qd_max_ = Eigen::Map<const Eigen::VectorXd>(limits.velocity.data(), n);
  apply_override(overrides.q_min, "q_min", joint_names_, src, q_min_);
  apply_override(overrides.q_max, "q_max", joint_names_, src, q_max_);
  apply_override(overrides.qd_max, "qd_max", joint_names_, src, qd_max_);
  const double margin = overrides.position_margin;
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    fail(src, "expected a finite position_margin >= 0, found " + num(margin));
  }
  q_min_.array() += margin;
  q_max_.array() -= margin;

  for (int i = 0; i < n; ++i) {
    const std::string name = "joint '" + joint_names_[i] + "'";
    const double qd = qd_max_[i];
    if (std::isnan(qd)) {
      fail(src, name +
                    ": expected a velocity limit (<limit velocity=...> or a qd_max override), "
                    "found none");
    }
    if (!(qd > 0.0) || !std::isfinite(qd)) {
      fail(src, name + ": expected a positive finite velocity limit, found " + num(qd));
    }
    if (!(q_min_[i] < q_max_[i])) {
      fail(src, name + ": expected q_min < q_max after a position margin of " + num(margin) +
                    ", found q_min = " + num(q_min_[i]) + ", q_max = " + num(q_max_[i]));
    }
  }
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& base_link,
                                        const std::string& tool_link,
                                        const LimitOverrides& overrides,
                                        const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr urdf_model = parse(xml, source_name);
  RobotModel model;
  ChainLimits limits;
  model.add_joints(chain_between(*urdf_model, base_link, tool_link, source_name), source_name,
                   limits);
  if (model.dof() == 0) {
    fail(source_name, "expected at least one revolute or continuous joint between base link '" +
                          base_link + "' and tool link '" + tool_link + "', found none");
  }
  model.turn_frames_onto_axes();
  model.set_limits(limits, overrides, source_name);
  return model;
}

Kinematics::Kinematics(int dof)
    : p(Eigen::Vector3d::Zero()),
      R(Eigen::Matrix3d::Identity()),
      n(Eigen::Vector3d::UnitZ()),
      J(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, std::max(dof, 0))),
      joint_axes(Eigen::Matrix3Xd::Zero(3, std::max(dof, 0))),
      joint_origins(Eigen::Matrix3Xd::Zero(3, std::max(dof, 0))) {
  if (dof < 0) throw Error("Kinematics: expected dof >= 0, found " + std::to_string(dof));
}

void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        Kinematics& kin) {
  const int n = model.dof();
  assert(q.size() == n && kin.J.cols() == n);

  // joint frames: o_j, z_j, then the rotation about z by q_j
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  for (int j = 0; j < n; ++j) {
    pos.noalias() += rot * model.stage_translations_[j];
    rot = rot * model.stage_rotations_[j];
    kin.joint_origins.col(j) = pos;
    kin.joint_axes.col(j) = rot.col(2);
    const double c = std::cos(q[j]);
    const double s = std::sin(q[j]);
    const Eigen::Vector3d x = rot.col(0);
    rot.col(0) = c * x + s * rot.col(1);
    rot.col(1) = c * rot.col(1) - s * x;
  }

  // tool frame
  pos.noalias() += rot * model.tool_translation_;
  kin.R.noalias() = rot * model.tool_rotation_;
  kin.p = pos;
  kin.n = kin.R.col(2);

  // geometric jacobian: j_{p,j} = z_j x (p - o_j), j_{r,j} = z_j
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d z = kin.joint_axes.col(j);
    kin.J.col(j).head<3>() = z.cross(pos - kin.joint_origins.col(j));
    kin.J.col(j).tail<3>() = z;
  }
}

// (19b) in O(n): column l is z_l x (sum_{j>=l} qd_j j_{p,j}) + (sum_{j<l} qd_j z_j) x j_{p,l}
void position_jacobian_derivative(const Kinematics& kin,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  Eigen::Ref<Eigen::Matrix3Xd> out) {
  const Eigen::Index n = kin.J.cols();
  assert(qd.size() == n && out.cols() == n);
  Eigen::Vector3d after = Eigen::Vector3d::Zero();  // sum_{j>=l} qd_j j_{p,j}
  for (Eigen::Index j = 0; j < n; ++j) after.noalias() += qd[j] * kin.J.col(j).head<3>();
  Eigen::Vector3d before = Eigen::Vector3d::Zero();  // sum_{j<l} qd_j z_j
  for (Eigen::Index l = 0; l < n; ++l) {
    const Eigen::Vector3d jp = kin.J.col(l).head<3>();
    const Eigen::Vector3d z = kin.J.col(l).tail<3>();
    out.col(l) = z.cross(after) + before.cross(jp);
    after -= qd[l] * jp;
    before += qd[l] * z;
  }
}

}  // namespace ppfc
