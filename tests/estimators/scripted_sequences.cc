#include "tests/estimators/scripted_sequences.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace hpomdp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// x+ = x + u, z = x + w in n dimensions.
ModeSpec FreeMotionMode(std::string name, int n, double process_noise,
                        const Eigen::VectorXd& W_diagonal, std::optional<GuardSet> region) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  return ModeSpec::Affine(std::move(name), I, I, zero, I, zero, process_noise * I,
                          W_diagonal.asDiagonal(), std::move(region));
}

GuardSet Box2(double x_lo, double y_lo, double x_hi, double y_hi) {
  return GuardSet::Box(Eigen::Vector2d(x_lo, y_lo), Eigen::Vector2d(x_hi, y_hi));
}

// `count` copies of the control (ux, uy), appended.
void Repeat(double ux, double uy, int count, std::vector<Eigen::VectorXd>* controls) {
  for (int j = 0; j < count; ++j) controls->push_back(Eigen::Vector2d(ux, uy));
}
void Repeat(double u, int count, std::vector<Eigen::VectorXd>* controls) {
  for (int j = 0; j < count; ++j) controls->push_back(Eigen::VectorXd::Constant(1, u));
}

struct Leg {
  double ux, uy;
  int count;
};
std::vector<Eigen::VectorXd> Controls2(std::initializer_list<Leg> legs) {
  std::vector<Eigen::VectorXd> controls;
  for (const Leg& leg : legs) Repeat(leg.ux, leg.uy, leg.count, &controls);
  return controls;
}
std::vector<Eigen::VectorXd> Controls1(std::initializer_list<std::pair<double, int>> legs) {
  std::vector<Eigen::VectorXd> controls;
  for (const auto& [u, count] : legs) Repeat(u, count, &controls);
  return controls;
}

ScriptedSequence Walled(std::string name, std::vector<Eigen::VectorXd> controls,
                        double process_noise = 0.0) {
  const auto [lower, upper] = WalledDomain();
  return {std::move(name),
          MakeShippedWalledModel(process_noise),
          lower,
          upper,
          Eigen::Vector2d(5, 5),
          11.5 * Eigen::Matrix2d::Identity(),
          std::move(controls)};
}

ScriptedSequence OneDimensional(std::string name, std::vector<Eigen::VectorXd> controls) {
  return {std::move(name),
          MakeOneDimensionalWallModel(),
          Eigen::VectorXd::Constant(1, -2.0),
          Eigen::VectorXd::Constant(1, 15.0),
          Eigen::VectorXd::Constant(1, 5.0),
          Eigen::MatrixXd::Constant(1, 1, 11.5),
          std::move(controls)};
}

// The strip's start is narrow across the strip (sd 1), so that "approached, not entered" holds
// for most starts; along it, walled's 11.5.
ScriptedSequence Strip(std::string name, std::vector<Eigen::VectorXd> controls) {
  return {std::move(name),
          MakePreciseStripModel(),
          Eigen::Vector2d::Constant(-100),
          Eigen::Vector2d::Constant(100),
          Eigen::Vector2d(0, 0),
          Eigen::Vector2d(1.0, 11.5).asDiagonal(),
          std::move(controls)};
}

}  // namespace

HybridModel MakeShippedWalledModel(double process_noise) {
  std::vector<ModeSpec> modes;
  modes.push_back(FreeMotionMode("free", 2, process_noise, Eigen::Vector2d(15, 15), std::nullopt));
  modes.push_back(FreeMotionMode("wall_left", 2, process_noise, Eigen::Vector2d(0.01, 15),
                                 Box2(-kInf, -kInf, -1.9, kInf)));
  modes.push_back(FreeMotionMode("wall_bottom", 2, process_noise, Eigen::Vector2d(15, 0.01),
                                 Box2(-1.9, -kInf, kInf, -1.9)));
  modes.push_back(FreeMotionMode("goal", 2, process_noise, Eigen::Vector2d(15, 15),
                                 Box2(-0.2, -0.2, 0.2, 0.2)));
  return HybridModel(2, 2, 2, std::move(modes));
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> WalledDomain() {
  return {Eigen::Vector2d::Constant(-2.0), Eigen::Vector2d::Constant(15.0)};
}

HybridModel MakeOneDimensionalWallModel() {
  std::vector<ModeSpec> modes;
  modes.push_back(FreeMotionMode("free", 1, 0.0, Eigen::VectorXd::Constant(1, 15), std::nullopt));
  modes.push_back(FreeMotionMode(
      "contact", 1, 0.0, Eigen::VectorXd::Constant(1, 0.01),
      GuardSet::Box(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, -1.9))));
  return HybridModel(1, 1, 1, std::move(modes));
}

HybridModel MakePreciseStripModel() {
  std::vector<ModeSpec> modes;
  modes.push_back(FreeMotionMode("free", 2, 0.0, Eigen::Vector2d(15, 15), std::nullopt));
  modes.push_back(
      FreeMotionMode("strip", 2, 0.0, Eigen::Vector2d(0.01, 15), Box2(3.85, -kInf, 4.15, kInf)));
  return HybridModel(2, 2, 2, std::move(modes));
}

std::vector<ScriptedSequence> ScriptedSequences() {
  std::vector<ScriptedSequence> s;
  s.push_back(
      Walled("walled: free space out and back", Controls2({{0.3, 0.3, 10}, {-0.3, -0.3, 10}})));
  s.push_back(Walled("walled: push into the left wall hard, then slide down",
                     Controls2({{-1, 0, 12}, {-1, -0.5, 10}})));
  s.push_back(Walled("walled: push into the left wall gently, then slide down",
                     Controls2({{-1, 0, 5}, {-0.25, 0, 9}, {-0.25, -0.5, 8}})));
  s.push_back(Walled("walled: push into the bottom wall, then slide left",
                     Controls2({{0, -1, 12}, {-0.5, -1, 10}})));
  s.push_back(
      Walled("walled: drive into the corner and stop", Controls2({{-1, -1, 12}, {0, 0, 10}})));
  s.push_back(Walled("walled: stop just short of the left wall",
                     Controls2({{-1, 0, 10}, {0.5, 0, 3}, {-0.4, 0, 3}, {0, 0, 8}})));
  s.push_back(Walled("walled: push into the left wall, then leave it",
                     Controls2({{-1, 0, 10}, {1, 0.2, 10}})));
  s.push_back(OneDimensional("1-D: push into the wall hard", Controls1({{-1, 20}})));
  s.push_back(OneDimensional("1-D: push into the wall gently", Controls1({{-1, 5}, {-0.25, 17}})));
  s.push_back(
      OneDimensional("1-D: push into the wall, then leave it", Controls1({{-1, 12}, {1, 10}})));
  s.push_back(Strip("strip: approached, not entered", Controls2({{0.2, 0, 12}, {0, 0, 10}})));
  s.push_back(Strip("strip: entered and crossed", Controls2({{0.25, 0, 24}})));
  s.push_back(Walled("noisy walled: push into the left wall hard, then slide down",
                     Controls2({{-1, 0, 12}, {-1, -0.5, 10}}), 0.01));
  s.push_back(Walled("noisy walled: push into the bottom wall, then slide left",
                     Controls2({{0, -1, 12}, {-0.5, -1, 10}}), 0.01));
  return s;
}

ScriptedSequence FindScriptedSequence(const std::string& name) {
  std::string known;
  for (ScriptedSequence& sequence : ScriptedSequences()) {
    if (sequence.name == name) return std::move(sequence);
    known += "\n  " + sequence.name;
  }
  throw std::invalid_argument("no scripted sequence '" + name + "'; the sequences are:" + known);
}

}  // namespace hpomdp::testing
