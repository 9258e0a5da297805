// STL: binary (80-byte header, uint32 count, 50 bytes per triangle) and
// ASCII (solid / facet normal / outer loop / vertex x3 / endloop / endfacet).

#include <cctype>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"
#include "surface/mesh_io_detail.hpp"

namespace ppfc::app {
namespace detail {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kRecordBytes = 50;

std::uint32_t read_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

float read_f32(const char* p) {
  const std::uint32_t bits = read_u32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

void append_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void append_f32(std::string& out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  append_u32(out, bits);
}

// orient the triangle by the file's facet normal when it disagrees with the winding
void add_triangle(TriangleSoup& soup, const Eigen::Vector3d& normal, Eigen::Vector3d a,
                  Eigen::Vector3d b, Eigen::Vector3d c) {
  if (normal.squaredNorm() > 0.0 && (b - a).cross(c - a).dot(normal) < 0.0) std::swap(b, c);
  soup.corners.push_back(a);
  soup.corners.push_back(b);
  soup.corners.push_back(c);
}

TriangleSoup parse_binary(const std::string& bytes, std::uint32_t count) {
  TriangleSoup soup;
  soup.corners.reserve(3 * static_cast<std::size_t>(count));
  const char* p = bytes.data() + kHeaderBytes + 4;
  for (std::uint32_t t = 0; t < count; ++t, p += kRecordBytes) {
    Eigen::Vector3d v[4];
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 3; ++i) v[j](i) = read_f32(p + 12 * j + 4 * i);
    }
    add_triangle(soup, v[0].allFinite() ? v[0] : Eigen::Vector3d::Zero(), v[1], v[2], v[3]);
  }
  return soup;
}

bool is_keyword(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(token[i])) != keyword[i]) return false;
  }
  return true;
}

// the ASCII grammar as a small state machine over lines
class AsciiStlParser {
 public:
  explicit AsciiStlParser(const std::string& file) : file_(file) {}

  TriangleSoup parse(const std::string& text) {
    for_each_line(text, [this](int line, std::string_view l) { this->line(line, l); });
    if (state_ != State::outside_solid && state_ != State::in_solid) {
      fail(last_line_, "unexpected end of file inside a facet");
    }
    if (!seen_solid_) fail(last_line_, "no 'solid' found");
    return std::move(soup_);
  }

 private:
  enum class State { outside_solid, in_solid, in_facet, in_loop, after_loop };

  [[noreturn]] void fail(int line, const std::string& what) const {
    std::ostringstream s;
    s << file_ << ":" << line << ": ASCII STL: " << what;
    throw Error(s.str());
  }

  Eigen::Vector3d vector_at(int line, const std::vector<std::string_view>& t, std::size_t first,
                            const char* what) const {
    Eigen::Vector3d v;
    if (t.size() != first + 3)
      fail(line, std::string("expected three numbers after '") + what + "'");
    for (int i = 0; i < 3; ++i) {
      if (!parse_double(t[first + i], v(i))) {
        fail(line, "'" + std::string(t[first + i]) + "' is not a number");
      }
    }
    return v;
  }

  [[noreturn]] void expect(int line, const std::vector<std::string_view>& t,
                           const char* what) const {
    std::string found = t.empty() ? std::string("an empty line") : "'" + std::string(t[0]) + "'";
    fail(line, std::string("expected '") + what + "', found " + found);
  }

  void line(int line, std::string_view text) {
    const std::vector<std::string_view> t = split_tokens(text);
    if (t.empty()) return;
    last_line_ = line;
    switch (state_) {
      case State::outside_solid:
        if (!is_keyword(t[0], "solid")) expect(line, t, "solid");
        seen_solid_ = true;
        state_ = State::in_solid;
        return;
      case State::in_solid:
        if (is_keyword(t[0], "endsolid")) {
          state_ = State::outside_solid;
          return;
        }
        if (!is_keyword(t[0], "facet") || t.size() < 2 || !is_keyword(t[1], "normal")) {
          expect(line, t, "facet normal");
        }
        normal_ = vector_at(line, t, 2, "facet normal");
        state_ = State::in_facet;
        return;
      case State::in_facet:
        if (t.size() != 2 || !is_keyword(t[0], "outer") || !is_keyword(t[1], "loop")) {
          expect(line, t, "outer loop");
        }
        corners_ = 0;
        state_ = State::in_loop;
        return;
      case State::in_loop:
        if (is_keyword(t[0], "endloop")) {
          if (corners_ != 3)
            fail(line, "a facet has " + std::to_string(corners_) + " vertices, expected 3");
          state_ = State::after_loop;
          return;
        }
        if (!is_keyword(t[0], "vertex")) expect(line, t, "vertex");
        if (corners_ == 3) fail(line, "a facet has more than 3 vertices");
        corner_[corners_++] = vector_at(line, t, 1, "vertex");
        return;
      case State::after_loop:
        if (!is_keyword(t[0], "endfacet")) expect(line, t, "endfacet");
        add_triangle(soup_, normal_, corner_[0], corner_[1], corner_[2]);
        state_ = State::in_solid;
        return;
    }
  }

  const std::string& file_;
  TriangleSoup soup_;
  State state_ = State::outside_solid;
  bool seen_solid_ = false;
  int last_line_ = 1;
  Eigen::Vector3d normal_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d corner_[3];
  int corners_ = 0;
};

bool starts_with_solid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.compare(i, 5, "solid") == 0;
}

}  // namespace

TriangleSoup parse_stl(const std::string& bytes, const std::string& file) {
  if (bytes.empty()) throw Error(file + ": empty file, expected an STL mesh");
  // a binary file's size follows from its triangle count
  if (bytes.size() >= kHeaderBytes + 4) {
    const std::uint32_t count = read_u32(bytes.data() + kHeaderBytes);
    if (bytes.size() == kHeaderBytes + 4 + kRecordBytes * static_cast<std::size_t>(count)) {
      return parse_binary(bytes, count);
    }
  }
  // text without NUL bytes that starts with "solid" is ASCII
  if (starts_with_solid(bytes) && bytes.find('\0') == std::string::npos) {
    return AsciiStlParser(file).parse(bytes);
  }
  std::ostringstream s;
  s << file << ": ";
  if (bytes.size() < kHeaderBytes + 4) {
    s << "not an STL file: " << bytes.size()
      << " bytes, shorter than a binary STL header (84 bytes), and not ASCII STL";
  } else {
    const std::uint32_t count = read_u32(bytes.data() + kHeaderBytes);
    s << "truncated or corrupt binary STL: the header announces " << count << " triangles ("
      << kHeaderBytes + 4 + kRecordBytes * static_cast<std::size_t>(count)
      << " bytes), the file has " << bytes.size() << " bytes";
  }
  throw Error(s.str());
}

}  // namespace detail

std::string to_binary_stl(const TriangleMesh& mesh) {
  std::string out;
  out.reserve(detail::kHeaderBytes + 4 + detail::kRecordBytes * mesh.face_count());
  std::string header = "binary STL written by ppfc";
  header.resize(detail::kHeaderBytes, ' ');
  out += header;
  detail::append_u32(out, static_cast<std::uint32_t>(mesh.face_count()));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const Eigen::Vector3d cross = mesh.face_cross(f);
    const double norm = cross.norm();
    const Eigen::Vector3d n = norm > 0.0 ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) detail::append_f32(out, n(i));
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) detail::append_f32(out, mesh.vertices(i, mesh.faces(j, f)));
    }
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

}  // namespace ppfc::app
