// A tiny out-of-tree user of hpomdp: a first-order lag x' = -x + u with a
// constant input, built into a diagram and simulated with CVODE. Exits 0 only
// when the simulated state matches the closed form 1 - exp(-t).
#include <cmath>
#include <cstdio>
#include <memory>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/simulator.h"

namespace {

class Lag final : public hpomdp::LeafSystem {
 public:
  Lag() {
    DeclareVectorInputPort("u", 1);
    DeclareContinuousState(Eigen::VectorXd::Zero(1));
  }

 private:
  void DoCalcTimeDerivatives(const hpomdp::Context& context, Eigen::VectorXd* xdot) const override {
    (*xdot)(0) = -context.get_continuous_state_vector()(0) + get_input_port().Eval(context)(0);
  }
};

class One final : public hpomdp::LeafSystem {
 public:
  One() { DeclareVectorOutputPort("y", 1, &One::Calc, hpomdp::kNothingTicket); }

 private:
  void Calc(const hpomdp::Context&, Eigen::VectorXd* y) const { (*y)(0) = 1.0; }
};

}  // namespace

int main() {
  hpomdp::DiagramBuilder builder;
  auto* one = builder.AddNamedSystem<One>("one");
  auto* lag = builder.AddNamedSystem<Lag>("lag");
  builder.Connect(*one, *lag);
  auto diagram = builder.Build("consumer");
  hpomdp::Simulator simulator(*diagram);
  simulator.AdvanceTo(2.0);
  const double x =
      diagram->GetSubsystemContext(*lag, simulator.get_context()).get_continuous_state_vector()(0);
  const double expected = 1.0 - std::exp(-2.0);
  std::printf("consumer: x(2) = %.12f, closed form %.12f\n", x, expected);
  return std::abs(x - expected) < 1e-7 ? 0 : 1;
}
