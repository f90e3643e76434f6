// RandomDropFeeder: the paper's protocol. Each batch is released at rest (or thrown with
// the scenario's feed.speed/spin) at one height, at horizontal positions uniformly random
// over the container's cross-section there, with no overlap inside the batch; cubes get
// uniformly random orientations; each particle's material is drawn by its feed fraction.
#pragma once

#include <random>
#include <string>

#include "feeders/feeder.h"
#include "geometry/container.h"
#include "scenario/scenario_spec.h"

namespace packsim {

class RandomDropFeeder : public Feeder {
 public:
  // `spec` must be validated and resolved (feed.height set); `container` outlives the feeder.
  RandomDropFeeder(const ScenarioSpec& spec, const Container& container);
  std::vector<BodySpec> next_batch(int count, const FeedContext& context) override;

  // Release height of the next batch: feed.height, or lower with feed.above_bed.
  double release_height_m(const FeedContext& context) const;
  // Radius of the sphere that bounds one particle (a cube's circumscribed sphere).
  double bounding_radius_m() const { return bounding_radius_m_; }
  // Checkpoints: the random generator's state as text, and back.
  std::string save_state() const;
  void restore_state(const std::string& state);

 private:
  BodySpec make_body(const Eigen::Vector3d& position);
  int draw_material();

  const ScenarioSpec& spec_;
  const Container& container_;
  double bounding_radius_m_;
  std::mt19937_64 rng_;
  std::vector<double> material_weights_;
};

// Radius of the sphere that bounds one particle: the sphere itself, or a cube's circumsphere.
double bounding_radius_m(const ParticlesSpec& particles);

// Mass of one particle of the given material (a rounded cube's exact volume).
double particle_mass_kg(const ParticlesSpec& particles, const MaterialSpec& material);
// The volume of one particle (m^3): its mass at a density of 1 kg/m^3, the one formula.
double particle_volume_m3(const ParticlesSpec& particles);
ContactMaterial contact_material(const MaterialSpec& material);

}  // namespace packsim
