#include "hpomdp/diagrams/svg_figure.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hpomdp {

namespace {

constexpr double kSize = 640.0;   // drawing area, pixels
constexpr double kMargin = 40.0;  // around it
const char* const kRegionColors[] = {"#f4d03f", "#85c1e9", "#82e0aa", "#f5b7b1", "#d7bde2"};

class Canvas {
 public:
  Canvas(Eigen::Vector2d lo, Eigen::Vector2d hi) : lo_(lo), hi_(hi) {
    scale_ = kSize / std::max(hi_(0) - lo_(0), hi_(1) - lo_(1));
  }
  double X(double x) const { return kMargin + (x - lo_(0)) * scale_; }
  double Y(double y) const { return kMargin + (hi_(1) - y) * scale_; }
  double scale() const { return scale_; }
  const Eigen::Vector2d& lo() const { return lo_; }
  const Eigen::Vector2d& hi() const { return hi_; }

 private:
  Eigen::Vector2d lo_, hi_;
  double scale_;
};

void Ellipse(std::ostream& out, const Canvas& c, const Eigen::VectorXd& mean,
             const Eigen::MatrixXd& cov, const char* style) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov.topLeftCorner<2, 2>());
  const Eigen::Vector2d radii = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * c.scale();
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  // SVG's y axis points down, so the angle changes sign.
  const double angle = -std::atan2(axis(1), axis(0)) * 180.0 / M_PI;
  out << "<ellipse cx='" << c.X(mean(0)) << "' cy='" << c.Y(mean(1)) << "' rx='" << radii(1)
      << "' ry='" << radii(0) << "' transform='rotate(" << angle << " " << c.X(mean(0)) << " "
      << c.Y(mean(1)) << ")' " << style << "/>\n";
}

template <class Points>
void Path(std::ostream& out, const Canvas& c, const Points& points, const char* style) {
  out << "<polyline points='";
  for (const auto& p : points) out << c.X(p(0)) << "," << c.Y(p(1)) << " ";
  out << "' fill='none' " << style << "/>\n";
}

// A hierarchical plan's legs: a cross at each intermediate mode goal (named), a square where
// each leg after the first starts.
void MarkLegs(std::ostream& out, const Canvas& c, const BeliefPlan& plan) {
  const HierarchicalPlanInfo& h = plan.hierarchical;
  for (std::size_t l = 0; l + 1 < h.leg_goals.size(); ++l) {
    const double x = c.X(h.leg_goals[l](0)), y = c.Y(h.leg_goals[l](1));
    out << "<path d='M" << x - 6 << "," << y - 6 << " L" << x + 6 << "," << y + 6 << " M" << x - 6
        << "," << y + 6 << " L" << x + 6 << "," << y - 6
        << "' stroke='#7d3c98' stroke-width='2.5'><title>goal of mode "
        << (l + 1 < h.mode_sequence.size() ? h.mode_sequence[l + 1] : std::string())
        << "</title></path>\n";
  }
  for (std::size_t l = 1; l < h.leg_starts.size(); ++l) {
    const Eigen::VectorXd& p = plan.means.at(static_cast<std::size_t>(h.leg_starts[l]));
    out << "<rect x='" << c.X(p(0)) - 4 << "' y='" << c.Y(p(1)) - 4
        << "' width='8' height='8' fill='none' stroke='#7d3c98' stroke-width='2'><title>leg " << l
        << " starts (step " << h.leg_starts[l] << ")</title></rect>\n";
  }
}

}  // namespace

std::string TrajectoryFigureSvg(const Scenario& scenario, const std::string& planner,
                                const EpisodeResult& run) {
  if (scenario.model.num_states() != 2) {
    throw std::invalid_argument("TrajectoryFigureSvg: scenario '" + scenario.name + "' is not 2-D");
  }
  Eigen::Vector2d lo, hi;
  if (scenario.domain_lower.size() == 2) {
    lo = scenario.domain_lower;
    hi = scenario.domain_upper;
  } else {
    lo = hi = scenario.true_start;
    for (const auto& s : run.trajectory) {
      lo = lo.cwiseMin(s.true_state.head<2>());
      hi = hi.cwiseMax(s.true_state.head<2>());
    }
    lo.array() -= 1.0;
    hi.array() += 1.0;
  }
  const Canvas c(lo, hi);
  std::ostringstream out;
  out.precision(5);
  const double width = 2 * kMargin + (hi(0) - lo(0)) * c.scale();
  const double height = 2 * kMargin + (hi(1) - lo(1)) * c.scale() + 60;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n";
  out << "<rect width='100%' height='100%' fill='white'/>\n";
  // Guard regions, clipped to the domain.
  for (int q = 0; q < scenario.model.num_modes(); ++q) {
    const auto& region = scenario.model.mode(q).region;
    if (!region || region->kind() != GuardKind::kBox) continue;
    const Eigen::Vector2d a = region->lower().head<2>().cwiseMax(lo);
    const Eigen::Vector2d b = region->upper().head<2>().cwiseMin(hi);
    if ((a.array() >= b.array()).any()) continue;
    out << "<rect x='" << c.X(a(0)) << "' y='" << c.Y(b(1)) << "' width='"
        << (b(0) - a(0)) * c.scale() << "' height='" << (b(1) - a(1)) * c.scale() << "' fill='"
        << kRegionColors[q % 5] << "' fill-opacity='0.6'><title>" << scenario.model.mode_name(q)
        << "</title></rect>\n";
    out << "<text x='" << c.X(a(0)) + 3 << "' y='" << c.Y(b(1)) + 14 << "'>"
        << scenario.model.mode_name(q) << "</text>\n";
  }
  out << "<rect x='" << c.X(lo(0)) << "' y='" << c.Y(hi(1)) << "' width='"
      << (hi(0) - lo(0)) * c.scale() << "' height='" << (hi(1) - lo(1)) * c.scale()
      << "' fill='none' stroke='black' stroke-width='2'/>\n";
  // Belief along the run, then the plan, then the truth on top.
  std::vector<Eigen::VectorXd> means, truth;
  for (const auto& s : run.trajectory) {
    Ellipse(out, c, s.belief_mean, s.belief_covariance,
            "fill='none' stroke='#2e8b57' stroke-opacity='0.35'");
    means.push_back(s.belief_mean);
    truth.push_back(s.true_state);
  }
  for (size_t t = 0; t < run.first_plan.means.size(); ++t) {
    Ellipse(out, c, run.first_plan.means[t], run.first_plan.covariances[t],
            "fill='none' stroke='#1f4e99' stroke-opacity='0.35' stroke-dasharray='3,3'");
  }
  Path(out, c, run.first_plan.means, "stroke='#1f4e99' stroke-width='2' stroke-dasharray='6,4'");
  MarkLegs(out, c, run.first_plan);
  Path(out, c, means, "stroke='#2e8b57' stroke-width='1.5'");
  Path(out, c, truth, "stroke='#c0392b' stroke-width='2'");
  out << "<circle cx='" << c.X(scenario.goal(0)) << "' cy='" << c.Y(scenario.goal(1)) << "' r='"
      << scenario.goal_radius * c.scale() << "' fill='none' stroke='black'/>\n";
  const double legend = c.Y(lo(1)) + 24;
  out << "<text x='" << kMargin << "' y='" << legend << "'>" << scenario.name << ", " << planner
      << " planner, run seed " << run.seed << ": " << (run.success ? "success" : "no success")
      << " in " << run.steps << " steps, " << run.replans << " replans</text>\n";
  out << "<text x='" << kMargin << "' y='" << legend + 18
      << "'><tspan fill='#1f4e99'>- - first plan (1-sigma)</tspan>   <tspan fill='#2e8b57'>"
         "belief mean (1-sigma)</tspan>   <tspan fill='#c0392b'>true state</tspan>";
  if (!run.first_plan.hierarchical.leg_starts.empty()) {
    out << "   <tspan fill='#7d3c98'>x mode goal, [] leg start: "
        << run.first_plan.hierarchical.mode_sequence.size() << "-mode sequence</tspan>";
  }
  out << "</text>\n";
  out << "</svg>\n";
  return out.str();
}

}  // namespace hpomdp
