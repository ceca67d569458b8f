#pragma once

#include <Eigen/Dense>
#include <vector>

#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/insertion/insertion_world.h"

namespace hpomdp {

/// What the gear touches, as the wrist force sensor reports it (from the directions of the
/// contact forces of Bullet's manifold). The first four are the paper's four modes (Domain II).
enum class InsertionContact {
  kFree = 0,     ///< no contact force
  kEdgeX = 1,    ///< only the edge face x = edge_x() pushes (towards -x): x in [4, 4.5], y > -13.5
  kEdgeY = 2,    ///< only the edge face y = edge_y() pushes (towards +y): x < 4, y in [-14, -13]
  kCorner = 3,   ///< both edge faces push: x in [4, 4.5], y in [-14, -13.5]
  kSurface = 4,  ///< anything else: the wing's top face, the hole's walls or floor
};

/// The name of `contact` ("free", "edge_x", "edge_y", "corner", "surface").
const char* InsertionContactName(InsertionContact contact);

/// Options of InsertionScene. Lengths in cm, masses in kg, times in s (docs/insertion.md).
struct InsertionSceneOptions {
  /// The paper's step (the period of the block's update) and Bullet's fixed internal rate (Hz);
  /// step_period * internal_rate must be a whole number of internal steps.
  double step_period = 0.5;
  double internal_rate = 1000.0;
  /// The updates run at t = offset + k step_period (a closed loop orders its blocks this way).
  double offset = 0.0;
  /// The gear: a square peg of this half width and height, and its mass.
  double gear_half_width = 0.25;
  double gear_height = 2.0;
  double gear_mass = 0.05;
  /// The wing plate's thickness; its top face is z = 0.
  double wing_thickness = 1.0;
  /// The hole: centre (x, y) on the wing, clearance on each side of the peg (the paper's
  /// tolerance), its depth being the plate's thickness (a floor closes it).
  Eigen::Vector2d hole_center = Eigen::Vector2d(0.0, -18.0);
  double hole_clearance = 0.2;
  /// Coulomb friction between gear and wing.
  double friction = 0.1;
  /// The compliant hand: natural frequency (Hz) and damping ratio of the spring-damper that
  /// pulls the gear to the hand's target, and the fraction of a step over which the target
  /// moves (then it holds).
  double hand_frequency = 8.0;
  double hand_damping_ratio = 1.0;
  double ramp_fraction = 0.5;
  /// Contact forces below this (N) are not reported; the gear counts as seated when its tip is
  /// within seat_tolerance (cm) of the hole's floor.
  double contact_force_threshold = 0.01;
  double seat_tolerance = 0.1;
  /// The gear's tip (centre of its bottom face) at the start: in the localization plane.
  Eigen::Vector3d initial_position = Eigen::Vector3d(0.0, 0.0, -0.5);
};

/// The insertion scene of the paper's Domain II (section 5.2): a landing gear held by a
/// compliant hand, moved against a wing and into a hole in it, simulated by Bullet.
///
/// Wing frame: x, y in the wing's plane, z up, the top face at z = 0. The wing is an L-shaped
/// plate whose two inner edges are the faces x = edge_x() and y = edge_y(), placed so that the
/// gear's axis touching them lies in the middle of the paper's mode regions (x = 4.25, y =
/// -13.75), with a hole at hole_center away from the edges.
///
/// Input `motion` (3): the displacement (dx, dy, dz) of the hand's target over the next step,
/// from the gear's pose at the step's start. Outputs: `pose` (3), the tip's position; `contact`
/// (4), [InsertionContact code, fx, fy, fz] with the contact force on the gear in N; `seated`
/// (1), 1 when the tip is within seat_tolerance of the hole's floor, else 0.
///
/// State, all in the Context: discrete group 0 = [tip position (3), velocity (3)], group 1 =
/// the contact output of the last step. Each periodic update resets a per-context Bullet world
/// (cache entry; see InsertionWorld) from group 0, runs step_period * internal_rate fixed
/// internal steps and reads the gear and its contacts back, so the update is a pure function of
/// the state and the input: one block serves many contexts, on several threads, and the same
/// inputs give the same outputs bit for bit.
class InsertionScene final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field of a bad option.
  explicit InsertionScene(InsertionSceneOptions options = {});

  const InputPort& motion_input() const { return get_input_port(0); }
  const OutputPort& pose_output() const { return get_output_port(0); }
  const OutputPort& contact_output() const { return get_output_port(1); }
  const OutputPort& seated_output() const { return get_output_port(2); }
  const InsertionSceneOptions& options() const { return options_; }

  /// The wing's edge faces: x = edge_x() (for y >= edge_y()) and y = edge_y() (for x <=
  /// edge_x()), cm.
  double edge_x() const { return edge_x_; }
  double edge_y() const { return edge_y_; }
  /// The wing as boxes (cm), as given to Bullet.
  const std::vector<Eigen::AlignedBox3d>& wing_boxes() const { return world_.wing_boxes; }
  /// Everything the per-context Bullet world is built from.
  const InsertionWorldDescription& world_description() const { return world_; }
  /// Bullet internal steps per update.
  int internal_steps_per_update() const { return num_internal_steps_; }

  /// Puts the gear's tip at `tip` (cm) at rest, contact kFree; throws std::invalid_argument if
  /// the gear would overlap the wing.
  void SetGearPosition(Context* context, const Eigen::Vector3d& tip) const;

 private:
  EventStatus Update(const Context& context, DiscreteValues* next) const;
  Eigen::Vector3d HandForce(const Eigen::Vector3d& target, const Eigen::Vector3d& target_velocity,
                            const Eigen::Vector3d& tip, const Eigen::Vector3d& velocity) const;
  InsertionContact Classify(const InsertionContactForces& forces) const;
  void CheckClearOfWing(const Eigen::Vector3d& tip, const char* what) const;
  void CalcPose(const Context& context, Eigen::VectorXd* pose) const;
  void CalcContact(const Context& context, Eigen::VectorXd* contact) const;
  void CalcSeated(const Context& context, Eigen::VectorXd* seated) const;

  InsertionSceneOptions options_;
  double edge_x_ = 0.0;
  double edge_y_ = 0.0;
  int num_internal_steps_ = 0;
  double stiffness_ = 0.0;  // kg/s^2
  double damping_ = 0.0;    // kg/s
  InsertionWorldDescription world_;
  int world_index_ = 0;  // per-context scratch: the Bullet world
};

}  // namespace hpomdp
