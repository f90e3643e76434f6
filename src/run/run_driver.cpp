#include "run/run_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "feeders/random_drop_feeder.h"
#include "run/freezer.h"

namespace packsim {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Settled: return "settled";
    case RunStatus::TimeReached: return "time_reached";
    case RunStatus::TimeLimit: return "time_limit";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::ContainerFull: return "container_full";
  }
  return "?";
}

WorldSettings world_settings(const ScenarioSpec& spec) {
  WorldSettings w;
  w.length_unit_m = particle_size_m(spec.particles);
  w.mass_unit_kg = particle_mass_kg(spec.particles, spec.materials.front());
  w.gravity_m_per_s2 = spec.gravity_m_per_s2;
  w.timestep_s = spec.solver.timestep_s;
  w.substeps = spec.solver.substeps;
  w.iterations = spec.solver.iterations;
  w.split_impulse = spec.solver.split_impulse;
  w.sleeping = spec.solver.sleeping;
  w.sleep_linear_m_per_s = spec.solver.sleep_linear_m_per_s.value();
  w.sleep_angular_rad_per_s = spec.solver.sleep_angular_rad_per_s.value();
  w.sleep_time_s = spec.solver.sleep_time_s;
  w.ccd = spec.solver.ccd;
  return w;
}

Snapshot take_snapshot(const World& world, const Container& container, std::int64_t step, double t_s) {
  Snapshot s;
  s.step = step;
  s.time_s = t_s;
  s.box_lo_m = container.bounds_m().lo;
  s.box_hi_m = container.bounds_m().hi;
  s.particles.reserve(world.body_count());
  for (BodyId id = 0; id < world.body_count(); ++id) {
    const BodySpec& spec = world.spec(id);
    const BodyState state = world.state(id);
    ParticleRecord p;
    p.id = id + 1;
    p.type = spec.type;
    p.position_m = state.position_m;
    p.orientation = state.orientation;
    if (spec.shape == BodyShape::Sphere) {
      p.radius_m = spec.radius_m;
    } else {
      p.half_extents_m = spec.half_extents_m;
    }
    // The dump's box must hold every particle, including any that left the container.
    s.box_lo_m = s.box_lo_m.cwiseMin(state.position_m);
    s.box_hi_m = s.box_hi_m.cwiseMax(state.position_m);
    s.particles.push_back(p);
  }
  return s;
}

namespace {

// The walls' contact material, as the scenario's [container] gives it.
ContactMaterial wall_material(const ContainerSpec& c) {
  ContactMaterial m;
  m.friction = c.wall.friction;
  m.rolling_friction = c.wall.rolling_friction;
  m.restitution = c.wall.restitution;
  return m;
}

FreezeSettings freeze_settings(const ScenarioSpec& spec) {
  FreezeSettings f;
  f.freeze_distance_m = spec.solver.freeze_distance_m.value();
  f.thaw_distance_m = spec.solver.thaw_distance_m.value();
  f.interval_s = spec.solver.freeze_interval_s;
  // Moving means faster than a body may be and still fall asleep.
  f.moving_speed_m_per_s = spec.solver.sleep_linear_m_per_s.value();
  return f;
}

class Loop {
 public:
  Loop(const PreparedRun& run, RunObserver& observer, const std::atomic<bool>* interrupt)
      : spec_(run.spec),
        container_(run.container),
        observer_(observer),
        interrupt_(interrupt),
        world_(world_settings(run.spec)),
        feeder_(run.spec, run.container),
        freezer_(freeze_settings(run.spec)),
        dt_(run.spec.solver.timestep_s),
        size_m_(particle_size_m(run.spec.particles)) {
    if (container_.is_convex()) {
      world_.add_wall_planes(container_.wall_planes(), wall_material(spec_.container));
    } else {
      world_.add_wall_mesh(container_.wall_mesh(), wall_material(spec_.container));
    }
  }

  RunResult run() {
    const double t_end = spec_.stop.time_s.value();
    const double ts_every = spec_.output.timeseries_interval_s;
    const double frame_every = spec_.output.trajectory_interval_s;
    const double half_step = 0.5 * dt_;
    double next_feed = 0.0, next_sample = 0.0;
    double next_frame = frame_every > 0 ? 0.0 : kNever;
    const double render_every = spec_.render.interval_s.value_or(0.0);
    double next_render = render_every > 0 ? 0.0 : kNever;
    double rest_elapsed = 0.0;
    bool feeding = true;
    RunStatus status = RunStatus::Settled;

    while (true) {
      if (interrupt_ && interrupt_->load()) {
        status = RunStatus::Interrupted;
        break;
      }
      // Events due at this time: feed first, so samples and frames show the new batch.
      if (feeding && t_ >= next_feed - half_step) {
        feeding = feed_batch();
        next_feed += spec_.feed.interval_s;
      }
      if (t_ >= next_sample - half_step) {
        sample();
        next_sample += ts_every;
      }
      if (t_ >= next_frame - half_step) {
        observer_.on_frame(take_snapshot(world_, container_, steps_, t_));
        next_frame += frame_every;
      }
      if (t_ >= next_render - half_step) {
        observer_.on_render_frame(take_snapshot(world_, container_, steps_, t_));
        next_render += render_every;
      }
      if ((loop_count_++ & 255) == 0) report_progress(t_end);

      const bool all_fed = !feeding;
      const bool asleep = world_.all_asleep();  // one O(N) scan per iteration
      if (spec_.stop.when == StopWhen::Settled && all_fed && asleep) break;
      if (t_ >= t_end - half_step) {
        status = spec_.stop.when == StopWhen::Time ? RunStatus::TimeReached : RunStatus::TimeLimit;
        break;
      }
      // Idle: nothing moves and no effect depends on time, so jump to the next event.
      if (asleep) {
        if (spec_.solver.freeze) freezer_.update(world_, t_, /*force=*/true);
        const double next = std::min({feeding ? next_feed : kNever, next_sample, next_frame, next_render, t_end});
        if (next > t_) {
          skipped_ += next - t_;
          t_ = next;
          continue;
        }
      }
      world_.step();
      ++steps_;
      t_ += dt_;
      if (spec_.solver.freeze) freezer_.update(world_, t_);
      if (spec_.stop.when == StopWhen::Settled && all_fed) {
        rest_elapsed = world_.max_speed_m_per_s() < spec_.stop.rest_speed_m_per_s.value() ? rest_elapsed + dt_ : 0.0;
        if (rest_elapsed >= spec_.stop.rest_time_s - half_step) break;
      }
    }
    if (status == RunStatus::Settled && container_full_) status = RunStatus::ContainerFull;
    sample();  // the final state always ends the series

    RunResult r;
    r.status = status;
    r.simulated_s = t_;
    r.skipped_s = skipped_;
    r.steps = steps_;
    r.particles = world_.body_count();
    r.batches = batches_;
    r.final_snapshot = take_snapshot(world_, container_, steps_, t_);
    r.effects = world_.active_effects();
    r.solver = world_.solver_counters();
    r.freezes = freezer_.freezes();
    r.thaws = freezer_.thaws();
    return r;
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  // Adds the next batch; false when feeding is over (all fed, or the container is full).
  bool feed_batch() {
    const int remaining = spec_.particles.count - world_.body_count();
    FeedContext context;
    context.particle_clearance_m = feeder_.bounding_radius_m();
    context.particle_positions_m.reserve(world_.body_count());
    for (BodyId id = 0; id < world_.body_count(); ++id) {
      context.particle_positions_m.push_back(world_.state(id).position_m);
    }
    const std::vector<BodySpec> batch = feeder_.next_batch(std::min(remaining, spec_.feed.batch), context);
    if (batch.empty()) {
      container_full_ = true;
      return false;
    }
    for (const BodySpec& b : batch) world_.add_body(b);
    ++batches_;
    return world_.body_count() < spec_.particles.count;
  }

  void sample() {
    TimeseriesRow row;
    row.t_s = t_;
    row.particles = world_.body_count();
    row.kinetic_energy_j = world_.kinetic_energy_j();
    row.max_speed_m_per_s = world_.max_speed_m_per_s();
    const double z0 = container_.bounds_m().lo.z();
    for (BodyId id = 0; id < world_.body_count(); ++id) row.eg += (world_.state(id).position_m.z() - z0) / size_m_;
    row.awake = world_.awake_count();
    row.steps = steps_;
    observer_.on_sample(row);
  }

  void report_progress(double t_end) {
    RunProgress p;
    p.t_s = t_;
    p.t_end_s = t_end;
    p.fed = world_.body_count();
    p.total = spec_.particles.count;
    p.awake = world_.awake_count();
    p.steps = steps_;
    p.skipped_s = skipped_;
    observer_.on_progress(p);
  }

  const ScenarioSpec& spec_;
  const Container& container_;
  RunObserver& observer_;
  const std::atomic<bool>* interrupt_;
  World world_;
  RandomDropFeeder feeder_;
  Freezer freezer_;
  const double dt_;
  const double size_m_;
  double t_ = 0.0;
  double skipped_ = 0.0;
  std::int64_t steps_ = 0;
  int batches_ = 0;
  std::uint64_t loop_count_ = 0;
  bool container_full_ = false;
};

}  // namespace

RunResult run_simulation(const PreparedRun& run, RunObserver& observer, const std::atomic<bool>* interrupt) {
  return Loop(run, observer, interrupt).run();
}

}  // namespace packsim
