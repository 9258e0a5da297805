#include "toolpath/gcode.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "ppfc/error.hpp"
#include "yaml/error.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr std::size_t kMaxMoves = 20'000'000;

struct Word {
  char letter = 0;
  double value = 0.0;
  int column = 0;
};

struct Line {
  std::vector<Word> words;
  std::string comment;
  int number = 0;
};

// the words of one line and its ';' comment; parentheses are comments too
Line split_line(const std::string& text, int number, const std::string& file) {
  Line line;
  line.number = number;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      line.comment = text.substr(i + 1);
      break;
    }
    if (c == '*') break;  // a checksum
    if (c == '(') {
      const std::size_t close = text.find(')', i);
      i = close == std::string::npos ? text.size() : close + 1;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    const int column = static_cast<int>(i) + 1;
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      throw ScenarioError(
          {file, number, column}, "",
          std::string("expected a word (a letter and a number), found '") + c + "'");
    }
    std::size_t j = i + 1;
    while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) ||
                               text[j] == '.' || text[j] == '-' || text[j] == '+'))
      ++j;
    const std::string digits = text.substr(i + 1, j - i - 1);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(digits.c_str(), &end);
    if (digits.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      const std::size_t stop = text.find_first_of(" \t;", i);
      throw ScenarioError({file, number, column}, "",
                          std::string("expected a number after '") + c + "', found '" +
                              text.substr(i, stop == std::string::npos ? stop : stop - i) + "'");
    }
    line.words.push_back(
        {static_cast<char>(std::toupper(static_cast<unsigned char>(c))), v, column});
    i = j;
  }
  return line;
}

std::optional<double> value_of(const Line& l, char letter) {
  for (const Word& w : l.words) {
    if (w.letter == letter) return w.value;
  }
  return std::nullopt;
}

struct Machine {
  std::string file;
  GcodeSettings settings;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();     // mm, the machine's
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // mm: machine = logical + offset
  double e = 0.0;                                    // logical E, mm
  bool absolute = true, absolute_e = true;
  double unit = 1.0;  // mm per unit
  double feed = 0.0;  // mm/min
  bool layer_comments = false;
  double layer_z = 0.0;
  GcodeProgram program;

  void new_layer(int line) {
    program.layer_lines.push_back(line);
    program.layers = static_cast<int>(program.layer_lines.size());
  }
  int layer() const { return program.layers - 1; }

  Eigen::Vector3d target(const Line& l) const {
    Eigen::Vector3d t = pos;
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a) {
      if (const std::optional<double> v = value_of(l, axes[a]))
        t(a) = absolute ? *v * unit + offset(a) : pos(a) + *v * unit;
    }
    return t;
  }

  double extrusion(const Line& l) {
    const std::optional<double> v = value_of(l, 'E');
    if (!v) return 0.0;
    const double de = absolute_e ? *v * unit - e : *v * unit;
    e += de;
    return de;
  }

  void emit(const Eigen::Vector3d& to, bool extruding, int line) {
    if ((to.head<2>() - pos.head<2>()).norm() > 0.0) {
      if (extruding && !layer_comments &&
          (program.layers == 0 || std::abs(to.z() - layer_z) > 1e-6)) {
        new_layer(line);
        layer_z = to.z();
      }
      if (program.moves.size() >= kMaxMoves) {
        throw ScenarioError({file, line, 1}, "", "expected at most 20000000 moves");
      }
      program.moves.push_back({kMm * pos, kMm * to, extruding, kMm * feed / 60.0, line, layer()});
      if (layer() < 0) ++program.preamble_moves;
    }
    pos = to;
  }
};

}  // namespace

namespace {

void linear_move(Machine& m, const Line& l) {
  if (const std::optional<double> f = value_of(l, 'F')) m.feed = *f * m.unit;
  const Eigen::Vector3d to = m.target(l);
  const double de = m.extrusion(l);
  m.emit(to, de > 0.0, l.number);
}

[[noreturn]] void refuse(const Machine& m, const Line& l, int column, const std::string& what) {
  throw ScenarioError({m.file, l.number, column}, "", what);
}

// G2 (clockwise) and G3 about I J (from the start) or of radius R, as chords
void arc_move(Machine& m, const Line& l, bool clockwise) {
  if (const std::optional<double> f = value_of(l, 'F')) m.feed = *f * m.unit;
  const Eigen::Vector3d from = m.pos, to = m.target(l);
  const Eigen::Vector2d a = from.head<2>(), b = to.head<2>();
  Eigen::Vector2d centre;
  const std::optional<double> r_word = value_of(l, 'R');
  if (r_word) {
    // the centre on the chord's bisector; a negative R takes the long way
    const double r = std::abs(*r_word * m.unit), half = 0.5 * (b - a).norm();
    if (half <= 0.0 || half > r * (1.0 + 1e-9))
      refuse(m, l, 1, "an arc of radius R cannot join its ends");
    const Eigen::Vector2d mid = 0.5 * (a + b), along = (b - a).normalized();
    const Eigen::Vector2d left(-along.y(), along.x());
    const double h = std::sqrt(std::max(0.0, r * r - half * half));
    const bool left_side = clockwise == (*r_word < 0.0);
    centre = mid + (left_side ? h : -h) * left;
  } else {
    centre = a + m.unit * Eigen::Vector2d(value_of(l, 'I').value_or(0.0),
                                          value_of(l, 'J').value_or(0.0));
  }
  const double r0 = (a - centre).norm(), r1 = (b - centre).norm();
  if (r0 <= 0.0 || std::abs(r0 - r1) > std::max(1e-3, 1e-4 * r0)) {
    refuse(m, l, 1,
           "expected an arc whose end lies on its circle, found radii " + std::to_string(r0) +
               " and " + std::to_string(r1) + " mm");
  }
  const double a0 = std::atan2(a.y() - centre.y(), a.x() - centre.x());
  double sweep = std::atan2(b.y() - centre.y(), b.x() - centre.x()) - a0;
  if (clockwise) {
    while (sweep >= 0.0) sweep -= 2.0 * M_PI;
  } else {
    while (sweep <= 0.0) sweep += 2.0 * M_PI;
  }
  const double tol = std::min(m.settings.arc_tolerance / kMm, 0.5 * r0);
  const double step = 2.0 * std::acos(1.0 - tol / r0);
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / step)));
  const double de = m.extrusion(l);
  for (int k = 1; k <= n; ++k) {
    const double phi = a0 + sweep * k / n;
    Eigen::Vector3d p =
        k == n ? to
               : Eigen::Vector3d(centre.x() + r0 * std::cos(phi), centre.y() + r0 * std::sin(phi),
                                 from.z() + (to.z() - from.z()) * k / n);
    m.emit(p, de > 0.0, l.number);
  }
}

// G92: the named axes (all without any) take the given values, nothing moves
void set_position(Machine& m, const Line& l) {
  const bool none = l.words.size() == 1;
  const char axes[3] = {'X', 'Y', 'Z'};
  for (int a = 0; a < 3; ++a) {
    const std::optional<double> v = value_of(l, axes[a]);
    if (v || none) m.offset(a) = m.pos(a) - v.value_or(0.0) * m.unit;
  }
  if (const std::optional<double> v = value_of(l, 'E')) m.e = *v * m.unit;
  if (none) m.e = 0.0;
}

void skip(Machine& m, const std::string& code) { ++m.program.skipped[code]; }

void g_command(Machine& m, const Line& l, const Word& w) {
  const double g = w.value;
  if (g == 0.0 || g == 1.0) return linear_move(m, l);
  if (g == 2.0 || g == 3.0) return arc_move(m, l, g == 2.0);
  if (g == 90.0 || g == 91.0) {
    m.absolute = m.absolute_e = g == 90.0;
    return;
  }
  if (g == 92.0) return set_position(m, l);
  if (g == 20.0 || g == 21.0) {
    m.unit = g == 20.0 ? 25.4 : 1.0;
    return;
  }
  if (g == 17.0) return;
  if (g == 28.0) {
    // home: the named axes (all without any) at the machine's zero
    const char axes[3] = {'X', 'Y', 'Z'};
    for (int a = 0; a < 3; ++a) {
      if (l.words.size() == 1 || value_of(l, axes[a])) m.pos(a) = m.offset(a) = 0.0;
    }
    return skip(m, "G28");
  }
  if (g == 4.0 || g == 10.0 || g == 11.0 || g == 29.0) {
    std::ostringstream code;
    code << "G" << g;
    return skip(m, code.str());
  }
  std::ostringstream s;
  s << "expected a command that keeps the path (G0 G1 G2 G3 G4 G10 G11 G17 G20 G21 G28 G29 G90 "
       "G91 G92, M and T codes), found G"
    << g << ", which would change the path and is not honoured";
  refuse(m, l, w.column, s.str());
}

void command(Machine& m, const Line& l) {
  if (l.comment.rfind("LAYER:", 0) == 0 || l.comment.rfind("LAYER_CHANGE", 0) == 0) {
    if (m.layer_comments) m.new_layer(l.number);
  }
  const Word* cmd = nullptr;
  for (const Word& w : l.words) {
    if (w.letter != 'G' && w.letter != 'M' && w.letter != 'T') continue;
    if (cmd) refuse(m, l, w.column, "expected one command a line, found a second");
    cmd = &w;
  }
  if (!cmd) {
    if (l.words.empty() || (l.words.size() == 1 && l.words[0].letter == 'N')) return;
    refuse(m, l, l.words[0].column, "expected a G, M or T command, found parameters alone");
  }
  if (cmd->letter == 'G') return g_command(m, l, *cmd);
  if (cmd->letter == 'M' && (cmd->value == 82.0 || cmd->value == 83.0)) {
    m.absolute_e = cmd->value == 82.0;
    return;
  }
  std::ostringstream code;
  code << cmd->letter << cmd->value;
  skip(m, code.str());
}

}  // namespace

int GcodeProgram::skipped_total() const {
  int n = 0;
  for (const auto& [code, count] : skipped) n += count;
  return n;
}

GcodeProgram parse_gcode(const std::string& text, const std::string& file,
                         const GcodeSettings& settings) {
  Machine m;
  m.file = file;
  m.settings = settings;
  m.program.file = file;
  m.layer_comments =
      text.find(";LAYER:") != std::string::npos || text.find(";LAYER_CHANGE") != std::string::npos;
  std::istringstream in(text);
  std::string raw;
  for (int number = 1; std::getline(in, raw); ++number) command(m, split_line(raw, number, file));
  return m.program;
}

GcodeProgram read_gcode(const std::filesystem::path& file, const GcodeSettings& settings) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read the G-code file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_gcode(s.str(), file.string(), settings);
}

}  // namespace ppfc::app
