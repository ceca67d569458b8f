#include "hpomdp/systems/hybrid/hybrid_model.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

// Expects `f` to throw std::invalid_argument whose message contains every fragment.
template <class F>
void ExpectInvalid(F f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    for (const auto& s : fragments) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos)
          << "message '" << e.what() << "' lacks '" << s << "'";
    }
  }
}

ModeSpec FreeMode(const std::string& name, std::optional<GuardSet> region = std::nullopt) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  return ModeSpec::Affine(name, I, I, Eigen::Vector2d::Zero(), I, Eigen::Vector2d::Zero(),
                          Eigen::Matrix2d::Zero(), I, std::move(region));
}

TEST(HybridModel, WalledDomainGraph) {
  const HybridModel m = testing::MakeWalledModel();
  EXPECT_EQ(m.num_modes(), 4);
  EXPECT_EQ(m.num_states(), 2);
  const int f = m.FindMode("free"), l = m.FindMode("wall_left"), b = m.FindMode("wall_bottom"),
            g = m.FindMode("goal");
  EXPECT_EQ(m.default_mode(), f);
  for (int q = 0; q < 4; ++q) {
    EXPECT_TRUE(m.HasEdge(q, q));
    EXPECT_TRUE(m.HasEdge(f, q));
    EXPECT_TRUE(m.HasEdge(q, f));
  }
  EXPECT_TRUE(m.HasEdge(l, b));
  EXPECT_TRUE(m.HasEdge(b, l));
  EXPECT_FALSE(m.HasEdge(l, g));
  EXPECT_FALSE(m.HasEdge(g, l));
  EXPECT_FALSE(m.HasEdge(b, g));
  EXPECT_FALSE(m.HasEdge(g, b));
  EXPECT_EQ(m.edges().size(), 16u - 4u);
  EXPECT_EQ(m.ActiveMode(Eigen::Vector2d(-2, 5)), l);
  EXPECT_EQ(m.ActiveMode(Eigen::Vector2d(-2, -2)), l);  // corner: first declared region wins
  EXPECT_EQ(m.ActiveMode(Eigen::Vector2d(3, -2)), b);
  EXPECT_EQ(m.ActiveMode(Eigen::Vector2d(0.1, -0.1)), g);
  EXPECT_EQ(m.ActiveMode(Eigen::Vector2d(5, 5)), f);
  EXPECT_TRUE(m.all_affine());
  ExpectInvalid([&] { m.FindMode("wall_top"); }, {"unknown mode 'wall_top'", "'wall_left'"});

  HybridModel edited = m;
  edited.SetEdge(l, g, true);
  edited.SetEdge(f, g, false);
  EXPECT_TRUE(edited.HasEdge(l, g));
  EXPECT_FALSE(edited.HasEdge(f, g));
  EXPECT_TRUE(m.HasEdge(f, g));  // value semantics
  ExpectInvalid([&] { edited.SetEdge(g, g, false); }, {"self-loop", "'goal'"});
}

TEST(HybridModel, AffineEvaluation) {
  const HybridModel m = testing::MakeWalledModel();
  const int l = m.FindMode("wall_left");
  Eigen::VectorXd x_next, z;
  m.CalcDynamics(l, Eigen::Vector2d(-2, 3), Eigen::Vector2d(-1, -0.5), &x_next);
  EXPECT_TRUE(x_next.isApprox(Eigen::Vector2d(-2, 2.5)));
  Eigen::MatrixXd Fx, Fu, H;
  m.CalcDynamicsJacobians(l, Eigen::Vector2d(-2, 3), Eigen::Vector2d(-1, -0.5), &Fx, &Fu);
  EXPECT_TRUE(Fu.isApprox(Eigen::Matrix2d(Eigen::Vector2d(0, 1).asDiagonal())));
  m.CalcObservation(l, Eigen::Vector2d(-2, 3), &z);
  EXPECT_TRUE(z.isApprox(Eigen::Vector2d(-2, 3)));
}

TEST(HybridModel, NonlinearJacobiansFromAutoDiff) {
  // Pendulum-like: x+ = [x0 + 0.1 x1, x1 - 0.1 sin(x0) + 0.1 u0], z = [x0^2 + x1].
  NonlinearDynamics f([](const auto& x, const auto& u) {
    using std::sin;
    using V = std::decay_t<decltype(x)>;
    V out(2);
    out(0) = x(0) + 0.1 * x(1);
    out(1) = x(1) - 0.1 * sin(x(0)) + 0.1 * u(0);
    return out;
  });
  NonlinearObservation h([](const auto& x) {
    using V = std::decay_t<decltype(x)>;
    V out(1);
    out(0) = x(0) * x(0) + x(1);
    return out;
  });
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec{"swing", f, h, Eigen::Matrix2d::Identity() * 1e-3,
                           Eigen::MatrixXd::Identity(1, 1), std::nullopt});
  const HybridModel m(2, 1, 1, std::move(modes));
  EXPECT_FALSE(m.is_affine(0));
  const Eigen::Vector2d x(0.7, -0.3);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.4);
  Eigen::MatrixXd Fx, Fu, H;
  m.CalcDynamicsJacobians(0, x, u, &Fx, &Fu);
  Eigen::Matrix2d Fx_expected;
  Fx_expected << 1, 0.1, -0.1 * std::cos(0.7), 1;
  EXPECT_TRUE(Fx.isApprox(Fx_expected, 1e-15));
  EXPECT_NEAR(Fu(1, 0), 0.1, 1e-15);
  EXPECT_EQ(Fu(0, 0), 0.0);
  m.CalcObservationJacobian(0, x, &H);
  EXPECT_NEAR(H(0, 0), 1.4, 1e-15);
  EXPECT_NEAR(H(0, 1), 1.0, 1e-15);
  Eigen::VectorXd xn;
  m.CalcDynamics(0, x, u, &xn);
  EXPECT_NEAR(xn(1), -0.3 - 0.1 * std::sin(0.7) + 0.04, 1e-15);
  EXPECT_THROW(m.affine_dynamics(0), std::logic_error);
}

TEST(HybridModel, BadInputNamesModeAndField) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  ExpectInvalid([] { HybridModel(2, 2, 2, {}); }, {"mode set is empty"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {ModeSpec::Affine("wall_left", I, Eigen::MatrixXd::Identity(2, 3), zero, I,
                                      zero, I, I, std::nullopt)});
      },
      {"mode 'wall_left': B is 2x3, expected 2x2"});
  ExpectInvalid(
      [&] {
        HybridModel(
            2, 2, 2,
            {ModeSpec::Affine("free", I, I, Eigen::Vector3d::Zero(), I, zero, I, I, std::nullopt)});
      },
      {"mode 'free': c has 3 entries, expected 2"});
  Eigen::Matrix2d W_asym;
  W_asym << 1, 0.5, 0.1, 1;
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {ModeSpec::Affine("free", I, I, zero, I, zero, I, W_asym, std::nullopt)});
      },
      {"mode 'free': W is not symmetric"});
  Eigen::Matrix2d W_indef;
  W_indef << 1, 2, 2, 1;
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {ModeSpec::Affine("goal", I, I, zero, I, zero, I, W_indef, std::nullopt)});
      },
      {"mode 'goal': W is not positive definite"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {ModeSpec::Affine("goal", I, I, zero, I, zero, Eigen::Matrix2d::Zero(),
                                      Eigen::Matrix2d::Zero(), std::nullopt)});
      },
      {"mode 'goal': W is not positive definite"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2, {ModeSpec::Affine("free", I, I, zero, I, zero, -I, I, std::nullopt)});
      },
      {"mode 'free': V is not positive semi-definite"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {ModeSpec::Affine("free", I, I, zero, Eigen::MatrixXd::Identity(3, 2),
                                      Eigen::Vector3d::Zero(), I, I, std::nullopt)});
      },
      {"mode 'free': C is 3x2, expected 2x2"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {FreeMode("a", GuardSet::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2))),
                     FreeMode("b", GuardSet::Box(Eigen::Vector2d(1, 1), Eigen::Vector2d(3, 3)))});
      },
      {"modes 'a'", "'b'", "overlap"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2, {FreeMode("a"), FreeMode("b")});
      },
      {"'a'", "'b'", "default mode"});
  ExpectInvalid(
      [&] {
        HybridModel(2, 2, 2,
                    {FreeMode("a"),
                     FreeMode("a", GuardSet::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)))});
      },
      {"duplicate mode name 'a'"});
  ExpectInvalid(
      [&] {
        HybridModel(
            2, 2, 2,
            {FreeMode("a", GuardSet::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()))});
      },
      {"mode 'a': region has dimension 3, expected 2"});
  // Overlap allowed when not required disjoint; the overlap then gives an edge.
  HybridModelOptions opt;
  opt.require_disjoint_regions = false;
  const HybridModel ok(
      2, 2, 2,
      {FreeMode("a", GuardSet::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2))),
       FreeMode("b", GuardSet::Box(Eigen::Vector2d(1, 1), Eigen::Vector2d(3, 3))),
       FreeMode("c", GuardSet::Box(Eigen::Vector2d(5, -kInf), Eigen::Vector2d(kInf, kInf)))},
      opt);
  EXPECT_TRUE(ok.HasEdge(0, 1));
  EXPECT_FALSE(ok.HasEdge(0, 2));
  EXPECT_EQ(ok.default_mode(), -1);
  EXPECT_THROW(ok.ActiveMode(Eigen::Vector2d(4, 4)), std::runtime_error);
}

}  // namespace
}  // namespace hpomdp
