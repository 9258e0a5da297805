// fill.csv and fill_section.csv (run_folder.hpp's FillMap): lengths in mm,
// one row a node of the deposited surface's grid. fill_section.csv has a
// column of tops per layer, layer_1_mm first.

#include <cmath>
#include <string>
#include <vector>

#include "folder/run_files.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

constexpr double kMm = 1e3;

std::string layer_column(std::size_t layer) { return "layer_" + std::to_string(layer + 1) + "_mm"; }

// the layer columns of fill_section.csv, in order: layer_1_mm, layer_2_mm, ...
std::size_t layer_columns(const CsvFile& file) {
  std::size_t n = 0;
  while (file.has(layer_column(n))) ++n;
  return n;
}

}  // namespace

std::string fill_csv(const FillMap& fill) {
  std::string out = header({"x_mm", "y_mm", "skin_mm", "intact_mm", "top_mm", "error_mm"});
  CsvLine line;
  for (const FillNode& n : fill.nodes) {
    line.number(n.x * kMm).number(n.y * kMm).number(n.skin * kMm).number(n.intact * kMm);
    line.number(n.top * kMm).number(n.error * kMm);
    line.append_to(out);
  }
  return out;
}

std::string fill_section_csv(const FillSection& s) {
  std::vector<std::string> columns = {"x_mm", "y_mm", "skin_mm", "intact_mm"};
  for (std::size_t l = 0; l < s.tops.size(); ++l) columns.push_back(layer_column(l));
  std::string out = header(columns);
  CsvLine line;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    line.number(s.x[i] * kMm).number(s.y * kMm).number(s.skin[i] * kMm).number(s.intact[i] * kMm);
    for (const std::vector<double>& top : s.tops) line.number(top[i] * kMm);
    line.append_to(out);
  }
  return out;
}

FillMap read_fill(const CsvFile& nodes, const CsvFile& section) {
  FillMap f;
  const int x = nodes.column("x_mm"), y = nodes.column("y_mm"), skin = nodes.column("skin_mm");
  const int intact = nodes.column("intact_mm"), top = nodes.column("top_mm");
  const int error = nodes.column("error_mm");
  for (std::size_t r = 0; r < nodes.rows(); ++r) {
    f.nodes.push_back({nodes.number(r, x) / kMm, nodes.number(r, y) / kMm,
                       nodes.number(r, skin) / kMm, nodes.number(r, intact) / kMm,
                       nodes.number(r, top) / kMm, nodes.number(r, error) / kMm});
  }
  if (f.nodes.size() >= 2) {
    f.spacing = std::abs(f.nodes[1].x - f.nodes[0].x);
    if (!(f.spacing > 0.0)) {
      throw Error(nodes.where(1) + ": expected the grid's nodes along x_mm, found " +
                  nodes.text(1, x) + " after " + nodes.text(0, x));
    }
  }
  const std::size_t layers = layer_columns(section);
  const int sx = section.column("x_mm"), sy = section.column("y_mm");
  const int ss = section.column("skin_mm"), si = section.column("intact_mm");
  std::vector<int> tops(layers);
  for (std::size_t l = 0; l < layers; ++l) tops[l] = section.column(layer_column(l));
  FillSection& s = f.section;
  s.tops.resize(layers);
  for (std::size_t r = 0; r < section.rows(); ++r) {
    s.y = section.number(r, sy) / kMm;
    s.x.push_back(section.number(r, sx) / kMm);
    s.skin.push_back(section.number(r, ss) / kMm);
    s.intact.push_back(section.number(r, si) / kMm);
    for (std::size_t l = 0; l < layers; ++l) {
      s.tops[l].push_back(section.number(r, tops[l]) / kMm);
    }
  }
  return f;
}

}  // namespace ppfc::app
