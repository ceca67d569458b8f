#include "tools/hpomdp/insertion_figure.h"

#include <sstream>
#include <stdexcept>

#include "hpomdp/diagrams/insertion_plant_kind.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

namespace {

constexpr double kScale = 32.0;   // pixels per cm
constexpr double kMargin = 30.0;  // pixels
// The part of the wing's plane drawn (cm): the notch, the corner and the hole.
const Eigen::Vector2d kLo(-4.0, -21.0);
const Eigen::Vector2d kHi(8.0, 0.0);

double X(double x) { return kMargin + (x - kLo.x()) * kScale; }
double Y(double y) { return kMargin + (kHi.y() - y) * kScale; }

// An axis-aligned rectangle clipped to the drawing.
void Rect(std::ostream& out, Eigen::Vector2d a, Eigen::Vector2d b, const std::string& style,
          const std::string& title) {
  a = a.cwiseMax(kLo);
  b = b.cwiseMin(kHi);
  if ((a.array() >= b.array()).any()) return;
  out << "<rect x='" << X(a.x()) << "' y='" << Y(b.y()) << "' width='" << (b.x() - a.x()) * kScale
      << "' height='" << (b.y() - a.y()) * kScale << "' " << style << "><title>" << title
      << "</title></rect>\n";
}

template <class Points>
void Path(std::ostream& out, const Points& points, const char* style) {
  out << "<polyline points='";
  for (const auto& p : points) out << X(p(0)) << "," << Y(p(1)) << " ";
  out << "' fill='none' " << style << "/>\n";
}

// The wing (its boxes that reach the top face z = 0), the edges, the hole and the mode regions.
void DrawWing(std::ostream& out, const Scenario& scenario, const InsertionScene& scene) {
  for (const Eigen::AlignedBox3d& box : scene.wing_boxes()) {
    if (box.max().z() < -1e-9) continue;  // the hole's floor
    Rect(out, box.min().head<2>(), box.max().head<2>(), "fill='#d5d8dc'", "wing");
  }
  const char* const colors[] = {"#f4d03f", "#85c1e9", "#82e0aa", "#f5b7b1"};
  for (int q = 0; q < scenario.model.num_modes(); ++q) {
    const auto& region = scenario.model.mode(q).region;
    if (!region || region->kind() != GuardKind::kBox) continue;
    Rect(out, region->lower().head<2>(), region->upper().head<2>(),
         std::string("fill='") + colors[q % 4] + "' fill-opacity='0.5'",
         "mode " + scenario.model.mode_name(q));
  }
  const double ex = scene.edge_x(), ey = scene.edge_y();
  out << "<polyline points='" << X(ex) << "," << Y(kHi.y()) << " " << X(ex) << "," << Y(ey) << " "
      << X(kLo.x()) << "," << Y(ey) << "' fill='none' stroke='black' stroke-width='4'>"
      << "<title>the wing's edges</title></polyline>\n";
  const InsertionSceneOptions& o = scene.options();
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(o.gear_half_width + o.hole_clearance);
  Rect(out, o.hole_center - half, o.hole_center + half, "fill='white' stroke='black'", "hole");
}

}  // namespace

std::string InsertionFigureSvg(const Scenario& scenario, const std::string& planner,
                               const EpisodeResult& run) {
  const InsertionScene scene(InsertionTaskOf(scenario).scene);
  std::ostringstream out;
  out.precision(5);
  const double width = 2 * kMargin + (kHi.x() - kLo.x()) * kScale;
  const double height = 2 * kMargin + (kHi.y() - kLo.y()) * kScale + 50;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n";
  DrawWing(out, scenario, scene);
  std::vector<Eigen::VectorXd> means, localize, insert;
  for (const EpisodeStep& step : run.trajectory) {
    means.push_back(step.belief_mean);
    (InsertionStepValues::Of(step).phase == 1 ? localize : insert).push_back(step.true_state);
  }
  if (!localize.empty()) insert.insert(insert.begin(), localize.back());
  Path(out, run.first_plan.means, "stroke='#1f4e99' stroke-width='2' stroke-dasharray='6,4'");
  Path(out, means, "stroke='#2e8b57' stroke-width='1.5'");
  Path(out, localize, "stroke='#c0392b' stroke-width='2'");
  Path(out, insert, "stroke='#c0392b' stroke-width='2' stroke-dasharray='2,3'");
  const double legend = Y(kLo.y()) + 20;
  out << "<text x='" << kMargin << "' y='" << legend << "'>" << scenario.name << ", " << planner
      << " planner, run seed " << run.seed << ": " << (run.success ? "seated" : "not seated")
      << " after " << run.steps << " steps, " << run.replans
      << (run.replans == 1 ? " replan" : " replans") << "; 1 unit = 1 cm</text>\n";
  out << "<text x='" << kMargin << "' y='" << legend + 18
      << "'><tspan fill='#1f4e99'>- - first plan</tspan>   <tspan fill='#2e8b57'>belief "
         "mean</tspan>   <tspan fill='#c0392b'>tip (dotted: above the wing, to the "
         "hole)</tspan>   bold: edges</text>\n</svg>\n";
  return out.str();
}

}  // namespace hpomdp
