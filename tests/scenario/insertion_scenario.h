#pragma once

// Domain II of the paper (section 5.2, appendix B.2) built in code: the reference that
// scenarios/insertion.yaml and scenarios/insertion-paper-noise.yaml are tested against
// (tests/experiments/compiled_scenarios_test.cc); the tool and MakeScenario read the files.
// docs/insertion.md has the choices.

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp::test {

namespace insertion_reference {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// The paper's observation noise (1 unit = 1 cm), N(0, 2 I).
inline constexpr double kObservationNoise = 2.0;
// The variance of a coordinate read across a touched edge: the wrist sensor says which edge
// pushes, and the edge's place on the wing is known (docs/insertion.md, "Observations").
inline constexpr double kContactNoise = 0.0025;
// The variance of a contact indicator (0 or 1): sigma 0.1, a misread needs 5 sigma.
inline constexpr double kIndicatorNoise = 0.01;

// The observation of a mode: z = (x, y, contact_x, contact_y) = C x + d, the position and the
// wrist sensor's two contact indicators (1 when the edge face x = 4.5, resp. y = -14, pushes);
// W: the paper's 2 I on the position, kContactNoise across a touched edge, kIndicatorNoise on
// the indicators.
inline ModeSpec Mode(const char* name, const Eigen::Matrix2d& B, bool touches_x, bool touches_y,
                     double process_noise, std::optional<GuardSet> region) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(4, 2);
  C.topRows<2>().setIdentity();
  const Eigen::Vector4d d(0.0, 0.0, touches_x ? 1.0 : 0.0, touches_y ? 1.0 : 0.0);
  const Eigen::Vector4d w(touches_x ? kContactNoise : kObservationNoise,
                          touches_y ? kContactNoise : kObservationNoise, kIndicatorNoise,
                          kIndicatorNoise);
  return ModeSpec::Affine(name, I, B, Eigen::Vector2d::Zero(), C, d, process_noise * I,
                          w.asDiagonal(), std::move(region));
}

// The paper's four modes (section 5.2): B removes the motion into a touched edge.
inline HybridModel FourModeModel(double process_noise) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d B_edge_x = Eigen::Vector2d(0, 1).asDiagonal();
  const Eigen::Matrix2d B_edge_y = Eigen::Vector2d(1, 0).asDiagonal();
  const GuardSet edge_x = GuardSet::Box(Eigen::Vector2d(4.0, -13.5), Eigen::Vector2d(4.5, kInf));
  const GuardSet edge_y = GuardSet::Box(Eigen::Vector2d(-kInf, -14.0), Eigen::Vector2d(4.0, -13.0));
  const GuardSet corner = GuardSet::Box(Eigen::Vector2d(4.0, -14.0), Eigen::Vector2d(4.5, -13.5));
  std::vector<ModeSpec> modes;
  modes.push_back(Mode("free", I, false, false, process_noise, std::nullopt));
  modes.push_back(Mode("edge_x", B_edge_x, true, false, process_noise, edge_x));
  modes.push_back(Mode("edge_y", B_edge_y, false, true, process_noise, edge_y));
  modes.push_back(Mode("corner", Eigen::Matrix2d::Zero(), true, true, process_noise, corner));
  return HybridModel(2, 2, 4, std::move(modes));
}

// The estimator's model: every mode moving freely (B = I). The paper's edge modes remove the
// motion across the edge, which is wrong when the command pulls away from it; the estimator instead
// lets the motion happen and learns the edge from the contact indicators and the domain's limits
// (docs/insertion.md, "Estimator").
inline HybridModel FreeMotion(const HybridModel& model) {
  std::vector<ModeSpec> modes;
  for (int q = 0; q < model.num_modes(); ++q) {
    ModeSpec mode = model.mode(q);
    std::get<AffineDynamics>(mode.dynamics).B =
        Eigen::MatrixXd::Identity(model.num_states(), model.num_inputs());
    modes.push_back(std::move(mode));
  }
  return HybridModel(model.num_states(), model.num_inputs(), model.num_outputs(), std::move(modes));
}

}  // namespace insertion_reference

/// Domain II of the paper built in code, as it was before scenarios/insertion.yaml: process noise
/// N(0, process_noise I) (the paper's 1 is `insertion-paper-noise`).
inline Scenario MakeInsertionScenario(double process_noise = 0.01) {
  using namespace insertion_reference;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const InsertionScene geometry;  // the default scene: where its edges and hole are
  const bool paper_noise = process_noise == 1.0;
  Scenario s{.name = paper_noise ? "insertion-paper-noise" : "insertion",
             .description =
                 "Domain II of Jain & Niekum (2018): a landing gear localized against the "
                 "edges of a wing, then inserted into its hole; Bullet simulates the contact" +
                 std::string(paper_noise ? "; the paper's process noise N(0, I)" : ""),
             .model = FourModeModel(process_noise),
             .plant_model = FourModeModel(process_noise),
             .estimator_model = FreeMotion(FourModeModel(process_noise)),
             .plant = {"insertion", InsertionTask{}}};
  // The gear's axis cannot pass the edge faces: x <= 4.25, y >= -13.75 (docs/insertion.md).
  s.domain_lower = Eigen::Vector2d(-10.0, geometry.edge_y() + geometry.options().gear_half_width);
  s.domain_upper = Eigen::Vector2d(geometry.edge_x() - geometry.options().gear_half_width, 6.0);
  s.belief_mean = Eigen::Vector2d(0.0, -4.0);
  s.belief_covariance = kObservationNoise * I;
  s.true_start = Eigen::Vector2d(1.0, -5.0);
  // Localize at the corner: the axis touching both edge faces.
  s.goal = Eigen::Vector2d(s.domain_upper(0), s.domain_lower(1));
  s.planner.Q = 0.5 * I;
  s.planner.R = 0.1 * I;
  s.planner.Q_T = Eigen::MatrixXd::Constant(1, 1, 5000);
  s.planner.horizon = 12;
  s.planner.num_segments = 4;
  s.planner.u_lower = Eigen::Vector2d::Constant(-2.0);
  s.planner.u_upper = Eigen::Vector2d::Constant(2.0);
  s.replan_threshold = 1.0;
  s.goal_radius = 0.2;
  // The insertion's tolerance as a standard deviation: sigma <= 0.1 cm, half the clearance.
  s.max_covariance = 0.01;
  s.goal_tolerance = geometry.options().hole_clearance;
  s.max_steps = 60;
  s.hierarchical.goal_mode = "corner";
  s.hierarchical.leg_horizon = 6;
  s.hierarchical.leg_segments = 2;
  s.hierarchical.goals.confidence_covariance = s.max_covariance * I;
  s.hierarchical.goals.tie_break_point = s.goal;
  return s;
}

}  // namespace hpomdp::test
