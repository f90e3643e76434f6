// WallMotion: where a vibrated container's walls are at time t ([vibration] in a scenario).
// offset(t) = A sin(2 pi f (t - start)) along the unit direction for start <= t < end, and
// zero outside. `end` is the first whole period at or after vibration.stop, so the walls stop
// at their rest position with no jump (a jump of up to A in one step would be a hammer blow).
#pragma once

#include <Eigen/Core>

#include "scenario/scenario_spec.h"

namespace packsim {

class WallMotion {
 public:
  explicit WallMotion(const VibrationSpec& spec);
  bool present() const { return present_; }  // the scene vibrates at some time
  Eigen::Vector3d offset_m(double t_s) const;
  double end_s() const { return end_s_; }  // infinity without vibration.stop

 private:
  bool present_ = false;
  double amplitude_m_ = 0, omega_rad_per_s_ = 0, start_s_ = 0, end_s_ = 0;
  Eigen::Vector3d direction_{0, 0, 1};
};

}  // namespace packsim
