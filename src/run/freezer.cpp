#include "run/freezer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/support_margin.h"
#include "io/exact_text.h"

namespace packsim {

namespace {
constexpr double kMoving = std::numeric_limits<double>::quiet_NaN();
// A wall whose inward normal is within 1 degree of vertical is a floor.
constexpr double kFloorNormalZ = 0.99985;
}

Freezer::Freezer(const FreezeSettings& settings)
    : settings_(settings),
      frozen_(settings.thaw_distance_m),
      unsettled_(settings.freeze_distance_m),
      dynamic_(retire_distance_m(settings)) {}

double Freezer::retire_distance_m(const FreezeSettings& s) {
  // Beyond every recall ball (reach + 2 slack around a body's current position) with room to
  // spare, so a retire pass never removes a body that a recall has put in place.
  return s.contact_reach_m + 3.0 * s.recall_slack_m;
}

void Freezer::add_collider(int id) {
  if (collider_slot_.size() <= size_t(id)) collider_slot_.resize(size_t(id) + 1, -1);
  collider_slot_[size_t(id)] = int(colliders_.size());
  colliders_.push_back(id);
}

void Freezer::remove_collider(int id) {
  if (collider_slot_.size() <= size_t(id) || collider_slot_[size_t(id)] < 0) return;
  const int slot = collider_slot_[size_t(id)], last = colliders_.back();
  colliders_[size_t(slot)] = last;
  collider_slot_[size_t(last)] = slot;
  colliders_.pop_back();
  collider_slot_[size_t(id)] = -1;
}

void Freezer::track_settling(const World& world, double t_s) {
  settled_.clear();
  unsettled_ids_.clear();
  moving_.clear();
  if (still_since_s_.size() < size_t(world.body_count())) {
    still_since_s_.resize(size_t(world.body_count()), kMoving);
    recalled_at_m_.resize(size_t(world.body_count()), Eigen::Vector3d::Constant(kMoving));
  }
  if (settings_.settle_drift_m && anchor_m_.size() < size_t(world.body_count())) {
    anchor_m_.resize(size_t(world.body_count()), Eigen::Vector3d::Constant(kMoving));
    anchor_orientation_.resize(size_t(world.body_count()), Eigen::Quaterniond::Identity());
  }
  const double vm2 = settings_.moving_speed_m_per_s * settings_.moving_speed_m_per_s;
  // Half a microsecond of slack: still_since and t_s are sums of the same time steps.
  const double settled_after_s = settings_.settle_time_s - 5e-7;
  for (BodyId id : world.dynamic_bodies()) {
    double& since = still_since_s_[size_t(id)];
    const bool awake = world.is_awake(id);
    // Over a window, a body is always still (its window restarts when it leaves its ball),
    // and it is moving only as it leaves the ball: one shaking inside it thaws nothing.
    bool still = !awake, may_move = true, window_restarts = false;
    if (awake && settings_.settle_drift_m) {
      window_restarts = left_anchor_ball(world, id);
      may_move = window_restarts;
      still = true;
    } else if (awake) {
      still = still_by_speed(world, id);
    }
    if (!still) {
      since = kMoving;
    } else if (window_restarts || std::isnan(since)) {
      since = t_s;
    }
    const bool settled = !awake || t_s - since >= settled_after_s;
    (settled ? settled_ : unsettled_ids_).push_back(id);
    if (may_move && world.speed2_m2_per_s2(id) > vm2) moving_.push_back(id);
  }
}

bool Freezer::still_by_speed(const World& world, BodyId id) const {
  const double vl2 = settings_.settle_linear_m_per_s * settings_.settle_linear_m_per_s;
  const double wa2 = settings_.settle_angular_rad_per_s * settings_.settle_angular_rad_per_s;
  return world.speed2_m2_per_s2(id) < vl2 && world.angular_speed2_rad2_per_s2(id) < wa2;
}

// A body that leaves the ball around its anchor (or has none yet) is anchored again where it
// is, and its window starts now (track_settling restarts its clock); it has settled once it
// stayed in one ball for settle_time. A cube's corners move 2 R sin(angle / 2) =
// 2 R sqrt(1 - cos^2(angle / 2)) when it turns by `angle` (R: its bounding radius), and must
// stay within the ball too. Returns whether the body was anchored again.
bool Freezer::left_anchor_ball(const World& world, BodyId id) {
  const double drift_m = *settings_.settle_drift_m;
  Eigen::Vector3d& at = anchor_m_[size_t(id)];
  const Eigen::Vector3d p = world.position_m(id);
  const bool sphere = world.spec(id).shape == BodyShape::Sphere;
  const Eigen::Quaterniond q = sphere ? Eigen::Quaterniond::Identity() : world.state(id).orientation;
  bool inside = !std::isnan(at.x()) && (p - at).squaredNorm() < drift_m * drift_m;
  if (inside && !sphere) {
    const double cos_half = std::abs(anchor_orientation_[size_t(id)].dot(q));
    const double corner_m = 2.0 * world.spec(id).half_extents_m.norm() * std::sqrt(std::max(0.0, 1.0 - cos_half * cos_half));
    inside = corner_m < drift_m;
  }
  if (!inside) {
    at = p;
    anchor_orientation_[size_t(id)] = q;
  }
  return !inside;
}

// Thawed or kicked: the body must settle again from scratch.
void Freezer::restart_settling(BodyId id) {
  still_since_s_[size_t(id)] = kMoving;
  if (settings_.settle_drift_m) anchor_m_[size_t(id)] = Eigen::Vector3d::Constant(kMoving);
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
    remove_collider(f);
    world.thaw(f);
    restart_settling(f);  // it must settle again before it can refreeze
    recalled_at_m_[size_t(f)] = Eigen::Vector3d::Constant(kMoving);  // and look around itself
    ++thaws_;
  }
}

void Freezer::recall_near_dynamic(World& world) {
  if (world.retired_count() == 0) return;
  const double slack2 = settings_.recall_slack_m * settings_.recall_slack_m;
  std::vector<int> to_recall;
  for (BodyId id : world.dynamic_bodies()) {
    const Eigen::Vector3d p = world.position_m(id);
    Eigen::Vector3d& at = recalled_at_m_[size_t(id)];
    // Covered: everything within reach + slack of `at` is a collider, and the body is within
    // slack of `at`. It stays covered through the next step unless it moves further.
    const double step_m = std::sqrt(world.speed2_m2_per_s2(id)) * settings_.lookahead_s;
    if (!std::isnan(at.x()) && (p - at).squaredNorm() < slack2 && step_m < settings_.recall_slack_m) continue;
    const double r = settings_.contact_reach_m + settings_.recall_slack_m + step_m;
    const double r2 = r * r;
    frozen_.for_each_near(p, r, [&](int f) {
      if (world.is_retired(f) && (world.position_m(f) - p).squaredNorm() < r2) to_recall.push_back(f);
    });
    at = p;
  }
  std::sort(to_recall.begin(), to_recall.end());
  to_recall.erase(std::unique(to_recall.begin(), to_recall.end()), to_recall.end());
  for (int f : to_recall) {
    world.recall(f);
    add_collider(f);
  }
}

void Freezer::retire_far_from_dynamic(World& world) {
  const double r = retire_distance_m(settings_), r2 = r * r;
  dynamic_.clear();
  for (BodyId id : world.dynamic_bodies()) dynamic_.insert(id, world.position_m(id));
  std::vector<int> to_retire;
  for (int c : colliders_) {
    const Eigen::Vector3d p = world.position_m(c);
    bool near = false;
    dynamic_.for_each_near(p, r, [&](int a) { near = near || (world.position_m(a) - p).squaredNorm() < r2; });
    if (!near) to_retire.push_back(c);
  }
  std::sort(to_retire.begin(), to_retire.end());
  for (int c : to_retire) {
    remove_collider(c);
    world.retire(c);
  }
}

// How far the sphere's centre lies inside the hull of its supports (geometry/support_margin.h);
// +infinity on a floor. The touches are found from positions, not from Bullet's contact
// manifolds: Bullet does not update the manifolds of a sleeping body, and one that fell
// asleep before a neighbour was recalled has no manifold with it at all. A sphere neighbour
// supports only from below: one level with the centre pushes it down as soon as it sinks (a
// flat wall does not). A floor touches right below the centre, a hull of one point, but it is
// not a saddle: moved sideways the sphere still rests there (neutral, not unstable).
SupportMargin Freezer::support(const World& world, int id) const {
  const Eigen::Vector3d p = world.position_m(id);
  const double r = world.spec(id).radius_m;
  std::vector<Eigen::Vector3d> touches;
  for (const Plane& wall : settings_.wall_planes) {
    if (wall.distance_m(p) >= r + settings_.touch_gap_m) continue;
    if (wall.normal.z() > kFloorNormalZ) return {std::numeric_limits<double>::infinity(), Eigen::Vector2d::Zero()};
    touches.push_back(p - wall.normal * r);
  }
  auto touch_sphere = [&](int other) {
    if (other == id || world.spec(other).shape != BodyShape::Sphere) return;
    const Eigen::Vector3d q = world.position_m(other);
    const double reach = r + world.spec(other).radius_m + settings_.touch_gap_m;
    const double dist2 = (q - p).squaredNorm();
    if (!(dist2 < reach * reach && dist2 > 0)) return;
    const Eigen::Vector3d touch = p + (q - p) * (r / std::sqrt(dist2));
    if (touch.z() <= p.z() - settings_.sphere_support_depth_m) touches.push_back(touch);
  };
  const double query_m = settings_.contact_reach_m + settings_.touch_gap_m;
  frozen_.for_each_near(p, query_m, touch_sphere);
  dynamic_.for_each_near(p, query_m, touch_sphere);
  return horizontal_support(p, touches, settings_.above_tolerance_m);
}

void Freezer::hold_balanced_spheres(World& world, double t_s) {
  if (settled_.empty()) return;
  dynamic_.clear();
  for (BodyId id : world.dynamic_bodies()) dynamic_.insert(id, world.position_m(id));
  const bool kicking = settings_.balance_kick_m_per_s > 0;
  // Without kicks the counts stay empty: nothing to keep, and nothing in the checkpoint.
  if (kicking && kicks_.size() < size_t(world.body_count())) kicks_.resize(size_t(world.body_count()), 0);
  // The bodies unsettled before any is held: a balanced sphere with one of them within the
  // freeze distance would not freeze yet anyway, and what moves near it may still tip it.
  // The kick stands in for that push only where nothing moves (docs/physics.md): kicking
  // spheres of a batch that is still sorting itself out stirred it into misplaced patches.
  unsettled_.clear();
  if (kicking) {
    for (int u : unsettled_ids_) unsettled_.insert(u, world.position_m(u));
  }
  const double quiet_r2 = settings_.freeze_distance_m * settings_.freeze_distance_m;
  const auto quiet_around = [&](int id) {
    const Eigen::Vector3d p = world.position_m(id);
    bool near = false;
    unsettled_.for_each_near(p, settings_.freeze_distance_m, [&](int u) { near = near || (world.position_m(u) - p).squaredNorm() < quiet_r2; });
    return !near;
  };
  std::vector<int> resting;
  resting.reserve(settled_.size());
  // still_since_s_ is when the body last became still; it settled settle_time later.
  const double hold_until_still_s = settings_.settle_time_s + settings_.balance_hold_s;
  for (int id : settled_) {
    // Kicked as often as allowed and still balanced: no push tips it, and it freezes.
    const bool kicks_spent = kicking && kicks_[size_t(id)] >= settings_.max_balance_kicks;
    const bool held_long_enough = kicks_spent || t_s - still_since_s_[size_t(id)] >= hold_until_still_s;
    if (world.spec(id).shape != BodyShape::Sphere || held_long_enough) {
      resting.push_back(id);
      continue;
    }
    const SupportMargin s = support(world, id);
    if (s.margin_m >= *settings_.min_support_margin_m) {
      resting.push_back(id);
      continue;
    }
    unsettled_ids_.push_back(id);
    ++balanced_holds_;
    if (kicking && s.tip_direction != Eigen::Vector2d::Zero() && quiet_around(id)) {
      world.kick(id, settings_.balance_kick_m_per_s * Eigen::Vector3d(s.tip_direction.x(), s.tip_direction.y(), 0));
      ++kicks_[size_t(id)];
      restart_settling(id);  // kicked: it must settle again, and its hold restarts
    }
  }
  settled_.swap(resting);
}

void Freezer::freeze_far_from_unsettled(World& world, double t_s) {
  if (settings_.min_support_margin_m) hold_balanced_spheres(world, t_s);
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
    add_collider(id);
    ++freezes_;
  }
}

void Freezer::update(World& world, double t_s) {
  track_settling(world, t_s);
  thaw_near_moving(world);
  recall_near_dynamic(world);
  if (t_s >= next_freeze_s_ - 5e-7) {
    // Bodies thawed just now are not in settled_: they are candidates once they settle again.
    freeze_far_from_unsettled(world, t_s);
    retire_far_from_dynamic(world);
    next_freeze_s_ = t_s + settings_.interval_s;
  }
}

std::string Freezer::save_state() const {
  ExactWriter out;
  out.word("freezer").real(next_freeze_s_).integer(freezes_).integer(thaws_).integer(balanced_holds_);
  out.integer(std::int64_t(still_since_s_.size()));
  for (double t : still_since_s_) out.real(t);
  out.integer(std::int64_t(kicks_.size()));
  for (int k : kicks_) out.integer(k);
  out.integer(std::int64_t(anchor_m_.size()));
  for (size_t i = 0; i < anchor_m_.size(); ++i) {
    for (int a = 0; a < 3; ++a) out.real(anchor_m_[i][a]);
    for (double c : anchor_orientation_[i].coeffs()) out.real(c);
  }
  out.newline();
  return out.str();
}

void Freezer::restore_state(const std::string& state, const World& world) {
  ExactReader in(state);
  in.expect("freezer");
  next_freeze_s_ = in.real();
  freezes_ = in.integer();
  thaws_ = in.integer();
  balanced_holds_ = in.integer();
  still_since_s_.assign(size_t(in.integer()), kMoving);
  for (double& t : still_since_s_) t = in.real();
  kicks_.assign(size_t(in.integer()), 0);
  for (int& k : kicks_) k = int(in.integer());
  anchor_m_.assign(size_t(in.integer()), Eigen::Vector3d::Zero());
  anchor_orientation_.assign(anchor_m_.size(), Eigen::Quaterniond::Identity());
  for (size_t i = 0; i < anchor_m_.size(); ++i) {
    for (int a = 0; a < 3; ++a) anchor_m_[i][a] = in.real();
    for (int c = 0; c < 4; ++c) anchor_orientation_[i].coeffs()[c] = in.real();
  }
  frozen_.clear();
  colliders_.clear();
  collider_slot_.assign(size_t(world.body_count()), -1);
  for (BodyId id = 0; id < world.body_count(); ++id) {
    if (!world.is_frozen(id)) continue;
    frozen_.insert(id, world.position_m(id));
    if (!world.is_retired(id)) add_collider(id);
  }
  // Every dynamic body looks around itself again at the next step.
  recalled_at_m_.assign(size_t(world.body_count()), Eigen::Vector3d::Constant(kMoving));
}

}  // namespace packsim
