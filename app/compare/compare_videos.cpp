#include "compare/compare_videos.hpp"

#include <filesystem>

namespace ppfc::app {

std::vector<std::string> render_compare_videos(const CompareOptions& compare, VideoOptions options,
                                               bool quiet) {
  const std::filesystem::path out(compare.out_dir), dir = out / "videos";
  std::filesystem::create_directories(dir);
  options.quiet = quiet;
  std::vector<std::string> files;
  for (const CompareGroup& g : compare_groups(compare)) {
    std::vector<VideoTile> tiles;
    for (std::size_t k = 0; k < g.run_dirs.size(); ++k) {
      tiles.push_back({(out / g.run_dirs[k]).string(), g.controllers[k]});
    }
    files.push_back((dir / (g.name + ".mp4")).string());
    render_side_by_side(tiles, files.back(), options);
  }
  return files;
}

}  // namespace ppfc::app
