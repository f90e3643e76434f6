#include "run/freezer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/exact_text.h"

namespace packsim {

namespace {
constexpr double kMoving = std::numeric_limits<double>::quiet_NaN();
}

Freezer::Freezer(const FreezeSettings& settings)
    : settings_(settings), frozen_(settings.thaw_distance_m), unsettled_(settings.freeze_distance_m) {}

void Freezer::track_settling(const World& world, double t_s) {
  settled_.clear();
  unsettled_ids_.clear();
  moving_.clear();
  if (still_since_s_.size() < size_t(world.body_count())) still_since_s_.resize(size_t(world.body_count()), kMoving);
  const double vl2 = settings_.settle_linear_m_per_s * settings_.settle_linear_m_per_s;
  const double wa2 = settings_.settle_angular_rad_per_s * settings_.settle_angular_rad_per_s;
  const double vm2 = settings_.moving_speed_m_per_s * settings_.moving_speed_m_per_s;
  // Half a microsecond of slack: still_since and t_s are sums of the same time steps.
  const double settled_after_s = settings_.settle_time_s - 5e-7;
  for (BodyId id : world.dynamic_bodies()) {
    double& since = still_since_s_[size_t(id)];
    const double v2 = world.speed2_m2_per_s2(id);
    const bool still = !world.is_awake(id) || (v2 < vl2 && world.angular_speed2_rad2_per_s2(id) < wa2);
    if (!still) {
      since = kMoving;
    } else if (std::isnan(since)) {
      since = t_s;
    }
    const bool settled = !world.is_awake(id) || (still && t_s - since >= settled_after_s);
    (settled ? settled_ : unsettled_ids_).push_back(id);
    if (v2 > vm2) moving_.push_back(id);
  }
}

void Freezer::thaw_near_moving(World& world) {
  if (frozen_.empty() || moving_.empty()) return;
  std::vector<int> to_thaw;
  for (int a : moving_) {
    const Eigen::Vector3d p = world.position_m(a);
    // Reach ahead by the distance the body covers in the next step, so that a fast body
    // thaws what it is about to hit before it hits it.
    const double r = settings_.thaw_distance_m + std::sqrt(world.speed2_m2_per_s2(a)) * settings_.lookahead_s;
    const double r2 = r * r;
    frozen_.for_each_near(p, r, [&](int f) {
      if ((world.position_m(f) - p).squaredNorm() < r2) to_thaw.push_back(f);
    });
  }
  // Thaw in id order, so the result does not depend on the grid's iteration order.
  std::sort(to_thaw.begin(), to_thaw.end());
  to_thaw.erase(std::unique(to_thaw.begin(), to_thaw.end()), to_thaw.end());
  for (int f : to_thaw) {
    frozen_.erase(f, world.position_m(f));
    world.thaw(f);
    still_since_s_[size_t(f)] = kMoving;  // it must settle again before it can refreeze
    ++thaws_;
  }
}

void Freezer::freeze_far_from_unsettled(World& world) {
  const double r2 = settings_.freeze_distance_m * settings_.freeze_distance_m;
  unsettled_.clear();
  for (int u : unsettled_ids_) unsettled_.insert(u, world.position_m(u));
  // settled_ is a snapshot: freezing edits World::dynamic_bodies() but not this list.
  std::vector<int> to_freeze;
  for (int id : settled_) {
    const Eigen::Vector3d p = world.position_m(id);
    bool near = false;
    unsettled_.for_each_near(p, settings_.freeze_distance_m, [&](int u) { near = near || (world.position_m(u) - p).squaredNorm() < r2; });
    if (!near) to_freeze.push_back(id);
  }
  std::sort(to_freeze.begin(), to_freeze.end());
  for (int id : to_freeze) {
    world.freeze(id);
    frozen_.insert(id, world.position_m(id));
    ++freezes_;
  }
}

void Freezer::update(World& world, double t_s, bool force) {
  track_settling(world, t_s);
  thaw_near_moving(world);
  if (force || t_s >= next_freeze_s_ - 5e-7) {
    // Bodies thawed just now are not in settled_: they are candidates once they settle again.
    freeze_far_from_unsettled(world);
    next_freeze_s_ = t_s + settings_.interval_s;
  }
}

std::string Freezer::save_state() const {
  ExactWriter out;
  out.word("freezer").real(next_freeze_s_).integer(freezes_).integer(thaws_).integer(std::int64_t(still_since_s_.size()));
  for (double t : still_since_s_) out.real(t);
  out.newline();
  return out.str();
}

void Freezer::restore_state(const std::string& state, const World& world) {
  ExactReader in(state);
  in.expect("freezer");
  next_freeze_s_ = in.real();
  freezes_ = in.integer();
  thaws_ = in.integer();
  still_since_s_.assign(size_t(in.integer()), kMoving);
  for (double& t : still_since_s_) t = in.real();
  frozen_.clear();
  for (BodyId id = 0; id < world.body_count(); ++id) {
    if (world.is_frozen(id)) frozen_.insert(id, world.position_m(id));
  }
}

}  // namespace packsim
