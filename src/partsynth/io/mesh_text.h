#pragma once
/// The vertex and triangle lines the ascii writers (OFF, ascii PLY) share.
#include <Eigen/Core>
#include <string>

#include "partsynth/io/text_scan.h"

namespace partsynth {

/// One line "x y z" per row of V, shortest round-trip decimal text.
inline void append_vertex_lines(std::string& out, const Eigen::MatrixXd& V) {
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      text::append_double(out, V(v, k));
    }
    out += '\n';
  }
}

/// "3 a b c" for triangle f of F (no line break: callers append per-face values).
inline void append_triangle(std::string& out, const Eigen::MatrixXi& F, Eigen::Index f) {
  out += '3';
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    text::append_int(out, F(f, k));
  }
}

}  // namespace partsynth
