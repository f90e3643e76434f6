// The scenario schema: every key, its field in ScenarioSpec, unit and when it applies,
// declared exactly once. Visitors walk it to read TOML (scenario_reader.cpp), write TOML
// (scenario_writer.cpp) and list keys (scenario_keys.cpp). Range checks are not here:
// they all live in validate.cpp.
//
// A visitor V provides, with Field = T& (reading) or const T& (writing, listing):
//   number(key, double, Key)              float; an integer is accepted
//   optional_number(key, optional<double>, Key)
//   integer(key, int or uint64_t, Key)    a float is a type error
//   boolean(key, bool, Key)   optional_boolean(key, optional<bool>, Key)
//   string(key, std::string, Key)
//   choice(key, Enum, std::array<Enum, N> values, Key)   words from to_string(Enum)
//   point(key, array<double, 3>, Key)     points(key, vector<array<double, 3>>, Key)
//   section(name, fn)                     [name] table; fn() visits its keys
//   named_sections(name, vector<Item>, fn)  [name.ITEM] tables in name order; fn(item)
// Adding a key: add its field to scenario_spec.h, one line here, a row in
// scenarios/README.md, and its range check in validate.cpp.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "scenario/scenario_spec.h"

namespace packsim::schema {

// What a visitor needs to know about a key besides its name and field.
struct Key {
  const char* unit = "";  // SI unit as written in messages and docs; "" when dimensionless
  bool used = true;       // false when this spec ignores the key (container.radius of a box)
  // Optional keys only: the value an unset key resolves to when it needs no geometry, and
  // a note saying what it resolves to (written as a comment by the writer).
  std::optional<double> unset_value;
  const char* unset_note = "";

  static Key in(const char* unit) {
    Key k;
    k.unit = unit;
    return k;
  }
  Key used_if(bool u) const {
    Key k = *this;
    k.used = u;
    return k;
  }
  Key unset_means(double value, const char* note) const {
    Key k = *this;
    k.unset_value = value;
    k.unset_note = note;
    return k;
  }
  Key unset_means(const char* note) const {
    Key k = *this;
    k.unset_note = note;
    return k;
  }
};

inline constexpr std::array kContainerKinds{
    ContainerKind::Tetra1, ContainerKind::Tetra2, ContainerKind::Tetra3, ContainerKind::Tetra4,
    ContainerKind::Tetra5, ContainerKind::Corner, ContainerKind::Box,    ContainerKind::Cylinder,
    ContainerKind::Hull,   ContainerKind::Mesh};
inline constexpr std::array kParticleShapes{ParticleShape::Sphere, ParticleShape::Cube};
inline constexpr std::array kPrecisions{Precision::Float, Precision::Double};
inline constexpr std::array kFrictionModels{FrictionModel::Sliding, FrictionModel::Anchored};
inline constexpr std::array kStopWhens{StopWhen::Settled, StopWhen::Time};

// Containers sized by Table 1's edge 'a'.
inline bool uses_edge(ContainerKind k) {
  return k != ContainerKind::Box && k != ContainerKind::Cylinder && k != ContainerKind::Hull &&
         k != ContainerKind::Mesh;
}

template <class V, class C>
void visit_container(V& v, C& c) {
  v.choice("kind", c.kind, kContainerKinds, Key{});
  const ContainerKind k = c.kind;  // after reading: decides which keys the writer writes
  v.number("edge", c.edge_m, Key::in("m").used_if(uses_edge(k)));
  v.point("size", c.size_m, Key::in("m").used_if(k == ContainerKind::Box));
  v.number("radius", c.radius_m, Key::in("m").used_if(k == ContainerKind::Cylinder));
  v.number("height", c.height_m, Key::in("m").used_if(k == ContainerKind::Cylinder));
  v.integer("sides", c.sides, Key{}.used_if(k == ContainerKind::Cylinder));
  v.points("vertices", c.vertices_m, Key::in("m").used_if(k == ContainerKind::Hull));
  v.string("file", c.file, Key{}.used_if(k == ContainerKind::Mesh));
  v.number("scale", c.scale, Key::in("m per file unit").used_if(k == ContainerKind::Mesh));
  v.number("friction", c.wall.friction, Key{});
  v.number("rolling_friction", c.wall.rolling_friction, Key{});
  v.number("restitution", c.wall.restitution, Key{});
}

template <class V, class P>
void visit_particles(V& v, P& p) {
  v.choice("shape", p.shape, kParticleShapes, Key{});
  const bool sphere = p.shape == ParticleShape::Sphere;
  v.integer("count", p.count, Key{});
  v.number("diameter", p.diameter_m, Key::in("m").used_if(sphere));
  v.number("edge", p.edge_m, Key::in("m").used_if(!sphere));
  v.number("rounding", p.rounding_m, Key::in("m").used_if(!sphere));
}

template <class V, class M>
void visit_material(V& v, M& m) {
  v.number("density", m.density_kg_per_m3, Key::in("kg/m^3"));
  v.number("friction", m.friction, Key{});
  v.number("rolling_friction", m.rolling_friction, Key{});
  v.number("restitution", m.restitution, Key{});
  v.optional_number("stiffness", m.stiffness_n_per_m,
                    Key::in("N/m").unset_means("rigid contacts (no contact spring)"));
  v.optional_number("damping", m.damping_n_s_per_m,
                    Key::in("N s/m").unset_means("rigid contacts (no contact damper)"));
  v.number("fraction", m.fraction, Key{});
}

template <class V, class F>
void visit_feed(V& v, F& f) {
  v.integer("batch", f.batch, Key{});
  v.number("interval", f.interval_s, Key::in("s"));
  v.optional_number("height", f.height_m,
                    Key::in("m").unset_means("the container's rim height - 1 particle size"));
  v.optional_number("above_bed", f.above_bed_m,
                    Key::in("m").unset_means("no cap (particles are released at feed.height)"));
  v.number("clearance", f.clearance_m, Key::in("m"));
  v.number("speed", f.speed_m_per_s, Key::in("m/s"));
  v.number("spin", f.spin_rad_per_s, Key::in("rad/s"));
}

template <class V, class S>
void visit_solver(V& v, S& s, const ParticlesSpec& particles) {
  v.number("timestep", s.timestep_s, Key::in("s"));
  v.integer("substeps", s.substeps, Key{});
  v.integer("iterations", s.iterations, Key{});
  v.choice("precision", s.precision, kPrecisions, Key{});
  v.boolean("split_impulse", s.split_impulse, Key{});
  v.boolean("sleeping", s.sleeping, Key{});
  v.optional_number("sleep_linear", s.sleep_linear_m_per_s,
                    Key::in("m/s").unset_means(default_sleep_linear_m_per_s(particles),
                                               "3 particle sizes per second"));
  v.optional_number("sleep_angular", s.sleep_angular_rad_per_s,
                    Key::in("rad/s").unset_means(kDefaultSleepAngularRadPerS, "6 rad/s"));
  v.number("sleep_time", s.sleep_time_s, Key::in("s"));
  v.optional_number("settle_drift", s.settle_drift_m,
                    Key::in("m").unset_means(0.0, "0: settled means below the sleeping speeds for sleep_time"));
  v.optional_boolean("freeze", s.freeze, Key{}.unset_means("on for spheres, off for cubes"));
  v.optional_number("freeze_distance", s.freeze_distance_m,
                    Key::in("m").unset_means(kDefaultFreezeDistanceSizes * particle_size_m(particles), "3 particle sizes"));
  v.optional_number("thaw_distance", s.thaw_distance_m,
                    Key::in("m").unset_means(kDefaultThawDistanceSizes * particle_size_m(particles), "1.2 particle sizes"));
  v.optional_number("freeze_margin", s.freeze_margin_m,
                    Key::in("m").unset_means(kDefaultFreezeMarginSizes * particle_size_m(particles), "0.02 particle sizes"));
  v.number("balance_hold", s.balance_hold_s, Key::in("s"));
  v.optional_number("balance_kick", s.balance_kick_m_per_s,
                    Key::in("m/s").unset_means(kDefaultBalanceKickSizesPerS * particle_size_m(particles), "4 particle sizes per second"));
  v.number("freeze_interval", s.freeze_interval_s, Key::in("s"));
  v.choice("friction", s.friction, kFrictionModels, Key{});
  v.number("erp", s.erp, Key{});
  v.number("cfm", s.cfm, Key{});
  v.optional_number("restitution_threshold", s.restitution_threshold_m_per_s,
                    Key::in("m/s").unset_means(kDefaultRestitutionThresholdSizesPerS * particle_size_m(particles),
                                               "0.2 particle sizes per second"));
  v.boolean("speculative_contacts", s.speculative_contacts, Key{});
  v.boolean("ccd", s.ccd, Key{});
}

template <class V, class S>
void visit_stop(V& v, S& s, const ParticlesSpec& particles) {
  v.choice("when", s.when, kStopWhens, Key{});
  v.optional_number("time", s.time_s, Key::in("s").unset_means("30 s after the last batch is released"));
  v.optional_number("rest_speed", s.rest_speed_m_per_s,
                    Key::in("m/s").unset_means(default_rest_speed_m_per_s(particles),
                                               "1 particle size per second"));
  v.number("rest_time", s.rest_time_s, Key::in("s"));
}

template <class V, class O>
void visit_output(V& v, O& o, const ParticlesSpec& particles) {
  v.number("trajectory_interval", o.trajectory_interval_s, Key::in("s"));
  v.number("trajectory_start", o.trajectory_start_s, Key::in("s").used_if(o.trajectory_interval_s > 0));
  v.number("timeseries_interval", o.timeseries_interval_s, Key::in("s"));
  v.integer("checkpoint_every", o.checkpoint_every, Key{});
  v.number("checkpoint_interval", o.checkpoint_interval_s, Key::in("s").used_if(o.checkpoint_every > 0));
  v.integer("alignment_every", o.alignment_every, Key{}.used_if(particles.shape == ParticleShape::Cube));
}

template <class V, class R>
void visit_render(V& v, R& r) {
  v.optional_number("interval", r.interval_s, Key::in("s").unset_means("no frames, no OpenGL"));
  const bool on = r.interval_s.has_value();
  v.string("view", r.view, Key{}.used_if(on));
  v.string("color_by", r.color_by, Key{}.used_if(on));
  v.integer("width", r.width_px, Key::in("px").used_if(on));
  v.integer("height", r.height_px, Key::in("px").used_if(on));
  v.integer("supersample", r.supersample, Key{}.used_if(on));
  v.boolean("movie", r.movie, Key{}.used_if(on));
  v.number("fps", r.fps, Key::in("1/s").used_if(on));
}

template <class V, class S>
void visit_vibration(V& v, S& s) {
  v.optional_number("amplitude", s.amplitude_m, Key::in("m").unset_means("no vibration: static walls"));
  const bool on = s.amplitude_m.has_value();
  v.number("frequency", s.frequency_hz, Key::in("Hz").used_if(on));
  v.point("direction", s.direction, Key{}.used_if(on));
  v.number("start", s.start_s, Key::in("s").used_if(on));
  v.optional_number("stop", s.stop_s, Key::in("s").used_if(on).unset_means("until the run ends"));
}

// The whole file. Top-level keys come first: TOML puts them before any [table].
template <class V, class Spec>
void visit_scenario(V& v, Spec& s) {
  v.integer("seed", s.seed, Key{});
  v.number("gravity", s.gravity_m_per_s2, Key::in("m/s^2"));
  v.section("container", [&] { visit_container(v, s.container); });
  v.section("particles", [&] { visit_particles(v, s.particles); });
  v.named_sections("materials", s.materials, [&](auto& m) { visit_material(v, m); });
  v.section("feed", [&] { visit_feed(v, s.feed); });
  v.section("solver", [&] { visit_solver(v, s.solver, s.particles); });
  v.section("stop", [&] { visit_stop(v, s.stop, s.particles); });
  v.section("output", [&] { visit_output(v, s.output, s.particles); });
  v.section("render", [&] { visit_render(v, s.render); });
  v.section("vibration", [&] { visit_vibration(v, s.vibration); });
}

// The unit declared for a dotted key ("" when dimensionless). materials.NAME.KEY is looked
// up as materials.<name>.KEY. Throws std::logic_error for a key the schema lacks, so a
// typo in validate.cpp fails its tests instead of printing a wrong message.
std::string unit_of_key(const std::string& dotted);

}  // namespace packsim::schema
