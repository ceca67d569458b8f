#include "hpomdp/systems/insertion/insertion_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLocalizationZ = -0.5;  // tip height in the localization plane (cm)

// One simulation of the scene: a Simulator on its own context, advanced a step at a time.
class SceneRun {
 public:
  explicit SceneRun(const InsertionScene& scene, std::unique_ptr<Context> context = nullptr)
      : scene_(scene), simulator_(scene, std::move(context)) {}

  void Place(const Eigen::Vector3d& tip) { scene_.SetGearPosition(&context(), tip); }
  // One step of the block under the commanded displacement u (cm).
  void Step(const Eigen::Vector3d& u) {
    scene_.motion_input().FixValue(&context(), Eigen::VectorXd(u));
    simulator_.AdvanceTo(context().get_time() + scene_.options().step_period);
  }
  Eigen::Vector3d pose() { return scene_.pose_output().Eval(context()); }
  InsertionContact contact() {
    return static_cast<InsertionContact>(std::lround(scene_.contact_output().Eval(context())(0)));
  }
  Eigen::Vector3d force() { return scene_.contact_output().Eval(context()).tail<3>(); }
  bool seated() { return scene_.seated_output().Eval(context())(0) == 1.0; }
  Context& context() { return simulator_.get_mutable_context(); }

 private:
  const InsertionScene& scene_;
  Simulator simulator_;
};

// The hand's stiffness m (2 pi f)^2 in N/cm: the normal force of a target u cm inside a wall.
double HandStiffnessNewtonPerCm(const InsertionSceneOptions& o) {
  const double omega = 2 * kPi * o.hand_frequency;
  return 0.01 * o.gear_mass * omega * omega;
}

TEST(InsertionSceneTest, GeometryPutsTheEdgesAtThePapersModeRegions) {
  const InsertionScene scene;
  // Gear half width 0.25: the axis touching the faces lies at x = 4.25 and y = -13.75.
  EXPECT_DOUBLE_EQ(scene.edge_x(), 4.5);
  EXPECT_DOUBLE_EQ(scene.edge_y(), -14.0);
  EXPECT_EQ(scene.internal_steps_per_update(), 500);
}

TEST(InsertionSceneTest, FreeMotionFollowsTheCommandedDisplacement) {
  const InsertionScene scene;
  SceneRun run(scene);
  Eigen::Vector3d expected(0.0, 0.0, kLocalizationZ);
  const Eigen::Vector3d u(0.6, -0.8, 0.1);
  for (int k = 0; k < 4; ++k) {
    run.Step(u);
    expected += u;  // the paper's free mode: x+ = x + u
    EXPECT_LT((run.pose() - expected).norm(), 1e-4) << "step " << k;
    EXPECT_EQ(run.contact(), InsertionContact::kFree);
    EXPECT_EQ(run.force().norm(), 0.0);
  }
}

// Pushed against the edge x = 4.5 at 45 degrees, the gear slides along it: its x stays at the
// wall (penetration < 1e-3 cm), the wall's normal force is the hand's spring k u_x, and the
// static friction keeps the slide within Coulomb's cone: |slide - u_y| <= mu u_x per step.
TEST(InsertionSceneTest, PushedAgainstAnEdgeTheGearSlidesAlongIt) {
  const InsertionScene scene;
  const InsertionSceneOptions& o = scene.options();
  SceneRun run(scene);
  run.Place(Eigen::Vector3d(3.5, 0.0, kLocalizationZ));
  const Eigen::Vector3d u(1.0, -1.0, 0.0);
  run.Step(u);
  for (int k = 0; k < 6; ++k) {
    const double y0 = run.pose().y();
    run.Step(u);
    const Eigen::Vector3d p = run.pose();
    const double penetration = p.x() + o.gear_half_width - scene.edge_x();
    EXPECT_LT(penetration, 1e-3) << "step " << k;
    EXPECT_GT(penetration, -1e-3) << "step " << k;  // still touching
    EXPECT_NEAR(p.z(), kLocalizationZ, 1e-6);
    const double slide = y0 - p.y();
    EXPECT_GE(slide, -u.y() - o.friction * u.x() - 1e-3) << "step " << k;
    EXPECT_LE(slide, -u.y() + o.friction * u.x() + 1e-3) << "step " << k;
    EXPECT_EQ(run.contact(), InsertionContact::kEdgeX);
    const Eigen::Vector3d f = run.force();
    EXPECT_NEAR(f.x(), -HandStiffnessNewtonPerCm(o) * u.x(), 1e-3 * std::abs(f.x()));
    EXPECT_LE(std::abs(f.y()), o.friction * std::abs(f.x()) * (1 + 1e-6));
  }
}

TEST(InsertionSceneTest, TheCommandAwayFromAnEdgeLeavesIt) {
  const InsertionScene scene;
  SceneRun run(scene);
  run.Place(Eigen::Vector3d(4.0, 0.0, kLocalizationZ));
  run.Step(Eigen::Vector3d(1.0, 0.0, 0.0));
  ASSERT_EQ(run.contact(), InsertionContact::kEdgeX);
  run.Step(Eigen::Vector3d(-1.0, 0.5, 0.0));
  EXPECT_EQ(run.contact(), InsertionContact::kFree);
  EXPECT_LT((run.pose() - Eigen::Vector3d(3.25, 0.5, kLocalizationZ)).norm(), 1e-3);
}

// A walk around the notch: every reported contact is checked against the paper's region of that
// mode (section 5.2), and each of the four modes is seen.
TEST(InsertionSceneTest, ContactNamesMatchWhereTheGearIs) {
  const InsertionScene scene;
  SceneRun run(scene);
  run.Place(Eigen::Vector3d(2.0, -10.0, kLocalizationZ));
  const std::vector<Eigen::Vector3d> moves = {
      {1.0, 0.0, 0.0},  {1.0, 0.0, 0.0},  {1.0, 0.0, 0.0},  {0.5, -1.0, 0.0},  {0.5, -1.0, 0.0},
      {0.5, -1.0, 0.0}, {0.5, -1.0, 0.0}, {0.5, -1.0, 0.0}, {-1.0, -0.5, 0.0}, {-1.0, -0.5, 0.0},
      {-1.0, 0.0, 0.0}, {0.0, 1.0, 0.0},  {0.0, 1.0, 0.0}};
  std::vector<int> seen(5, 0);
  for (const Eigen::Vector3d& u : moves) {
    run.Step(u);
    const Eigen::Vector3d p = run.pose();
    const InsertionContact c = run.contact();
    ++seen[static_cast<int>(c)];
    const bool x_band = p.x() >= 4.0 && p.x() <= 4.5;
    switch (c) {
      case InsertionContact::kEdgeX:
        EXPECT_TRUE(x_band && p.y() > -13.5) << p.transpose();
        break;
      case InsertionContact::kEdgeY:
        EXPECT_TRUE(p.x() < 4.0 && p.y() >= -14.0 && p.y() <= -13.0) << p.transpose();
        break;
      case InsertionContact::kCorner:
        EXPECT_TRUE(x_band && p.y() >= -14.0 && p.y() <= -13.5) << p.transpose();
        break;
      case InsertionContact::kFree:
        EXPECT_TRUE(p.x() < scene.edge_x() - 0.25 - 1e-3 || p.y() > scene.edge_y() + 0.25 + 1e-3)
            << p.transpose();
        break;
      case InsertionContact::kSurface:
        ADD_FAILURE() << "surface contact at " << p.transpose();
    }
  }
  for (int mode = 0; mode < 4; ++mode) {
    EXPECT_GT(seen[mode], 0) << InsertionContactName(static_cast<InsertionContact>(mode));
  }
}

// Moved down from 0.5 cm above the wing at 0.5 cm per step, the peg drops in when its axis is
// within the clearance of the hole's axis and stops on the wing's top face otherwise.
TEST(InsertionSceneTest, TheGearDropsIntoTheHoleOnlyWithinTheTolerance) {
  const InsertionScene scene;
  const InsertionSceneOptions& o = scene.options();
  Eigen::Vector3d force;
  auto insert = [&](double offset, Eigen::Vector3d* final_pose, InsertionContact* contact) {
    SceneRun run(scene);
    run.Place(Eigen::Vector3d(o.hole_center.x() + offset, o.hole_center.y(), 0.5));
    for (int k = 0; k < 5; ++k) run.Step(Eigen::Vector3d(0.0, 0.0, -0.5));
    *final_pose = run.pose();
    *contact = run.contact();
    force = run.force();
    return run.seated();
  };
  Eigen::Vector3d p;
  InsertionContact contact;
  EXPECT_TRUE(insert(0.0, &p, &contact));
  EXPECT_NEAR(p.z(), -o.wing_thickness, 1e-3);  // on the hole's floor
  EXPECT_EQ(contact, InsertionContact::kSurface);
  // The floor holds the hand's spring: the target is 0.5 cm below it.
  EXPECT_NEAR(force.z(), 0.5 * HandStiffnessNewtonPerCm(o), 1e-3);
  EXPECT_TRUE(insert(0.15, &p, &contact));  // inside the 0.2 cm tolerance
  EXPECT_FALSE(insert(1.0, &p, &contact));  // 1 cm off: on the top face
  EXPECT_NEAR(p.z(), 0.0, 1e-3);
  EXPECT_NEAR(p.x(), o.hole_center.x() + 1.0, 1e-3);
  EXPECT_EQ(contact, InsertionContact::kSurface);
  EXPECT_FALSE(insert(0.3, &p, &contact));  // the peg overlaps the rim by 0.1 cm
  EXPECT_GT(p.z(), -0.05);
}

// A walk that touches the edges and the corner, as bits.
std::vector<double> Walk(SceneRun* run, int first, int count) {
  std::vector<double> out;
  for (int k = first; k < first + count; ++k) {
    run->Step(Eigen::Vector3d(0.8 + 0.05 * (k % 3), -0.9 + 0.1 * (k % 2), 0.0));
    const Eigen::Vector3d p = run->pose();
    const Eigen::VectorXd c = run->contact() == InsertionContact::kFree
                                  ? Eigen::VectorXd::Zero(4)
                                  : Eigen::VectorXd(run->context().get_discrete_state(1));
    out.insert(out.end(), {p.x(), p.y(), p.z(), c(0), c(1), c(2), c(3)});
  }
  return out;
}

TEST(InsertionSceneTest, SameInputsSameBitsInAnyOrderAndOnAnyThread) {
  const InsertionScene scene;
  const Eigen::Vector3d start(1.0, -8.0, kLocalizationZ);
  SceneRun alone(scene);
  alone.Place(start);
  const std::vector<double> reference = Walk(&alone, 0, 12);
  std::vector<int> codes;
  for (size_t i = 3; i < reference.size(); i += 7) codes.push_back(static_cast<int>(reference[i]));
  // The walk meets the edge x = 4.5, slides down it into the corner.
  EXPECT_EQ(codes, std::vector<int>({0, 0, 0, 1, 1, 1, 3, 3, 3, 3, 3, 3}));

  // Two contexts of one block, stepped in interleaved order.
  SceneRun a(scene), b(scene);
  a.Place(start);
  b.Place(start);
  std::vector<double> ra, rb;
  for (int k = 0; k < 12; ++k) {
    for (double v : Walk(&a, k, 1)) ra.push_back(v);
    for (double v : Walk(&b, k, 1)) rb.push_back(v);
  }
  EXPECT_EQ(ra, reference);
  EXPECT_EQ(rb, reference);

  // A context cloned half way continues as the original did.
  SceneRun half(scene);
  half.Place(start);
  const std::vector<double> first = Walk(&half, 0, 6);
  SceneRun cloned(scene, half.context().Clone());
  std::vector<double> continued = first, from_clone = first;
  for (double v : Walk(&half, 6, 6)) continued.push_back(v);
  for (double v : Walk(&cloned, 6, 6)) from_clone.push_back(v);
  EXPECT_EQ(continued, reference);
  EXPECT_EQ(from_clone, reference);

  // Four threads, each with its own context of the one block.
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      SceneRun run(scene);
      run.Place(start);
      results[i] = Walk(&run, 0, 12);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
}

// With an offset, the update (and so the motion) happens at t = offset + k step_period.
TEST(InsertionSceneTest, TheOffsetDelaysTheUpdate) {
  InsertionSceneOptions o;
  o.offset = 0.2;
  const InsertionScene scene(o);
  Simulator simulator(scene);
  Context& context = simulator.get_mutable_context();
  scene.motion_input().FixValue(&context, Eigen::VectorXd(Eigen::Vector3d(0.5, 0.0, 0.0)));
  simulator.AdvanceTo(0.1);
  EXPECT_EQ(scene.pose_output().Eval(context)(0), o.initial_position.x());
  simulator.AdvanceTo(0.3);
  EXPECT_NEAR(scene.pose_output().Eval(context)(0), o.initial_position.x() + 0.5, 1e-4);
}

TEST(InsertionSceneTest, BadOptionsNameTheField) {
  auto message = [](InsertionSceneOptions o) {
    try {
      InsertionScene scene(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  InsertionSceneOptions o;
  o.internal_rate = 999.0;
  EXPECT_NE(message(o).find("internal_rate"), std::string::npos) << message(o);
  o = {};
  o.hole_center = Eigen::Vector2d(0.0, -14.2);
  EXPECT_NE(message(o).find("hole_center"), std::string::npos) << message(o);
  o = {};
  o.friction = -0.1;
  EXPECT_NE(message(o).find("friction"), std::string::npos) << message(o);
  o = {};
  o.initial_position = Eigen::Vector3d(6.0, 0.0, -0.5);
  EXPECT_NE(message(o).find("initial_position"), std::string::npos) << message(o);
  o = {};
  o.offset = -0.1;
  EXPECT_NE(message(o).find("offset"), std::string::npos) << message(o);
  const InsertionScene scene;
  SceneRun run(scene);
  EXPECT_NO_THROW(run.Place(Eigen::Vector3d(0.0, -18.0, -0.5)));  // in the hole
  EXPECT_THROW(run.Place(Eigen::Vector3d(0.0, -17.0, -0.5)), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
