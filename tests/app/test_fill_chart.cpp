// fill.csv and fill_section.csv written and read back, and the picture of a
// fill (report/fill_chart.hpp) of a map whose errors are known: the map's
// cells take the colour of their error, the scale runs from blue to red, a
// folder without fill.csv gets no picture.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "folder/run_folder.hpp"
#include "report/fill_chart.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;

// a disc of 5 mm radius on a 0.1 mm grid: 0.2 mm proud where x > 0, 0.2 mm
// hollow where x < 0, no wound outside; a section along y = 0 with two layers
FillMap half_proud_map() {
  FillMap f;
  f.spacing = 0.1 * kMm;
  for (int j = -60; j <= 60; ++j) {
    for (int i = -60; i <= 60; ++i) {
      const double x = i * f.spacing, y = j * f.spacing;
      const bool wound = std::hypot(x, y) < 5 * kMm;
      const double error = !wound ? std::nan("") : (x > 0 ? 0.2 : -0.2) * kMm;
      f.nodes.push_back({x, y, 0.03 - 0.001, 0.03, 0.03 + (wound ? error : 0.0), error});
    }
  }
  f.section.y = 0.0;
  f.section.tops.resize(2);
  for (int i = -60; i <= 60; ++i) {
    f.section.x.push_back(i * f.spacing);
    f.section.skin.push_back(0.029);
    f.section.intact.push_back(0.030);
    f.section.tops[0].push_back(0.0295);
    f.section.tops[1].push_back(0.0300 + (i > 0 ? 0.2 : -0.2) * kMm);
  }
  return f;
}

TEST(FillChart, FillFilesReadBackAsWritten) {
  const auto dir = test::fresh_dir("fill_chart", "files");
  const FillMap f = half_proud_map();
  {
    RunFolderWriter writer(dir.string(), 7);
    writer.write_fill(f);
  }
  const std::optional<FillMap> back = load_fill(dir);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->nodes.size(), f.nodes.size());
  EXPECT_NEAR(back->spacing, f.spacing, 1e-15);
  for (std::size_t k = 0; k < f.nodes.size(); ++k) {
    EXPECT_NEAR(back->nodes[k].x, f.nodes[k].x, 1e-15);
    EXPECT_NEAR(back->nodes[k].top, f.nodes[k].top, 1e-15);
    EXPECT_EQ(std::isnan(back->nodes[k].error), std::isnan(f.nodes[k].error));
    if (std::isfinite(f.nodes[k].error)) {
      EXPECT_NEAR(back->nodes[k].error, f.nodes[k].error, 1e-15);
    }
  }
  ASSERT_EQ(back->section.tops.size(), 2u);
  EXPECT_EQ(back->section.x.size(), f.section.x.size());
  EXPECT_NEAR(back->section.tops[1].back(), f.section.tops[1].back(), 1e-15);
  EXPECT_FALSE(load_fill(test::fresh_dir("fill_chart", "none")));
}

TEST(FillChart, EachCellTakesTheColourOfItsError) {
  const Rgb white = fill_colour(0.0), red = fill_colour(kFillColourRange);
  const Rgb blue = fill_colour(-kFillColourRange);
  EXPECT_FLOAT_EQ(white[0], 1.0f);
  EXPECT_FLOAT_EQ(white[2], 1.0f);
  EXPECT_GT(red[0], 0.6f);
  EXPECT_LT(red[2], 0.2f);
  EXPECT_GT(blue[2], 0.7f);
  EXPECT_LT(blue[0], 0.3f);
  // beyond the range the colours saturate
  EXPECT_EQ(fill_colour(3 * kFillColourRange), red);

  const Chart c = fill_chart(half_proud_map(), "test");
  ASSERT_EQ(c.panels.size(), 3u);
  const Panel& map = c.panels[0];
  const Rgb proud = fill_colour(0.2 * kMm), hollow = fill_colour(-0.2 * kMm);
  int cells = 0, wrong = 0;
  for (const Bar& b : map.bars) {
    const double x = 0.5 * (b.x0 + b.x1), y = 0.5 * (b.y0 + b.y1);
    if (std::hypot(x, y) > 5.0) continue;  // the scale strip lies beyond the disc
    ++cells;
    // a cell straddling x = 0 holds both
    if (std::abs(x) < 0.25) continue;
    wrong += b.rgb != (x > 0 ? proud : hollow);
  }
  // the disc's area in 0.25 mm cells, and none coloured against its error
  EXPECT_NEAR(cells, M_PI * 25.0 / (0.25 * 0.25), 0.05 * M_PI * 25.0 / (0.25 * 0.25));
  EXPECT_EQ(wrong, 0);
  // the section: the skin, two layers and the intact skin; its error line
  EXPECT_EQ(c.panels[1].lines.size(), 4u);
  ASSERT_FALSE(c.panels[2].lines.empty());
  EXPECT_NEAR(c.panels[2].lines[0].points.back()[1], 0.2, 1e-9);
  EXPECT_NEAR(c.panels[2].lines[0].points.front()[1], -0.2, 1e-9);
}

TEST(FillChart, AFolderWithoutAFillHasNoPicture) {
  EXPECT_EQ(write_fill_picture(test::fresh_dir("fill_chart", "empty")), "");
}

}  // namespace
}  // namespace ppfc::app
