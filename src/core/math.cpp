#include "core/math.h"

#include <cmath>

namespace adam::core {

namespace {
// quarter turns if `deg` is an exact multiple of 90, else -1
int exact_quarter_turns(double deg) {
  const double q = deg / 90.0;
  if (q != std::floor(q) || std::fabs(q) > 1e9) return -1;
  const long long k = static_cast<long long>(q);
  return static_cast<int>(((k % 4) + 4) % 4);
}
}  // namespace

double cos_deg(double deg) {
  static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
  const int k = exact_quarter_turns(deg);
  return k >= 0 ? kCos[k] : std::cos(deg_to_rad(deg));
}

double sin_deg(double deg) {
  static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
  const int k = exact_quarter_turns(deg);
  return k >= 0 ? kSin[k] : std::sin(deg_to_rad(deg));
}

Mat3 rotation_about(const Vec3& axis, double deg) {
  // Rodrigues: R = c I + s [a]x + (1 - c) a a^T
  const double c = cos_deg(deg);
  const double s = sin_deg(deg);
  Mat3 cross;
  cross << 0, -axis.z(), axis.y(),
           axis.z(), 0, -axis.x(),
           -axis.y(), axis.x(), 0;
  return c * Mat3::Identity() + s * cross + (1.0 - c) * (axis * axis.transpose());
}

}  // namespace adam::core
