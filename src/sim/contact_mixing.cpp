#include "sim/contact_mixing.h"

#include <cmath>
#include <mutex>

#include <btBulletDynamicsCommon.h>

namespace packsim {

double mixed_coefficient(double a, double b) { return std::sqrt(a * b); }

double reduced_radius(double r0, double r1) {
  if (r0 <= 0.0) return r1;
  if (r1 <= 0.0) return r0;
  return r0 * r1 / (r0 + r1);
}

std::optional<double> in_series(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return (*a * *b) / (*a + *b);
}

namespace {

const ContactData& data_of(const btCollisionObject* body) {
  return *static_cast<const ContactData*>(body->getUserPointer());
}

btScalar combined_friction(const btCollisionObject* b0, const btCollisionObject* b1) {
  return btScalar(mixed_coefficient(data_of(b0).friction, data_of(b1).friction));
}

btScalar combined_restitution(const btCollisionObject* b0, const btCollisionObject* b1) {
  return btScalar(mixed_coefficient(data_of(b0).restitution, data_of(b1).restitution));
}

// Bullet's rolling friction is a torque arm: the rolling torque is capped at this value
// times the normal force. Zero here means Bullet builds no rolling-friction rows at all.
btScalar combined_rolling_friction(const btCollisionObject* b0, const btCollisionObject* b1) {
  const ContactData& d0 = data_of(b0);
  const ContactData& d1 = data_of(b1);
  return btScalar(mixed_coefficient(d0.rolling_friction, d1.rolling_friction) *
                  reduced_radius(d0.radius, d1.radius));
}

btScalar no_spinning_friction(const btCollisionObject*, const btCollisionObject*) { return 0; }

// Only called when one of the bodies has CF_HAS_CONTACT_STIFFNESS_DAMPING.
btScalar combined_stiffness(const btCollisionObject* b0, const btCollisionObject* b1) {
  return btScalar(in_series(data_of(b0).stiffness, data_of(b1).stiffness).value());
}

btScalar combined_damping(const btCollisionObject* b0, const btCollisionObject* b1) {
  return btScalar(in_series(data_of(b0).damping, data_of(b1).damping).value_or(0.0));
}

}  // namespace

void install_contact_mixing() {
  static std::once_flag once;
  std::call_once(once, [] {
    gCalculateCombinedFrictionCallback = &combined_friction;
    gCalculateCombinedRestitutionCallback = &combined_restitution;
    gCalculateCombinedRollingFrictionCallback = &combined_rolling_friction;
    gCalculateCombinedSpinningFrictionCallback = &no_spinning_friction;
    gCalculateCombinedContactStiffnessCallback = &combined_stiffness;
    gCalculateCombinedContactDampingCallback = &combined_damping;
  });
}

}  // namespace packsim
