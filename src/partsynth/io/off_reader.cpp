#include "partsynth/io/off_reader.h"

#include <Eigen/Core>
#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/io/face_components.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

using text::parse_double;
using text::parse_int;
using text::quoted;

class OffParser {
 public:
  OffParser(std::string fname, std::string_view data)
      : fname_(std::move(fname)), lines_(data), size_(data.size()) {}

  [[noreturn]] void fail_line(const std::string& problem) const {
    throw InputError(fname_, "line " + std::to_string(lines_.line_no()), problem);
  }

  /// Next line with content (comments and blanks removed).
  bool next_content(std::string_view& out) {
    std::string_view line;
    while (lines_.next(line)) {
      std::string_view s = text::trim(text::strip_comment(line));
      if (!s.empty()) {
        out = s;
        return true;
      }
    }
    return false;
  }

  MeshFile parse() {
    std::string_view line;
    if (!next_content(line))
      throw InputError(fname_, "header", "empty file (expected 'OFF' header)");
    if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    text::Tokens head(line);
    std::string_view kw;
    head.next(kw);
    check_keyword(kw);
    long long counts[3] = {-1, -1, 0};
    int ncounts = 0;
    std::string_view tok;
    text::Tokens* count_src = &head;
    text::Tokens second("");
    if (!head.next(tok)) {
      if (!next_content(line))
        throw InputError(fname_, "header",
                         "unexpected end of file: missing counts line 'nv nf ne'");
      second = text::Tokens(line);
      count_src = &second;
      if (!count_src->next(tok)) fail_line("missing counts 'nv nf ne'");
    } else if (tok == "BINARY") {
      fail_line("binary OFF is not supported (convert it to ascii OFF or PLY)");
    }
    do {
      if (ncounts == 3) fail_line("too many numbers on the counts line (expected 'nv nf ne')");
      if (!parse_int(tok, counts[ncounts]) || counts[ncounts] < 0)
        fail_line("count " + quoted(tok) + " is not a non-negative integer");
      ++ncounts;
    } while (count_src->next(tok));
    if (ncounts < 2) fail_line("expected counts 'nv nf ne', got only one number");
    const long long nv = counts[0], nf = counts[1];
    if (nv > INT_MAX || nf > INT_MAX) fail_line("counts too large");
    if (nf == 0) fail_line("the mesh has no faces (the header says 0 faces)");
    if (nv == 0) fail_line("the mesh has no vertices (the header says 0 vertices)");

    // Vertices and triangles go straight into the final matrices. Allocations are capped by what
    // the file can hold (every vertex line but the last has >= 6 bytes, every face line >= 8), so
    // a lying header cannot exhaust memory: it fails with "unexpected end of file" instead.
    const auto bytes = static_cast<long long>(size_);
    MeshFile out;
    Shape& s = out.shape;
    Eigen::MatrixXd& V = s.mesh.V;
    Eigen::MatrixXi& F = s.mesh.F;
    V.resize(static_cast<Eigen::Index>(std::min(nv, bytes / 5 + 1)), 3);
    for (long long i = 0; i < nv; ++i) {
      if (!next_content(line))
        throw InputError(fname_, "vertex " + std::to_string(i),
                         "unexpected end of file: the header says " + std::to_string(nv) +
                             " vertices but only " + std::to_string(i) + " were found");
      if (i == V.rows())
        V.conservativeResize(std::min<Eigen::Index>(V.rows() * 2 + 16, nv), 3);  // defensive
      text::Tokens t(line);
      for (int k = 0; k < 3; ++k) {
        double x;
        if (!t.next(tok))
          fail_line("vertex " + std::to_string(i) + ": expected 3 coordinates, got " +
                    std::to_string(k));
        if (!parse_double(tok, x))
          fail_line("vertex " + std::to_string(i) + ": coordinate " + quoted(tok) +
                    " is not a number");
        if (!std::isfinite(x))
          fail_line("vertex " + std::to_string(i) + ": non-finite coordinate " + quoted(tok));
        V(static_cast<Eigen::Index>(i), k) = x;
      }
    }
    Eigen::Index ntris = 0;
    F.resize(static_cast<Eigen::Index>(std::min(nf, bytes / 8 + 1)), 3);
    auto add_triangle = [&](int a, int b, int c) {
      if (ntris == F.rows()) F.conservativeResize(F.rows() * 2 + 16, 3);  // polygons only
      F(ntris, 0) = a;
      F(ntris, 1) = b;
      F(ntris, 2) = c;
      ++ntris;
    };
    std::vector<int> poly;
    for (long long i = 0; i < nf; ++i) {
      if (!next_content(line))
        throw InputError(fname_, "face " + std::to_string(i),
                         "unexpected end of file: the header says " + std::to_string(nf) +
                             " faces but only " + std::to_string(i) + " were found");
      text::Tokens t(line);
      long long n = 0;
      t.next(tok);
      if (!parse_int(tok, n))
        fail_line("face " + std::to_string(i) + ": vertex count " + quoted(tok) +
                  " is not an integer");
      if (n < 3)
        fail_line("face " + std::to_string(i) + " has " + std::to_string(n) +
                  " vertices (need at least 3)");
      poly.clear();
      for (long long k = 0; k < n; ++k) {
        long long idx;
        if (!t.next(tok))
          fail_line("face " + std::to_string(i) + ": expected " + std::to_string(n) +
                    " vertex indices, got " + std::to_string(k));
        if (!parse_int(tok, idx))
          fail_line("face " + std::to_string(i) + ": vertex index " + quoted(tok) +
                    " is not an integer");
        if (idx < 0 || idx >= nv)
          fail_line("face " + std::to_string(i) + ": vertex index " + std::to_string(idx) +
                    " out of range [0, " + std::to_string(nv) + ")");
        poly.push_back(static_cast<int>(idx));
      }
      for (size_t k = 1; k + 1 < poly.size(); ++k) add_triangle(poly[0], poly[k], poly[k + 1]);
    }
    if (ntris != F.rows()) F.conservativeResize(ntris, 3);
    s.labels = Eigen::VectorXi::Constant(ntris, -1);
    s.components = face_components(F, static_cast<int>(V.rows()));
    return out;
  }

 private:
  void check_keyword(std::string_view kw) const {
    if (kw.size() < 3 || kw.substr(kw.size() - 3) != "OFF")
      throw InputError(fname_, "line " + std::to_string(lines_.line_no()),
                       "expected 'OFF' header, got " + quoted(kw));
    std::string_view prefix = kw.substr(0, kw.size() - 3);
    if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
      throw InputError(fname_, "line " + std::to_string(lines_.line_no()),
                       "unsupported OFF variant " + quoted(kw) + " (only 3D OFF is supported)");
    for (char c : prefix)
      if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
        throw InputError(fname_, "line " + std::to_string(lines_.line_no()),
                         "expected 'OFF' header, got " + quoted(kw));
  }

  std::string fname_;
  text::LineReader lines_;
  size_t size_;
};

}  // namespace

MeshFile read_off(const std::filesystem::path& path) {
  const FileView file(path);
  return parse_off(file.bytes(), path);
}

MeshFile parse_off(std::string_view data, const std::filesystem::path& path) {
  MeshFile out = OffParser(path.string(), data).parse();
  finish_mesh_file(out, path);
  return out;
}

}  // namespace partsynth
