// Tested by tests/synth/remix_checks_test.cpp (rendered thumbnails).
#include "partsynth/synth/remix/thumbnail.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace partsynth {

RgbImage render_thumbnail(const Mesh& mesh, const std::vector<Color>& colors,
                          const ThumbnailOptions& o) {
  const int S = 2;  // supersampling
  const int W = o.size * S;
  RgbImage out(o.size, o.size, 255, 255, 255);
  if (mesh.num_faces() == 0) return out;
  // Camera frame: forward looks at the shape from azimuth/elevation about up.
  const Eigen::Vector3d up = o.up.normalized();
  const Eigen::Vector3d side = up.unitOrthogonal(), front = side.cross(up);
  const double az = o.azimuth_degrees * M_PI / 180, el = o.elevation_degrees * M_PI / 180;
  const Eigen::Vector3d eye_dir =
      (std::cos(el) * (std::cos(az) * front + std::sin(az) * side) + std::sin(el) * up)
          .normalized();
  const Eigen::Vector3d right = up.cross(eye_dir).normalized();
  const Eigen::Vector3d cam_up = eye_dir.cross(right);
  Eigen::MatrixXd P(mesh.num_vertices(), 3);  // (x right, y up, depth toward the eye)
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d x = mesh.V.row(v).transpose();
    P.row(v) << x.dot(right), x.dot(cam_up), x.dot(eye_dir);
  }
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = P.row(mesh.F(f, k)).head<2>().transpose();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-12});
  const double scale = 0.9 * W / extent;
  const Eigen::Vector2d mid = (lo + hi) / 2;
  auto to_px = [&](int v) {
    return Eigen::Vector3d((P(v, 0) - mid.x()) * scale + W / 2.0,
                           W / 2.0 - (P(v, 1) - mid.y()) * scale, P(v, 2));
  };
  std::vector<double> depth(static_cast<size_t>(W) * W, -std::numeric_limits<double>::infinity());
  std::vector<float> rgb(static_cast<size_t>(W) * W * 3, 1.0f);
  const Eigen::Vector3d light = (eye_dir + 0.5 * up + 0.3 * right).normalized();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = to_px(mesh.F(f, 0)), b = to_px(mesh.F(f, 1)), c = to_px(mesh.F(f, 2));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;
    const Eigen::Vector3d v0 = mesh.V.row(mesh.F(f, 0)).transpose(),
                          v1 = mesh.V.row(mesh.F(f, 1)).transpose(),
                          v2 = mesh.V.row(mesh.F(f, 2)).transpose();
    const Eigen::Vector3d n = (v1 - v0).cross(v2 - v0).normalized();
    const double shade = 0.35 + 0.65 * std::abs(n.dot(light));  // two-sided: meshes may be open
    const Color& col = colors[static_cast<size_t>(f)];
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()})))),
              x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()})))),
              y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()})))),
              y1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a.z() + w1 * b.z() + w2 * c.z();
        const size_t i = static_cast<size_t>(y) * W + x;
        if (z <= depth[i]) continue;
        depth[i] = z;
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = static_cast<float>(col[k] * shade);
      }
  }
  for (int y = 0; y < o.size; ++y)
    for (int x = 0; x < o.size; ++x)
      for (int k = 0; k < 3; ++k) {
        float sum = 0;
        for (int dy = 0; dy < S; ++dy)
          for (int dx = 0; dx < S; ++dx)
            sum += rgb[3 * (static_cast<size_t>(y * S + dy) * W + (x * S + dx)) + k];
        out.pixels[3 * (static_cast<size_t>(y) * o.size + x) + k] =
            static_cast<std::uint8_t>(std::lround(std::clamp(sum / (S * S), 0.0f, 1.0f) * 255));
      }
  return out;
}

}  // namespace partsynth
