// Bullet implementation of rpb::physics::Scene. This is the only file that includes Bullet.
#include "rpb/physics/scene.h"

#include <btBulletDynamicsCommon.h>

#include <cassert>
#include <stdexcept>
#include <vector>

namespace rpb::physics {
namespace {

// Collision groups: every tested pair involves the agent (docs/platform.md: filtering to the agent's
// pairs makes a tick about 40% cheaper than Bullet's default filtering).
constexpr int kAgentGroup = 1;
constexpr int kSolidGroup = 2;
constexpr int kSensorGroup = 4;
constexpr int kSolidIndex = -1;

// Small pools: a scene holds a few dozen bodies, and rebuilding one (on a layout change) with
// Bullet's default 4096-entry pools costs about ten times more.
constexpr int kPoolSize = 256;

btVector3 to_bt(Vec3 v) {
  return {static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z)};
}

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
    world.setGravity(btVector3(0, 0, 0));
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
    agent->setLinearFactor(btVector3(1, 1, 0));
    agent->setAngularFactor(0);
    agent->setActivationState(DISABLE_DEACTIVATION);
    agent->setUserIndex(kSolidIndex);
    agent->setWorldTransform(at({0, 0, s.agent_radius}));
    world.addRigidBody(agent.get(), kAgentGroup, kSolidGroup | kSensorGroup);
  }

  ~Impl() {
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i) {
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
    }
  }

  // Reads which sensors have a penetrating contact point with the agent in the current manifolds.
  std::uint64_t sensor_contacts() {
    std::uint64_t mask = 0;
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* other =
          manifold->getBody0() == agent.get() ? manifold->getBody1() : manifold->getBody0();
      const int index = other->getUserIndex();
      if (index < 0) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        if (manifold->getContactPoint(p).getDistance() < 0) {
          mask |= std::uint64_t{1} << index;
          break;
        }
      }
    }
    return mask;
  }

  SceneSettings settings;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btSphereShape agent_shape;
  btSphereShape sensor_shape;
  std::vector<std::unique_ptr<btBoxShape>> box_shapes;
  std::unique_ptr<btRigidBody> agent;
  std::vector<std::unique_ptr<btRigidBody>> solids;
  std::vector<std::unique_ptr<btRigidBody>> sensors;
  btDiscreteDynamicsWorld world;
};

Scene::Scene(const SceneSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

void Scene::add_solid_box(Vec3 center, Vec3 half_extents) {
  auto& shape = impl_->box_shapes.emplace_back(std::make_unique<btBoxShape>(to_bt(half_extents)));
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
  info.m_friction = 0;
  info.m_restitution = 0;
  auto& body = impl_->solids.emplace_back(std::make_unique<btRigidBody>(info));
  body->setWorldTransform(at(center));
  body->setUserIndex(kSolidIndex);
  impl_->world.addRigidBody(body.get(), kSolidGroup, kAgentGroup);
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

void Scene::place_agent(Vec3 position) {
  Impl& s = *impl_;
  btRigidBody& agent = *s.agent;
  const btTransform t = at({position.x, position.y, s.settings.agent_radius});
  agent.setWorldTransform(t);
  agent.setInterpolationWorldTransform(t);
  agent.setLinearVelocity(btVector3(0, 0, 0));
  agent.setAngularVelocity(btVector3(0, 0, 0));
  agent.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  agent.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  agent.clearForces();
  // Every pair involves the agent: dropping its pairs drops every manifold and warm-start impulse.
  s.broadphase.getOverlappingPairCache()->cleanProxyFromPairs(agent.getBroadphaseHandle(), &s.dispatcher);
  s.world.updateSingleAabb(&agent);
  s.solver.reset();
}

void Scene::set_agent_velocity(Vec3 velocity) {
  impl_->agent->setLinearVelocity(to_bt({velocity.x, velocity.y, 0}));
}

Vec3 Scene::agent_position() const {
  const btVector3& p = impl_->agent->getWorldTransform().getOrigin();
  return {p.x(), p.y(), p.z()};
}

std::uint64_t Scene::step() {
  const auto dt = static_cast<btScalar>(impl_->settings.tick_seconds);
  impl_->world.stepSimulation(dt, 0, dt);
  // Bullet detects contacts before it integrates, so these are the tick's starting poses.
  return impl_->sensor_contacts();
}

std::uint64_t Scene::touching() {
  impl_->world.performDiscreteCollisionDetection();
  return impl_->sensor_contacts();
}

const SceneSettings& Scene::settings() const { return impl_->settings; }

}  // namespace rpb::physics
