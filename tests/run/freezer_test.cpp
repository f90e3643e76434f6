// The freezer's promises, checked after every step of a small HSP drop: a body that could
// touch a frozen one within the next step always finds it in Bullet's world (never
// retired), thawing and freezing keep the counts consistent, and the pile really is
// retired (the test would pass trivially if nothing were).
#include "run/freezer.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace packsim
