#include "feeders/random_drop_feeder.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace packsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Tries per particle before a batch is declared not to fit at this height.
constexpr int kPlacementAttempts = 4000;

// Uniform random rotation (Shoemake, Graphics Gems III, 1992).
Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2),
                            a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3));
}

Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (v.norm() < 1e-12);
  return v.normalized();
}

}  // namespace

double particle_mass_kg(const ParticlesSpec& p, const MaterialSpec& m) {
  if (p.shape == ParticleShape::Sphere) {
    return m.density_kg_per_m3 * kPi * std::pow(p.diameter_m, 3) / 6.0;
  }
  // A cube of outer edge e with edges rounded by r: the inner box (e-2r)^3, six face slabs,
  // twelve quarter-cylinder edges and eight sphere-octant corners.
  const double r = p.rounding_m, c = p.edge_m - 2 * r;
  const double volume = c * c * c + 6 * c * c * r + 3 * kPi * r * r * c + 4.0 / 3.0 * kPi * r * r * r;
  return m.density_kg_per_m3 * volume;
}

double particle_volume_m3(const ParticlesSpec& p) {
  MaterialSpec unit_density;
  unit_density.density_kg_per_m3 = 1.0;
  return particle_mass_kg(p, unit_density);
}

double bounding_radius_m(const ParticlesSpec& p) {
  return p.shape == ParticleShape::Sphere ? 0.5 * p.diameter_m : 0.5 * std::sqrt(3.0) * p.edge_m;
}

ContactMaterial contact_material(const MaterialSpec& m) {
  ContactMaterial c;
  c.friction = m.friction;
  c.rolling_friction = m.rolling_friction;
  c.restitution = m.restitution;
  c.stiffness_n_per_m = m.stiffness_n_per_m;
  c.damping_n_s_per_m = m.damping_n_s_per_m;
  return c;
}

RandomDropFeeder::RandomDropFeeder(const ScenarioSpec& spec, const Container& container)
    : spec_(spec), container_(container), rng_(spec.seed) {
  bounding_radius_m_ = packsim::bounding_radius_m(spec.particles);
  for (const MaterialSpec& m : spec.materials) material_weights_.push_back(m.fraction);
}

double RandomDropFeeder::release_height_m(const FeedContext& context) const {
  const double top = spec_.feed.height_m.value();
  if (!spec_.feed.above_bed_m) return top;
  double bed_top = container_.bounds_m().lo.z();
  for (const Eigen::Vector3d& q : context.particle_positions_m) bed_top = std::max(bed_top, q.z());
  return std::min(top, bed_top + *spec_.feed.above_bed_m);
}

int RandomDropFeeder::draw_material() {
  if (material_weights_.size() == 1) return 0;
  std::discrete_distribution<int> pick(material_weights_.begin(), material_weights_.end());
  return pick(rng_);
}

BodySpec RandomDropFeeder::make_body(const Eigen::Vector3d& position) {
  const ParticlesSpec& p = spec_.particles;
  const int material = draw_material();
  const MaterialSpec& m = spec_.materials[material];
  BodySpec b;
  if (p.shape == ParticleShape::Sphere) {
    b.shape = BodyShape::Sphere;
    b.radius_m = 0.5 * p.diameter_m;
  } else {
    b.shape = BodyShape::Box;
    b.half_extents_m = Eigen::Vector3d::Constant(0.5 * p.edge_m);
    b.rounding_m = p.rounding_m;
    b.orientation = random_rotation(rng_);
  }
  b.mass_kg = particle_mass_kg(p, m);
  b.position_m = position;
  if (spec_.feed.speed_m_per_s > 0) {
    Eigen::Vector3d direction = random_unit_vector(rng_);
    if (direction.z() > 0) direction.z() = -direction.z();  // thrown into the container
    b.velocity_m_per_s = spec_.feed.speed_m_per_s * direction;
  }
  if (spec_.feed.spin_rad_per_s > 0) {
    b.angular_velocity_rad_per_s = spec_.feed.spin_rad_per_s * random_unit_vector(rng_);
  }
  b.material = contact_material(m);
  b.type = material + 1;
  return b;
}

std::vector<BodySpec> RandomDropFeeder::next_batch(int count, const FeedContext& context) {
  const double gap = spec_.feed.clearance_m;
  const double wall_clearance = bounding_radius_m_ + gap;
  const double new_new = 2 * bounding_radius_m_ + gap;
  const double new_old = bounding_radius_m_ + context.particle_clearance_m + gap;
  const double step_up = particle_size_m(spec_.particles);

  std::vector<BodySpec> batch;
  // Release at the nominal height; where the batch does not fit there (a crowded bed under
  // feed.above_bed), try one particle size higher, up to feed.height.
  for (double z = release_height_m(context); int(batch.size()) < count; z += step_up) {
    const double top = spec_.feed.height_m.value();
    if (z > top + 1e-12) break;
    // Only particles near this height can overlap a new one.
    std::vector<Eigen::Vector3d> nearby;
    for (const Eigen::Vector3d& q : context.particle_positions_m) {
      if (std::abs(q.z() - z) < new_old) nearby.push_back(q);
    }
    // Sample in the bounding rectangle of the section (exact polygon for convex containers).
    Eigen::Vector2d lo = container_.bounds_m().lo.head<2>(), hi = container_.bounds_m().hi.head<2>();
    if (container_.is_convex()) {
      const auto section = convex_section(container_.wall_planes(), z, wall_clearance);
      if (section.empty()) continue;
      lo = hi = section.front();
      for (const auto& v : section) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
    std::vector<Eigen::Vector3d> placed;
    for (const BodySpec& b : batch) placed.push_back(b.position_m);
    for (int i = int(batch.size()); i < count; ++i) {
      bool found = false;
      Eigen::Vector3d c;
      for (int attempt = 0; attempt < kPlacementAttempts && !found; ++attempt) {
        c = {ux(rng_), uy(rng_), z};
        if (!container_.contains(c, wall_clearance)) continue;
        found = std::none_of(placed.begin(), placed.end(), [&](const Eigen::Vector3d& q) { return (q - c).norm() < new_new; }) &&
                std::none_of(nearby.begin(), nearby.end(), [&](const Eigen::Vector3d& q) { return (q - c).norm() < new_old; });
      }
      if (!found) break;
      placed.push_back(c);
      batch.push_back(make_body(c));
    }
  }
  return batch;
}

std::string RandomDropFeeder::save_state() const {
  std::ostringstream out;
  out << rng_;
  return out.str();
}

void RandomDropFeeder::restore_state(const std::string& state) {
  std::istringstream in(state);
  in >> rng_;
  if (!in) throw std::runtime_error("checkpoint: cannot read the feeder's random state");
}

}  // namespace packsim
