#include "render/render.hpp"

#include <algorithm>
#include <filesystem>

#include "ppfc/error.hpp"
#include "render/offscreen.hpp"
#include "render/replay.hpp"
#include "render/replay_scene.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names = {"closeup", "wide", "all"};
  return names;
}

std::vector<std::string> render_run(const std::string& run_dir, const RenderOptions& o) {
  const auto& names = camera_names();
  if (std::find(names.begin(), names.end(), o.camera) == names.end()) {
    throw Error("render: unknown camera '" + o.camera + "', expected closeup, wide or all");
  }
  if (o.camera == "all" && !o.out.empty()) {
    throw Error("render: --out names one file; choose --camera closeup or wide with it");
  }
  OffscreenCanvas canvas(o.width, o.height);
  const fs::path dir(run_dir);
  const Replay replay(dir);
  ReplayScene scene(replay, o.width, o.height);
  const ContextPtr context = canvas.make_context(scene);

  // the run's end: the arm in its final pose, the whole bead
  const ReplayState end = replay.final_state();
  std::vector<std::string> written;
  const std::vector<std::string> cameras = o.camera == "all"
                                               ? std::vector<std::string>{"closeup", "wide"}
                                               : std::vector<std::string>{o.camera};
  Picture picture;
  for (const std::string& name : cameras) {
    const fs::path file = o.out.empty() ? dir / ("render_" + name + ".png") : fs::path(o.out);
    canvas.draw(scene, *context, end, make_view(name, replay, end), picture);
    write_png(file, picture.rgb, picture.width, picture.height);
    written.push_back(file.string());
  }
  return written;
}

}  // namespace ppfc::app
