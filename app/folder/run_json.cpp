// run.json and registration.json: the run's constants, its scene and the
// ICP transform, for the pictures and the plots.

#include "folder/run_files.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// what each file holds, written into run.json for a reader of the folder
struct FileNote {
  const char* file;
  const char* holds;
};
constexpr FileNote kFileNotes[] = {
    {run_files::kTrace,
     "one row per control step, SI, base frame: q and qd the angles the controller read "
     "(measured), p and n its forward kinematics of them, true_p the plant's nozzle, belief p "
     "less the robot's own view of the plant's nozzle, skin_d the skin's displacement"},
    {run_files::kPrinted,
     "one row per printing step, the robot-view metrics' samples: tracked the tool position in "
     "achievable_path.csv's frame (p less the skin's motion and the belief), registered p in "
     "the desired tool path's frame (the ICP's)"},
    {run_files::kPath, "P_d, N_d and the desired tool path P_d - h_d N_d (tool_), base frame, m"},
    {run_files::kAchievable, "the tool path a perfect controller prints, skin at rest, m"},
    {run_files::kIntended, "where the plan meant to print, skin frame, outward normals, m"},
    {run_files::kDeposit,
     "the bead where the true nozzle's axis met the true skin, skin frame, m, with the truth "
     "metrics' samples"},
    {run_files::kSkin, "the true skin at rest, base frame, binary STL (float), m"},
    {run_files::kRegistration, "the ICP transform of the position metrics (desired to printed)"},
    {run_files::kScenario, "the resolved scenario"},
    {run_files::kMetrics, "the metrics (docs/usage.md), written last"},
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3d vec(const nlohmann::json& j, const std::string& key, const std::string& file) {
  if (!j.is_array() || j.size() != 3) {
    throw Error(file + ": key '" + key + "': expected 3 numbers, found " + j.dump());
  }
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

nlohmann::json run_json(const RunSetup& s) {
  nlohmann::json files = nlohmann::json::object();
  for (const FileNote& note : kFileNotes) files[note.file] = note.holds;
  return {{"scenario", s.scenario},
          {"seed", s.seed},
          {"dof", s.dof},
          {"target_height_m", s.target_height},
          {"path_speed_m_s", s.path_speed},
          {"scene",
           {{"mjcf", s.scene.mjcf},
            {"movable_skin", s.scene.movable_skin},
            {"rangefinder_offset_m", vec(s.scene.rangefinder_offset)},
            {"rangefinder_direction", vec(s.scene.rangefinder_direction)}}},
          {"files", files}};
}

void read_run_json(const nlohmann::json& j, const std::string& file, RunSetup& s) {
  try {
    s.scenario = j.at("scenario").get<std::string>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.dof = j.at("dof").get<int>();
    s.target_height = j.at("target_height_m").get<double>();
    s.path_speed = j.at("path_speed_m_s").get<double>();
    const nlohmann::json& scene = j.at("scene");
    s.scene.mjcf = scene.at("mjcf").get<std::string>();
    s.scene.movable_skin = scene.at("movable_skin").get<bool>();
    s.scene.rangefinder_offset =
        vec(scene.at("rangefinder_offset_m"), "scene.rangefinder_offset_m", file);
    s.scene.rangefinder_direction =
        vec(scene.at("rangefinder_direction"), "scene.rangefinder_direction", file);
  } catch (const nlohmann::json::exception& e) {
    throw Error(file + ": " + e.what());
  }
  if (s.dof < 1)
    throw Error(file + ": key 'dof': expected a joint count, found " + std::to_string(s.dof));
}

nlohmann::json registration_json(const Eigen::Matrix4d& t, double target_height) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({t(r, 0), t(r, 1), t(r, 2), t(r, 3)});
  return {{"desired_to_printed", rows}, {"target_height_m", target_height}};
}

Eigen::Matrix4d read_registration(const nlohmann::json& j, const std::string& file) {
  Eigen::Matrix4d t;
  try {
    const nlohmann::json& rows = j.at("desired_to_printed");
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) t(r, c) = rows.at(r).at(c).get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(file + ": key 'desired_to_printed': expected a 4 x 4 matrix (" + e.what() + ")");
  }
  return t;
}

}  // namespace ppfc::app
