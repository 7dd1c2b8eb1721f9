#include "partsynth/io/stl_reader.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "partsynth/core/byte_order.h"
#include "partsynth/core/error.h"
#include "partsynth/io/face_components.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

using text::quoted;
using Point = std::array<double, 3>;

/// `word` in single quotes (appended, not "'" + ...: GCC 12 warns falsely, -Wrestrict).
std::string in_quotes(std::string_view word) {
  std::string s(1, '\'');
  s += word;
  s += '\'';
  return s;
}

struct PointHash {
  size_t operator()(const Point& p) const {
    uint64_t h = 1469598103934665603ull;
    for (double x : p) {
      if (x == 0) x = 0;  // -0 and +0 are one vertex
      uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<size_t>(h);
  }
};

/// Corners welded into shared vertices, faces as vertex index triples.
class Welder {
 public:
  explicit Welder(size_t expected_corners) {
    index_.reserve(expected_corners / 4 + 1);
    V_.reserve(expected_corners / 4 * 3 + 3);
    F_.reserve(expected_corners);
  }
  int vertex(const Point& p) {
    auto [it, inserted] = index_.emplace(p, static_cast<int>(V_.size() / 3));
    if (inserted) V_.insert(V_.end(), p.begin(), p.end());
    return it->second;
  }
  void triangle(int a, int b, int c) { F_.insert(F_.end(), {a, b, c}); }
  long long num_triangles() const { return static_cast<long long>(F_.size() / 3); }
  void store(Mesh& m) const {
    const auto nv = static_cast<Eigen::Index>(V_.size() / 3);
    const auto nf = static_cast<Eigen::Index>(F_.size() / 3);
    m.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(V_.data(), nv,
                                                                                      3);
    m.F =
        Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(F_.data(), nf, 3);
  }

 private:
  std::unordered_map<Point, int, PointHash> index_;
  std::vector<double> V_;
  std::vector<int> F_;
};

MeshFile parse_binary(std::string_view data, const std::string& fname, uint32_t n) {
  if (n == 0) throw InputError(fname, "header", "the mesh has no faces (0 facets)");
  if (n > static_cast<uint32_t>(INT_MAX)) throw InputError(fname, "header", "mesh too large");
  const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + 84;
  Welder w(static_cast<size_t>(n) * 3);
  MeshFile out;
  bool any_color = false;
  std::vector<int> colors(n, -1);
  for (uint32_t i = 0; i < n; ++i, p += 50) {
    int corner[3];
    for (int k = 0; k < 3; ++k) {
      Point pt;
      for (int c = 0; c < 3; ++c) {
        const float x = load_le<float>(p + 12 + 12 * k + 4 * c);
        if (!std::isfinite(x))
          throw InputError(fname, "facet " + std::to_string(i),
                           "non-finite coordinate (" + std::to_string(x) + ")");
        pt[static_cast<size_t>(c)] = x;
      }
      corner[k] = w.vertex(pt);
    }
    w.triangle(corner[0], corner[1], corner[2]);
    const unsigned attr = static_cast<unsigned>(p[48]) | static_cast<unsigned>(p[49]) << 8;
    if (attr & 0x8000u) {
      const auto expand = [](unsigned v5) { return static_cast<int>((v5 << 3) | (v5 >> 2)); };
      colors[i] =
          expand((attr >> 10) & 31u) << 16 | expand((attr >> 5) & 31u) << 8 | expand(attr & 31u);
      any_color = true;
    }
  }
  w.store(out.shape.mesh);
  if (any_color) out.face_colors = std::move(colors);
  return out;
}

class AsciiStl {
 public:
  AsciiStl(std::string fname, std::string_view data)
      : fname_(std::move(fname)), lines_(data), size_(data.size()) {}

  MeshFile parse() {
    // Every facet takes at least ~100 bytes of text: reserve no more than the file can hold.
    Welder w(size_ / 32 + 3);
    std::vector<int> solid_of_face;
    std::vector<std::string> solid_names;
    std::string_view tok;
    bool in_solid = false;
    while (next(tok)) {
      if (tok == "solid") {
        if (in_solid)
          fail("'solid' inside solid '" + solid_names.back() + "' (missing 'endsolid')");
        in_solid = true;
        solid_names.emplace_back(tokens_.rest());
        tokens_ = text::Tokens(std::string_view());
        continue;
      }
      if (!in_solid) fail("expected 'solid', got " + quoted(tok));
      if (tok == "endsolid") {
        in_solid = false;
        tokens_ = text::Tokens(std::string_view());  // the optional name
        continue;
      }
      if (tok != "facet") fail("expected 'facet' or 'endsolid', got " + quoted(tok));
      const long long facet = facets_++;
      expect_word("normal");
      for (int k = 0; k < 3; ++k) number("normal");
      line_end();
      expect_line("outer", "loop");
      std::vector<int> poly;
      for (;;) {
        if (!next(tok)) eof("'vertex' or 'endloop'");
        if (tok == "endloop") break;
        if (tok != "vertex") fail("expected 'vertex' or 'endloop', got " + quoted(tok));
        Point p;
        for (int k = 0; k < 3; ++k) p[static_cast<size_t>(k)] = number("vertex");
        line_end();
        poly.push_back(w.vertex(p));
      }
      line_end();
      if (poly.size() < 3)
        fail("facet " + std::to_string(facet) + " has " + std::to_string(poly.size()) +
             " vertices (need at least 3)");
      for (size_t k = 1; k + 1 < poly.size(); ++k) {
        w.triangle(poly[0], poly[k], poly[k + 1]);
        solid_of_face.push_back(static_cast<int>(solid_names.size()) - 1);
      }
      if (w.num_triangles() > INT_MAX) fail("mesh too large");
      expect_line("endfacet", {});
    }
    if (in_solid)
      throw InputError(
          fname_, "line " + std::to_string(lines_.line_no()),
          "unexpected end of file: no 'endsolid' for solid '" + solid_names.back() + "'");
    if (w.num_triangles() == 0) throw InputError(fname_, "", "the mesh has no faces (no facets)");
    MeshFile out;
    w.store(out.shape.mesh);
    if (solid_names.size() > 1) {
      out.shape.components = Eigen::Map<const Eigen::VectorXi>(
          solid_of_face.data(), static_cast<Eigen::Index>(solid_of_face.size()));
      out.shape.component_names = solid_names;
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(fname_, "line " + std::to_string(lines_.line_no()), problem);
  }
  [[noreturn]] void eof(const std::string& expected) const {
    throw InputError(fname_, "facet " + std::to_string(facets_ - 1),
                     "unexpected end of file: expected " + expected);
  }
  /// Next token, moving to the next non-blank line when the current one is used up.
  bool next(std::string_view& tok) {
    while (!tokens_.next(tok)) {
      std::string_view line;
      if (!lines_.next(line)) return false;
      tokens_ = text::Tokens(line);
    }
    return true;
  }
  /// The next token on the current line.
  std::string_view same_line(const std::string& expected) {
    std::string_view tok;
    if (!tokens_.next(tok)) fail("expected " + expected + " on this line");
    return tok;
  }
  void line_end() {
    std::string_view tok;
    if (tokens_.next(tok)) fail("unexpected " + quoted(tok) + " at the end of the line");
  }
  void expect_word(std::string_view word) {
    std::string_view tok = same_line(in_quotes(word));
    if (tok != word) fail("expected " + in_quotes(word) + ", got " + quoted(tok));
  }
  /// A line "first [second]".
  void expect_line(std::string_view first, std::string_view second) {
    std::string_view tok;
    if (!next(tok)) eof(in_quotes(first));
    if (tok != first) fail("expected " + in_quotes(first) + ", got " + quoted(tok));
    if (!second.empty()) expect_word(second);
    line_end();
  }
  double number(const char* what) {
    std::string_view tok = same_line(std::string(what) + " coordinates");
    double x;
    if (!text::parse_double(tok, x))
      fail(std::string(what) + " coordinate " + quoted(tok) + " is not a number");
    if (!std::isfinite(x))
      fail(std::string(what) + " coordinate " + quoted(tok) + " is not finite");
    return x;
  }

  std::string fname_;
  text::LineReader lines_;
  text::Tokens tokens_{std::string_view()};
  size_t size_;
  long long facets_ = 0;
};

}  // namespace

MeshFile read_stl(const std::filesystem::path& path) {
  const FileView file(path);
  return parse_stl(file.bytes(), path);
}

MeshFile parse_stl(std::string_view data, const std::filesystem::path& path) {
  const std::string fname = path.string();
  MeshFile out;
  const bool sized_binary =
      data.size() >= 84 && (data.size() - 84) % 50 == 0 &&
      (data.size() - 84) / 50 ==
          load_le<uint32_t>(reinterpret_cast<const unsigned char*>(data.data()) + 80);
  std::string_view head = text::trim(data.substr(0, 512));
  if (sized_binary) {
    out = parse_binary(data, fname,
                       load_le<uint32_t>(reinterpret_cast<const unsigned char*>(data.data()) + 80));
  } else if (head.substr(0, 5) == "solid") {
    out = AsciiStl(fname, data).parse();
  } else if (data.size() >= 84) {
    const uint32_t n = load_le<uint32_t>(reinterpret_cast<const unsigned char*>(data.data()) + 80);
    throw InputError(fname, "header",
                     "binary STL says " + std::to_string(n) + " facets (" +
                         std::to_string(84 + 50ull * n) + " bytes) but the file has " +
                         std::to_string(data.size()) + " bytes");
  } else {
    throw InputError(fname, "header",
                     "not an STL file (ASCII STL starts with 'solid', binary STL has an 84-byte "
                     "header)");
  }
  if (out.shape.components.size() == 0)
    out.shape.components =
        face_components(out.shape.mesh.F, static_cast<int>(out.shape.mesh.num_vertices()));
  finish_mesh_file(out, path);
  return out;
}

}  // namespace partsynth
