#include "tools/hpomdp/svg_figure.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hpomdp {

namespace {

constexpr double kPlot = 520.0;    // the longer side of the plot area, pixels
constexpr double kLeft = 70.0;     // room for the y ticks and title
constexpr double kTop = 44.0;      // room for the title
constexpr double kBottom = 56.0;   // room for the x ticks and title
constexpr double kLegend = 250.0;  // the legend's column, right of the plot
const char* const kRegionColors[] = {"#f4d03f", "#85c1e9", "#82e0aa", "#f5b7b1", "#d7bde2"};
const char* const kTruth = "#c0392b";
const char* const kBelief = "#2e8b57";
const char* const kPlan = "#1f4e99";
const char* const kLegs = "#7d3c98";

// World (state) coordinates to pixels: equal scales on both axes, y up.
class Canvas {
 public:
  Canvas(Eigen::Vector2d lo, Eigen::Vector2d hi) : lo_(lo), hi_(hi) {
    scale_ = kPlot / std::max(hi_(0) - lo_(0), hi_(1) - lo_(1));
  }
  double X(double x) const { return kLeft + (x - lo_(0)) * scale_; }
  double Y(double y) const { return kTop + (hi_(1) - y) * scale_; }
  double scale() const { return scale_; }
  double width() const { return (hi_(0) - lo_(0)) * scale_; }
  double height() const { return (hi_(1) - lo_(1)) * scale_; }
  const Eigen::Vector2d& lo() const { return lo_; }
  const Eigen::Vector2d& hi() const { return hi_; }

 private:
  Eigen::Vector2d lo_, hi_;
  double scale_;
};

// The view: every drawn trajectory, the start and the goal, with a margin.
std::pair<Eigen::Vector2d, Eigen::Vector2d> FitView(const Scenario& scenario,
                                                    const EpisodeResult& run) {
  Eigen::Vector2d lo = scenario.goal.head<2>(), hi = lo;
  auto add = [&](const Eigen::VectorXd& p) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  };
  for (const auto& s : run.trajectory) {
    add(s.true_state);
    add(s.belief_mean);
  }
  for (const auto& plan : run.plans) {
    for (const auto& m : plan.means) add(m);
  }
  const double span = std::max((hi - lo).maxCoeff(), 1.0);
  lo.array() -= 0.08 * span + scenario.goal_radius;
  hi.array() += 0.08 * span + scenario.goal_radius;
  return {lo, hi};
}

// A tick spacing of 1, 2 or 5 times a power of ten giving about six ticks over `span`.
double TickStep(double span) {
  const double raw = span / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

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
void Path(std::ostream& out, const Canvas& c, const Points& points, const std::string& style) {
  out << "<polyline points='";
  for (const auto& p : points) out << c.X(p(0)) << "," << c.Y(p(1)) << " ";
  out << "' fill='none' " << style << "/>\n";
}

// A tick value as text, without the "-0" that rounding leaves near zero.
double TickValue(double v, double step) { return std::abs(v) < 1e-9 * step ? 0.0 : v; }

// The grid lines, drawn first so that the regions, the walls and the runs lie over them.
void Grid(std::ostream& out, const Canvas& c, double step) {
  const double x0 = c.X(c.lo()(0)), x1 = c.X(c.hi()(0)), y0 = c.Y(c.lo()(1)), y1 = c.Y(c.hi()(1));
  out << "<g stroke='#ddd'>\n";
  for (double v = std::ceil(c.lo()(0) / step) * step; v <= c.hi()(0) + 1e-9; v += step) {
    out << "<line x1='" << c.X(v) << "' y1='" << y1 << "' x2='" << c.X(v) << "' y2='" << y0
        << "'/>\n";
  }
  for (double v = std::ceil(c.lo()(1) / step) * step; v <= c.hi()(1) + 1e-9; v += step) {
    out << "<line x1='" << x0 << "' y1='" << c.Y(v) << "' x2='" << x1 << "' y2='" << c.Y(v)
        << "'/>\n";
  }
  out << "</g>\n";
}

// The tick spacing of both axes.
double AxesStep(const Canvas& c) {
  return TickStep(std::max(c.hi()(0) - c.lo()(0), c.hi()(1) - c.lo()(1)));
}

// The axes: the frame of the plot, ticks and their values, the axis titles (the grid is Grid's).
void Axes(std::ostream& out, const Canvas& c) {
  const double step = AxesStep(c);
  const double x0 = c.X(c.lo()(0)), x1 = c.X(c.hi()(0)), y0 = c.Y(c.lo()(1)), y1 = c.Y(c.hi()(1));
  out << "<g font-size='11' fill='#333'>\n";
  for (double v = std::ceil(c.lo()(0) / step) * step; v <= c.hi()(0) + 1e-9; v += step) {
    out << "<line x1='" << c.X(v) << "' y1='" << y0 << "' x2='" << c.X(v) << "' y2='" << y0 + 5
        << "' stroke='black'/><text x='" << c.X(v) << "' y='" << y0 + 18
        << "' text-anchor='middle'>" << TickValue(v, step) << "</text>\n";
  }
  for (double v = std::ceil(c.lo()(1) / step) * step; v <= c.hi()(1) + 1e-9; v += step) {
    out << "<line x1='" << x0 - 5 << "' y1='" << c.Y(v) << "' x2='" << x0 << "' y2='" << c.Y(v)
        << "' stroke='black'/><text x='" << x0 - 8 << "' y='" << c.Y(v) + 4
        << "' text-anchor='end'>" << TickValue(v, step) << "</text>\n";
  }
  out << "</g>\n<rect x='" << x0 << "' y='" << y1 << "' width='" << c.width() << "' height='"
      << c.height() << "' fill='none' stroke='black'/>\n";
  out << "<text x='" << (x0 + x1) / 2 << "' y='" << y0 + 40
      << "' text-anchor='middle'>x0 (state units)</text>\n";
  out << "<text transform='translate(" << x0 - 48 << " " << (y0 + y1) / 2
      << ") rotate(-90)' text-anchor='middle'>x1 (state units)</text>\n";
}

// Guard regions and the domain's walls, inside the plot's clip.
void Domain(std::ostream& out, const Canvas& c, const Scenario& scenario) {
  const Eigen::Vector2d far = Eigen::Vector2d::Constant(1e6);
  const bool walls = scenario.domain_lower.size() == 2;
  const Eigen::Vector2d dlo = walls ? Eigen::Vector2d(scenario.domain_lower) : -far;
  const Eigen::Vector2d dhi = walls ? Eigen::Vector2d(scenario.domain_upper) : far;
  for (int q = 0; q < scenario.model.num_modes(); ++q) {
    const auto& region = scenario.model.mode(q).region;
    if (!region || region->kind() != GuardKind::kBox) continue;
    const Eigen::Vector2d a = region->lower().head<2>().cwiseMax(dlo).cwiseMax(c.lo());
    const Eigen::Vector2d b = region->upper().head<2>().cwiseMin(dhi).cwiseMin(c.hi());
    if ((a.array() >= b.array()).any()) continue;
    out << "<rect x='" << c.X(a(0)) << "' y='" << c.Y(b(1)) << "' width='"
        << (b(0) - a(0)) * c.scale() << "' height='" << (b(1) - a(1)) * c.scale() << "' fill='"
        << kRegionColors[q % 5] << "' fill-opacity='0.6'><title>" << scenario.model.mode_name(q)
        << "</title></rect>\n";
  }
  if (walls) {
    out << "<rect x='" << c.X(dlo(0)) << "' y='" << c.Y(dhi(1)) << "' width='"
        << (dhi(0) - dlo(0)) * c.scale() << "' height='" << (dhi(1) - dlo(1)) * c.scale()
        << "' fill='none' stroke='black' stroke-width='3'><title>domain walls</title></rect>\n";
  }
}

// A hierarchical plan's legs: a cross at each intermediate mode goal, a square where each leg
// after the first starts.
void MarkLegs(std::ostream& out, const Canvas& c, const BeliefPlan& plan) {
  const HierarchicalPlanInfo& h = plan.hierarchical;
  for (std::size_t l = 0; l + 1 < h.leg_goals.size(); ++l) {
    const double x = c.X(h.leg_goals[l](0)), y = c.Y(h.leg_goals[l](1));
    out << "<path d='M" << x - 6 << "," << y - 6 << " L" << x + 6 << "," << y + 6 << " M" << x - 6
        << "," << y + 6 << " L" << x + 6 << "," << y - 6 << "' stroke='" << kLegs
        << "' stroke-width='2.5'><title>goal of mode "
        << (l + 1 < h.mode_sequence.size() ? h.mode_sequence[l + 1] : std::string())
        << "</title></path>\n";
  }
  for (std::size_t l = 1; l < h.leg_starts.size(); ++l) {
    const Eigen::VectorXd& p = plan.means.at(static_cast<std::size_t>(h.leg_starts[l]));
    out << "<rect x='" << c.X(p(0)) - 4 << "' y='" << c.Y(p(1)) - 4
        << "' width='8' height='8' fill='none' stroke='" << kLegs
        << "' stroke-width='2'><title>leg " << l << " starts (step " << h.leg_starts[l]
        << ")</title></rect>\n";
  }
}

// Beliefs, plans (every replan lighter than the first plan), the truth, the goal.
void Trajectories(std::ostream& out, const Canvas& c, const Scenario& scenario,
                  const EpisodeResult& run) {
  std::vector<Eigen::VectorXd> means, truth;
  for (const auto& s : run.trajectory) {
    Ellipse(out, c, s.belief_mean, s.belief_covariance,
            "fill='none' stroke='#2e8b57' stroke-opacity='0.35'");
    means.push_back(s.belief_mean);
    truth.push_back(s.true_state);
  }
  for (std::size_t k = 1; k < run.plans.size(); ++k) {
    Path(out, c, run.plans[k].means,
         std::string("stroke='") + kPlan + "' stroke-opacity='0.35' stroke-width='1.5'");
  }
  const BeliefPlan& first = run.plans.empty() ? run.first_plan : run.plans.front();
  for (size_t t = 0; t < first.means.size(); ++t) {
    Ellipse(out, c, first.means[t], first.covariances[t],
            "fill='none' stroke='#1f4e99' stroke-opacity='0.35' stroke-dasharray='3,3'");
  }
  Path(out, c, first.means,
       std::string("stroke='") + kPlan + "' stroke-width='2' stroke-dasharray='6,4'");
  MarkLegs(out, c, first);
  Path(out, c, means, std::string("stroke='") + kBelief + "' stroke-width='1.5'");
  Path(out, c, truth, std::string("stroke='") + kTruth + "' stroke-width='2'");
  out << "<circle cx='" << c.X(scenario.goal(0)) << "' cy='" << c.Y(scenario.goal(1)) << "' r='"
      << scenario.goal_radius * c.scale()
      << "' fill='none' stroke='black' stroke-width='1' stroke-dasharray='3,2'/>\n";
  // The run's own true start (a scenario may draw one per run).
  const Eigen::VectorXd& start =
      run.trajectory.empty() ? scenario.true_start : run.trajectory.front().true_state;
  out << "<circle cx='" << c.X(start(0)) << "' cy='" << c.Y(start(1)) << "' r='4' fill='" << kTruth
      << "'/>\n";
}

// The legend, in its column right of the plot: one line per kind of mark, then the regions.
double Legend(std::ostream& out, double x, const Scenario& scenario, const EpisodeResult& run) {
  double y = kTop + 8;
  auto line = [&](const std::string& swatch, const std::string& text) {
    out << "<g transform='translate(" << x << " " << y << ")'>" << swatch << "<text x='34' y='4'>"
        << text << "</text></g>\n";
    y += 20;
  };
  auto stroke = [](const char* color, const char* extra) {
    return std::string("<line x1='0' y1='0' x2='26' y2='0' stroke='") + color + "' " + extra + "/>";
  };
  line(stroke(kTruth, "stroke-width='2'"), "true state (dot: start)");
  line(stroke(kBelief, "stroke-width='1.5'"), "belief mean, 1-sigma ellipses");
  line(stroke(kPlan, "stroke-width='2' stroke-dasharray='6,4'"), "first plan, 1-sigma ellipses");
  const std::size_t replans = run.plans.size() > 0 ? run.plans.size() - 1 : 0;
  line(stroke(kPlan, "stroke-width='1.5' stroke-opacity='0.35'"),
       replans == 1 ? std::string("1 replan's plan") : std::to_string(replans) + " replans' plans");
  line("<circle cx='13' cy='0' r='6' fill='none' stroke='black' stroke-dasharray='3,2'/>",
       "goal radius");
  if (!run.first_plan.hierarchical.leg_starts.empty()) {
    line(std::string("<text x='8' y='5' fill='") + kLegs + "'>x []</text>",
         "mode goal, leg start (" +
             std::to_string(run.first_plan.hierarchical.mode_sequence.size()) + " modes)");
  }
  for (int q = 0; q < scenario.model.num_modes(); ++q) {
    const auto& region = scenario.model.mode(q).region;
    if (!region || region->kind() != GuardKind::kBox) continue;
    line(std::string("<rect x='0' y='-6' width='26' height='12' fill='") + kRegionColors[q % 5] +
             "' fill-opacity='0.6'/>",
         "region of mode " + scenario.model.mode_name(q));
  }
  line("<rect x='0' y='-6' width='26' height='12' fill='none' stroke='black' stroke-width='3'/>",
       "domain walls");
  return y;
}

}  // namespace

std::string TrajectoryFigureSvg(const Scenario& scenario, const std::string& planner,
                                const EpisodeResult& run) {
  if (scenario.model.num_states() != 2) {
    throw std::invalid_argument("TrajectoryFigureSvg: scenario '" + scenario.name + "' is not 2-D");
  }
  const auto [lo, hi] = FitView(scenario, run);
  const Canvas c(lo, hi);
  std::ostringstream body;
  body.precision(5);
  body << "<defs><clipPath id='plot'><rect x='" << kLeft << "' y='" << kTop << "' width='"
       << c.width() << "' height='" << c.height() << "'/></clipPath></defs>\n";
  body << "<g clip-path='url(#plot)'>\n";
  Grid(body, c, AxesStep(c));
  Domain(body, c, scenario);
  Trajectories(body, c, scenario, run);
  body << "</g>\n";
  Axes(body, c);
  const double legend_end = Legend(body, kLeft + c.width() + 24, scenario, run);
  body << "<text x='" << kLeft << "' y='24' font-size='14'>" << scenario.name << ", " << planner
       << " planner, run " << run.run << " (seed " << run.seed
       << "): " << (run.success ? "success" : "no success") << " in " << run.steps << " steps, "
       << run.replans << (run.replans == 1 ? " replan" : " replans") << "</text>\n";
  // Whole pixels, so that a renderer's image has exactly this size.
  const double width = std::ceil(kLeft + c.width() + 24 + kLegend);
  const double height = std::ceil(std::max(kTop + c.height() + kBottom, legend_end + 10));
  std::ostringstream out;
  out.precision(5);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' viewBox='0 0 " << width << " " << height
      << "' font-family='sans-serif' font-size='12'>\n";
  out << "<rect width='100%' height='100%' fill='white'/>\n" << body.str() << "</svg>\n";
  return out.str();
}

}  // namespace hpomdp
