#include "tools/hpomdp/svg_figure.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "hpomdp/scenario/scenario.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

namespace fs = std::filesystem;

// A hand-made run near the walled domain's corner: from (1, 1) to the wall at x = -2 and down to
// the goal, a first plan and one replan.
EpisodeResult CornerRun() {
  EpisodeResult run;
  run.run = 3;
  run.seed = 42;
  run.success = true;
  run.steps = 4;
  run.replans = 1;
  const Eigen::Vector2d path[] = {{1.0, 1.0}, {-1.0, 0.5}, {-2.0, -0.5}, {-1.0, -0.5}, {0.0, 0.0}};
  for (int t = 0; t < 5; ++t) {
    EpisodeStep s;
    s.step = t;
    s.true_state = path[t];
    s.belief_mean = path[t] + Eigen::Vector2d(0.1, 0.1);
    s.belief_covariance = 0.04 * Eigen::Matrix2d::Identity();
    run.trajectory.push_back(s);
  }
  for (int k = 0; k < 2; ++k) {
    BeliefPlan plan;
    for (int t = k * 2; t < 5; ++t) {
      plan.means.push_back(path[t] - Eigen::Vector2d(0.1, 0.0));
      plan.covariances.push_back(0.09 * Eigen::Matrix2d::Identity());
    }
    run.plans.push_back(plan);
    run.plan_steps.push_back(2 * k);
  }
  run.first_plan = run.plans[0];
  return run;
}

double Attribute(const std::string& svg, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex("<svg[^>]* " + name + "='([0-9.]+)'"))) << name;
  return m.empty() ? 0.0 : std::stod(m[1]);
}

TEST(SvgFigureTest, ScalesHasAxesAndALegendOutsideThePlot) {
  const std::string svg = TrajectoryFigureSvg(test::MakeWalledScenario(), "direct", CornerRun());
  const double width = Attribute(svg, "width"), height = Attribute(svg, "height");
  EXPECT_NE(svg.find("viewBox='0 0 " + std::to_string(static_cast<int>(width))), std::string::npos)
      << svg.substr(0, 200);
  EXPECT_NE(svg.find("x0 (state units)"), std::string::npos);
  EXPECT_NE(svg.find("x1 (state units)"), std::string::npos);
  EXPECT_NE(svg.find("run 3 (seed 42)"), std::string::npos) << "the chosen run is named";
  EXPECT_NE(svg.find("1 replan's plan<"), std::string::npos) << "singular for one";
  EXPECT_NE(svg.find("in 4 steps, 1 replan<"), std::string::npos);
  // The view is fitted to the run (x from about -2.5 to 1.5): x ticks 0 and -2 appear (the wall
  // at x = -2 is in view), the domain's far corner 15 does not.
  EXPECT_NE(svg.find("'middle'>-2</text>"), std::string::npos);
  EXPECT_NE(svg.find("'middle'>0</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">15</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">-0</text>"), std::string::npos);
  // The legend's entries start right of the plot's clip rectangle.
  std::smatch clip, legend;
  ASSERT_TRUE(std::regex_search(
      svg, clip,
      std::regex("<clipPath id='plot'><rect x='([0-9.]+)' y='[0-9.]+' width='([0-9.]+)'")));
  ASSERT_TRUE(std::regex_search(svg, legend, std::regex("<g transform='translate\\(([0-9.]+) ")));
  EXPECT_GT(std::stod(legend[1]), std::stod(clip[1]) + std::stod(clip[2]));
  EXPECT_LE(std::stod(legend[1]) + 200, width);
  EXPECT_GT(height, 0.0);
}

// The PNG's width and height from its IHDR chunk (bytes 16-23, big-endian).
std::pair<int, int> PngSize(const std::string& png) {
  auto word = [&png](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  return {word(16), word(20)};
}

std::string Render(const std::string& svg, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hpomdp_svg_test_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "figure.svg") << svg;
  const std::string command = "rsvg-convert -f png -o '" + (dir / "figure.png").string() + "' '" +
                              (dir / "figure.svg").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0)
      << command << " failed (rsvg-convert is librsvg2-bin: bash scripts/install-deps.sh)";
  std::ifstream in(dir / "figure.png", std::ios::binary);
  std::ostringstream png;
  png << in.rdbuf();
  return png.str();
}

// rsvg-convert renders the figure at its size, and it is not blank: its PNG is many times the
// size of a white image of the same size (a blank PNG compresses to almost nothing; a figure
// whose marks all fell off the canvas would too).
// The layers (issue 26, point 11): the grid lies under the regions and the walls (its lines over
// the walls' stroke made them look doubled), and the goal circle is a thin dashed line, through
// which the goal region's fill shows.
TEST(SvgFigureTest, TheGridLiesUnderTheWallsAndTheGoalRegionShows) {
  const std::string svg = TrajectoryFigureSvg(test::MakeWalledScenario(), "direct", CornerRun());
  const std::size_t grid = svg.find("<g stroke='#ddd'>");
  const std::size_t walls = svg.find("<title>domain walls</title>");
  const std::size_t region = svg.find("<title>goal</title>");
  ASSERT_NE(grid, std::string::npos);
  ASSERT_NE(walls, std::string::npos);
  ASSERT_NE(region, std::string::npos);
  EXPECT_LT(grid, region);
  EXPECT_LT(grid, walls);
  EXPECT_EQ(svg.find("#ddd", grid + 20), std::string::npos) << "one grid, under everything";
  EXPECT_TRUE(
      std::regex_search(svg, std::regex("<circle [^>]*fill='none' stroke='black' stroke-width='1' "
                                        "stroke-dasharray='3,2'/>")))
      << svg;
  EXPECT_EQ(std::regex_search(svg, std::regex("<circle [^>]*stroke-width='1.5'")), false);
  EpisodeResult two = CornerRun();
  two.plans.push_back(two.plans.back());
  two.replans = 2;
  const std::string svg2 = TrajectoryFigureSvg(test::MakeWalledScenario(), "direct", two);
  EXPECT_NE(svg2.find("2 replans' plans<"), std::string::npos);
  EXPECT_NE(svg2.find("2 replans<"), std::string::npos);
}

TEST(SvgFigureTest, RendersToANonBlankPng) {
  const std::string svg = TrajectoryFigureSvg(test::MakeWalledScenario(), "direct", CornerRun());
  const std::string png = Render(svg, "figure");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const int width = static_cast<int>(std::lround(Attribute(svg, "width")));
  const int height = static_cast<int>(std::lround(Attribute(svg, "height")));
  EXPECT_EQ(PngSize(png), std::make_pair(width, height));
  const std::string blank = "<svg xmlns='http://www.w3.org/2000/svg' width='" +
                            std::to_string(width) + "' height='" + std::to_string(height) +
                            "'><rect width='100%' height='100%' fill='white'/></svg>\n";
  const std::string blank_png = Render(blank, "blank");
  EXPECT_EQ(PngSize(blank_png), std::make_pair(width, height));
  EXPECT_GT(png.size(), 10 * blank_png.size())
      << "figure PNG " << png.size() << " bytes, blank " << blank_png.size();
}

}  // namespace
}  // namespace hpomdp
