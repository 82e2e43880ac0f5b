#include "animate/interpolate.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace jz::animate {
namespace {

// Tangent of component c at key i (Catmull-Rom inside, zero at the ends).
std::vector<Vec3> tangents(const std::vector<double>& t, const std::vector<Vec3>& p, bool monotone) {
  const std::size_t n = t.size();
  std::vector<Vec3> m(n, Vec3(0));
  for (std::size_t i = 1; i + 1 < n; ++i) m[i] = (p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]);
  if (!monotone) return m;
  // Fritsch-Carlson per component: flat where the secants change sign (a local extremum of
  // the keys), and (alpha, beta) pulled into the circle of radius 3 on every segment.
  for (int c = 0; c < 3; ++c) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double d0 = (p[i][c] - p[i - 1][c]) / (t[i] - t[i - 1]);
      const double d1 = (p[i + 1][c] - p[i][c]) / (t[i + 1] - t[i]);
      if (d0 * d1 <= 0) m[i][c] = 0;
    }
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double d = (p[k + 1][c] - p[k][c]) / (t[k + 1] - t[k]);
      if (d == 0) {
        m[k][c] = m[k + 1][c] = 0;
        continue;
      }
      const double a = m[k][c] / d, b = m[k + 1][c] / d;
      const double r2 = a * a + b * b;
      if (r2 > 9) {
        const double tau = 3 / std::sqrt(r2);
        m[k][c] = tau * a * d;
        m[k + 1][c] = tau * b * d;
      }
    }
  }
  return m;
}

}  // namespace

Sample interpolateKeys(const std::vector<double>& times, const std::vector<Vec3>& values,
                       scene::Interpolation mode, double t, bool monotone) {
  JZ_ASSERT(!times.empty() && times.size() == values.size(), "a track needs keys");
  const std::size_t n = times.size();
  if (!(t > times.front())) return {values.front(), 0};
  if (!(t < times.back())) return {values.back(), int(n - 1)};
  // k: last key with times[k] <= t (t is strictly inside the key range here).
  const std::size_t k = std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  if (times[k] == t || mode == scene::Interpolation::Step) return {values[k], int(k)};
  const double h = times[k + 1] - times[k];
  const double s = (t - times[k]) / h;
  if (mode == scene::Interpolation::Linear) return {values[k] + s * (values[k + 1] - values[k]), -1};
  const std::vector<Vec3> m = tangents(times, values, monotone);
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  return {h00 * values[k] + h10 * h * m[k] + h01 * values[k + 1] + h11 * h * m[k + 1], -1};
}

Sample sampleTrack(const scene::Track& track, double t) {
  std::vector<double> times;
  std::vector<Vec3> values;
  for (const auto& key : track.keys) {
    times.push_back(key.t);
    values.push_back(key.value);
  }
  const bool scalar = track.kind == scene::TrackKind::Param || track.kind == scene::TrackKind::Scale ||
                      track.kind == scene::TrackKind::Rotation || track.kind == scene::TrackKind::CameraFov;
  const scene::Interpolation mode =
      track.kind == scene::TrackKind::Visible ? scene::Interpolation::Step : track.interpolation;
  return interpolateKeys(times, values, mode, t, scalar);
}

}  // namespace jz::animate
