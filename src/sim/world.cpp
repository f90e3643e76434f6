#include "sim/world.h"

#include <cmath>
#include <deque>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "io/exact_text.h"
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

  SolverCounters counters;
  // Bullet's engine objects. They hold caches (contact manifolds with their warm-start
  // impulses, the pair cache, broadphase trees) that no body state shows; rebuild() replaces
  // them so that a world restored from saved state is the same world bit for bit.
  struct Engine {
    explicit Engine(SolverCounters& counters) : solver(counters) {}
    btDefaultCollisionConfiguration collision_config;
    btCollisionDispatcher dispatcher{&collision_config};
    btDbvtBroadphase broadphase;
    CountingSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  };
  std::unique_ptr<Engine> engine;
  btDiscreteDynamicsWorld* world = nullptr;  // engine->world

  // Owned Bullet objects. deque: stable addresses for the user pointers.
  std::deque<btDefaultMotionState> motion_states;
  std::deque<std::unique_ptr<btCollisionShape>> shapes;
  std::deque<std::unique_ptr<btRigidBody>> walls;
  btVector3 wall_offset{0, 0, 0}, wall_target{0, 0, 0};  // internal units
  bool walls_kinematic = false;  // moving_walls until make_walls_static
  std::deque<std::unique_ptr<btTriangleMesh>> triangle_meshes;
  std::deque<ContactData> contact_data;
  std::vector<btRigidBody*> bodies;  // dynamic bodies, index = BodyId
  std::vector<btCollisionShape*> body_shapes;  // index = BodyId
  std::vector<ContactData*> body_contact;      // index = BodyId
  std::vector<BodySpec> specs;
  std::vector<bool> frozen;
  std::vector<bool> retired;  // frozen and out of Bullet's world
  int frozen_count = 0, retired_count = 0;
  std::vector<BodyId> dynamic;         // bodies not frozen
  std::vector<int> dynamic_slot;       // index in `dynamic`, or -1 when frozen

  bool any_friction = false, any_rolling = false, any_restitution = false, any_soft = false;

  explicit Impl(const WorldSettings& s)
      : settings(s), L(s.length_unit_m), M(s.mass_unit_kg), velocity_unit(s.length_unit_m) {
    install_contact_mixing();
    // Bullet keeps the time a body must stay below its thresholds in a process-wide global.
    gDeactivationTime = btScalar(s.sleep_time_s);
    make_engine();
  }

  void make_engine() {
    engine.reset();  // the old engine's pools go before the new one's are allocated
    engine = std::make_unique<Engine>(counters);
    world = &engine->world;
    world->setGravity(btVector3(0, 0, btScalar(-settings.gravity_m_per_s2 / L)));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = settings.iterations;
    info.m_splitImpulse = settings.split_impulse ? 1 : 0;
    info.m_erp2 = btScalar(settings.contact_erp);
    info.m_globalCfm = btScalar(settings.contact_cfm);
    if (settings.restitution_threshold_m_per_s) {
      info.m_restitutionVelocityThreshold = btScalar(*settings.restitution_threshold_m_per_s / velocity_unit);
    }
    if (settings.friction == FrictionModel::Anchored) {
      info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING |
                           SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
    }
    world->getDispatchInfo().m_deterministicOverlappingPairs = settings.deterministic_pairs;
    // Bullet recomputes every object's bounding box each step unless told not to; static and
    // sleeping bodies do not move, and with thousands of frozen bodies that scan would be
    // most of a step. Bodies are only ever moved by the dynamics, so this is exact.
    world->setForceUpdateAllAabbs(false);
  }

  // A new Bullet body for `id` at `pose`, moving with `v` and `w` (internal units), frozen or
  // not; not yet in the world.
  btRigidBody* make_body(BodyId id, const btTransform& pose, const btVector3& v, const btVector3& w) {
    const BodySpec& spec = specs[size_t(id)];
    btCollisionShape* shape = body_shapes[size_t(id)];
    const btScalar mass = btScalar(spec.mass_kg / M);
    btVector3 inertia(0, 0, 0);
    shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform = pose;
    info.m_linearSleepingThreshold = btScalar(settings.sleep_linear_m_per_s / velocity_unit);
    info.m_angularSleepingThreshold = btScalar(settings.sleep_angular_rad_per_s);
    auto* body = new btRigidBody(info);
    body->setLinearVelocity(v);
    body->setAngularVelocity(w);
    apply_material(body, spec.material, *body_contact[size_t(id)]);
    if (!settings.sleeping) body->setActivationState(DISABLE_DEACTIVATION);
    if (settings.ccd) {
      // Bullet sweeps a sphere of this radius when the body moves more than the threshold in
      // one step; slower bodies cost nothing extra.
      const double radius = body_contact[size_t(id)]->radius;
      body->setCcdMotionThreshold(btScalar(0.5 * radius));
      body->setCcdSweptSphereRadius(btScalar(0.9 * radius));
    }
    return body;
  }

  // Frozen: a static collider (Bullet files a body as static or dynamic when it is added).
  static void make_static(btRigidBody* b) {
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->setAngularVelocity(btVector3(0, 0, 0));
    b->setMassProps(0, btVector3(0, 0, 0));
    b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    b->updateInertiaTensor();
  }

  void add_dynamic(BodyId id) {
    dynamic_slot[size_t(id)] = int(dynamic.size());
    dynamic.push_back(id);
  }

  void remove_dynamic(BodyId id) {
    // Swap with the last: O(1), and the order stays a function of the sequence of calls.
    const int slot = dynamic_slot[size_t(id)];
    const BodyId last = dynamic.back();
    dynamic[size_t(slot)] = last;
    dynamic_slot[size_t(last)] = slot;
    dynamic.pop_back();
    dynamic_slot[size_t(id)] = -1;
  }

  ~Impl() {
    remove_all();
    for (btRigidBody* b : bodies) delete b;
  }

  void remove_all() {
    for (int i = world->getNumCollisionObjects() - 1; i >= 0; --i) {
      world->removeCollisionObject(world->getCollisionObjectArray()[i]);
    }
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
    // Bullet solves a contact point from the moment it is found, up to the contact breaking
    // distance before touching ("speculative"); 0 solves touching points only.
    if (!settings.speculative_contacts) object->setContactProcessingThreshold(0);
    if (data.stiffness) {
      object->setContactStiffnessAndDamping(btScalar(*data.stiffness),
                                            btScalar(data.damping.value_or(0.0)));
    }
  }

  void add_static(btCollisionShape* shape, const ContactMaterial& m) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
    auto body = std::make_unique<btRigidBody>(info);
    if (settings.moving_walls) {
      walls_kinematic = true;
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body->setActivationState(DISABLE_DEACTIVATION);
    }
    apply_material(body.get(), m, make_contact_data(m, 0.0));
    world->addRigidBody(body.get());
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

namespace {

// A cube with edges and corners rounded by `rounding` (internal units), outer half extents
// `half`. btBoxShape cannot be it: its box-box contacts (btBoxBoxDetector) and its support
// points (box-plane contacts) are those of the sharp outer box whatever its margin, so a
// margin on a box rounds nothing (tests/sim/rounded_cube_test.cpp measured it). A convex hull
// of the inner box's 8 corners with the rounding as its margin is the inner box swept by a
// sphere, which is what GJK/EPA and the plane contacts then see. Without rounding the sharp
// btBoxShape (exact box-box manifolds) is used.
std::unique_ptr<btCollisionShape> make_cube_shape(const btVector3& half, btScalar rounding) {
  if (rounding <= 0) {
    auto box = std::make_unique<btBoxShape>(half);
    box->setMargin(0);
    return box;
  }
  auto hull = std::make_unique<btConvexHullShape>();
  const btVector3 inner = half - btVector3(rounding, rounding, rounding);
  for (int corner = 0; corner < 8; ++corner) {
    hull->addPoint(btVector3(corner & 1 ? inner.x() : -inner.x(), corner & 2 ? inner.y() : -inner.y(),
                             corner & 4 ? inner.z() : -inner.z()),
                   false);
  }
  hull->recalcLocalAabb();
  hull->setMargin(rounding);
  return hull;
}

}  // namespace

BodyId World::add_body(const BodySpec& spec) {
  Impl& w = *impl_;
  std::unique_ptr<btCollisionShape> shape;
  double radius_internal = 0.0;
  if (spec.shape == BodyShape::Sphere) {
    radius_internal = spec.radius_m / w.L;
    shape = std::make_unique<btSphereShape>(btScalar(radius_internal));
  } else {
    shape = make_cube_shape(to_bt(spec.half_extents_m, w.L), btScalar(spec.rounding_m / w.L));
    radius_internal = spec.half_extents_m.minCoeff() / w.L;
  }
  const BodyId id = BodyId(w.bodies.size());
  w.specs.push_back(spec);
  w.body_shapes.push_back(shape.get());
  w.body_contact.push_back(&w.make_contact_data(spec.material, radius_internal));
  w.shapes.push_back(std::move(shape));

  btTransform pose;
  pose.setOrigin(to_bt(spec.position_m, w.L));
  pose.setRotation(btQuaternion(btScalar(spec.orientation.x()), btScalar(spec.orientation.y()),
                                btScalar(spec.orientation.z()), btScalar(spec.orientation.w())));
  btRigidBody* body = w.make_body(id, pose, to_bt(spec.velocity_m_per_s, w.velocity_unit),
                                  to_bt(spec.angular_velocity_rad_per_s, 1.0));
  w.world->addRigidBody(body);

  w.bodies.push_back(body);
  w.frozen.push_back(false);
  w.retired.push_back(false);
  w.dynamic_slot.push_back(-1);
  w.add_dynamic(id);
  w.any_friction |= spec.material.friction > 0;
  w.any_rolling |= spec.material.rolling_friction > 0;
  w.any_restitution |= spec.material.restitution > 0;
  w.any_soft |= spec.material.stiffness_n_per_m.has_value();
  return id;
}

void World::step() {
  Impl& w = *impl_;
  const int n = w.settings.substeps;
  const double h = w.settings.timestep_s / n;
  const btVector3 from = w.wall_offset;
  for (int i = 0; i < n; ++i) {
    btVector3 next;
    if (w.walls_kinematic) {
      next = i + 1 == n ? w.wall_target : from + (w.wall_target - from) * btScalar(double(i + 1) / n);
      // Contacts are found with the walls where they are now, and the walls move with the
      // velocity that takes them to `next` in this substep: Bullet gives a kinematic body
      // the velocity (transform - previous transform) / h, so the previous one is put a
      // substep behind. Moving the walls to `next` before the step instead would make them
      // overlap the particles by v h, which Bullet's contact solver turns into extra velocity
      // (it launched a sphere 20 % faster than its floor: tests/sim/vibration_test.cpp).
      for (auto& wall : w.walls) {
        btTransform behind = wall->getWorldTransform();
        behind.setOrigin(w.wall_offset - (next - w.wall_offset));
        wall->setInterpolationWorldTransform(behind);
      }
    }
    // maxSubSteps = 0: exactly one internal step of h per call, no interpolation, no
    // accumulator round-off that could occasionally add or drop a substep.
    w.world->stepSimulation(btScalar(h), 0);
    if (w.walls_kinematic) {
      w.wall_offset = next;
      for (auto& wall : w.walls) {
        wall->getWorldTransform().setOrigin(next);
        wall->setInterpolationWorldTransform(wall->getWorldTransform());
      }
    }
  }
  w.counters.dynamic_body_steps += std::uint64_t(n) * w.dynamic.size();
}

void World::move_walls_to(const Eigen::Vector3d& offset_m) {
  if (!impl_->walls_kinematic) throw std::logic_error("World::move_walls_to without moving walls");
  impl_->wall_target = to_bt(offset_m, impl_->L);
}

void World::place_walls_at(const Eigen::Vector3d& offset_m) {
  Impl& w = *impl_;
  if (!w.settings.moving_walls) throw std::logic_error("World::place_walls_at without WorldSettings::moving_walls");
  w.wall_offset = w.wall_target = to_bt(offset_m, w.L);
  for (auto& wall : w.walls) {
    wall->getWorldTransform().setOrigin(w.wall_offset);
    wall->setInterpolationWorldTransform(wall->getWorldTransform());
    wall->setLinearVelocity(btVector3(0, 0, 0));
    wall->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  }
}

void World::make_walls_static() {
  Impl& w = *impl_;
  for (auto& wall : w.walls) {
    wall->setCollisionFlags(wall->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    wall->setLinearVelocity(btVector3(0, 0, 0));
    wall->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    wall->forceActivationState(ACTIVE_TAG);
  }
  w.walls_kinematic = false;
}

void World::allow_sleeping() { impl_->settings.sleeping = true; }

void World::start_sleeping() {
  allow_sleeping();
  for (BodyId id : impl_->dynamic) {
    btRigidBody* b = impl_->bodies[size_t(id)];
    b->forceActivationState(ACTIVE_TAG);
    b->setDeactivationTime(0);
  }
}

Eigen::Vector3d World::wall_offset_m() const {
  const btVector3& o = impl_->wall_offset;
  return Eigen::Vector3d(o.x(), o.y(), o.z()) * impl_->L;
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
  for (BodyId id : impl_->dynamic) n += impl_->bodies[size_t(id)]->isActive() ? 1 : 0;
  return n;
}

const std::vector<BodyId>& World::dynamic_bodies() const { return impl_->dynamic; }

double World::kinetic_energy_j() const {
  double e = 0.0;  // internal units: M L^2 / s^2
  for (BodyId id : impl_->dynamic) {
    const btRigidBody* b = impl_->bodies[size_t(id)];
    if (!b->isActive()) continue;  // sleeping and frozen bodies do not move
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
  for (BodyId id : impl_->dynamic) {
    const btRigidBody* b = impl_->bodies[size_t(id)];
    if (b->isActive()) v2 = std::max(v2, double(b->getLinearVelocity().length2()));
  }
  return std::sqrt(v2) * impl_->velocity_unit;
}

void World::wake_all() {
  for (BodyId id : impl_->dynamic) impl_->bodies[size_t(id)]->activate(true);
}

Eigen::Vector3d World::position_m(BodyId id) const {
  return from_bt(impl_->bodies[size_t(id)]->getWorldTransform().getOrigin(), impl_->L);
}

bool World::is_awake(BodyId id) const { return !impl_->frozen[size_t(id)] && impl_->bodies[size_t(id)]->isActive(); }

double World::speed2_m2_per_s2(BodyId id) const {
  if (impl_->frozen[size_t(id)]) return 0.0;
  return double(impl_->bodies[size_t(id)]->getLinearVelocity().length2()) * impl_->velocity_unit * impl_->velocity_unit;
}

double World::angular_speed2_rad2_per_s2(BodyId id) const {
  if (impl_->frozen[size_t(id)]) return 0.0;
  return double(impl_->bodies[size_t(id)]->getAngularVelocity().length2());
}

void World::kick(BodyId id, const Eigen::Vector3d& dv_m_per_s) {
  Impl& w = *impl_;
  if (w.frozen[size_t(id)]) throw std::logic_error("World::kick: body " + std::to_string(id) + " is frozen");
  btRigidBody* b = w.bodies[size_t(id)];
  b->setLinearVelocity(b->getLinearVelocity() + to_bt(dv_m_per_s, w.velocity_unit));
  b->activate(true);
}

void World::freeze(BodyId id) {
  Impl& w = *impl_;
  if (w.frozen[size_t(id)]) return;
  btRigidBody* b = w.bodies[size_t(id)];
  w.world->removeRigidBody(b);
  Impl::make_static(b);
  w.world->addRigidBody(b);
  w.frozen[size_t(id)] = true;
  ++w.frozen_count;
  w.remove_dynamic(id);
}

void World::thaw(BodyId id) {
  Impl& w = *impl_;
  if (!w.frozen[size_t(id)]) return;
  btRigidBody* old = w.bodies[size_t(id)];
  if (w.retired[size_t(id)]) {
    w.retired[size_t(id)] = false;
    --w.retired_count;
  } else {
    w.world->removeRigidBody(old);
  }
  // A fresh body at the same pose, at rest: exactly the state add_body would give it.
  btRigidBody* b = w.make_body(id, old->getWorldTransform(), btVector3(0, 0, 0), btVector3(0, 0, 0));
  delete old;
  w.bodies[size_t(id)] = b;
  w.world->addRigidBody(b);
  b->activate(true);
  if (!w.settings.sleeping) b->setActivationState(DISABLE_DEACTIVATION);
  w.frozen[size_t(id)] = false;
  --w.frozen_count;
  w.add_dynamic(id);
}

namespace {

void write_vector(ExactWriter& out, const Eigen::Vector3d& v) { out.real(v.x()).real(v.y()).real(v.z()); }
Eigen::Vector3d read_vector(ExactReader& in) {
  const double x = in.real(), y = in.real();
  return Eigen::Vector3d(x, y, in.real());
}
void write_bt(ExactWriter& out, const btVector3& v) { out.real(double(v.x())).real(double(v.y())).real(double(v.z())); }
btVector3 read_bt(ExactReader& in) {
  const btScalar x = btScalar(in.real()), y = btScalar(in.real());
  return btVector3(x, y, btScalar(in.real()));
}

void write_spec(ExactWriter& out, const BodySpec& b) {
  out.word(b.shape == BodyShape::Sphere ? "sphere" : "box").real(b.radius_m);
  write_vector(out, b.half_extents_m);
  out.real(b.rounding_m).real(b.mass_kg).integer(b.type);
  const ContactMaterial& m = b.material;
  out.real(m.friction).real(m.rolling_friction).real(m.restitution);
  out.real(m.stiffness_n_per_m.value_or(-1.0)).real(m.damping_n_s_per_m.value_or(-1.0));
  // The spec's pose and velocities are those at release (the state below is the current one).
  write_vector(out, b.position_m);
  out.real(b.orientation.w()).real(b.orientation.x()).real(b.orientation.y()).real(b.orientation.z());
  write_vector(out, b.velocity_m_per_s);
  write_vector(out, b.angular_velocity_rad_per_s);
}

BodySpec read_spec(ExactReader& in) {
  BodySpec b;
  const std::string shape = in.word();
  if (shape != "sphere" && shape != "box") throw std::runtime_error("checkpoint: unknown shape '" + shape + "'");
  b.shape = shape == "sphere" ? BodyShape::Sphere : BodyShape::Box;
  b.radius_m = in.real();
  b.half_extents_m = read_vector(in);
  b.rounding_m = in.real();
  b.mass_kg = in.real();
  b.type = int(in.integer());
  ContactMaterial& m = b.material;
  m.friction = in.real();
  m.rolling_friction = in.real();
  m.restitution = in.real();
  const double stiffness = in.real(), damping = in.real();
  if (stiffness >= 0) m.stiffness_n_per_m = stiffness;
  if (damping >= 0) m.damping_n_s_per_m = damping;
  b.position_m = read_vector(in);
  const double qw = in.real(), qx = in.real(), qy = in.real();
  b.orientation = Eigen::Quaterniond(qw, qx, qy, in.real());
  b.velocity_m_per_s = read_vector(in);
  b.angular_velocity_rad_per_s = read_vector(in);
  return b;
}

}  // namespace

std::string World::save_state() const {
  const Impl& w = *impl_;
  ExactWriter out;
  out.word("world").integer(body_count()).word(bullet_precision());
  out.integer(std::int64_t(w.counters.contact_rows)).integer(std::int64_t(w.counters.friction_rows));
  out.integer(std::int64_t(w.counters.rolling_friction_rows)).integer(std::int64_t(w.counters.solver_calls));
  out.integer(std::int64_t(w.counters.dynamic_body_steps));
  out.newline();
  for (BodyId id = 0; id < body_count(); ++id) {
    const btRigidBody* b = w.bodies[size_t(id)];
    out.word("body");
    write_spec(out, w.specs[size_t(id)]);
    out.integer(w.retired[size_t(id)] ? 2 : w.frozen[size_t(id)] ? 1 : 0).integer(b->getActivationState()).real(double(b->getDeactivationTime()));
    const btTransform& t = b->getWorldTransform();
    write_bt(out, t.getOrigin());
    // The rotation matrix itself: a quaternion round trip would not restore it bit for bit.
    for (int r = 0; r < 3; ++r) write_bt(out, t.getBasis()[r]);
    write_bt(out, b->getLinearVelocity());
    write_bt(out, b->getAngularVelocity());
    out.newline();
  }
  return out.str();
}

void World::restore_state(const std::string& state) {
  Impl& w = *impl_;
  ExactReader in(state);
  in.expect("world");
  const int n = int(in.integer());
  const std::string precision = in.word();
  if (precision != bullet_precision()) {
    throw std::runtime_error("checkpoint was written by the " + precision + " build; this is the " +
                             bullet_precision() + " build");
  }
  SolverCounters counters;
  counters.contact_rows = std::uint64_t(in.integer());
  counters.friction_rows = std::uint64_t(in.integer());
  counters.rolling_friction_rows = std::uint64_t(in.integer());
  counters.solver_calls = std::uint64_t(in.integer());
  counters.dynamic_body_steps = std::uint64_t(in.integer());
  const bool add_bodies = body_count() == 0;
  if (!add_bodies && n != body_count()) {
    throw std::runtime_error("checkpoint holds " + std::to_string(n) + " bodies, the world " +
                             std::to_string(body_count()));
  }
  struct Saved {
    bool frozen, retired;
    int activation;
    btScalar deactivation_time;
    btTransform pose;
    btVector3 v, omega;
  };
  std::vector<Saved> saved(static_cast<size_t>(n));
  for (int id = 0; id < n; ++id) {
    in.expect("body");
    const BodySpec spec = read_spec(in);
    if (add_bodies) add_body(spec);
    Saved& s = saved[size_t(id)];
    const std::int64_t kind = in.integer();  // 0 dynamic, 1 frozen, 2 retired
    s.frozen = kind != 0;
    s.retired = kind == 2;
    s.activation = int(in.integer());
    s.deactivation_time = btScalar(in.real());
    const btVector3 origin = read_bt(in);
    btMatrix3x3 basis;
    for (int r = 0; r < 3; ++r) basis[r] = read_bt(in);
    s.pose = btTransform(basis, origin);
    s.v = read_bt(in);
    s.omega = read_bt(in);
  }

  // A new engine, the walls in their order, then every body new, in id order.
  w.remove_all();
  w.make_engine();
  for (auto& wall : w.walls) w.world->addRigidBody(wall.get());
  w.dynamic.clear();
  w.frozen_count = w.retired_count = 0;
  for (BodyId id = 0; id < n; ++id) {
    const Saved& s = saved[size_t(id)];
    delete w.bodies[size_t(id)];
    btRigidBody* b = w.make_body(id, s.pose, s.v, s.omega);
    w.bodies[size_t(id)] = b;
    w.frozen[size_t(id)] = s.frozen;
    w.retired[size_t(id)] = s.retired;
    if (s.frozen) {
      Impl::make_static(b);
      if (s.retired) {
        ++w.retired_count;
      } else {
        w.world->addRigidBody(b);
      }
      ++w.frozen_count;
      w.dynamic_slot[size_t(id)] = -1;
    } else {
      w.world->addRigidBody(b);
      b->forceActivationState(s.activation);
      b->setDeactivationTime(s.deactivation_time);
      w.add_dynamic(id);
    }
  }
  w.counters = counters;
}

bool World::is_frozen(BodyId id) const { return impl_->frozen[size_t(id)]; }
int World::frozen_count() const { return impl_->frozen_count; }

void World::retire(BodyId id) {
  Impl& w = *impl_;
  if (!w.frozen[size_t(id)] || w.retired[size_t(id)]) return;
  w.world->removeRigidBody(w.bodies[size_t(id)]);
  w.retired[size_t(id)] = true;
  ++w.retired_count;
}

void World::recall(BodyId id) {
  Impl& w = *impl_;
  if (!w.retired[size_t(id)]) return;
  w.world->addRigidBody(w.bodies[size_t(id)]);
  w.retired[size_t(id)] = false;
  --w.retired_count;
}

bool World::is_retired(BodyId id) const { return impl_->retired[size_t(id)]; }
int World::retired_count() const { return impl_->retired_count; }

const WorldSettings& World::settings() const { return impl_->settings; }
const SolverCounters& World::solver_counters() const { return impl_->counters; }

std::vector<std::string> World::active_effects() const {
  std::vector<std::string> effects;
  if (impl_->settings.gravity_m_per_s2 != 0.0) effects.push_back("gravity");
  if (impl_->any_friction) effects.push_back("friction");
  if (impl_->any_rolling) effects.push_back("rolling_friction");
  if (impl_->any_restitution) effects.push_back("restitution");
  if (impl_->any_soft) effects.push_back("soft_contact");
  if (impl_->settings.moving_walls) effects.push_back("vibration");
  return effects;
}

const char* World::bullet_precision() { return sizeof(btScalar) == 8 ? "double" : "float"; }
int World::bullet_version() { return btGetVersion(); }

}  // namespace packsim
