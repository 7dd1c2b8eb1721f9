// Tested by tests/cli/analyze_relations_test.cpp (`relations --svg` writes the plot).
#include "partsynth/relation_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace partsynth::cli {
namespace {

struct Panel {
  double x0, y0, w, h;            // pixel box
  double xmin, xmax, ymin, ymax;  // data range
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  double py(double y) const { return y0 + h - (y - ymin) / (ymax - ymin) * h; }
};

void pad(double& lo, double& hi) {
  if (!(hi > lo)) lo -= 0.5, hi += 0.5;
  const double m = 0.05 * (hi - lo);
  lo -= m;
  hi += m;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

void axes(std::ostringstream& o, const Panel& p, const std::string& xl, const std::string& yl) {
  o << "<rect x='" << p.x0 << "' y='" << p.y0 << "' width='" << p.w << "' height='" << p.h
    << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = p.xmin + (p.xmax - p.xmin) * i / 4, fy = p.ymin + (p.ymax - p.ymin) * i / 4;
    o << "<text x='" << p.px(fx) << "' y='" << p.y0 + p.h + 14
      << "' font-size='10' text-anchor='middle'>" << fmt(fx) << "</text>\n";
    o << "<text x='" << p.x0 - 4 << "' y='" << p.py(fy) + 3 << "' font-size='10' text-anchor='end'>"
      << fmt(fy) << "</text>\n";
  }
  o << "<text x='" << p.x0 + p.w / 2 << "' y='" << p.y0 + p.h + 30
    << "' font-size='12' text-anchor='middle'>" << xl << "</text>\n";
  o << "<text x='" << p.x0 - 50 << "' y='" << p.y0 + p.h / 2
    << "' font-size='12' text-anchor='middle' "
    << "transform='rotate(-90 " << p.x0 - 50 << " " << p.y0 + p.h / 2 << ")'>" << yl << "</text>\n";
}

}  // namespace

std::string relation_plot_svg(const Relation& r, const std::string& title) {
  std::ostringstream o;
  const int W = 900, H = 420;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='20' font-size='15' text-anchor='middle'>" << title << " — "
    << r.edges.size() << " edges, " << parameter_mode_name(r.mode) << "</text>\n";
  const char* colors[3] = {"#4e79a7", "#e15759", "#59a14f"};
  // Left: scale against the other three features (Figure 4.4).
  Panel L{70, 40, 340, 320, 1e300, -1e300, 1e300, -1e300};
  for (const RelationEdge& e : r.edges) {
    for (int f = 0; f < 3; ++f)
      L.xmin = std::min(L.xmin, e.x[f]), L.xmax = std::max(L.xmax, e.x[f]);
    L.ymin = std::min(L.ymin, e.x[3]), L.ymax = std::max(L.ymax, e.x[3]);
  }
  if (r.edges.empty()) L.xmin = L.ymin = 0, L.xmax = L.ymax = 1;
  pad(L.xmin, L.xmax);
  pad(L.ymin, L.ymax);
  axes(o, L, "d_y (blue), d_xz (red), θ (green)", "scale s");
  for (const RelationEdge& e : r.edges)
    for (int f = 0; f < 3; ++f)
      o << "<circle cx='" << L.px(e.x[f]) << "' cy='" << L.py(e.x[3]) << "' r='2.2' fill='"
        << colors[f] << "' fill-opacity='0.55'/>\n";
  for (int f = 0; f < 3; ++f)
    o << "<text x='" << L.x0 + 8 << "' y='" << L.y0 + 16 + 14 * f << "' font-size='11' fill='"
      << colors[f] << "'>" << feature_name(f) << ": var " << fmt(r.variance[f])
      << (r.kept[f] ? "" : " (dropped)") << "</text>\n";
  // Right: PC scores (Figure 4.5 / 6.2).
  Panel R{530, 40, 340, 320, 0, 1, 0, 1};
  if (r.num_params >= 1 && r.scores.rows() > 0) {
    R.xmin = r.score_min[0], R.xmax = r.score_max[0];
    if (r.num_params >= 2) R.ymin = r.score_min[1], R.ymax = r.score_max[1];
    pad(R.xmin, R.xmax);
    if (r.num_params >= 2) pad(R.ymin, R.ymax);
    axes(o, R, "parameter 1", r.num_params >= 2 ? "parameter 2" : "density");
    if (r.num_params >= 2) {
      for (Eigen::Index i = 0; i < r.scores.rows(); ++i)
        o << "<circle cx='" << R.px(r.scores(i, 0)) << "' cy='" << R.py(r.scores(i, 1))
          << "' r='2.4' fill='#f28e2b' fill-opacity='0.6'/>\n";
    } else {
      // Gaussian kernel density of PC1 (Silverman's bandwidth) and the edges as a strip.
      const int n = static_cast<int>(r.scores.rows());
      const double mean = r.scores.col(0).mean();
      const double sd =
          std::sqrt((r.scores.col(0).array() - mean).square().sum() / std::max(1, n - 1));
      const double bw = std::max(1.06 * sd * std::pow(n, -0.2), 1e-6);
      std::vector<double> dens(101);
      for (int k = 0; k <= 100; ++k) {
        const double x = R.xmin + (R.xmax - R.xmin) * k / 100;
        double s = 0;
        for (int i = 0; i < n; ++i) s += std::exp(-0.5 * std::pow((x - r.scores(i, 0)) / bw, 2));
        dens[k] = s / (n * bw * std::sqrt(2 * M_PI));
      }
      R.ymax = *std::max_element(dens.begin(), dens.end()) * 1.1;
      if (!(R.ymax > 0)) R.ymax = 1;
      o << "<polyline fill='none' stroke='#f28e2b' stroke-width='2' points='";
      for (int k = 0; k <= 100; ++k)
        o << R.px(R.xmin + (R.xmax - R.xmin) * k / 100) << "," << R.py(dens[k]) << " ";
      o << "'/>\n";
      for (int i = 0; i < n; ++i)
        o << "<line x1='" << R.px(r.scores(i, 0)) << "' x2='" << R.px(r.scores(i, 0)) << "' y1='"
          << R.y0 + R.h - 10 << "' y2='" << R.y0 + R.h
          << "' stroke='#555' stroke-opacity='0.4'/>\n";
    }
  } else {
    axes(o, R, "(no parameters)", "");
    o << "<text x='" << R.x0 + R.w / 2 << "' y='" << R.y0 + R.h / 2
      << "' font-size='13' text-anchor='middle'>" << (r.note.empty() ? "not explorable" : r.note)
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace partsynth::cli
