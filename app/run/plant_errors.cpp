#include "run/plant_errors.hpp"

#include <cmath>

#include "common/random.hpp"
#include "ppfc/error.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

namespace {

// a list of the section: empty, or one entry per joint
template <class T>
void check_length(const std::vector<T>& v, int dof, const std::string& key,
                  const std::string& source) {
  if (v.empty() || static_cast<int>(v.size()) == dof) return;
  throw Error(source + ": key '" + key + "': expected [] or one entry per joint of the chain (" +
              std::to_string(dof) + "), found " + std::to_string(v.size()));
}

// Rz(yaw) Ry(pitch) Rx(roll)
Eigen::Matrix3d turn(const Eigen::Vector3d& roll_pitch_yaw) {
  return (Eigen::AngleAxisd(roll_pitch_yaw.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(roll_pitch_yaw.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_pitch_yaw.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

RobotErrors plant_errors(const RobotErrorSection& s, int dof, std::uint64_t seed,
                         const std::string& source) {
  check_length(s.joint_offset_rad, dof, "robot_error.joint_offset_rad", source);
  check_length(s.link_offset_mm, dof, "robot_error.link_offset_mm", source);
  check_length(s.link_rotation_deg, dof, "robot_error.link_rotation_deg", source);
  RobotErrors e;
  e.joint_offset = Eigen::VectorXd::Zero(dof);
  e.link_offset.assign(dof, Eigen::Vector3d::Zero());
  e.link_rotation.assign(dof, Eigen::Matrix3d::Identity());
  // the draws in a fixed order, each spread its own stream: a spread switched
  // on leaves the others' draws as they were
  Random joints(derive_seed(seed, 0)), offsets(derive_seed(seed, 1)), turns(derive_seed(seed, 2));
  for (int j = 0; j < dof; ++j) {
    e.joint_offset(j) =
        (s.joint_offset_rad.empty() ? 0.0 : s.joint_offset_rad[j]) +
        (s.joint_offset_std_rad > 0 ? s.joint_offset_std_rad * joints.normal() : 0.0);
    Eigen::Vector3d offset = s.link_offset_mm.empty() ? Eigen::Vector3d::Zero()
                                                      : Eigen::Vector3d(vec(s.link_offset_mm[j]));
    Eigen::Vector3d rotation = s.link_rotation_deg.empty()
                                   ? Eigen::Vector3d::Zero()
                                   : Eigen::Vector3d(vec(s.link_rotation_deg[j]));
    for (int a = 0; a < 3; ++a) {
      if (s.link_offset_std_mm > 0) offset(a) += s.link_offset_std_mm * offsets.normal();
      if (s.link_rotation_std_deg > 0) rotation(a) += s.link_rotation_std_deg * turns.normal();
    }
    e.link_offset[j] = from_mm(offset);
    if (!rotation.isZero(0.0)) e.link_rotation[j] = turn(from_deg(rotation));
  }
  e.payload_mass = s.payload_mass_kg;
  e.payload_com = from_mm(vec(s.payload_com_mm));
  return e;
}

}  // namespace ppfc::app
