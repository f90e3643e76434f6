#include "sim/world.h"

#include <cmath>
#include <deque>

#include <btBulletDynamicsCommon.h>

#include "sim/contact_mixing.h"
#include "sim/counting_solver.h"

namespace packsim {

namespace {

btVector3 to_bt(const Eigen::Vector3d& v, double scale) {
  return btVector3(btScalar(v.x() / scale), btScalar(v.y() / scale), btScalar(v.z() / scale));
}

Eigen::Vector3d from_bt(const btVector3& v, double scale) {
  return Eigen::Vector3d(double(v.x()), double(v.y()), double(v.z())) * scale;
}

}  // namespace

struct World::Impl {
  WorldSettings settings;
  // Internal unit conversions: Bullet value = SI value / unit.
  double L;            // m
  double M;            // kg
  double velocity_unit;  // m/s (time unit is 1 s)

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  CountingSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};

  // Owned Bullet objects. deque: stable addresses for the user pointers.
  std::deque<btDefaultMotionState> motion_states;
  std::deque<std::unique_ptr<btCollisionShape>> shapes;
  std::deque<std::unique_ptr<btRigidBody>> walls;
  std::deque<std::unique_ptr<btTriangleMesh>> triangle_meshes;
  std::deque<ContactData> contact_data;
  std::vector<btRigidBody*> bodies;  // dynamic bodies, index = BodyId
  std::vector<BodySpec> specs;
  std::vector<bool> frozen;
  int frozen_count = 0;

  bool any_friction = false, any_rolling = false, any_restitution = false, any_soft = false;

  explicit Impl(const WorldSettings& s)
      : settings(s), L(s.length_unit_m), M(s.mass_unit_kg), velocity_unit(s.length_unit_m) {
    install_contact_mixing();
    world.setGravity(btVector3(0, 0, btScalar(-s.gravity_m_per_s2 / L)));
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = s.iterations;
    info.m_splitImpulse = s.split_impulse ? 1 : 0;
    world.getDispatchInfo().m_deterministicOverlappingPairs = s.deterministic_pairs;
    // Bullet keeps the time a body must stay below its thresholds in a process-wide global.
    gDeactivationTime = btScalar(s.sleep_time_s);
  }

  ~Impl() {
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i) {
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
    }
    for (btRigidBody* b : bodies) delete b;
  }

  ContactData& make_contact_data(const ContactMaterial& m, double radius_internal) {
    ContactData d;
    d.friction = m.friction;
    d.rolling_friction = m.rolling_friction;
    d.restitution = m.restitution;
    d.radius = radius_internal;
    // Stiffness N/m = kg/s^2 and damping N s/m = kg/s: divide by the mass unit only.
    if (m.stiffness_n_per_m) d.stiffness = *m.stiffness_n_per_m / M;
    if (m.damping_n_s_per_m) d.damping = *m.damping_n_s_per_m / M;
    contact_data.push_back(d);
    return contact_data.back();
  }

  void apply_material(btCollisionObject* object, const ContactMaterial& m, ContactData& data) {
    object->setUserPointer(&data);
    // Bullet looks at these fields only to decide whether to build rows; our mixing
    // callbacks compute the values. Friction and restitution fields are informative.
    object->setFriction(btScalar(m.friction));
    object->setRestitution(btScalar(m.restitution));
    object->setRollingFriction(btScalar(m.rolling_friction * data.radius));
    object->setSpinningFriction(0);
    if (data.stiffness) {
      object->setContactStiffnessAndDamping(btScalar(*data.stiffness),
                                            btScalar(data.damping.value_or(0.0)));
    }
  }

  void add_static(btCollisionShape* shape, const ContactMaterial& m) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
    auto body = std::make_unique<btRigidBody>(info);
    apply_material(body.get(), m, make_contact_data(m, 0.0));
    world.addRigidBody(body.get());
    walls.push_back(std::move(body));
  }
};

World::World(const WorldSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
World::~World() = default;

void World::add_wall_planes(const std::vector<Plane>& walls, const ContactMaterial& material) {
  for (const Plane& p : walls) {
    // btStaticPlaneShape is solid on the side opposite its normal: exactly our inward walls.
    auto shape = std::make_unique<btStaticPlaneShape>(
        btVector3(btScalar(p.normal.x()), btScalar(p.normal.y()), btScalar(p.normal.z())),
        btScalar(p.offset_m / impl_->L));
    impl_->add_static(shape.get(), material);
    impl_->shapes.push_back(std::move(shape));
  }
}

void World::add_wall_mesh(const TriangleMesh& mesh, const ContactMaterial& material) {
  auto triangles = std::make_unique<btTriangleMesh>(/*32-bit indices*/ true, false);
  for (const auto& t : mesh.triangles) {
    triangles->addTriangle(to_bt(mesh.vertices_m[t[0]], impl_->L),
                           to_bt(mesh.vertices_m[t[1]], impl_->L),
                           to_bt(mesh.vertices_m[t[2]], impl_->L));
  }
  auto shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(), true);
  impl_->add_static(shape.get(), material);
  impl_->shapes.push_back(std::move(shape));
  impl_->triangle_meshes.push_back(std::move(triangles));
}

BodyId World::add_body(const BodySpec& spec) {
  Impl& w = *impl_;
  std::unique_ptr<btCollisionShape> shape;
  double radius_internal = 0.0;
  if (spec.shape == BodyShape::Sphere) {
    radius_internal = spec.radius_m / w.L;
    shape = std::make_unique<btSphereShape>(btScalar(radius_internal));
  } else {
    // btBoxShape keeps its outer half extents when the margin changes: the box is the
    // inner box grown by a sphere of radius `margin`, i.e. edges rounded by the margin.
    auto box = std::make_unique<btBoxShape>(to_bt(spec.half_extents_m, w.L));
    box->setMargin(btScalar(spec.rounding_m / w.L));
    radius_internal = spec.half_extents_m.minCoeff() / w.L;
    shape = std::move(box);
  }
  const btScalar mass = btScalar(spec.mass_kg / w.M);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(mass, inertia);

  btTransform pose;
  pose.setOrigin(to_bt(spec.position_m, w.L));
  pose.setRotation(btQuaternion(btScalar(spec.orientation.x()), btScalar(spec.orientation.y()),
                                btScalar(spec.orientation.z()), btScalar(spec.orientation.w())));
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = pose;
  info.m_linearSleepingThreshold = btScalar(w.settings.sleep_linear_m_per_s / w.velocity_unit);
  info.m_angularSleepingThreshold = btScalar(w.settings.sleep_angular_rad_per_s);
  auto* body = new btRigidBody(info);
  body->setLinearVelocity(to_bt(spec.velocity_m_per_s, w.velocity_unit));
  body->setAngularVelocity(to_bt(spec.angular_velocity_rad_per_s, 1.0));
  w.apply_material(body, spec.material, w.make_contact_data(spec.material, radius_internal));
  if (!w.settings.sleeping) body->setActivationState(DISABLE_DEACTIVATION);
  if (w.settings.ccd) {
    // Bullet sweeps a sphere of this radius when the body moves more than the threshold in
    // one step; slower bodies cost nothing extra.
    body->setCcdMotionThreshold(btScalar(0.5 * radius_internal));
    body->setCcdSweptSphereRadius(btScalar(0.9 * radius_internal));
  }
  w.world.addRigidBody(body);

  w.shapes.push_back(std::move(shape));
  w.bodies.push_back(body);
  w.specs.push_back(spec);
  w.frozen.push_back(false);
  w.any_friction |= spec.material.friction > 0;
  w.any_rolling |= spec.material.rolling_friction > 0;
  w.any_restitution |= spec.material.restitution > 0;
  w.any_soft |= spec.material.stiffness_n_per_m.has_value();
  return BodyId(w.bodies.size() - 1);
}

void World::step() {
  const double h = impl_->settings.timestep_s / impl_->settings.substeps;
  // maxSubSteps = 0: exactly one internal step of h per call, no interpolation, no
  // accumulator round-off that could occasionally add or drop a substep.
  for (int i = 0; i < impl_->settings.substeps; ++i) impl_->world.stepSimulation(btScalar(h), 0);
}

int World::body_count() const { return int(impl_->bodies.size()); }

BodyState World::state(BodyId id) const {
  const btRigidBody* b = impl_->bodies.at(id);
  const btTransform& t = b->getWorldTransform();
  const btQuaternion q = t.getRotation();
  BodyState s;
  s.position_m = from_bt(t.getOrigin(), impl_->L);
  s.orientation = Eigen::Quaterniond(double(q.w()), double(q.x()), double(q.y()), double(q.z()));
  s.velocity_m_per_s = from_bt(b->getLinearVelocity(), impl_->velocity_unit);
  s.angular_velocity_rad_per_s = from_bt(b->getAngularVelocity(), 1.0);
  s.awake = !impl_->frozen[size_t(id)] && b->isActive();
  return s;
}

const BodySpec& World::spec(BodyId id) const { return impl_->specs.at(id); }

int World::awake_count() const {
  int n = 0;
  for (size_t i = 0; i < impl_->bodies.size(); ++i) n += !impl_->frozen[i] && impl_->bodies[i]->isActive() ? 1 : 0;
  return n;
}

double World::kinetic_energy_j() const {
  double e = 0.0;  // internal units: M L^2 / s^2
  for (size_t i = 0; i < impl_->bodies.size(); ++i) {
    const btRigidBody* b = impl_->bodies[i];
    if (impl_->frozen[i] || !b->isActive()) continue;  // sleeping and frozen bodies do not move
    const btVector3 v = b->getLinearVelocity();
    const btVector3 w = b->getAngularVelocity();
    const btVector3 inv_inertia = b->getInvInertiaDiagLocal();
    const btVector3 w_local = w * b->getWorldTransform().getBasis();
    double rot = 0.0;
    for (int k = 0; k < 3; ++k) {
      if (inv_inertia[k] > 0) rot += double(w_local[k]) * double(w_local[k]) / double(inv_inertia[k]);
    }
    e += 0.5 * double(v.length2()) / double(b->getInvMass()) + 0.5 * rot;
  }
  return e * impl_->M * impl_->L * impl_->L;
}

double World::max_speed_m_per_s() const {
  double v2 = 0.0;
  for (size_t i = 0; i < impl_->bodies.size(); ++i) {
    const btRigidBody* b = impl_->bodies[i];
    if (!impl_->frozen[i] && b->isActive()) v2 = std::max(v2, double(b->getLinearVelocity().length2()));
  }
  return std::sqrt(v2) * impl_->velocity_unit;
}

void World::wake_all() {
  for (size_t i = 0; i < impl_->bodies.size(); ++i) {
    if (!impl_->frozen[i]) impl_->bodies[i]->activate(true);
  }
}

Eigen::Vector3d World::position_m(BodyId id) const {
  return from_bt(impl_->bodies[size_t(id)]->getWorldTransform().getOrigin(), impl_->L);
}

bool World::is_awake(BodyId id) const { return !impl_->frozen[size_t(id)] && impl_->bodies[size_t(id)]->isActive(); }

double World::speed2_m2_per_s2(BodyId id) const {
  if (impl_->frozen[size_t(id)]) return 0.0;
  return double(impl_->bodies[size_t(id)]->getLinearVelocity().length2()) * impl_->velocity_unit * impl_->velocity_unit;
}

void World::freeze(BodyId id) {
  Impl& w = *impl_;
  if (w.frozen[size_t(id)]) return;
  btRigidBody* b = w.bodies[size_t(id)];
  // Bullet files a body as static or dynamic when it is added, so remove and re-add it.
  w.world.removeRigidBody(b);
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->setMassProps(0, btVector3(0, 0, 0));
  b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  b->updateInertiaTensor();
  w.world.addRigidBody(b);
  w.frozen[size_t(id)] = true;
  ++w.frozen_count;
}

void World::thaw(BodyId id) {
  Impl& w = *impl_;
  if (!w.frozen[size_t(id)]) return;
  btRigidBody* b = w.bodies[size_t(id)];
  w.world.removeRigidBody(b);
  b->setCollisionFlags(b->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT);
  const btScalar mass = btScalar(w.specs[size_t(id)].mass_kg / w.M);
  btVector3 inertia(0, 0, 0);
  b->getCollisionShape()->calculateLocalInertia(mass, inertia);
  b->setMassProps(mass, inertia);
  b->updateInertiaTensor();
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  w.world.addRigidBody(b);
  b->activate(true);
  if (!w.settings.sleeping) b->setActivationState(DISABLE_DEACTIVATION);
  w.frozen[size_t(id)] = false;
  --w.frozen_count;
}

bool World::is_frozen(BodyId id) const { return impl_->frozen[size_t(id)]; }
int World::frozen_count() const { return impl_->frozen_count; }

const WorldSettings& World::settings() const { return impl_->settings; }
const SolverCounters& World::solver_counters() const { return impl_->solver.counters(); }

std::vector<std::string> World::active_effects() const {
  std::vector<std::string> effects;
  if (impl_->settings.gravity_m_per_s2 != 0.0) effects.push_back("gravity");
  if (impl_->any_friction) effects.push_back("friction");
  if (impl_->any_rolling) effects.push_back("rolling_friction");
  if (impl_->any_restitution) effects.push_back("restitution");
  if (impl_->any_soft) effects.push_back("soft_contact");
  return effects;
}

const char* World::bullet_precision() { return sizeof(btScalar) == 8 ? "double" : "float"; }
int World::bullet_version() { return btGetVersion(); }

}  // namespace packsim
