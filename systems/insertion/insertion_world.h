#pragma once

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <vector>

namespace hpomdp {

/// What InsertionWorld builds: static wing boxes, one dynamic box (the gear), units cm, kg, s.
struct InsertionWorldDescription {
  /// The wing, as axis-aligned boxes (lower and upper corners, cm, wing frame).
  std::vector<Eigen::AlignedBox3d> wing_boxes;
  /// Half extents of the gear's box (cm), its mass (kg).
  Eigen::Vector3d gear_half_extents = Eigen::Vector3d::Constant(0.25);
  double gear_mass = 0.05;
  /// The Coulomb coefficient between gear and wing (Bullet multiplies the two bodies'
  /// coefficients; the gear's is 1, the wing's this one).
  double friction = 0.1;
  /// Bullet's fixed internal step (s) and gravity (cm/s^2).
  double internal_step = 1e-3;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -981.0);
};

/// The contact forces on the gear after the last internal step, as a wrist force sensor would
/// read them: the total (normal and friction) and the normal forces split by the direction in
/// which they push the gear (kg cm/s^2, wing frame).
struct InsertionContactForces {
  /// Directions: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z (the dominant axis of each point's normal).
  std::array<double, 6> normal_by_direction{};
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
};

/// Scratch of InsertionScene: one single-threaded btDiscreteDynamicsWorld holding the wing (a
/// static compound of boxes) and the gear (a dynamic box whose rotation is locked). It holds no
/// state of the simulation: Reset() rewrites the gear's pose and velocity and drops every cached
/// contact (the pair's collision algorithm and manifolds, warm-starting impulses included), so
/// what follows depends only on Reset()'s arguments and the forces given to Step().
///
/// Copying copies the description only: the copy builds its own world on first use, so two
/// copies (two contexts) never share Bullet objects. The Bullet world is built lazily, on the
/// first Reset().
class InsertionWorld {
 public:
  InsertionWorld();
  explicit InsertionWorld(InsertionWorldDescription description);
  InsertionWorld(const InsertionWorld& other);
  InsertionWorld& operator=(const InsertionWorld& other);
  ~InsertionWorld();

  const InsertionWorldDescription& description() const { return description_; }

  /// Puts the gear's centre of mass at `position` (cm) with velocity `velocity` (cm/s), no
  /// rotation, no accumulated force, no cached contacts.
  void Reset(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);
  /// One fixed internal step with `force` (kg cm/s^2) on the gear's centre, gravity besides.
  void Step(const Eigen::Vector3d& force);
  /// The gear's centre of mass (cm) and velocity (cm/s).
  void GetGear(Eigen::Vector3d* position, Eigen::Vector3d* velocity) const;
  /// The contact forces of the last step, read from Bullet's contact manifolds.
  void CalcContactForces(InsertionContactForces* forces) const;

 private:
  struct Bullet;

  InsertionWorldDescription description_;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace hpomdp
