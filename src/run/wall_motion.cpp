#include "run/wall_motion.h"

#include <cmath>
#include <limits>

namespace packsim {

WallMotion::WallMotion(const VibrationSpec& spec) {
  if (!spec.amplitude_m) return;
  present_ = true;
  amplitude_m_ = *spec.amplitude_m;
  omega_rad_per_s_ = 2 * 3.14159265358979323846 * spec.frequency_hz;
  start_s_ = spec.start_s;
  direction_ = Eigen::Vector3d(spec.direction[0], spec.direction[1], spec.direction[2]).normalized();
  end_s_ = std::numeric_limits<double>::infinity();
  if (spec.stop_s) {
    const double periods = std::ceil((*spec.stop_s - start_s_) * spec.frequency_hz - 1e-9);
    end_s_ = start_s_ + periods / spec.frequency_hz;
  }
}

Eigen::Vector3d WallMotion::offset_m(double t_s) const {
  if (!present_ || t_s < start_s_ || t_s >= end_s_) return Eigen::Vector3d::Zero();
  return amplitude_m_ * std::sin(omega_rad_per_s_ * (t_s - start_s_)) * direction_;
}

}  // namespace packsim
