// The freezer's promises, checked after every step of a small HSP drop: a body that could
// touch a frozen one within the next step always finds it in Bullet's world (never
// retired), thawing and freezing keep the counts consistent, and the pile really is
// retired (the test would pass trivially if nothing were).
#include "run/freezer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "feeders/random_drop_feeder.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"

namespace packsim {
namespace {

TEST(Freezer, EveryBodyWithinReachOfADynamicOneIsInTheWorld) {
  const PreparedRun run = prepare_run(read_scenario_text(
      "seed = 4\n[container]\nkind = \"tetra1\"\nedge = 0.1\n"
      "[particles]\ncount = 40\ndiameter = 0.005\n[feed]\ninterval = 0.3\n[solver]\nfreeze = true\n",
      "freezer.toml"));
  World world(world_settings(run.spec));
  world.add_wall_planes(run.container.wall_planes(), ContactMaterial{});
  RandomDropFeeder feeder(run.spec, run.container);

  FreezeSettings settings;
  const double d = 0.005;
  settings.freeze_distance_m = 3 * d;
  settings.thaw_distance_m = 1.2 * d;
  settings.lookahead_s = run.spec.solver.timestep_s;
  settings.contact_reach_m = 1.1 * d;
  settings.recall_slack_m = 0.25 * d;
  Freezer freezer(settings);

  // Two 5 mm spheres touch at a centre distance of d; Bullet keeps contact points up to 0.02 d
  // apart. A frozen body closer than this to a dynamic one must be a collider.
  const double touching_m = 1.05 * d;
  double t = 0;
  int most_retired = 0;
  for (int particle = 0; particle < 40; ++particle) {
    FeedContext context;
    context.particle_clearance_m = feeder.bounding_radius_m();
    for (BodyId id = 0; id < world.body_count(); ++id) context.particle_positions_m.push_back(world.position_m(id));
    for (const BodySpec& b : feeder.next_batch(1, context)) world.add_body(b);
    for (int step = 0; step < 300; ++step) {
      world.step();
      t += run.spec.solver.timestep_s;
      freezer.update(world, t);
      for (BodyId a : world.dynamic_bodies()) {
        for (BodyId f = 0; f < world.body_count(); ++f) {
          if (!world.is_frozen(f)) continue;
          const double gap = (world.position_m(a) - world.position_m(f)).norm();
          ASSERT_FALSE(gap < touching_m && world.is_retired(f))
              << "body " << f << " is retired " << gap / d << " d from dynamic body " << a << " at t = " << t;
        }
      }
      ASSERT_EQ(int(world.dynamic_bodies().size()) + world.frozen_count(), world.body_count());
      most_retired = std::max(most_retired, world.retired_count());
    }
  }
  EXPECT_GT(most_retired, 10) << "the pile was never retired: the check above tested nothing";
  EXPECT_GT(freezer.thaws(), 0);
  // Nothing fell through a retired floor: every sphere is inside the container.
  for (BodyId id = 0; id < world.body_count(); ++id) {
    EXPECT_TRUE(run.container.contains(world.position_m(id), 0.0)) << "sphere " << id;
  }
}


// A box (floor at z = 0), frozen spheres around a sphere released at rest, and the freezer
// after 1 s of steps:
//   Saddle: two spheres on the floor 1.2 d apart, the sphere exactly above their middle,
//           where any push would tip it into the gap between them.
//   Floor:  the sphere alone on the floor.
//   Wedge:  one support below the sphere, 0.3 d off its axis, and two neighbours level with
//           its centre on the other side: held, but only by those neighbours, which would
//           push it down as soon as it sank.
enum class Arrangement { Saddle, Floor, Wedge };

struct BalanceScene {
  BalanceScene(bool check_balance, Arrangement arrangement, double sphere_support_depth_d = 0.01,
               double balance_hold_s = 10.0, double balance_kick_m_per_s = 0.0)
      : run(prepare_run(read_scenario_text("[container]\nkind = \"box\"\nsize = [0.05, 0.05, 0.05]\n"
                                           "[particles]\ncount = 3\ndiameter = 0.005\n[solver]\nfreeze = true\n",
                                           "balance.toml"))),
        world(world_settings(run.spec)),
        freezer(settings(check_balance, sphere_support_depth_d, balance_hold_s, balance_kick_m_per_s)) {
    world.add_wall_planes(run.container.wall_planes(), ContactMaterial{});
    const double d = 0.005;
    BodySpec sphere;
    sphere.radius_m = d / 2;
    sphere.mass_kg = 1.6e-4;
    auto add_frozen = [&](const Eigen::Vector3d& p) {
      sphere.position_m = p;
      world.freeze(world.add_body(sphere));
    };
    switch (arrangement) {
      case Arrangement::Saddle: {
        const double half_gap = 0.6 * d;
        add_frozen({-half_gap, 0, d / 2});
        add_frozen({half_gap, 0, d / 2});
        sphere.position_m = {0, 0, d / 2 + std::sqrt(d * d - half_gap * half_gap)};
        break;
      }
      case Arrangement::Floor: sphere.position_m = {0, 0, d / 2}; break;
      case Arrangement::Wedge: {
        const double z = 3 * d, off = 0.3 * d;
        add_frozen({0, off, z - std::sqrt(d * d - off * off)});
        for (double x : {-0.866 * d, 0.866 * d}) add_frozen({x, -0.5 * d, z});
        sphere.position_m = {0, 0, z};
        break;
      }
    }
    top = world.add_body(sphere);
    // The freezer finds its neighbours among the frozen bodies it knows: a restore files the
    // world's frozen ones.
    freezer.restore_state(freezer.save_state(), world);
    double t = 0;
    for (int step = 0; step < 1000; ++step) {
      world.step();
      t += run.spec.solver.timestep_s;
      freezer.update(world, t);
    }
  }
  FreezeSettings settings(bool check_balance, double sphere_support_depth_d, double balance_hold_s,
                          double balance_kick_m_per_s) const {
    FreezeSettings s;
    const double d = 0.005;
    s.contact_reach_m = 1.1 * d;
    s.recall_slack_m = 0.25 * d;
    s.touch_gap_m = 0.02 * d;
    s.above_tolerance_m = 0.01 * d;
    s.sphere_support_depth_m = sphere_support_depth_d * d;
    s.balance_hold_s = balance_hold_s;
    s.balance_kick_m_per_s = balance_kick_m_per_s;
    if (check_balance) {
      s.min_support_margin_m = 0.02 * d;
      s.wall_planes = run.container.wall_planes();
    }
    return s;
  }
  PreparedRun run;
  World world;
  Freezer freezer;
  BodyId top = -1;
};

TEST(Freezer, ASphereBalancedOnASaddleStaysDynamicWhenBalanceIsChecked) {
  BalanceScene unchecked(false, Arrangement::Saddle);
  // The symmetric release keeps it on the saddle in Bullet: it settles and freezes there.
  EXPECT_NEAR(unchecked.world.position_m(unchecked.top).x(), 0.0, 1e-6);
  EXPECT_TRUE(unchecked.world.is_frozen(unchecked.top));
  EXPECT_EQ(unchecked.freezer.balanced_holds(), 0);

  BalanceScene checked(true, Arrangement::Saddle);
  // Its two supports are on the line through its centre: margin 0 < 0.02 d.
  EXPECT_FALSE(checked.world.is_frozen(checked.top));
  EXPECT_GT(checked.freezer.balanced_holds(), 0);
}

TEST(Freezer, ASphereOnTheFloorFreezesWhenBalanceIsChecked) {
  // One touch right below the centre is a degenerate hull, but a floor is not a saddle.
  BalanceScene checked(true, Arrangement::Floor);
  EXPECT_TRUE(checked.world.is_frozen(checked.top));
  EXPECT_EQ(checked.freezer.balanced_holds(), 0);
}

TEST(Freezer, ASphereWedgedByANeighbourLevelWithItStaysDynamic) {
  // Counting the level neighbour as a support, the hull holds the centre and it freezes ...
  BalanceScene level_counts(true, Arrangement::Wedge, -0.01);
  EXPECT_TRUE(level_counts.world.is_frozen(level_counts.top));
  // ... but a neighbour sphere supports only from below (the default): it is held.
  BalanceScene checked(true, Arrangement::Wedge);
  EXPECT_FALSE(checked.world.is_frozen(checked.top));
  EXPECT_GT(checked.freezer.balanced_holds(), 0);
}

TEST(Freezer, ABalancedSphereFreezesOnceItsHoldIsOver) {
  // Still on its saddle 0.1 s (settling) + 0.5 s (the hold) after it came to rest: frozen
  // within the scene's 1 s.
  BalanceScene short_hold(true, Arrangement::Saddle, 0.01, 0.5);
  EXPECT_TRUE(short_hold.world.is_frozen(short_hold.top));
  EXPECT_GT(short_hold.freezer.balanced_holds(), 0);
}

TEST(Freezer, AKickTipsABalancedSphereOffItsSaddle) {
  // Kicked at 2 cm/s perpendicular to the line of its two supports (+y: the segment's left
  // normal), it rolls off them and comes to rest on the floor beside them, where it freezes.
  // Lost potential energy: 0.8 d of height against the kick's (0.02 m/s)^2 / 2 / g = 0.004 d.
  BalanceScene kicked(true, Arrangement::Saddle, 0.01, 10.0, 0.02);
  const double d = 0.005;
  EXPECT_EQ(kicked.freezer.balance_kicks(), 1);
  const Eigen::Vector3d p = kicked.world.position_m(kicked.top);
  EXPECT_NEAR(p.z(), d / 2, 0.01 * d);
  EXPECT_GT(p.y(), 0.5 * d);  // on the kicked side
  EXPECT_TRUE(kicked.world.is_frozen(kicked.top));
  // With no kick it still sits on the saddle (the first test above), held dynamic.
  BalanceScene unkicked(true, Arrangement::Saddle);
  EXPECT_EQ(unkicked.freezer.balance_kicks(), 0);
  EXPECT_NEAR(unkicked.world.position_m(unkicked.top).z(), d / 2 + std::sqrt(d * d - 0.36 * d * d), 0.01 * d);
}

TEST(Freezer, AWedgedSphereFreezesOnceItsKicksAreSpent) {
  // The wedge keeps its sphere against a 5 mm/s kick: it settles again, balanced, and is
  // kicked again until its kicks are spent. Then no push tips it, and it freezes within the
  // scene's 1 s, long before its 10 s hold would be over.
  BalanceScene wedged(true, Arrangement::Wedge, 0.01, 10.0, 0.005);
  EXPECT_EQ(wedged.freezer.balance_kicks(), FreezeSettings{}.max_balance_kicks);
  EXPECT_TRUE(wedged.world.is_frozen(wedged.top));
  EXPECT_NEAR(wedged.world.position_m(wedged.top).z(), 3 * 0.005, 0.01 * 0.005);  // still wedged
}

// Settling over a window (settle_drift_m). A body alone on the floor of a box for 1 s, the
// freezer judging it after every step:
//   Hopping:  a sphere kicked up at 3 cm/s every 20 ms (from 10 ms on). Each hop rises v^2 / 2g = 0.046 mm
//             and lasts 2v / g = 6 ms, so its speed passes the 15 mm/s settling speed at
//             every hop, while its centre stays within 0.05 mm of where it rests.
//   Spinning: a cube turning about the vertical at 0.5 rad/s on a frictionless floor: its
//             centre stands still, its speeds stay below the thresholds (0 m/s, 0.5 rad/s <
//             6 rad/s), and its corners (R = 4.3 mm out) move 0.2 mm in 0.1 s.
// Beside the hopping sphere, a frozen one on the floor 1.05 d away (within thaw distance).
enum class Motion { Hopping, Spinning };

struct DriftOutcome {
  bool frozen = false;
  std::int64_t thaws = 0;
};

DriftOutcome after_1_s(Motion motion, std::optional<double> settle_drift_m) {
  const PreparedRun run = prepare_run(read_scenario_text(
      "[container]\nkind = \"box\"\nsize = [0.05, 0.05, 0.05]\n"
      "[particles]\ncount = 1\ndiameter = 0.005\n[solver]\nfreeze = true\nsleeping = false\n",
      "drift.toml"));
  World world(world_settings(run.spec));
  ContactMaterial frictionless;
  frictionless.friction = 0;
  frictionless.rolling_friction = 0;
  world.add_wall_planes(run.container.wall_planes(), motion == Motion::Spinning ? frictionless : ContactMaterial{});
  const double d = 0.005;
  BodySpec body;
  body.mass_kg = 1.6e-4;
  if (motion == Motion::Spinning) {
    body.shape = BodyShape::Box;
    body.half_extents_m = Eigen::Vector3d::Constant(d / 2);
    body.position_m = {0, 0, d / 2};
    body.angular_velocity_rad_per_s = {0, 0, 0.5};
    body.material = frictionless;
  } else {
    body.radius_m = d / 2;
    body.position_m = {0, 0, d / 2};
  }
  const BodyId id = world.add_body(body);
  if (motion == Motion::Hopping) {
    BodySpec neighbour = body;
    neighbour.position_m.x() = 1.05 * d;
    world.freeze(world.add_body(neighbour));
  }
  FreezeSettings s;
  s.contact_reach_m = 1.1 * d;
  s.recall_slack_m = 0.25 * d;
  s.settle_drift_m = settle_drift_m;
  Freezer freezer(s);
  freezer.restore_state(freezer.save_state(), world);  // files the frozen neighbour
  double t = 0;
  for (int step = 0; step < 1000 && !world.is_frozen(id); ++step) {
    if (motion == Motion::Hopping && step % 20 == 10) world.kick(id, {0, 0, 0.03});
    world.step();
    t += run.spec.solver.timestep_s;
    freezer.update(world, t);
  }
  return {world.is_frozen(id), freezer.thaws()};
}

bool frozen_after_1_s(Motion motion, std::optional<double> settle_drift_m) {
  return after_1_s(motion, settle_drift_m).frozen;
}

TEST(Freezer, ASphereHoppingInPlaceSettlesOverAWindowOnly) {
  // By speed, each hop restarts its clock: never still for 0.1 s, never frozen.
  EXPECT_FALSE(frozen_after_1_s(Motion::Hopping, std::nullopt));
  // Over a window, it stays within 0.1 mm (0.02 d) of its anchor: settled, frozen.
  EXPECT_TRUE(frozen_after_1_s(Motion::Hopping, 0.02 * 0.005));
  // A ball smaller than its hops is left at every hop: never settled.
  EXPECT_FALSE(frozen_after_1_s(Motion::Hopping, 0.004 * 0.005));
}

TEST(Freezer, ASphereShakingInItsBallThawsNothing) {
  // By speed, the first hop (30 mm/s > 15 mm/s) thaws the frozen neighbour ...
  EXPECT_EQ(after_1_s(Motion::Hopping, std::nullopt).thaws, 1);
  // ... but over a window a body is moving only as it leaves its ball: inside it, never.
  EXPECT_EQ(after_1_s(Motion::Hopping, 0.02 * 0.005).thaws, 0);
  // Leaving a smaller ball at its first hop, it thaws the neighbour.
  EXPECT_EQ(after_1_s(Motion::Hopping, 0.004 * 0.005).thaws, 1);
}

TEST(Freezer, ACubeTurningInPlaceIsNotSettledOverAWindow) {
  // Below both speed thresholds, it settles by speed and freezes, still turning ...
  EXPECT_TRUE(frozen_after_1_s(Motion::Spinning, std::nullopt));
  // ... but its corners leave a 0.1 mm ball within 0.05 s: over a window it never settles.
  EXPECT_FALSE(frozen_after_1_s(Motion::Spinning, 0.02 * 0.005));
  // In a 1 mm ball its corners stay for 0.46 s: settled, frozen.
  EXPECT_TRUE(frozen_after_1_s(Motion::Spinning, 0.2 * 0.005));
}

}  // namespace
}  // namespace packsim
