#include "run/run_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "feeders/random_drop_feeder.h"
#include "io/exact_text.h"
#include "run/wall_motion.h"
#include "run/freezer.h"

namespace packsim {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Settled: return "settled";
    case RunStatus::TimeReached: return "time_reached";
    case RunStatus::TimeLimit: return "time_limit";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::ContainerFull: return "container_full";
    case RunStatus::Failed: return "failed";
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
  w.friction = spec.solver.friction;
  w.contact_erp = spec.solver.erp;
  w.contact_cfm = spec.solver.cfm;
  w.restitution_threshold_m_per_s = spec.solver.restitution_threshold_m_per_s.value();
  w.speculative_contacts = spec.solver.speculative_contacts;
  w.moving_walls = spec.vibration.amplitude_m.has_value();
  // Bullet does not wake a body resting on a moving wall: while the walls shake, none sleeps
  // (the loop lets them once the shaking is over).
  if (w.moving_walls) w.sleeping = false;
  return w;
}

void add_container_walls(World& world, const Container& container, const ContainerSpec& spec) {
  ContactMaterial m;
  m.friction = spec.wall.friction;
  m.rolling_friction = spec.wall.rolling_friction;
  m.restitution = spec.wall.restitution;
  if (container.is_convex()) {
    world.add_wall_planes(container.wall_planes(), m);
  } else {
    world.add_wall_mesh(container.wall_mesh(), m);
  }
}

Snapshot take_snapshot(const World& world, const Container& container, std::int64_t step, double t_s) {
  Snapshot s;
  s.step = step;
  s.time_s = t_s;
  s.box_lo_m = container.bounds_m().lo;
  s.box_hi_m = container.bounds_m().hi;
  s.particles.reserve(world.body_count());
  // Positions in the container's frame: a vibrated container is drawn and analysed at rest.
  const Eigen::Vector3d wall_offset = world.wall_offset_m();
  for (BodyId id = 0; id < world.body_count(); ++id) {
    const BodySpec& spec = world.spec(id);
    BodyState state = world.state(id);
    state.position_m -= wall_offset;
    ParticleRecord p;
    p.id = id + 1;
    p.type = spec.type;
    p.position_m = state.position_m;
    p.orientation = state.orientation;
    p.speed_m_per_s = state.velocity_m_per_s.norm();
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

FreezeSettings freeze_settings(const ScenarioSpec& spec, const Container& container) {
  FreezeSettings f;
  f.freeze_distance_m = spec.solver.freeze_distance_m.value();
  f.thaw_distance_m = spec.solver.thaw_distance_m.value();
  f.lookahead_s = spec.solver.timestep_s;
  f.interval_s = spec.solver.freeze_interval_s;
  // Moving means faster than a body may be and still fall asleep; settled means below the
  // sleeping thresholds for the sleeping time, whether or not Bullet sleeps the body.
  f.moving_speed_m_per_s = spec.solver.sleep_linear_m_per_s.value();
  f.settle_linear_m_per_s = spec.solver.sleep_linear_m_per_s.value();
  f.settle_angular_rad_per_s = spec.solver.sleep_angular_rad_per_s.value();
  f.settle_time_s = spec.solver.sleep_time_s;
  if (settle_drift_m(spec) > 0) f.settle_drift_m = settle_drift_m(spec);  // 0: off
  // Bodies touch at up to twice their bounding radius (cubes: corner to corner), plus
  // Bullet's contact slack; recalls are redone after a move of a quarter size.
  const double size_m = particle_size_m(spec.particles);
  f.contact_reach_m = 2.0 * bounding_radius_m(spec.particles) + 0.1 * size_m;
  f.recall_slack_m = 0.25 * size_m;
  // The balance check needs every wall a sphere may rest on: plane walls only (a mesh
  // container's spheres are not checked).
  if (*spec.solver.freeze_margin_m >= 0 && container.is_convex()) {
    f.min_support_margin_m = spec.solver.freeze_margin_m;
    f.wall_planes = container.wall_planes();
  }
  f.balance_hold_s = spec.solver.balance_hold_s;
  f.balance_kick_m_per_s = balance_kick_m_per_s(spec);
  // Surfaces within 2 % of a size touch (a resting contact overlaps by about 0.1 %). A wall
  // touch up to 1 % of a size above the centre still counts as a support (a vertical wall
  // props a sphere at its equator); a sphere's touch must be 1 % of a size below it.
  f.touch_gap_m = 0.02 * size_m;
  f.above_tolerance_m = 0.01 * size_m;
  f.sphere_support_depth_m = 0.01 * size_m;
  return f;
}

// The most kinetic energy one particle can hold in a sound run, with the heaviest material:
// its fall from the release height to the container's lowest point, and the speed of its
// throw (feed.speed, plus feed.spin times its size, which over-counts the spin's energy), of a
// balance kick and of the shaking walls (twice their peak speed, a bounce off a wall moving
// towards it); at least its fall through its own size under 9.81 m/s^2, so that a scene with
// neither gravity nor throws has room for contact pushes.
double energy_budget_per_body_j(const ScenarioSpec& spec, const Container& container) {
  constexpr double kTwoPi = 6.283185307179586;
  double mass_kg = 0;
  for (const MaterialSpec& m : spec.materials) mass_kg = std::max(mass_kg, particle_mass_kg(spec.particles, m));
  const double size_m = particle_size_m(spec.particles);
  const double drop_m = spec.feed.height_m.value() - container.bounds_m().lo.z() + size_m;
  const double wall_speed_m_per_s =
      spec.vibration.amplitude_m ? 2 * kTwoPi * spec.vibration.frequency_hz * *spec.vibration.amplitude_m : 0.0;
  const double speed_m_per_s = spec.feed.speed_m_per_s + spec.feed.spin_rad_per_s * size_m +
                               balance_kick_m_per_s(spec) + wall_speed_m_per_s;
  const double budget_j = mass_kg * (std::abs(spec.gravity_m_per_s2) * drop_m + 0.5 * speed_m_per_s * speed_m_per_s);
  return std::max(budget_j, mass_kg * 9.81 * size_m);
}

// Everything the time loop carries from one iteration to the next besides the World, the
// feeder's random state and the freezer: what a checkpoint must hold.
struct LoopState {
  double t_s = 0, skipped_s = 0, rest_elapsed_s = 0;
  double next_feed_s = 0, next_sample_s = 0, next_frame_s = 0, next_render_s = 0;
  std::int64_t steps = 0;
  std::uint64_t loop_count = 0;
  int batches = 0;
  int render_frames = 0;
  int checkpoint_batches = -1;  // batches fed at the last checkpoint pass
  bool feeding = true;
  bool container_full = false;
  bool shaking_over = false;  // a vibrated scene's walls have stopped: its bodies may sleep again

  std::string save() const {
    ExactWriter out;
    out.word("loop").real(t_s).real(skipped_s).real(rest_elapsed_s).real(next_feed_s).real(next_sample_s);
    out.real(next_frame_s).real(next_render_s).integer(steps).integer(std::int64_t(loop_count)).integer(batches);
    out.integer(render_frames).integer(checkpoint_batches).integer(feeding).integer(container_full);
    out.integer(shaking_over).newline();
    return out.str();
  }
  void load(const std::string& text) {
    ExactReader in(text);
    in.expect("loop");
    t_s = in.real();
    skipped_s = in.real();
    rest_elapsed_s = in.real();
    next_feed_s = in.real();
    next_sample_s = in.real();
    next_frame_s = in.real();
    next_render_s = in.real();
    steps = in.integer();
    loop_count = std::uint64_t(in.integer());
    batches = int(in.integer());
    render_frames = int(in.integer());
    checkpoint_batches = int(in.integer());
    feeding = in.integer() != 0;
    container_full = in.integer() != 0;
    shaking_over = in.integer() != 0;
  }
};

// A checkpoint is named sections of text, each "section NAME BYTES" and then the bytes.
std::string join_sections(const std::map<std::string, std::string>& sections) {
  std::string out = "packsim-state 1\n";
  for (const auto& [name, text] : sections) out += "section " + name + " " + std::to_string(text.size()) + "\n" + text + "\n";
  return out;
}

// Sections are read in place (no stream over a copy of the text): at 15 000 bodies the text
// is ~15 MB, and each copy showed in the run's peak memory.
std::map<std::string, std::string> split_sections(const std::string& text) {
  std::map<std::string, std::string> sections;
  const std::string magic = "packsim-state 1\n";
  if (text.compare(0, magic.size(), magic) != 0) throw std::runtime_error("checkpoint: not a packsim state");
  size_t at = magic.size();
  while (at < text.size()) {
    const size_t eol = text.find('\n', at);
    if (eol == std::string::npos) throw std::runtime_error("checkpoint: a section header is cut short");
    std::istringstream header(text.substr(at, eol - at));
    std::string tag, name;
    size_t bytes = 0;
    if (!(header >> tag >> name >> bytes) || tag != "section") {
      throw std::runtime_error("checkpoint: expected 'section NAME BYTES', found '" + text.substr(at, eol - at) + "'");
    }
    if (eol + 1 + bytes > text.size()) throw std::runtime_error("checkpoint: section '" + name + "' is cut short");
    sections[name] = text.substr(eol + 1, bytes);
    at = eol + 1 + bytes + 1;  // the body, then its newline
  }
  for (const char* needed : {"loop", "feeder", "freezer", "world"}) {
    if (!sections.count(needed)) throw std::runtime_error(std::string("checkpoint: no '") + needed + "' section");
  }
  return sections;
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
        freezer_(freeze_settings(run.spec, run.container)),
        wall_motion_(run.spec.vibration),
        dt_(run.spec.solver.timestep_s),
        size_m_(particle_size_m(run.spec.particles)),
        energy_per_body_j_(energy_budget_per_body_j(run.spec, run.container)) {
    add_container_walls(world_, container_, spec_.container);
    s_.next_frame_s = spec_.output.trajectory_interval_s > 0 ? spec_.output.trajectory_start_s : kNever;
    s_.next_render_s = spec_.render.interval_s.value_or(0.0) > 0 ? 0.0 : kNever;
  }

  // Continues from a checkpoint instead of from an empty container.
  void resume(const std::string& state) {
    restore(state);
    observer_.on_resume(s_.render_frames, s_.t_s);
  }

  RunResult run() {
    const double t_end = spec_.stop.time_s.value();
    const double ts_every = spec_.output.timeseries_interval_s;
    const double frame_every = spec_.output.trajectory_interval_s;
    const double render_every = spec_.render.interval_s.value_or(0.0);
    const int checkpoint_every = spec_.output.checkpoint_every;
    const double half_step = 0.5 * dt_;
    RunStatus status = RunStatus::Settled;
    if (s_.steps == 0 && s_.batches == 0 && checkpoint_every > 0) offer_start_state();

    while (true) {
      if (interrupt_ && interrupt_->load()) {
        status = RunStatus::Interrupted;
        break;
      }
      // Events due at this time: feed first, so samples and frames show the new batch.
      if (s_.feeding && s_.t_s >= s_.next_feed_s - half_step) {
        if (checkpoint_every > 0 && s_.batches > 0 && s_.batches % checkpoint_every == 0 &&
            s_.batches != s_.checkpoint_batches) {
          checkpoint_pass();
        }
        if (alignment_due()) observer_.on_batch(take_snapshot(world_, container_, s_.steps, s_.t_s));
        s_.feeding = feed_batch();
        s_.next_feed_s += spec_.feed.interval_s;
      }
      if (s_.t_s >= s_.next_sample_s - half_step) {
        if (!sample()) {
          status = RunStatus::Failed;
          break;
        }
        s_.next_sample_s += ts_every;
      }
      // A frame of a broken state is never written: the state is checked first.
      const bool frame_due = s_.t_s >= s_.next_frame_s - half_step || s_.t_s >= s_.next_render_s - half_step;
      if (frame_due && !state_is_sound(measure())) {
        status = RunStatus::Failed;
        break;
      }
      if (s_.t_s >= s_.next_frame_s - half_step) {
        observer_.on_frame(take_snapshot(world_, container_, s_.steps, s_.t_s));
        s_.next_frame_s += frame_every;
      }
      if (s_.t_s >= s_.next_render_s - half_step) {
        observer_.on_render_frame(take_snapshot(world_, container_, s_.steps, s_.t_s));
        ++s_.render_frames;
        s_.next_render_s += render_every;
      }
      if ((s_.loop_count++ & 255) == 0) report_progress(t_end);

      const bool all_fed = !s_.feeding;
      const bool asleep = world_.all_asleep();  // scans the bodies that are not frozen
      if (spec_.stop.when == StopWhen::Settled && all_fed && asleep) break;
      if (s_.t_s >= t_end - half_step) {
        status = spec_.stop.when == StopWhen::Time ? RunStatus::TimeReached : RunStatus::TimeLimit;
        break;
      }
      // Idle: nothing moves and no effect depends on time, so jump to the next event. The
      // freezer keeps its own schedule of passes, which may kick or thaw: the run stops at each
      // pass and steps again if it did. Outputs are events to stop at but change nothing, so a
      // run is the same whatever it writes (tested).
      if (asleep) {
        if (freezing()) freezer_.update(world_, s_.t_s);
        if (world_.all_asleep()) {
          const double next = std::min({s_.feeding ? s_.next_feed_s : kNever, s_.next_sample_s, s_.next_frame_s,
                                        s_.next_render_s, t_end, freezing() ? freezer_.next_pass_s() : kNever});
          if (next > s_.t_s) {
            s_.skipped_s += next - s_.t_s;
            s_.t_s = next;
            continue;
          }
        }
      }
      if (wall_motion_.present() && !s_.shaking_over) {
        if (s_.t_s >= wall_motion_.end_s() - half_step) {
          s_.shaking_over = true;
          end_shaking();
          if (spec_.solver.sleeping) world_.start_sleeping();
        } else {
          world_.move_walls_to(wall_motion_.offset_m(s_.t_s + dt_));
        }
      }
      world_.step();
      ++s_.steps;
      s_.t_s += dt_;
      if (freezing()) freezer_.update(world_, s_.t_s);
      if (spec_.stop.when == StopWhen::Settled && all_fed) {
        s_.rest_elapsed_s =
            world_.max_speed_m_per_s() < spec_.stop.rest_speed_m_per_s.value() ? s_.rest_elapsed_s + dt_ : 0.0;
        if (s_.rest_elapsed_s >= spec_.stop.rest_time_s - half_step) break;
      }
    }
    if (status == RunStatus::Settled && s_.container_full) status = RunStatus::ContainerFull;
    // The final state always ends the series (a broken one has been checked already).
    if (status != RunStatus::Failed && !sample()) status = RunStatus::Failed;

    RunResult r;
    r.status = status;
    r.simulated_s = s_.t_s;
    r.skipped_s = s_.skipped_s;
    r.steps = s_.steps;
    r.particles = world_.body_count();
    r.batches = s_.batches;
    r.final_snapshot = take_snapshot(world_, container_, s_.steps, s_.t_s);
    r.effects = world_.active_effects();
    r.solver = world_.solver_counters();
    r.freezes = freezer_.freezes();
    r.thaws = freezer_.thaws();
    r.balanced_holds = freezer_.balanced_holds();
    r.balance_kicks = freezer_.balance_kicks();
    r.failure = failure_;
    return r;
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  // A sound run stays far below its energy budget (a landing converts potential energy it
  // already counts); a solver blow-up passes it by orders of magnitude within a few steps.
  static constexpr double kEnergyMargin = 10;

  // The run goes on from its own saved state, exactly as a run resumed from the file would.
  void checkpoint_pass() {
    s_.checkpoint_batches = s_.batches;
    // The sections are restored from as they are; the joined text is made only if the
    // observer keeps it (a checkpoint file is due): one copy of the state at a time.
    std::map<std::string, std::string> sections;
    sections["loop"] = s_.save();
    sections["feeder"] = feeder_.save_state();
    sections["freezer"] = freezer_.save_state();
    sections["world"] = world_.save_state();
    observer_.on_checkpoint([&sections] { return join_sections(sections); });
    restore(sections);
  }

  // The empty container's state, as a checkpoint would hold it: what a run stopped before its
  // first checkpoint pass continues from.
  void offer_start_state() {
    observer_.on_start([this] {
      std::map<std::string, std::string> sections;
      sections["loop"] = s_.save();
      sections["feeder"] = feeder_.save_state();
      sections["freezer"] = freezer_.save_state();
      sections["world"] = world_.save_state();
      return join_sections(sections);
    });
  }

  void restore(const std::string& state) { restore(split_sections(state)); }

  void restore(const std::map<std::string, std::string>& sections) {
    s_.load(sections.at("loop"));
    feeder_.restore_state(sections.at("feeder"));
    world_.restore_state(sections.at("world"));
    freezer_.restore_state(sections.at("freezer"), world_);
    if (wall_motion_.present()) world_.place_walls_at(wall_motion_.offset_m(s_.t_s));
    if (s_.shaking_over) {
      end_shaking();
      if (spec_.solver.sleeping) world_.allow_sleeping();  // the bodies carry their own restored states
    }
  }

  // A frozen body is a static collider and cannot ride a moving wall: a shaken scene freezes
  // nothing until its walls have stopped (a rule stated in the resolved scenario,
  // scenario/implicit_rules.h).
  bool freezing() const { return freeze_on(spec_) && (!wall_motion_.present() || s_.shaking_over); }

  // The walls come to rest where they started (the shaking ends at a whole period) and are
  // static again: Bullet keeps every body touching an active kinematic wall awake.
  void end_shaking() {
    world_.place_walls_at(Eigen::Vector3d::Zero());
    world_.make_walls_static();
  }

  // Dice over time: the bed every output.alignment_every batches (after the first).
  bool alignment_due() const {
    const int every = spec_.output.alignment_every;
    return spec_.particles.shape == ParticleShape::Cube && every > 0 && s_.batches > 0 && s_.batches % every == 0;
  }

  // Adds the next batch; false when feeding is over (all fed, or the container is full).
  bool feed_batch() {
    const int remaining = spec_.particles.count - world_.body_count();
    FeedContext context;
    context.particle_clearance_m = feeder_.bounding_radius_m();
    context.particle_positions_m.reserve(world_.body_count());
    const Eigen::Vector3d wall_offset = world_.wall_offset_m();  // feeding is planned at rest
    for (BodyId id = 0; id < world_.body_count(); ++id) {
      context.particle_positions_m.push_back(world_.position_m(id) - wall_offset);
    }
    const std::vector<BodySpec> batch = feeder_.next_batch(std::min(remaining, spec_.feed.batch), context);
    if (batch.empty()) {
      s_.container_full = true;
      return false;
    }
    for (BodySpec b : batch) {
      b.position_m += wall_offset;
      world_.add_body(b);
    }
    ++s_.batches;
    return world_.body_count() < spec_.particles.count;
  }

  // Samples the time series; false (with failure_ set) when the state has broken.
  bool sample() {
    const TimeseriesRow row = measure();
    if (!state_is_sound(row)) return false;
    observer_.on_sample(row);
    return true;
  }

  // The time series' measures of the state now.
  TimeseriesRow measure() const {
    TimeseriesRow row;
    row.t_s = s_.t_s;
    row.particles = world_.body_count();
    row.kinetic_energy_j = world_.kinetic_energy_j();
    row.max_speed_m_per_s = world_.max_speed_m_per_s();
    const double z0 = container_.bounds_m().lo.z();
    const double wall_z = world_.wall_offset_m().z();
    for (BodyId id = 0; id < world_.body_count(); ++id) row.eg += (world_.position_m(id).z() - wall_z - z0) / size_m_;
    row.awake = world_.awake_count();
    row.steps = s_.steps;
    return row;
  }

  // A blown-up state never reaches the outputs: a non-finite position or velocity, or more
  // kinetic energy than the bodies can have been given, stops the run (RunStatus::Failed).
  bool state_is_sound(const TimeseriesRow& row) {
    const double budget_j = kEnergyMargin * energy_per_body_j_ * world_.body_count();
    if (std::isfinite(row.kinetic_energy_j) && std::isfinite(row.eg) && std::isfinite(row.max_speed_m_per_s) &&
        row.kinetic_energy_j <= budget_j) {
      return true;
    }
    char where[160];
    std::snprintf(where, sizeof where, "at step %lld (t = %.6g s): ", static_cast<long long>(s_.steps), s_.t_s);
    failure_ = where;
    for (BodyId id = 0; id < world_.body_count(); ++id) {
      if (!world_.position_m(id).allFinite() || !std::isfinite(world_.speed2_m2_per_s2(id))) {
        failure_ += "particle " + std::to_string(id + 1) + " has a non-finite position or velocity";
        return false;
      }
    }
    char energy[200];
    std::snprintf(energy, sizeof energy,
                  "the kinetic energy %.6g J is more than %g times what gravity, the feed's throws and the shaking "
                  "can have given the %d particles (%.6g J)",
                  row.kinetic_energy_j, kEnergyMargin, world_.body_count(), budget_j / kEnergyMargin);
    failure_ += energy;
    return false;
  }

  void report_progress(double t_end) {
    RunProgress p;
    p.t_s = s_.t_s;
    p.t_end_s = t_end;
    p.fed = world_.body_count();
    p.total = spec_.particles.count;
    p.awake = world_.awake_count();
    p.steps = s_.steps;
    p.skipped_s = s_.skipped_s;
    observer_.on_progress(p);
  }

  const ScenarioSpec& spec_;
  const Container& container_;
  RunObserver& observer_;
  const std::atomic<bool>* interrupt_;
  World world_;
  RandomDropFeeder feeder_;
  Freezer freezer_;
  const WallMotion wall_motion_;
  const double dt_;
  const double size_m_;
  const double energy_per_body_j_;  // energy_budget_per_body_j
  std::string failure_;             // RunStatus::Failed: what broke
  LoopState s_;
};

}  // namespace

RunResult run_simulation(const PreparedRun& run, RunObserver& observer, const std::atomic<bool>* interrupt,
                         const std::string* resume_state) {
  Loop loop(run, observer, interrupt);
  if (resume_state) loop.resume(*resume_state);
  return loop.run();
}

void check_resume_state(const std::string& resume_state) { split_sections(resume_state); }

}  // namespace packsim
