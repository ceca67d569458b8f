#include "tests/estimators/exact_posterior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Dense>

namespace hpomdp::testing {
namespace {

using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;
using ObsVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A rectangle [lo, hi] of starts x_0 in which the mode sequence so far is fixed: x_t = o + s .* x_0
// (s_i in {0, 1}; 0 once coordinate i has met a wall), the log likelihood of z_1..t is
// c + g' x_0 - x_0' H x_0 / 2, and x_t lies in the region of `mode` (ActiveMode).
struct Cell {
  Vec lo, hi;
  Vec offset, slope;
  Mat H;
  Vec g;
  double c = 0.0;
  int mode = -1;
};

// What the cells need of the model, read once.
struct Problem {
  int n = 0;
  Vec wall_lo, wall_hi;
  // The box regions in declaration order (the first that contains x wins).
  std::vector<Vec> region_lo, region_hi;
  // Per mode: C' W^-1 (n x k), C' W^-1 C, W^-1, C, d and log N's constant -log det(2 pi W) / 2.
  std::vector<Eigen::MatrixXd> CtWinv, CtWinvC, Winv, C;
  std::vector<ObsVec> d;
  std::vector<double> log_norm;
  Vec prior_mean;
  Mat prior_precision;
  double prior_log_norm = 0.0;
};

// The Gaussian exp(log f) of a cell's posterior density over x_0 (prior times likelihood,
// unrestricted): log f(x) = log_peak - (x - mean)' precision (x - mean) / 2.
struct CellGaussian {
  Vec mean;
  Mat precision, covariance;
  double log_peak = 0.0;
  double log_total = 0.0;  // log of the integral over the whole plane
};

// A cell's integrals of f, (x - ref) f and (x - ref)(x - ref)' f, in units of exp(log_scale).
struct CellIntegral {
  double log_scale = 0.0;
  double mass = 0.0;
  Vec ref, first;
  Mat second;
  double radius = 0.0;  // of the window it was integrated over
};

struct GaussLegendre {
  std::vector<double> nodes, weights;  // on [-1, 1]
};

GaussLegendre MakeGaussLegendre(int order) {
  GaussLegendre rule;
  for (int i = 0; i < order; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (order + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;  // Legendre P_0, P_1, recurred up to P_order
      for (int j = 2; j <= order; ++j) {
        const double p2 = ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      derivative = order * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.nodes.push_back(x);
    rule.weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

Problem MakeProblem(const HybridModel& model, const Eigen::VectorXd& wall_lo,
                    const Eigen::VectorXd& wall_hi, const Eigen::VectorXd& prior_mean,
                    const Eigen::MatrixXd& prior_covariance) {
  Problem p;
  p.n = model.num_states();
  p.wall_lo = wall_lo.size() ? Vec(wall_lo) : Vec(Vec::Constant(p.n, -kInf));
  p.wall_hi = wall_hi.size() ? Vec(wall_hi) : Vec(Vec::Constant(p.n, kInf));
  for (int q = 0; q < model.num_modes(); ++q) {
    const ModeSpec& mode = model.mode(q);
    if (mode.region) {
      p.region_lo.push_back(mode.region->lower());
      p.region_hi.push_back(mode.region->upper());
    }
    const AffineObservation& obs = model.affine_observation(q);
    const Eigen::MatrixXd Winv = mode.W.inverse();
    p.C.push_back(obs.C);
    p.d.push_back(obs.d);
    p.Winv.push_back(Winv);
    p.CtWinv.push_back(obs.C.transpose() * Winv);
    p.CtWinvC.push_back(obs.C.transpose() * Winv * obs.C);
    p.log_norm.push_back(-0.5 * std::log((2.0 * std::numbers::pi * mode.W).determinant()));
  }
  p.prior_mean = prior_mean;
  p.prior_precision = prior_covariance.inverse();
  p.prior_log_norm = -0.5 * std::log((2.0 * std::numbers::pi * prior_covariance).determinant());
  return p;
}

double ImageLo(const Cell& cell, int i) {
  return cell.slope(i) != 0.0 ? cell.lo(i) + cell.offset(i) : cell.offset(i);
}
double ImageHi(const Cell& cell, int i) {
  return cell.slope(i) != 0.0 ? cell.hi(i) + cell.offset(i) : cell.offset(i);
}

// x_t at the centre of the cell.
void CalcCentreImage(const Cell& cell, Eigen::VectorXd* x) {
  for (int i = 0; i < cell.lo.size(); ++i) {
    (*x)(i) =
        cell.slope(i) != 0.0 ? 0.5 * (cell.lo(i) + cell.hi(i)) + cell.offset(i) : cell.offset(i);
  }
}

// Appends the pieces of `cell` cut along coordinate i at the starts in `cuts` (sorted; those not
// strictly inside the cell are ignored).
void AppendCut(const Cell& cell, int i, const std::vector<double>& cuts, std::vector<Cell>* out) {
  double from = cell.lo(i);
  for (double cut : cuts) {
    if (cut <= from || cut >= cell.hi(i)) continue;
    out->push_back(cell);
    out->back().lo(i) = from;
    out->back().hi(i) = cut;
    from = cut;
  }
  out->push_back(cell);
  out->back().lo(i) = from;
}

// One step of the dynamics: x_{t+1} = clamp(x_t + B_q u + c_q). A coordinate that follows x_0 is
// cut where its path reaches a wall, and beyond the cut it is the wall.
std::vector<Cell> MoveCells(const HybridModel& model, const Problem& p,
                            const std::vector<Cell>& cells, const Eigen::VectorXd& u) {
  std::vector<Cell> moved, pieces, next_pieces;
  Eigen::VectorXd x(p.n), next(p.n);
  for (const Cell& cell : cells) {
    CalcCentreImage(cell, &x);
    model.CalcDynamics(cell.mode, x, u, &next);
    pieces.assign(1, cell);
    for (int i = 0; i < p.n; ++i) {
      if (cell.slope(i) == 0.0) {
        for (Cell& piece : pieces)
          piece.offset(i) = std::clamp(next(i), p.wall_lo(i), p.wall_hi(i));
        continue;
      }
      const double shift = cell.offset(i) + (next(i) - x(i));
      const double to_lo = p.wall_lo(i) - shift, to_hi = p.wall_hi(i) - shift;
      next_pieces.clear();
      for (const Cell& piece : pieces) AppendCut(piece, i, {to_lo, to_hi}, &next_pieces);
      for (Cell& piece : next_pieces) {
        const double mid = 0.5 * (piece.lo(i) + piece.hi(i));
        piece.offset(i) = mid < to_lo ? p.wall_lo(i) : mid > to_hi ? p.wall_hi(i) : shift;
        piece.slope(i) = mid < to_lo || mid > to_hi ? 0.0 : 1.0;
      }
      pieces.swap(next_pieces);
    }
    moved.insert(moved.end(), pieces.begin(), pieces.end());
  }
  return moved;
}

// Cuts every cell where its image crosses a bound of a region the image meets, so that inside a
// cell every region holds the whole image or none of its interior.
void CutAtRegions(const Problem& p, std::vector<Cell>* cells) {
  std::vector<Cell> next;
  for (size_t r = 0; r < p.region_lo.size(); ++r) {
    for (int i = 0; i < p.n; ++i) {
      next.clear();
      for (const Cell& cell : *cells) {
        bool meets = cell.slope(i) != 0.0;
        for (int j = 0; j < p.n && meets; ++j) {
          meets = ImageLo(cell, j) <= p.region_hi[r](j) && ImageHi(cell, j) >= p.region_lo[r](j);
        }
        if (!meets) {
          next.push_back(cell);
          continue;
        }
        AppendCut(cell, i, {p.region_lo[r](i) - cell.offset(i), p.region_hi[r](i) - cell.offset(i)},
                  &next);
      }
      cells->swap(next);
    }
  }
}

void AssignModes(const HybridModel& model, std::vector<Cell>* cells) {
  Eigen::VectorXd x(model.num_states());
  for (Cell& cell : *cells) {
    CalcCentreImage(cell, &x);
    cell.mode = model.ActiveMode(x);
  }
}

// Multiplies the cell's likelihood by N(z; C x + d, W) of its mode, x = o + s .* x_0.
void AddMeasurement(const Problem& p, const Eigen::VectorXd& z, Cell* cell) {
  const int q = cell->mode;
  const ObsVec residual = z - p.d[q] - p.C[q] * cell->offset;  // = C s.* x_0 + w
  const Mat S = cell->slope.asDiagonal();
  cell->H += S * p.CtWinvC[q] * S;
  cell->g += S * (p.CtWinv[q] * residual);
  cell->c += p.log_norm[q] - 0.5 * residual.dot(p.Winv[q] * residual);
}

CellGaussian MakeCellGaussian(const Problem& p, const Cell& cell) {
  CellGaussian gauss;
  gauss.precision = p.prior_precision + cell.H;
  const Eigen::LLT<Mat> llt(gauss.precision);
  gauss.covariance = llt.solve(Mat::Identity(p.n, p.n));
  gauss.mean = llt.solve(Vec(p.prior_precision * p.prior_mean + cell.g));
  const Vec from_prior = gauss.mean - p.prior_mean;
  gauss.log_peak = p.prior_log_norm - 0.5 * from_prior.dot(p.prior_precision * from_prior) +
                   cell.c + cell.g.dot(gauss.mean) - 0.5 * gauss.mean.dot(cell.H * gauss.mean);
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  gauss.log_total = gauss.log_peak + 0.5 * p.n * std::log(2.0 * std::numbers::pi) - 0.5 * log_det;
  return gauss;
}

// The composite rule on [a, b] of `pieces` equal pieces, appended to x and w.
void CompositeRule(const GaussLegendre& rule, double a, double b, int pieces,
                   std::vector<double>* x, std::vector<double>* w) {
  x->clear();
  w->clear();
  const double half = 0.5 * (b - a) / pieces;
  for (int j = 0; j < pieces; ++j) {
    const double centre = a + (2 * j + 1) * half;
    for (size_t l = 0; l < rule.nodes.size(); ++l) {
      x->push_back(centre + half * rule.nodes[l]);
      w->push_back(half * rule.weights[l]);
    }
  }
}

// Per axis: the nodes' distances to the cell Gaussian's mean and to the reference point, and the
// weights times the axis's own factor exp(-P_ii d^2 / 2).
struct AxisNodes {
  std::vector<double> x, w, d, r, e;
};

void MakeAxisNodes(const GaussLegendre& rule, double a, double b, int pieces, double mean,
                   double precision, double ref, AxisNodes* axis) {
  CompositeRule(rule, a, b, pieces, &axis->x, &axis->w);
  const size_t count = axis->x.size();
  axis->d.resize(count);
  axis->r.resize(count);
  axis->e.resize(count);
  for (size_t j = 0; j < count; ++j) {
    axis->d[j] = axis->x[j] - mean;
    axis->r[j] = axis->x[j] - ref;
    axis->e[j] = axis->w[j] * std::exp(-0.5 * precision * axis->d[j] * axis->d[j]);
  }
}

// Sums of e, e r and e r^2 along one axis.
Eigen::Vector3d AxisSums(const AxisNodes& axis) {
  Eigen::Vector3d sums = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < axis.e.size(); ++j) {
    sums += axis.e[j] * Eigen::Vector3d(1.0, axis.r[j], axis.r[j] * axis.r[j]);
  }
  return sums;
}

// The 2-D integrals: a product of the axes' sums when the precision is diagonal, the full tensor
// rule otherwise.
void IntegratePlane(const AxisNodes& a0, const AxisNodes& a1, double cross, CellIntegral* out) {
  if (cross == 0.0) {
    const Eigen::Vector3d s0 = AxisSums(a0), s1 = AxisSums(a1);
    out->mass = s0(0) * s1(0);
    out->first << s0(1) * s1(0), s0(0) * s1(1);
    out->second << s0(2) * s1(0), s0(1) * s1(1), s0(1) * s1(1), s0(0) * s1(2);
    return;
  }
  double m = 0, f0 = 0, f1 = 0, s00 = 0, s01 = 0, s11 = 0;
  for (size_t j = 0; j < a0.e.size(); ++j) {
    for (size_t l = 0; l < a1.e.size(); ++l) {
      const double v = a0.e[j] * a1.e[l] * std::exp(-cross * a0.d[j] * a1.d[l]);
      m += v;
      f0 += v * a0.r[j];
      f1 += v * a1.r[l];
      s00 += v * a0.r[j] * a0.r[j];
      s01 += v * a0.r[j] * a1.r[l];
      s11 += v * a1.r[l] * a1.r[l];
    }
  }
  out->mass = m;
  out->first << f0, f1;
  out->second << s00, s01, s01, s11;
}

// The integrals of a cell's posterior over the part of the cell inside the bounding box of the
// ellipse of Mahalanobis radius `radius` of its Gaussian.
CellIntegral IntegrateCell(const Cell& cell, const CellGaussian& gauss, double radius,
                           const GaussLegendre& rule, const ExactPosteriorOptions& options) {
  const int n = static_cast<int>(cell.lo.size());
  CellIntegral out;
  out.log_scale = gauss.log_peak;
  out.radius = radius;
  out.ref = gauss.mean;
  out.first = Vec::Zero(n);
  out.second = Mat::Zero(n, n);
  AxisNodes axes[2];
  for (int i = 0; i < n; ++i) {
    const double reach = radius * std::sqrt(gauss.covariance(i, i));
    const double a = std::max(cell.lo(i), gauss.mean(i) - reach);
    const double b = std::min(cell.hi(i), gauss.mean(i) + reach);
    if (!(a < b)) return out;  // mass 0: the cell lies outside the window
    out.ref(i) = std::clamp(gauss.mean(i), a, b);
    const double pieces =
        std::ceil((b - a) * std::sqrt(gauss.precision(i, i)) / options.piece_width);
    if (pieces > 1e5) {
      throw std::runtime_error("ExactPosterior: a cell needs " + std::to_string(pieces) +
                               " quadrature pieces along x" + std::to_string(i));
    }
    MakeAxisNodes(rule, a, b, std::max(1, static_cast<int>(pieces)), gauss.mean(i),
                  gauss.precision(i, i), out.ref(i), &axes[i]);
  }
  if (n == 1) {
    const Eigen::Vector3d s = AxisSums(axes[0]);
    out.mass = s(0);
    out.first(0) = s(1);
    out.second(0, 0) = s(2);
  } else {
    IntegratePlane(axes[0], axes[1], gauss.precision(0, 1), &out);
  }
  return out;
}

double LogSumOfMasses(const std::vector<CellIntegral>& integrals) {
  double log_max = -kInf;
  for (const CellIntegral& I : integrals) {
    if (I.mass > 0) log_max = std::max(log_max, I.log_scale + std::log(I.mass));
  }
  if (log_max == -kInf) return -kInf;
  double sum = 0.0;
  for (const CellIntegral& I : integrals) {
    if (I.mass > 0) sum += std::exp(I.log_scale - log_max) * I.mass;
  }
  return log_max + std::log(sum);
}

// The moments of x_t = o + s .* x_0 and the mode probabilities from the cells' integrals.
ReferenceBelief CombineCells(const std::vector<Cell>& cells,
                             const std::vector<CellIntegral>& integrals, double log_total,
                             int num_modes) {
  const int n = static_cast<int>(cells.front().lo.size());
  std::vector<double> weight(cells.size(), 0.0);
  std::vector<Vec> mean_t(cells.size());
  ReferenceBelief belief{Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n),
                         Eigen::VectorXd::Zero(num_modes)};
  double sum = 0.0;
  for (size_t c = 0; c < cells.size(); ++c) {
    const CellIntegral& I = integrals[c];
    if (!(I.mass > 0)) continue;
    weight[c] = std::exp(I.log_scale - log_total) * I.mass;
    mean_t[c] = cells[c].offset + cells[c].slope.cwiseProduct(I.ref + I.first / I.mass);
    sum += weight[c];
    belief.mean += weight[c] * mean_t[c];
    belief.mode_probabilities(cells[c].mode) += weight[c];
  }
  belief.mean /= sum;
  belief.mode_probabilities /= sum;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (weight[c] == 0.0) continue;
    const CellIntegral& I = integrals[c];
    const Vec first = I.first / I.mass;
    const Mat S = cells[c].slope.asDiagonal();
    const Mat within = S * (I.second / I.mass - first * first.transpose()) * S;
    const Vec spread = mean_t[c] - belief.mean;
    belief.covariance += weight[c] * (within + spread * spread.transpose());
  }
  belief.covariance /= sum;
  belief.covariance = 0.5 * (belief.covariance + belief.covariance.transpose()).eval();
  return belief;
}

// An upper bound of log of a cell's mass: the peak of f over the rectangle (bounded through the
// smallest eigenvalue of the precision and the distance from the Gaussian's mean) times its area.
double LogMassBound(const Cell& cell, const CellGaussian& gauss) {
  const Vec gap = (cell.lo - gauss.mean).cwiseMax(gauss.mean - cell.hi).cwiseMax(0.0);
  const double smallest = Eigen::SelfAdjointEigenSolver<Mat>(gauss.precision).eigenvalues()(0);
  return gauss.log_peak - 0.5 * smallest * gap.squaredNorm() +
         (cell.hi - cell.lo).array().log().sum();
}

// Integrates every cell; cells whose Gaussian could hold more than their share of the tolerated
// left-out mass outside the first window are integrated again over a wider one.
ExactPosteriorStep IntegrateCells(const std::vector<Cell>& cells, const Problem& p, int num_modes,
                                  const GaussLegendre& rule, const ExactPosteriorOptions& options,
                                  int t, double* log_total, std::vector<double>* log_mass_bounds) {
  std::vector<CellGaussian> gaussians;
  std::vector<CellIntegral> integrals;
  log_mass_bounds->clear();
  for (const Cell& cell : cells) {
    gaussians.push_back(MakeCellGaussian(p, cell));
    integrals.push_back(
        IntegrateCell(cell, gaussians.back(), options.window_radius, rule, options));
  }
  const double first_total = LogSumOfMasses(integrals);
  if (first_total == -kInf) {
    throw std::runtime_error("ExactPosterior: the measurements up to step " + std::to_string(t) +
                             " have likelihood 0 (to double precision) under every start");
  }
  const double share =
      std::log(options.mass_tolerance) + first_total - std::log(static_cast<double>(cells.size()));
  for (size_t c = 0; c < cells.size(); ++c) {
    const double tail =
        gaussians[c].log_total - 0.5 * options.window_radius * options.window_radius;
    if (tail > share) {
      const double radius = std::sqrt(2.0 * (gaussians[c].log_total - share));
      integrals[c] = IntegrateCell(cells[c], gaussians[c], radius, rule, options);
    }
  }
  *log_total = LogSumOfMasses(integrals);
  ExactPosteriorStep step;
  step.belief = CombineCells(cells, integrals, *log_total, num_modes);
  step.num_cells = static_cast<int>(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) {
    const double r = integrals[c].radius;
    step.left_out_mass += std::exp(gaussians[c].log_total - 0.5 * r * r - *log_total);
    log_mass_bounds->push_back(LogMassBound(cells[c], gaussians[c]) - *log_total);
  }
  return step;
}

// Removes the cells whose mass bound (log, relative to the total) is below log(drop_below);
// returns the sum of their bounds.
double DropNegligibleCells(const std::vector<double>& log_bounds, double drop_below,
                           std::vector<Cell>* cells) {
  const double threshold = drop_below > 0 ? std::log(drop_below) : -kInf;
  double dropped = 0.0;
  size_t kept = 0;
  for (size_t c = 0; c < cells->size(); ++c) {
    if (log_bounds[c] < threshold) {
      dropped += std::exp(log_bounds[c]);
    } else {
      (*cells)[kept++] = (*cells)[c];
    }
  }
  cells->resize(kept);
  return dropped;
}

// The one cell of starts at t = 0: the domain within prior_radius marginal standard deviations
// of the prior mean.
Cell StartCell(const Problem& p, const Eigen::MatrixXd& prior_covariance, double prior_radius) {
  Cell cell;
  cell.lo.resize(p.n);
  cell.hi.resize(p.n);
  for (int i = 0; i < p.n; ++i) {
    const double reach = prior_radius * std::sqrt(prior_covariance(i, i));
    cell.lo(i) = std::max(p.wall_lo(i), p.prior_mean(i) - reach);
    cell.hi(i) = std::min(p.wall_hi(i), p.prior_mean(i) + reach);
    if (!(cell.lo(i) < cell.hi(i))) {
      throw std::invalid_argument("ExactPosterior: the prior has no mass in the domain along x" +
                                  std::to_string(i));
    }
  }
  cell.offset = Vec::Zero(p.n);
  cell.slope = Vec::Ones(p.n);
  cell.H = Mat::Zero(p.n, p.n);
  cell.g = Vec::Zero(p.n);
  return cell;
}

}  // namespace

ExactPosterior::ExactPosterior(HybridModel model, Eigen::VectorXd domain_lower,
                               Eigen::VectorXd domain_upper, Eigen::VectorXd prior_mean,
                               Eigen::MatrixXd prior_covariance, ExactPosteriorOptions options)
    : model_(std::move(model)),
      domain_lower_(std::move(domain_lower)),
      domain_upper_(std::move(domain_upper)),
      prior_mean_(std::move(prior_mean)),
      prior_covariance_(std::move(prior_covariance)),
      options_(options) {
  CheckScope();
}

void ExactPosterior::CheckScope() const {
  const int n = model_.num_states();
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("ExactPosterior: " + what);
  };
  if (n < 1 || n > 2) fail("the model has " + std::to_string(n) + " states; 1 or 2 are supported");
  if (model_.num_outputs() > 4) fail("the model has more than 4 outputs");
  for (int q = 0; q < model_.num_modes(); ++q) {
    const ModeSpec& mode = model_.mode(q);
    const std::string name = "mode '" + mode.name + "': ";
    if (!model_.is_affine(q)) fail(name + "dynamics and observation must be affine");
    if (model_.affine_dynamics(q).A != Eigen::MatrixXd::Identity(n, n)) fail(name + "A is not I");
    if (!mode.V.isZero(0.0)) fail(name + "V is not 0 (use the particle filter)");
    if (mode.region && mode.region->kind() != GuardKind::kBox) fail(name + "region is not a box");
  }
  if (domain_lower_.size() != domain_upper_.size() ||
      (domain_lower_.size() != 0 && domain_lower_.size() != n)) {
    fail("domain_lower and domain_upper must both have " + std::to_string(n) +
         " entries or both be empty");
  }
  if (prior_mean_.size() != n || prior_covariance_.rows() != n || prior_covariance_.cols() != n) {
    fail("the prior must have mean of size " + std::to_string(n) + " and an n x n covariance");
  }
  if (Eigen::LLT<Eigen::MatrixXd>(prior_covariance_).info() != Eigen::Success) {
    fail("the prior covariance is not positive definite");
  }
  const ExactPosteriorOptions& o = options_;
  if (o.quadrature_order < 1 || !(o.piece_width > 0) || !(o.window_radius > 0) ||
      !(o.mass_tolerance > 0) || !(o.prior_radius > 0)) {
    fail(
        "options: quadrature_order >= 1 and positive piece_width, window_radius, "
        "mass_tolerance and prior_radius are needed");
  }
}

std::vector<ExactPosteriorStep> ExactPosterior::Run(
    const std::vector<Eigen::VectorXd>& controls,
    const std::vector<Eigen::VectorXd>& measurements) const {
  if (controls.size() != measurements.size()) {
    throw std::invalid_argument("ExactPosterior::Run: " + std::to_string(controls.size()) +
                                " controls and " + std::to_string(measurements.size()) +
                                " measurements; one of each per step is needed");
  }
  for (size_t t = 0; t < controls.size(); ++t) {
    if (controls[t].size() != model_.num_inputs() ||
        measurements[t].size() != model_.num_outputs()) {
      throw std::invalid_argument("ExactPosterior::Run: control or measurement " +
                                  std::to_string(t) + " has the wrong size");
    }
  }
  const Problem p =
      MakeProblem(model_, domain_lower_, domain_upper_, prior_mean_, prior_covariance_);
  const GaussLegendre rule = MakeGaussLegendre(options_.quadrature_order);
  std::vector<Cell> cells = {StartCell(p, prior_covariance_, options_.prior_radius)};
  CutAtRegions(p, &cells);
  AssignModes(model_, &cells);
  std::vector<ExactPosteriorStep> steps;
  std::vector<double> log_bounds;
  double log_prior_mass = 0.0, log_total = 0.0, dropped = 0.0;
  steps.push_back(IntegrateCells(cells, p, model_.num_modes(), rule, options_, 0, &log_prior_mass,
                                 &log_bounds));
  dropped += DropNegligibleCells(log_bounds, options_.drop_below, &cells);
  steps.back().dropped_mass = dropped;
  for (size_t t = 0; t < controls.size(); ++t) {
    cells = MoveCells(model_, p, cells, controls[t]);
    CutAtRegions(p, &cells);
    AssignModes(model_, &cells);
    for (Cell& cell : cells) AddMeasurement(p, measurements[t], &cell);
    steps.push_back(IntegrateCells(cells, p, model_.num_modes(), rule, options_,
                                   static_cast<int>(t) + 1, &log_total, &log_bounds));
    steps.back().log_evidence = log_total - log_prior_mass;
    dropped += DropNegligibleCells(log_bounds, options_.drop_below, &cells);
    steps.back().dropped_mass = dropped;
  }
  return steps;
}

}  // namespace hpomdp::testing
