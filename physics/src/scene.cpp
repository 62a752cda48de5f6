// Bullet implementation of rpb::physics::Scene. This is the only file that includes Bullet.
#include "rpb/physics/scene.h"

#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <btBulletDynamicsCommon.h>

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rpb::physics {
namespace {

// Collision groups. In the servo scene every tested pair involves the agent (docs/platform.md:
// filtering to the agent's pairs makes a tick about 40% cheaper than Bullet's default filtering);
// in the free scene balls also meet the floor, the solids and each other.
constexpr int kAgentGroup = 1;
constexpr int kSolidGroup = 2;
constexpr int kSensorGroup = 4;
constexpr int kFloorGroup = 8;
constexpr int kBallGroup = 16;

// User indices: a sensor's index (>= 0), or one of these; ball i is kFirstBallIndex - i.
constexpr int kSolidIndex = -1;
constexpr int kFloorIndex = -2;
constexpr int kFirstBallIndex = -16;

// Small pools: a scene holds a few dozen bodies, and rebuilding one (on a layout change) with
// Bullet's default 4096-entry pools costs about ten times more.
constexpr int kPoolSize = 256;

// The solver's convergence threshold on the squared change of its impulses, N^2 s^2.
constexpr double kResidual = 1e-12;

// Where a ball out of the simulation waits: far below the floor, each in its own place.
constexpr double kParkingDepth = -1000.0;

// A ball whose speed stays below these for Bullet's deactivation time (2 s) sleeps until
// something touches it: a resting body costs no solver work.
constexpr double kSleepLinear = 0.01;   // m/s
constexpr double kSleepAngular = 0.02;  // rad/s

btVector3 to_bt(Vec3 v) {
  return {static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z)};
}

Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform at(Vec3 v) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(to_bt(v));
  return t;
}

btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
  info.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
  return info;
}

// Bullet's damping multiplies the velocity by (1 - d)^h each tick of h seconds, before the
// tick's forces are added: d = 1 - e^{-k} decays it as e^{-kh}.
btScalar damping(double drag) { return static_cast<btScalar>(1 - std::exp(-drag)); }

// The factor a constant force is applied with so that a tick of h seconds under drag k ends at
// the closed-form velocity v0 e^{-kh} + (F / (m k)) (1 - e^{-kh}): Bullet adds F h / m after the
// damping, so F is scaled by (1 - e^{-kh}) / (kh) (1 without drag).
double force_scale(double drag, double h) {
  const double kh = drag * h;
  return kh > 0 ? -std::expm1(-kh) / kh : 1.0;
}

void apply_material(btRigidBody& body, const Material& m) {
  body.setFriction(static_cast<btScalar>(m.friction));
  body.setRollingFriction(static_cast<btScalar>(m.rolling_friction));
  body.setRestitution(static_cast<btScalar>(m.restitution));
}

void set_mass(btRigidBody& body, double mass) {
  btVector3 inertia(0, 0, 0);
  body.getCollisionShape()->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
  body.setMassProps(static_cast<btScalar>(mass), inertia);
  body.updateInertiaTensor();
}

// A dynamic body's pose and velocities.
BodyState state_of(const btRigidBody& body) {
  const btTransform& t = body.getWorldTransform();
  const btQuaternion q = t.getRotation();
  return {.position = from_bt(t.getOrigin()),
          .orientation = {q.w(), q.x(), q.y(), q.z()},
          .velocity = from_bt(body.getLinearVelocity()),
          .angular_velocity = from_bt(body.getAngularVelocity())};
}

// Puts a dynamic body at rest at `t` with no force and no memory of its motion.
void rest(btRigidBody& body, const btTransform& t) {
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
}

struct Ball {
  BallSettings settings;
  std::unique_ptr<btSphereShape> shape;
  std::unique_ptr<btRigidBody> body;
  Vec3 force;  // this tick's force, newtons
  bool present = false;
};

}  // namespace

// Members are declared in dependency order: the dynamics world is destroyed first (it cleans the
// proxies of the bodies, which must still exist), then the bodies, their shapes, and the
// machinery the world was built on.
struct Scene::Impl {
  explicit Impl(const SceneSettings& s)
      : settings(s),
        config(small_pools()),
        dispatcher(&config),
        agent_shape(static_cast<btScalar>(s.agent_radius)),
        sensor_shape(static_cast<btScalar>(s.sensor_radius)),
        world(&dispatcher, &broadphase, &solver, &config) {
    world.setForceUpdateAllAabbs(false);
    world.getDispatchInfo().m_deterministicOverlappingPairs = true;

    btVector3 inertia(0, 0, 0);
    agent_shape.calculateLocalInertia(static_cast<btScalar>(s.agent_mass), inertia);
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(s.agent_mass), nullptr, &agent_shape,
                                                  inertia);
    info.m_friction = 0;
    info.m_restitution = 0;
    info.m_linearDamping = 0;
    info.m_angularDamping = 0;
    agent = std::make_unique<btRigidBody>(info);
    agent->setActivationState(DISABLE_DEACTIVATION);
    agent->setUserIndex(kSolidIndex);
    agent->setWorldTransform(at({0, 0, s.agent_radius}));
    if (!s.free_agent) {
      world.setGravity(btVector3(0, 0, 0));
      agent->setLinearFactor(btVector3(1, 1, 0));
      agent->setAngularFactor(0);
      world.addRigidBody(agent.get(), kAgentGroup, kSolidGroup | kSensorGroup);
      return;
    }
    // Sphere against box in closed form (the closest point of the box) instead of Bullet's
    // default, the convex (GJK) search: the same rounded-box geometry, a fifth of the free
    // scene's time (docs/measurements.md, "Speed"). Bullet 3.24 ships it unregistered; the tests check
    // it at faces and edges (docs/platform.md).
    dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &sphere_box);
    box_sphere.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE, &box_sphere);
    // The free scene (docs/physics.md, "Force dynamics"): these three solver settings make the
    // rebound ratio equal the combined restitution at every speed and step (docs/platform.md).
    world.setGravity(btVector3(0, 0, static_cast<btScalar>(-s.gravity)));
    btContactSolverInfo& solver_info = world.getSolverInfo();
    solver_info.m_restitutionVelocityThreshold = 0;
    solver_info.m_splitImpulse = true;
    solver_info.m_splitImpulsePenetrationThreshold = static_cast<btScalar>(1e30);
    // The solver stops iterating once its impulses change by less than this (squared, N^2 s^2):
    // a lone body's contacts converge in one or two of the ten iterations.
    solver_info.m_leastSquaresResidualThreshold = static_cast<btScalar>(kResidual);
    agent->setContactProcessingThreshold(0);
    agent->setFlags(agent->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);  // a sphere has none
    agent->setFlags(agent->getFlags() | BT_DISABLE_WORLD_GRAVITY);                   // set_drag gives its own
    apply_material(*agent, s.agent_material);
    set_drag(*agent, s.agent_drag, false);
    set_continuous(s.continuous);
    world.addRigidBody(agent.get(), kAgentGroup, kSolidGroup | kFloorGroup | kBallGroup);
  }

  ~Impl() {
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i) {
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
    }
  }

  // What the agent touches: the penetrating contact points of the agent's current manifolds.
  Contacts agent_contacts() {
    Contacts contacts;
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* other;
      if (manifold->getBody0() == agent.get()) {
        other = manifold->getBody1();
      } else if (manifold->getBody1() == agent.get()) {
        other = manifold->getBody0();
      } else {
        continue;
      }
      const int index = other->getUserIndex();
      if (index == kFloorIndex) continue;
      bool touching = false;
      for (int p = 0; p < manifold->getNumContacts() && !touching; ++p)
        touching = manifold->getContactPoint(p).getDistance() < 0;
      if (!touching) continue;
      if (index >= 0) {
        contacts.sensors |= std::uint64_t{1} << index;
      } else if (index == kSolidIndex) {
        contacts.solid = true;
      } else {
        contacts.balls |= std::uint64_t{1} << (kFirstBallIndex - index);
      }
    }
    return contacts;
  }

  // Sets a free-scene body's drag rate (1/s): its damping, linear and with `spin` angular too, and
  // its gravity, which under drag takes the same correction as every constant force (force_scale),
  // so that a body on a slope also ends each free step at its closed-form velocity (docs/physics.md).
  // Bullet keeps gravity as a force (acceleration times mass): call after every change of mass.
  void set_drag(btRigidBody& body, double drag, bool spin) const {
    body.setDamping(damping(drag), spin ? damping(drag) : 0);
    const double scale = force_scale(drag, settings.tick_seconds);
    body.setGravity(btVector3(0, 0, static_cast<btScalar>(-settings.gravity * scale)));
  }

  // The agent's continuous collision detection: Bullet sweeps a sphere of 0.9 radii along a step
  // whose motion exceeds half a radius, and stops the agent at the first contact on the way.
  void set_continuous(bool on) {
    agent->setCcdMotionThreshold(on ? static_cast<btScalar>(settings.agent_radius / 2) : 0);
    agent->setCcdSweptSphereRadius(on ? static_cast<btScalar>(settings.agent_radius * 0.9) : 0);
  }

  // Drops every pair of `body`: its manifolds and their warm-start impulses.
  void forget_pairs(btRigidBody& body) {
    broadphase.getOverlappingPairCache()->cleanProxyFromPairs(body.getBroadphaseHandle(), &dispatcher);
    world.updateSingleAabb(&body);
  }

  void add_static(btCollisionShape& shape, const btTransform& t, const Material& material, int index,
                  int group, int mask) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &shape);
    info.m_friction = static_cast<btScalar>(material.friction);
    info.m_rollingFriction = static_cast<btScalar>(material.rolling_friction);
    info.m_restitution = static_cast<btScalar>(material.restitution);
    auto& body = solids.emplace_back(std::make_unique<btRigidBody>(info));
    body->setWorldTransform(t);
    body->setUserIndex(index);
    if (settings.free_agent) body->setContactProcessingThreshold(0);
    world.addRigidBody(body.get(), group, mask);
  }

  void apply_ball_settings(Ball& ball) {
    const BallSettings& b = ball.settings;
    set_mass(*ball.body, b.mass);
    apply_material(*ball.body, b.material);
    set_drag(*ball.body, b.drag, true);
  }

  SceneSettings settings;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSphereBoxCollisionAlgorithm::CreateFunc sphere_box;  // the free scene's sphere-box contacts
  btSphereBoxCollisionAlgorithm::CreateFunc box_sphere;  // and the same, box first
  btSequentialImpulseConstraintSolver solver;
  btSphereShape agent_shape;
  btSphereShape sensor_shape;
  Vec3 agent_force;  // this tick's thrust, newtons
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> meshes;
  std::vector<std::vector<btScalar>> mesh_vertices;
  std::vector<std::vector<int>> mesh_indices;
  std::unique_ptr<btRigidBody> agent;
  std::vector<std::unique_ptr<btRigidBody>> solids;
  std::vector<std::unique_ptr<btRigidBody>> sensors;
  std::vector<Ball> balls;
  btDiscreteDynamicsWorld world;
};

Scene::Scene(const SceneSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

void Scene::add_solid_box(Vec3 center, Vec3 half_extents, const Material& material) {
  Impl& s = *impl_;
  auto& shape = s.shapes.emplace_back(std::make_unique<btBoxShape>(to_bt(half_extents)));
  s.add_static(*shape, at(center), material, kSolidIndex, kSolidGroup, kAgentGroup | kBallGroup);
}

void Scene::add_floor_box(Vec3 center, Vec3 half_extents, const Material& material) {
  Impl& s = *impl_;
  assert(s.settings.free_agent);
  auto& shape = s.shapes.emplace_back(std::make_unique<btBoxShape>(to_bt(half_extents)));
  s.add_static(*shape, at(center), material, kFloorIndex, kFloorGroup, kAgentGroup | kBallGroup);
}

void Scene::add_floor_plane(double height, const Material& material) {
  Impl& s = *impl_;
  assert(s.settings.free_agent);
  auto& shape = s.shapes.emplace_back(
      std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), static_cast<btScalar>(height)));
  btTransform identity;
  identity.setIdentity();
  s.add_static(*shape, identity, material, kFloorIndex, kFloorGroup, kAgentGroup | kBallGroup);
}

void Scene::add_floor_mesh(std::span<const Vec3> vertices, std::span<const int> indices,
                           const Material& material) {
  Impl& s = *impl_;
  assert(s.settings.free_agent && indices.size() % 3 == 0);
  std::vector<btScalar>& v = s.mesh_vertices.emplace_back();
  for (const Vec3& p : vertices)
    v.insert(v.end(), {static_cast<btScalar>(p.x), static_cast<btScalar>(p.y), static_cast<btScalar>(p.z)});
  std::vector<int>& i = s.mesh_indices.emplace_back(indices.begin(), indices.end());
  auto& mesh = s.meshes.emplace_back(std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(i.size() / 3), i.data(), static_cast<int>(3 * sizeof(int)),
      static_cast<int>(vertices.size()), v.data(), static_cast<int>(3 * sizeof(btScalar))));
  auto& shape = s.shapes.emplace_back(std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true));
  btTransform identity;
  identity.setIdentity();
  s.add_static(*shape, identity, material, kFloorIndex, kFloorGroup, kAgentGroup | kBallGroup);
}

int Scene::add_sensor(Vec3 center, bool kinematic) {
  const int index = static_cast<int>(impl_->sensors.size());
  if (index >= kMaxSensors) throw std::length_error("a scene holds at most 64 sensors");
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &impl_->sensor_shape);
  auto& body = impl_->sensors.emplace_back(std::make_unique<btRigidBody>(info));
  int flags = body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE;
  if (kinematic) {
    flags |= btCollisionObject::CF_KINEMATIC_OBJECT;
    body->setActivationState(DISABLE_DEACTIVATION);
  }
  body->setCollisionFlags(flags);
  body->setWorldTransform(at(center));
  body->setUserIndex(index);
  impl_->world.addRigidBody(body.get(), kSensorGroup, kAgentGroup);
  return index;
}

void Scene::move_sensor(int sensor, Vec3 center) {
  assert(sensor >= 0 && sensor < static_cast<int>(impl_->sensors.size()));
  btRigidBody& body = *impl_->sensors[static_cast<std::size_t>(sensor)];
  assert(body.isKinematicObject());
  const btTransform t = at(center);
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
}

int Scene::add_ball(const BallSettings& settings) {
  Impl& s = *impl_;
  assert(s.settings.free_agent);
  const int index = static_cast<int>(s.balls.size());
  if (index >= kMaxBalls) throw std::length_error("a scene holds at most 64 balls");
  Ball& ball = s.balls.emplace_back();
  ball.settings = settings;
  ball.shape = std::make_unique<btSphereShape>(static_cast<btScalar>(settings.radius));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(settings.mass), nullptr,
                                                ball.shape.get());
  ball.body = std::make_unique<btRigidBody>(info);
  ball.body->setFlags(ball.body->getFlags() | BT_DISABLE_WORLD_GRAVITY);  // set_drag gives its own
  s.apply_ball_settings(ball);
  ball.body->setUserIndex(kFirstBallIndex - index);
  ball.body->setContactProcessingThreshold(0);
  ball.body->setFlags(ball.body->getFlags() &
                      ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);  // a sphere has none
  ball.body->setSleepingThresholds(static_cast<btScalar>(kSleepLinear), static_cast<btScalar>(kSleepAngular));
  ball.body->setWorldTransform(at({0, 0, kParkingDepth - 10.0 * index}));
  s.world.addRigidBody(ball.body.get(), kBallGroup, kAgentGroup | kSolidGroup | kFloorGroup | kBallGroup);
  ball.body->forceActivationState(DISABLE_SIMULATION);
  return index;
}

void Scene::place_ball(int index, Vec3 position, bool present) {
  Impl& s = *impl_;
  Ball& ball = s.balls.at(static_cast<std::size_t>(index));
  ball.present = present;
  ball.force = {};
  btRigidBody& body = *ball.body;
  rest(body, at(present ? position : Vec3{0, 0, kParkingDepth - 10.0 * index}));
  body.setDeactivationTime(0);
  body.forceActivationState(present ? ACTIVE_TAG : DISABLE_SIMULATION);
  s.forget_pairs(body);
  s.solver.reset();
}

void Scene::set_ball(int index, const BallSettings& settings) {
  Ball& ball = impl_->balls.at(static_cast<std::size_t>(index));
  assert(settings.radius == ball.settings.radius);
  ball.settings = settings;
  impl_->apply_ball_settings(ball);
}

void Scene::set_ball_horizontal_velocity(int index, double vx, double vy) {
  btRigidBody& body = *impl_->balls.at(static_cast<std::size_t>(index)).body;
  const btVector3 v = body.getLinearVelocity();
  body.setLinearVelocity(btVector3(static_cast<btScalar>(vx), static_cast<btScalar>(vy), v.z()));
  body.activate();
}

void Scene::set_ball_force(int index, Vec3 force) {
  impl_->balls.at(static_cast<std::size_t>(index)).force = force;
}

BodyState Scene::ball(int index) const {
  return state_of(*impl_->balls.at(static_cast<std::size_t>(index)).body);
}

Vec3 Scene::ball_position(int index) const {
  return from_bt(impl_->balls.at(static_cast<std::size_t>(index)).body->getWorldTransform().getOrigin());
}

void Scene::place_agent(Vec3 position) {
  Impl& s = *impl_;
  btRigidBody& agent = *s.agent;
  rest(agent, at({position.x, position.y, s.settings.free_agent ? position.z : s.settings.agent_radius}));
  s.agent_force = {};
  // In the servo scene every pair involves the agent: dropping its pairs drops every manifold and
  // warm-start impulse. In the free scene place_ball does the same for each ball.
  s.forget_pairs(agent);
  s.solver.reset();
}

void Scene::set_agent_velocity(Vec3 velocity) {
  impl_->agent->setLinearVelocity(
      to_bt({velocity.x, velocity.y, impl_->settings.free_agent ? velocity.z : 0}));
}

void Scene::set_agent_force(Vec3 force) { impl_->agent_force = force; }

void Scene::set_agent(double mass, const Material& material, double drag) {
  Impl& s = *impl_;
  assert(s.settings.free_agent);
  s.settings.agent_mass = mass;
  s.settings.agent_material = material;
  s.settings.agent_drag = drag;
  set_mass(*s.agent, mass);
  apply_material(*s.agent, material);
  s.set_drag(*s.agent, drag, false);
}

void Scene::set_agent_continuous(bool on) {
  assert(impl_->settings.free_agent);
  impl_->set_continuous(on);
}

Vec3 Scene::agent_position() const { return from_bt(impl_->agent->getWorldTransform().getOrigin()); }

BodyState Scene::agent() const { return state_of(*impl_->agent); }

Vec3 Scene::agent_velocity() const { return from_bt(impl_->agent->getLinearVelocity()); }

Contacts Scene::step() {
  Impl& s = *impl_;
  const double h = s.settings.tick_seconds;
  if (s.settings.free_agent) {
    // The step's forces, with the drag correction that set_drag gave gravity.
    const double agent_scale = force_scale(s.settings.agent_drag, h);
    const Vec3 f = s.agent_force;
    s.agent->applyCentralForce(to_bt({f.x * agent_scale, f.y * agent_scale, f.z * agent_scale}));
    s.agent_force = {};
    for (Ball& ball : s.balls) {
      if (!ball.present || ball.force == Vec3{}) continue;
      const double scale = force_scale(ball.settings.drag, h);
      ball.body->applyCentralForce(to_bt({ball.force.x * scale, ball.force.y * scale, ball.force.z * scale}));
      ball.body->activate();
      ball.force = {};
    }
  }
  const auto dt = static_cast<btScalar>(h);
  s.world.stepSimulation(dt, 0, dt);
  // Bullet detects contacts before it integrates, so these are the tick's starting poses.
  return s.agent_contacts();
}

Contacts Scene::touching() {
  impl_->world.performDiscreteCollisionDetection();
  return impl_->agent_contacts();
}

const SceneSettings& Scene::settings() const { return impl_->settings; }

}  // namespace rpb::physics
