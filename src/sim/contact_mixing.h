// How two bodies' contact properties combine into one contact's, replacing Bullet's
// defaults (friction f0*f1, restitution e0*e1), which would give two spheres of friction
// 0.3 a contact friction of 0.09. Here a pair of identical materials keeps its values:
//   friction, restitution, rolling coefficient: geometric mean sqrt(a*b);
//   rolling torque arm: that coefficient times the reduced radius R0 R1/(R0+R1)
//     (a wall has infinite radius, so a sphere on a wall uses its own radius, as in DEM);
//   spinning friction: none (the paper's model has none);
//   soft contact: stiffness and damping in series, a body without them counts as rigid.
// Bullet takes these as process-wide function pointers; install_contact_mixing() sets them
// once and they read each body's data through its user pointer, so they hold no state.
#pragma once

#include <optional>

namespace packsim {

// Attached to every btCollisionObject as its user pointer. Internal units.
struct ContactData {
  double friction = 0.0;
  double rolling_friction = 0.0;  // dimensionless coefficient
  double restitution = 0.0;
  double radius = 0.0;  // internal length units; 0 = infinite (walls)
  std::optional<double> stiffness;  // internal units
  std::optional<double> damping;
};

void install_contact_mixing();

// The mixing rules, exposed for tests.
double mixed_coefficient(double a, double b);
double reduced_radius(double r0, double r1);  // 0 = infinite
std::optional<double> in_series(std::optional<double> a, std::optional<double> b);

}  // namespace packsim
