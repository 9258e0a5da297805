#pragma once

// G-code as a slicer writes it (Marlin's dialect), read into moves.
//
// Honoured: G0/G1 (X Y Z E F), G2/G3 arcs in the X-Y plane (I J centre
// offsets or R, a full circle when the end is the start; as chords whose
// sag is at most arc_tolerance), G90/G91 (absolute and relative X Y Z,
// and E as Marlin does), M82/M83 (E absolute or relative), G92 (sets the
// named axes, all without any), G20/G21 (inches, millimetres), G17. A move
// extrudes when it moves in X-Y while E grows; E alone (a retraction or a
// prime) and Z alone move nothing on the skin.
//
// Skipped and counted: the machine's commands, which mean nothing on skin:
// every M code but M82/M83 (temperatures M104/M109/M140/M190, fans
// M106/M107, M84, M105, ...), T (tool select), G4 (dwell), G10/G11
// (firmware retraction), G28 (home: the homed axes are then at 0, as
// Marlin's home is) and G29 (bed levelling).
//
// Refused (ScenarioError naming file, line and column): a command that
// would change the path and is not honoured (G5 splines, G18/G19 arcs in
// another plane, G53-G59 work offsets, any other G code), two commands on a
// line, a word without a number or with a malformed one, an arc whose
// radius does not fit.
//
// Layers: a slicer's ";LAYER:" (Cura) or ";LAYER_CHANGE" (PrusaSlicer,
// Slic3r) comment starts the next layer; a file without either starts a
// layer where an extruding move first runs at a new Z. The moves before the
// first layer are the preamble (homing, the move to the platform, the prime
// line); Z is the slicer's layer, never a height over the skin.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ppfc::app {

struct GcodeMove {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // the machine's X Y Z, m
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  bool extruding = false;
  double feed = 0.0;  // m/s (the F in force)
  int line = 0;       // in the file
  int layer = -1;     // -1: the preamble
};

struct GcodeProgram {
  std::string file;
  std::vector<GcodeMove> moves;        // only those that move in X-Y
  std::map<std::string, int> skipped;  // machine commands, by code ("M104": 2)
  int preamble_moves = 0;              // moves before the first layer
  int layers = 0;
  std::vector<int> layer_lines;  // the line where each layer starts

  int skipped_total() const;
};

struct GcodeSettings {
  double arc_tolerance = 5e-6;  // m, the chords' largest sag
};

// the program in `text`, errors naming `file`
GcodeProgram parse_gcode(const std::string& text, const std::string& file,
                         const GcodeSettings& settings = {});

// throws ppfc::Error when the file cannot be read
GcodeProgram read_gcode(const std::filesystem::path& file, const GcodeSettings& settings = {});

}  // namespace ppfc::app
