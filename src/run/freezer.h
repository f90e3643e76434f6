// Freezer: keeps the work of a growing pile where things move. A body is *settled* once it
// has stayed below the sleeping thresholds (linear and angular) for `settle_time`, or Bullet
// has put it to sleep. With `settle_drift_m` set, settling is judged over the window
// instead: settled once the body has stayed within that distance of where it was
// `settle_time` ago (a jolt that shakes a body in place does not restart its clock). A
// settled body with no unsettled body within `freeze_distance` is frozen (World::freeze: a
// static collider that joins no island); a frozen body with a moving body (faster than
// `moving_speed`) within `thaw_distance` is thawed before the next step. A thawed body
// starts at rest, so it thaws its own neighbours only once it is set moving: no cascade
// through a resting pile. A settled sphere that is only balanced (on a
// saddle, or held by friction: geometry/support_margin.h) is not frozen where it stands,
// since nothing could then push it into the pocket beside it (docs/physics.md); it may be
// kicked over the edge it balances on instead.
//
// Why per body and not per Bullet island: Bullet sleeps an island only when all of it is
// still, and one rolling sphere keeps every body it ever thawed awake with it. Freezing the
// still part of the island at once keeps the awake set to the neighbourhood of what moves,
// so the cost per dropped particle stays flat as the pile grows (docs/performance.md).
// Frozen bodies far from every dynamic body are also retired (World::retire): out of Bullet's
// world, whose per-step loops would otherwise still walk the whole pile. Around every dynamic
// body, every frozen body it could touch within the next step is recalled first.
// Every scan here walks World::dynamic_bodies() or a grid query, never the whole pile.
#pragma once

#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "geometry/plane.h"
#include "geometry/support_margin.h"
#include "run/spatial_hash.h"
#include "sim/world.h"

namespace packsim {

struct FreezeSettings {
  double freeze_distance_m = 0.015;   // no unsettled centre closer than this -> may freeze
  double thaw_distance_m = 0.006;     // a moving centre closer than this ...
  double lookahead_s = 0.001;         // ... plus its speed times this (one step) -> thaw
  double interval_s = 0.05;           // how often settled bodies are considered for freezing
  double moving_speed_m_per_s = 0.015;  // a body slower than this thaws nothing
  double settle_linear_m_per_s = 0.015;  // settled: slower than this ...
  double settle_angular_rad_per_s = 6.0;  // ... and turning slower than this ...
  double settle_time_s = 0.1;             // ... for this long
  // Settling over a window: a body is still while its centre stays within this distance of
  // its anchor (where it was when its window began) and, for a cube, its corners do too;
  // leaving the ball starts a new window there. The speed thresholds are then not used for
  // settling, and a body is moving (thaws) only in the step it leaves its ball, if faster
  // than moving_speed: one shaking in place thaws nothing. Below thaw distance - contact
  // distance, so that what it thaws as it leaves one ball covers all it could touch before
  // it leaves the next. Unset: the speed thresholds at every step.
  std::optional<double> settle_drift_m;
  // A frozen body closer than this to a dynamic one (centre to centre) may be touched by it:
  // twice the particles' bounding radius plus contact slack. It must be in Bullet's world.
  double contact_reach_m = 0.0055;
  // A dynamic body looks for frozen bodies to recall again once it has moved this far.
  double recall_slack_m = 0.00125;
  // Spheres only: a settled sphere whose centre lies less than this inside the hull of its
  // supports (geometry/support_margin.h) is balanced, not resting: it is kept dynamic, and
  // counts as unsettled for its neighbours. Unset: no such check.
  std::optional<double> min_support_margin_m;
  // A balanced sphere that stays still this long after it settled freezes after all: later
  // impacts had their chance to tip it, and it is held (by friction, or a wedge) for good.
  double balance_hold_s = 10.0;
  // A balanced sphere found still is kicked this fast (m/s, horizontally) in the direction it
  // would tip (geometry/support_margin.h): the push a real pile never lacks (docs/physics.md).
  // Once it has had `max_balance_kicks` kicks in all, no push tips it: balanced again, it
  // freezes, as when its hold is over. 0: no kicks, only the hold.
  double balance_kick_m_per_s = 0.0;
  int max_balance_kicks = 3;
  double touch_gap_m = 0.0001;          // surfaces closer than this touch
  double above_tolerance_m = 0.000025;  // wall touches this far above a centre still support it
  double sphere_support_depth_m = 0.00005;  // a sphere's touch supports only this far below
  std::vector<Plane> wall_planes;       // the walls a sphere may rest on (convex containers)
};

class Freezer {
 public:
  explicit Freezer(const FreezeSettings& settings);
  // After every step: thaw what moving bodies approach. Every interval: freeze settled bodies
  // far from every unsettled one.
  void update(World& world, double t_s);
  // When the next freeze pass is due: an idle run jumps to it, so that the passes keep their
  // schedule whatever else the run stops for (outputs must not change the trajectory).
  double next_pass_s() const { return next_freeze_s_; }
  // Checkpoints (World::save_state): the settling clocks, the next freeze pass and the counts.
  // restore_state() also re-files the world's frozen bodies, in id order.
  std::string save_state() const;
  void restore_state(const std::string& state, const World& world);
  std::int64_t freezes() const { return freezes_; }
  std::int64_t thaws() const { return thaws_; }
  // Freeze passes at which a settled sphere was kept dynamic because it was balanced.
  std::int64_t balanced_holds() const { return balanced_holds_; }
  // Kicks given to balanced spheres (balance_kick_m_per_s), all told.
  std::int64_t balance_kicks() const { return std::accumulate(kicks_.begin(), kicks_.end(), std::int64_t(0)); }

 private:
  void track_settling(const World& world, double t_s);
  bool still_by_speed(const World& world, BodyId id) const;
  bool left_anchor_ball(const World& world, BodyId id);
  void restart_settling(BodyId id);
  void thaw_near_moving(World& world);
  void recall_near_dynamic(World& world);
  SupportMargin support(const World& world, int id) const;
  void hold_balanced_spheres(World& world, double t_s);
  void freeze_far_from_unsettled(World& world, double t_s);
  void retire_far_from_dynamic(World& world);
  void add_collider(int id);
  static double retire_distance_m(const FreezeSettings& s);
  void remove_collider(int id);

  FreezeSettings settings_;
  double next_freeze_s_ = 0.0;
  SpatialHash frozen_;            // cell = thaw distance
  SpatialHash unsettled_;         // cell = freeze distance; rebuilt at each freeze pass
  SpatialHash dynamic_;           // cell = retire distance; rebuilt at each freeze pass
  std::vector<double> still_since_s_;  // per body id: when it last became still, NaN if moving
  // settle_drift_m only, per body id: where its settling window began (NaN: no window).
  std::vector<Eigen::Vector3d> anchor_m_;
  std::vector<Eigen::Quaterniond> anchor_orientation_;
  // Per body id: where it last recalled its surroundings (NaN: never, or since thawed).
  std::vector<Eigen::Vector3d> recalled_at_m_;
  std::vector<int> colliders_;      // frozen bodies in Bullet's world, in a deterministic order
  std::vector<int> collider_slot_;  // per body id: index in colliders_, or -1
  std::vector<int> kicks_;  // per body id: balance kicks so far
  std::vector<int> settled_, unsettled_ids_, moving_;  // scratch, filled by track_settling
  std::int64_t freezes_ = 0, thaws_ = 0, balanced_holds_ = 0;
};

}  // namespace packsim
