// The skin's tiles MuJoCo refuses: a patch of an open surface whose inertia,
// taken as a closed volume, fails MuJoCo's checks, which no planarity test
// foresees. The tile joins its neighbour and the scene loads.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "run/robot.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/scene.hpp"
#include "sim/skin_tiles.hpp"
#include "surface/mesh_io.hpp"

namespace ppfc::app {
namespace {

const std::string kSource = PPFC_SOURCE_DIR;

std::size_t faces_of(const std::string& tile) { return (tile.size() - 84) / 50; }

// the faces' records of a tile, in order
std::vector<std::string> records(const std::string& tile) {
  std::vector<std::string> out;
  for (std::size_t f = 0; f < faces_of(tile); ++f) out.push_back(tile.substr(84 + 50 * f, 50));
  return out;
}

TEST(SkinTiles, AMergedTileHoldsBothTilesFacesInOrder) {
  const World w = build_world(load_scenario(kSource + "/scenarios/short.yaml"));
  const std::vector<std::string> tiles =
      split_stl_into_tiles(to_binary_stl(w.true_skin), kSkinTileFaces);
  ASSERT_GE(tiles.size(), 3u);
  for (std::size_t i : {std::size_t{0}, std::size_t{2}}) {
    const std::vector<std::string> merged = merge_skin_tile(tiles, i);
    ASSERT_EQ(merged.size(), tiles.size() - 1);
    const std::size_t into = i == 0 ? 0 : i - 1;  // the neighbour, at its place after the merge
    std::vector<std::string> expected = records(tiles[i == 0 ? 1 : i - 1]);
    const std::vector<std::string> moved = records(tiles[i]);
    expected.insert(expected.end(), moved.begin(), moved.end());
    EXPECT_EQ(records(merged[into]), expected) << i;
    EXPECT_EQ(merged[into].size(), 84 + 50 * expected.size()) << i;
  }
  EXPECT_THROW(merge_skin_tile({tiles[0]}, 0), Error);
  EXPECT_THROW(merge_skin_tile(tiles, tiles.size()), Error);
}

TEST(SkinTiles, ASkinWithARefusedTileLoadsWithItMerged) {
  // seed 406849022 of the nominal scenario draws a skin one of whose tiles
  // MuJoCo 2.2 refuses ("eigenvalues of mesh inertia violate A + B >= C");
  // found as 2 of the 1000 seeds of scenarios/sweeps/lab_full.yaml
  const World w =
      build_world(load_scenario(kSource + "/scenarios/nominal.yaml", {"seed=406849022"}));
  const std::string skin = to_binary_stl(w.true_skin);
  const std::size_t split = split_stl_into_tiles(skin, kSkinTileFaces).size();
  ModelPtr model;
  ASSERT_NO_THROW(model = load_scene(w.config.robot.mjcf, skin,
                                     scene_layout(w.config.rangefinder, w.skin_motion.moving())));
  const int body = mj_name2id(model.get(), mjOBJ_BODY, kSkinName);
  int geoms = 0;
  for (int g = 0; g < model->ngeom; ++g) geoms += model->geom_bodyid[g] == body;
  EXPECT_LT(static_cast<std::size_t>(geoms), split) << "no tile was refused: choose another seed";
  EXPECT_GE(static_cast<std::size_t>(geoms), split - 3);
}

}  // namespace
}  // namespace ppfc::app
