#include "hpomdp/systems/insertion/insertion_world.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace hpomdp {
namespace {

btVector3 ToBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBullet(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z: the dominant axis of `n` and its sign.
int DominantDirection(const btVector3& n) {
  const int axis = n.absolute().maxAxis();
  return 2 * axis + (n[axis] < 0 ? 1 : 0);
}

}  // namespace

// Declared in construction order; destroyed in reverse, so the world goes first (it removes the
// bodies' broadphase proxies while the broadphase is alive), then bodies, shapes and the rest.
struct InsertionWorld::Bullet {
  explicit Bullet(const InsertionWorldDescription& d);

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::vector<std::unique_ptr<btBoxShape>> wing_parts;
  btCompoundShape wing_shape;
  btBoxShape gear_shape;
  std::unique_ptr<btRigidBody> wing;
  std::unique_ptr<btRigidBody> gear;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
};

InsertionWorld::Bullet::Bullet(const InsertionWorldDescription& d)
    : gear_shape(ToBullet(d.gear_half_extents)) {
  world.setGravity(ToBullet(d.gravity));
  for (const Eigen::AlignedBox3d& box : d.wing_boxes) {
    wing_parts.push_back(std::make_unique<btBoxShape>(ToBullet(0.5 * box.sizes())));
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(ToBullet(box.center()));
    wing_shape.addChildShape(pose, wing_parts.back().get());
  }
  wing = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &wing_shape));
  wing->setFriction(d.friction);
  wing->setRestitution(0.0);
  world.addRigidBody(wing.get());

  btVector3 inertia(0, 0, 0);
  gear_shape.calculateLocalInertia(d.gear_mass, inertia);
  gear = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(d.gear_mass, nullptr, &gear_shape, inertia));
  gear->setFriction(1.0);
  gear->setRestitution(0.0);
  gear->setAngularFactor(0.0);  // the hand holds the gear's orientation
  gear->setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(gear.get());
}

InsertionWorld::InsertionWorld() = default;
InsertionWorld::InsertionWorld(InsertionWorldDescription description)
    : description_(std::move(description)) {}
InsertionWorld::InsertionWorld(const InsertionWorld& other) : description_(other.description_) {}
InsertionWorld& InsertionWorld::operator=(const InsertionWorld& other) {
  if (this != &other) {
    description_ = other.description_;
    bullet_.reset();
  }
  return *this;
}
InsertionWorld::~InsertionWorld() = default;

void InsertionWorld::Reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  if (!bullet_) bullet_ = std::make_unique<Bullet>(description_);
  btRigidBody& gear = *bullet_->gear;
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(ToBullet(position));
  gear.setWorldTransform(pose);
  gear.setInterpolationWorldTransform(pose);
  gear.setLinearVelocity(ToBullet(velocity));
  gear.setInterpolationLinearVelocity(ToBullet(velocity));
  gear.setAngularVelocity(btVector3(0, 0, 0));
  gear.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  gear.clearForces();
  // Forget the contacts of the previous update: the collision algorithm of the (gear, wing)
  // pair, its child manifolds and their warm-starting impulses.
  bullet_->broadphase.getOverlappingPairCache()->cleanProxyFromPairs(gear.getBroadphaseHandle(),
                                                                     &bullet_->dispatcher);
  bullet_->world.updateSingleAabb(&gear);
  bullet_->solver.reset();
}

void InsertionWorld::Step(const Eigen::Vector3d& force) {
  bullet_->gear->applyCentralForce(ToBullet(force));
  // One fixed step of exactly internal_step: the world's time accumulator goes h -> 0.
  const double h = description_.internal_step;
  bullet_->world.stepSimulation(h, 1, h);
}

void InsertionWorld::GetGear(Eigen::Vector3d* position, Eigen::Vector3d* velocity) const {
  *position = FromBullet(bullet_->gear->getCenterOfMassPosition());
  *velocity = FromBullet(bullet_->gear->getLinearVelocity());
}

void InsertionWorld::CalcContactForces(InsertionContactForces* forces) const {
  forces->normal_by_direction.fill(0.0);
  forces->total.setZero();
  if (!bullet_) return;
  const double h = description_.internal_step;
  btCollisionDispatcher& dispatcher = bullet_->dispatcher;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(i);
    // m_normalWorldOnB points from body 1 to body 0; the impulses act on body 0 along it.
    double sign = 0.0;
    if (manifold->getBody0() == bullet_->gear.get()) sign = 1.0;
    if (manifold->getBody1() == bullet_->gear.get()) sign = -1.0;
    if (sign == 0.0) continue;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& point = manifold->getContactPoint(j);
      const btVector3 normal = sign * point.m_normalWorldOnB;
      const double normal_force = point.m_appliedImpulse / h;
      forces->normal_by_direction[DominantDirection(normal)] += normal_force;
      const btVector3 impulse =
          normal * point.m_appliedImpulse +
          sign * (point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                  point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2);
      forces->total += FromBullet(impulse) / h;
    }
  }
}

}  // namespace hpomdp
