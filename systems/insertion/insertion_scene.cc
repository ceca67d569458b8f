#include "hpomdp/systems/insertion/insertion_scene.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hpomdp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNewtonPerUnit = 0.01;  // Bullet's force unit here is kg cm/s^2
// The middle of the paper's mode regions (section 5.2): the edge along y is x in [4, 4.5], the
// edge along x is y in [-14, -13]; the corner x in [4, 4.5], y in [-14, -13.5].
constexpr double kEdgeXAxis = 4.25;
constexpr double kEdgeYAxis = -13.75;
constexpr double kHoleMargin = 1.0;  // the hole stays this far from the wing's edges (cm)

Eigen::AlignedBox3d Box(double x0, double x1, double y0, double y1, double z0, double z1) {
  return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
}

void RequirePositive(double value, const char* field) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("InsertionScene: options.") + field +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

void ValidateOptions(const InsertionSceneOptions& o) {
  RequirePositive(o.step_period, "step_period");
  RequirePositive(o.internal_rate, "internal_rate");
  if (!(o.offset >= 0) || !std::isfinite(o.offset)) {
    throw std::invalid_argument("InsertionScene: options.offset must be >= 0 and finite");
  }
  RequirePositive(o.gear_half_width, "gear_half_width");
  RequirePositive(o.gear_height, "gear_height");
  RequirePositive(o.gear_mass, "gear_mass");
  RequirePositive(o.wing_thickness, "wing_thickness");
  RequirePositive(o.hole_clearance, "hole_clearance");
  RequirePositive(o.hand_frequency, "hand_frequency");
  RequirePositive(o.hand_damping_ratio, "hand_damping_ratio");
  RequirePositive(o.contact_force_threshold, "contact_force_threshold");
  RequirePositive(o.seat_tolerance, "seat_tolerance");
  if (!(o.friction >= 0) || !std::isfinite(o.friction)) {
    throw std::invalid_argument("InsertionScene: options.friction must be >= 0 and finite");
  }
  if (!(o.ramp_fraction > 0 && o.ramp_fraction <= 1)) {
    throw std::invalid_argument("InsertionScene: options.ramp_fraction must be in (0, 1]");
  }
  const double steps = o.step_period * o.internal_rate;
  if (steps < 1 || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
    throw std::invalid_argument(
        "InsertionScene: options.step_period * options.internal_rate must be a whole number >= "
        "1 of internal steps, got " +
        std::to_string(steps));
  }
  if (!o.hole_center.allFinite() || !o.initial_position.allFinite()) {
    throw std::invalid_argument(
        "InsertionScene: options.hole_center and options.initial_position must be finite");
  }
  if (o.hand_frequency * 2 * kPi / o.internal_rate > 0.5) {
    throw std::invalid_argument(
        "InsertionScene: options.hand_frequency is too high for options.internal_rate (the "
        "explicit spring needs 2 pi f / rate <= 0.5)");
  }
}

// The L-shaped plate: arm A (x >= edge_x) and arm B (y <= edge_y) holding the hole, closed
// below by a floor; the notch x < edge_x, y > edge_y is free space.
std::vector<Eigen::AlignedBox3d> WingBoxes(const InsertionSceneOptions& o, double ex, double ey) {
  const double t = o.wing_thickness;
  const double bx0 = ex - 15.0, bx1 = ex + 6.0, by0 = ey - 12.0, by1 = ey;
  const double s = o.gear_half_width + o.hole_clearance;
  const double hx = o.hole_center.x(), hy = o.hole_center.y();
  if (hx - s < bx0 + kHoleMargin || hx + s > bx1 - kHoleMargin || hy - s < by0 + kHoleMargin ||
      hy + s > by1 - kHoleMargin) {
    std::ostringstream message;
    message << "InsertionScene: options.hole_center (" << hx << ", " << hy
            << ") must put the hole on the wing at least " << kHoleMargin
            << " cm from its edges: x in [" << bx0 + kHoleMargin + s << ", "
            << bx1 - kHoleMargin - s << "], y in [" << by0 + kHoleMargin + s << ", "
            << by1 - kHoleMargin - s << "]";
    throw std::invalid_argument(message.str());
  }
  return {Box(ex, bx1, ey, ey + 20.0, -t, 0.0),       // arm A, its face x = ex
          Box(bx0, hx - s, by0, by1, -t, 0.0),        // arm B, left of the hole
          Box(hx + s, bx1, by0, by1, -t, 0.0),        // right of the hole
          Box(hx - s, hx + s, hy + s, by1, -t, 0.0),  // between hole and edge y = ey
          Box(hx - s, hx + s, by0, hy - s, -t, 0.0),  // behind the hole
          Box(hx - s - 0.5, hx + s + 0.5, hy - s - 0.5, hy + s + 0.5, -t - 0.5, -t)};  // floor
}

}  // namespace

const char* InsertionContactName(InsertionContact contact) {
  switch (contact) {
    case InsertionContact::kFree:
      return "free";
    case InsertionContact::kEdgeX:
      return "edge_x";
    case InsertionContact::kEdgeY:
      return "edge_y";
    case InsertionContact::kCorner:
      return "corner";
    case InsertionContact::kSurface:
      return "surface";
  }
  return "unknown";
}

InsertionScene::InsertionScene(InsertionSceneOptions options) : options_(std::move(options)) {
  ValidateOptions(options_);
  edge_x_ = kEdgeXAxis + options_.gear_half_width;
  edge_y_ = kEdgeYAxis - options_.gear_half_width;
  num_internal_steps_ =
      static_cast<int>(std::lround(options_.step_period * options_.internal_rate));
  const double omega = 2 * kPi * options_.hand_frequency;
  stiffness_ = options_.gear_mass * omega * omega;
  damping_ = 2 * options_.hand_damping_ratio * options_.gear_mass * omega;

  world_.wing_boxes = WingBoxes(options_, edge_x_, edge_y_);
  world_.gear_half_extents = Eigen::Vector3d(options_.gear_half_width, options_.gear_half_width,
                                             0.5 * options_.gear_height);
  world_.gear_mass = options_.gear_mass;
  world_.friction = options_.friction;
  world_.internal_step = options_.step_period / num_internal_steps_;
  CheckClearOfWing(options_.initial_position, "options.initial_position");

  DeclareVectorInputPort("motion", 3);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(6);
  initial.head<3>() = options_.initial_position;
  DeclareDiscreteState(initial);
  DeclareDiscreteState(Eigen::VectorXd::Zero(4));
  world_index_ = DeclareCacheEntry(InsertionWorld(world_));
  DeclareVectorOutputPort("pose", 3, &InsertionScene::CalcPose, kDiscreteStateTicket);
  DeclareVectorOutputPort("contact", 4, &InsertionScene::CalcContact, kDiscreteStateTicket);
  DeclareVectorOutputPort("seated", 1, &InsertionScene::CalcSeated, kDiscreteStateTicket);
  DeclarePeriodicDiscreteUpdateEvent(options_.step_period, options_.offset,
                                     &InsertionScene::Update);
}

void InsertionScene::CheckClearOfWing(const Eigen::Vector3d& tip, const char* what) const {
  const double a = options_.gear_half_width;
  const Eigen::AlignedBox3d gear(tip - Eigen::Vector3d(a, a, 0.0),
                                 tip + Eigen::Vector3d(a, a, options_.gear_height));
  for (const Eigen::AlignedBox3d& box : world_.wing_boxes) {
    const Eigen::AlignedBox3d overlap = box.intersection(gear);
    if (!overlap.isEmpty() && overlap.volume() > 1e-12) {
      std::ostringstream message;
      message << "InsertionScene: " << what << " (" << tip.transpose()
              << ") puts the gear inside the wing";
      throw std::invalid_argument(message.str());
    }
  }
}

void InsertionScene::SetGearPosition(Context* context, const Eigen::Vector3d& tip) const {
  ValidateContext(*context);
  CheckClearOfWing(tip, "SetGearPosition: tip");
  Eigen::VectorXd& state = context->get_mutable_discrete_state(0);
  state.head<3>() = tip;
  state.tail<3>().setZero();
  context->get_mutable_discrete_state(1).setZero();
}

Eigen::Vector3d InsertionScene::HandForce(const Eigen::Vector3d& target,
                                          const Eigen::Vector3d& target_velocity,
                                          const Eigen::Vector3d& tip,
                                          const Eigen::Vector3d& velocity) const {
  // Impedance control with gravity compensation: k (target - x) + c (target' - x') - m g.
  return stiffness_ * (target - tip) + damping_ * (target_velocity - velocity) -
         options_.gear_mass * world_.gravity;
}

EventStatus InsertionScene::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& state = context.get_discrete_state(0);
  const Eigen::VectorXd& motion = motion_input().Eval(context);
  if (!motion.allFinite()) {
    throw std::invalid_argument("InsertionScene: input 'motion' is not finite");
  }
  const Eigen::Vector3d start = state.head<3>();
  const Eigen::Vector3d u = motion.head<3>();
  const Eigen::Vector3d com_offset(0.0, 0.0, 0.5 * options_.gear_height);
  InsertionWorld& world = get_mutable_cache_value<InsertionWorld>(context, world_index_);
  world.Reset(start + com_offset, state.tail<3>());

  // The target moves from the step's start pose by u over ramp_steps, then holds.
  const int n = num_internal_steps_;
  const int ramp_steps = std::max(1, static_cast<int>(std::lround(options_.ramp_fraction * n)));
  const Eigen::Vector3d ramp_velocity = u / (ramp_steps * world_.internal_step);
  Eigen::Vector3d com, velocity;
  for (int i = 0; i < n; ++i) {
    world.GetGear(&com, &velocity);
    if (i < ramp_steps) {
      const Eigen::Vector3d target = start + (static_cast<double>(i) / ramp_steps) * u;
      world.Step(HandForce(target, ramp_velocity, com - com_offset, velocity));
    } else {
      world.Step(HandForce(start + u, Eigen::Vector3d::Zero(), com - com_offset, velocity));
    }
  }
  world.GetGear(&com, &velocity);
  Eigen::VectorXd& next_state = next->get_mutable_value(0);
  next_state.head<3>() = com - com_offset;
  next_state.tail<3>() = velocity;

  InsertionContactForces forces;
  world.CalcContactForces(&forces);
  Eigen::VectorXd& contact = next->get_mutable_value(1);
  contact(0) = static_cast<double>(Classify(forces));
  contact.tail<3>() = kNewtonPerUnit * forces.total;
  return EventStatus::Succeeded();
}

InsertionContact InsertionScene::Classify(const InsertionContactForces& forces) const {
  const double threshold = options_.contact_force_threshold / kNewtonPerUnit;
  const auto& f = forces.normal_by_direction;  // 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z
  const bool edge_x = f[1] > threshold;        // the face x = edge_x pushes towards -x
  const bool edge_y = f[2] > threshold;        // the face y = edge_y pushes towards +y
  const bool other = f[0] > threshold || f[3] > threshold || f[4] > threshold || f[5] > threshold;
  if (other) return InsertionContact::kSurface;
  if (edge_x && edge_y) return InsertionContact::kCorner;
  if (edge_x) return InsertionContact::kEdgeX;
  if (edge_y) return InsertionContact::kEdgeY;
  return InsertionContact::kFree;
}

void InsertionScene::CalcPose(const Context& context, Eigen::VectorXd* pose) const {
  *pose = context.get_discrete_state(0).head<3>();
}

void InsertionScene::CalcContact(const Context& context, Eigen::VectorXd* contact) const {
  *contact = context.get_discrete_state(1);
}

void InsertionScene::CalcSeated(const Context& context, Eigen::VectorXd* seated) const {
  const Eigen::Vector3d tip = context.get_discrete_state(0).head<3>();
  const double s = options_.hole_clearance + 1e-9;
  const bool in_hole = std::abs(tip.x() - options_.hole_center.x()) <= s &&
                       std::abs(tip.y() - options_.hole_center.y()) <= s;
  const bool down = tip.z() <= -options_.wing_thickness + options_.seat_tolerance;
  (*seated)(0) = (in_hole && down) ? 1.0 : 0.0;
}

}  // namespace hpomdp
