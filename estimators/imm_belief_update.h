#pragma once

/// @file
/// The interacting-multiple-model hybrid belief update (Blom & Bar-Shalom, 1988) with the plant's
/// walls in the prediction: one truncated Gaussian per mode hypothesis (and per wall the state
/// may rest on), mixed through the transition probabilities of eq. (4) before each update
/// (docs/estimators.md, "The imm estimator").

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/estimators/censored_region_split.h"
#include "hpomdp/estimators/filter_math.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/hypothesis_mixture.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of ImmBeliefUpdate.
struct ImmBeliefUpdateOptions {
  /// Eq. (4): epsilon, the probability of each transition without an edge in the mode graph, and
  /// the region-mass estimator of regions that are not boxes (exact or fixed samples; the
  /// Monte-Carlo estimator is refused: this filter's transitions are computed, not sampled).
  TransitionOptions transition;
  /// The plant's walls (the hard limits of the state: it is clamped into this box after every
  /// step), or both empty; infinite sides allowed.
  Eigen::VectorXd domain_lower, domain_upper;
  /// After an update, a hypothesis with less weight than this is dropped (weight 0, the others
  /// renormalized): hypotheses the data has ruled out stop costing time.
  double prune_weight = 1e-12;
  /// Hypotheses kept per start component (at least the number of modes; 0: three per mode). A
  /// prediction that makes more merges the lightest into the heaviest of their mode.
  int max_hypotheses = 0;
};

class ImmBeliefUpdate;

/// Outputs, diagnostics and buffers of ImmBeliefUpdate for mixtures of L start components, made
/// by ImmBeliefUpdate::MakeWorkspace (a copyable value). The public members describe the last
/// call.
class ImmWorkspace {
 public:
  /// The prediction of the last Predict or Update.
  HypothesisMixture prior;
  /// (L H) x Q: row c holds the probabilities of the transitions from hypothesis c's mode to each
  /// mode (eq. (4) with this filter's rule for rows whose edges carry no mass); zero for a
  /// hypothesis of weight 0.
  Eigen::MatrixXd transition;
  /// L H: log p(z | hypothesis) of each prior hypothesis in the last correction (-inf for weight
  /// 0).
  Eigen::VectorXd log_likelihoods;
  /// Pieces of the censored predictions evaluated by the last Predict (a cost diagnostic).
  int split_pieces = 0;
  /// Rows of the transition that carried no mass along the graph's edges and kept the mode.
  int fallback_rows = 0;
  /// Hypotheses the last Predict merged because more were made than max_hypotheses.
  int merged_hypotheses = 0;

  int num_groups() const { return prior.num_groups(); }

 private:
  friend class ImmBeliefUpdate;
  ImmWorkspace(int n, int m, int k, int Q, int L, int H, CensoredSplitWorkspace split,
               RegionMassWorkspace<double> mass_ws);

  // The parent-space raw moments (about `reference`) of one predicted hypothesis, a mode and the
  // walls it rests on, and the hull of its parts' boxes.
  struct Entry {
    int mode = 0;
    int cell = -1;
    uint64_t low = 0, high = 0, fixed = 0;
    double a0 = 0.0;
    Eigen::VectorXd reference, a1;
    Eigen::MatrixXd a2;
    Eigen::VectorXd lower, upper;
  };

  CensoredSplitWorkspace split_;
  FilterWorkspace<double> filter_;
  RegionMassWorkspace<double> mass_ws_;
  Eigen::VectorXd predicted_mean_;         // n: one source's predicted parent
  Eigen::MatrixXd predicted_cov_;          // n x n
  Eigen::MatrixXd F_x_, F_u_, H_;          // Jacobians of a nonlinear mode
  Eigen::VectorXd z_hat_;                  // k
  Eigen::VectorXd source_mean_;            // n: the source's parent before the motion
  Eigen::MatrixXd source_cov_;             // n x n
  Eigen::VectorXd source_lo_, source_hi_;  // n: the source's box after the motion
  std::vector<char> keeps_bound_;          // n: whether each coordinate keeps its bounds
  Eigen::VectorXd row_;                    // Q: one motion's transition row
  std::vector<Entry> entries_;             // the predicted hypotheses of one start component
  int num_entries_ = 0;
  std::vector<int> order_;     // entries by decreasing weight
  std::vector<int> slot_of_;   // entry -> hypothesis slot (-1: merged)
  Eigen::VectorXd log_joint_;  // L H
};

/// The interacting-multiple-model update of a HypothesisMixture. Each start component l (a
/// component of the start belief) has H slots, l H .. l H + H - 1, each a hypothesis: a mode, the
/// walls it rests on, and a Gaussian truncated to a box (its support), so that conditioning again
/// on the same support does not shrink it a second time.
///
/// - Prediction: each hypothesis goes through its own mode's dynamics (EKF for a nonlinear mode,
///   plus V_q) as its parent, with the box's bounds moving with the coordinates the mode only
///   shifts or scales without noise (unbounded in the others); the plant's walls then act:
///   CensoredRegionSplit gives the clamped prediction's parts in every region and on every wall
///   (what a wall stops piles onto it, keeping its statistics along the wall), so the probability
///   of contact is the probability that the clamp holds the state in the contact region.
/// - Transitions, eq. (4) per hypothesis: along the graph's edges in proportion to those masses,
///   epsilon to each mode without an edge, so that a row sums to 1 and a mode the graph says is
///   unreachable gets exactly epsilon, never more; a row whose edges carry no mass at all keeps
///   its mode (probability 1 - epsilon times the number of modes without an edge). Every
///   transition carries the prediction's part in its target's region, so that a hypothesis always
///   lies in its mode's region; a row that kept its mode but has no part there hands on only its
///   epsilons. The paper's epsilon also covers a motion the model does not foresee: with
///   probability epsilon each, a hypothesis moves by the dynamics of every other mode whose
///   dynamics differ from its own (the paper's wall dynamics are wrong when the control pulls away
///   from the wall: the wall hypothesis would stay on it, refuted by every reading, with nothing
///   to take its place).
/// - Mixing (IMM): the parts of every source hypothesis of a start component that land in the
///   same mode (and cell of the default mode's region) on the same walls with the same
///   coordinates known exactly become one hypothesis, weighted by source weight times
///   transition probability times the part's share: their parents moment-matched, their boxes'
///   hull its box. The heaviest hypotheses keep slots (every mode's heaviest first); the rest merge
///   into their mode's heaviest.
/// - Correction: each hypothesis's parent is updated by its mode's observation model (Joseph
///   form); its likelihood is N(z; H mu, S) of the parent times the share of the updated parent
///   left in its box over the share before (eqs. (6), (7) per hypothesis, normalized in log
///   space). A hypothesis that a measurement rules out takes only its own Gaussian away.
class ImmBeliefUpdate {
 public:
  /// Copies the model. Throws std::invalid_argument for bad options (epsilon (Q - 1) >= 1, a
  /// Monte-Carlo mass estimator, walls of the wrong size or crossed, prune_weight not in [0, 1),
  /// max_hypotheses below the number of modes).
  explicit ImmBeliefUpdate(HybridModel model, ImmBeliefUpdateOptions options = {});

  const HybridModel& model() const { return model_; }
  const ImmBeliefUpdateOptions& options() const { return options_; }
  /// Hypothesis slots per start component (H).
  int hypotheses_per_group() const { return per_group_; }

  /// Workspace for mixtures of num_groups start components (num_groups H hypotheses).
  ImmWorkspace MakeWorkspace(int num_groups = 1) const;

  /// `belief` as a mixture: every component l becomes start component l with Q hypotheses
  /// (l, q) of weight alpha_l b_q[q] (for a mode-conditioned belief, its component's own mode with
  /// weight alpha_l), component l's mean and covariance as their parent truncated to the walls (the
  /// state is inside them; the first prediction conditions the hypotheses on the regions), and
  /// H - Q empty slots. Its summary has the belief's mode probabilities and, within the walls, its
  /// mixture mean and covariance. Throws std::invalid_argument if the belief does not fit the
  /// model.
  HypothesisMixture MakeMixture(const HybridBelief& belief) const;

  /// The prediction with control u into *prior (may not alias `mixture`). Throws
  /// std::invalid_argument for a mixture that does not fit the model or the workspace, or a bad u.
  void Predict(const HypothesisMixture& mixture, const Eigen::VectorXd& u, ImmWorkspace* ws,
               HypothesisMixture* prior) const;

  /// The correction of `prior` by measurement z into *posterior (may alias prior). Throws
  /// std::invalid_argument for a bad z, std::runtime_error when the measurement has zero
  /// likelihood under every hypothesis or an update lost all precision.
  void Correct(const HypothesisMixture& prior, const Eigen::VectorXd& z, ImmWorkspace* ws,
               HypothesisMixture* posterior) const;

  /// Predict, then Correct: *next from `mixture`, u and z (next may be &mixture).
  void Update(const HypothesisMixture& mixture, const Eigen::VectorXd& u, const Eigen::VectorXd& z,
              ImmWorkspace* ws, HypothesisMixture* next) const;

 private:
  void CheckMixture(const HypothesisMixture& mixture, const ImmWorkspace& ws,
                    const char* what) const;
  // One source hypothesis's prediction through its mode (into ws->predicted_*).
  void PredictSource(int q, const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                     const Eigen::VectorXd& u, ImmWorkspace* ws) const;
  // Which coordinates of hypothesis h keep their bounds through mode q's motion
  // (ws->keeps_bound_), and its parent with the others' truncation folded in (ws->source_*).
  void KeepOrMatchBounds(int q, const Hypothesis& h, ImmWorkspace* ws) const;
  // The source's box after the motion of mode q: the kept bounds moved with the state, unbounded
  // in the other coordinates.
  void MoveBox(int q, const Hypothesis& h, const Eigen::VectorXd& u, ImmWorkspace* ws) const;
  // The transition row of a hypothesis of mode q from the split of its prediction into ws->row_;
  // returns whether it fell back (kept its mode).
  bool TransitionRow(int q, ImmWorkspace* ws) const;
  // One motion of hypothesis h by mode d's dynamics, of weight w: its clamped prediction split
  // and routed into the entries by h's mode's transition row; returns whether that row kept its
  // mode.
  bool PredictBy(int d, const Hypothesis& h, double w, const Eigen::VectorXd& u,
                 ImmWorkspace* ws) const;
  // Adds weight w of part's Gaussian on its box to the entry of its mode, walls and fixed
  // coordinates.
  static void AddToEntry(const CensoredPart& part, double w, ImmWorkspace* ws);
  // Source hypothesis c's prediction, split and routed into the entries.
  void PredictHypothesis(int c, const Hypothesis& h, const Eigen::VectorXd& u,
                         ImmWorkspace* ws) const;
  // The entries of start component l into its H slots of ws->prior.
  void AssignSlots(int l, ImmWorkspace* ws) const;
  // Correction of hypothesis c: its log-likelihood, and its update in *posterior.
  double CorrectHypothesis(int c, const Eigen::VectorXd& z, ImmWorkspace* ws,
                           HypothesisMixture* posterior) const;
  // Posterior weights from ws->log_joint_ (log-sum-exp), pruned.
  void Reweight(ImmWorkspace* ws, HypothesisMixture* posterior) const;

  struct ModeData;
  // Whether two modes move the state alike (both affine with the same A, B, c and V).
  static bool SameDynamics(const ModeData& a, const ModeData& b);

  struct ModeData {
    bool affine_dynamics = false;
    bool affine_observation = false;
    Eigen::MatrixXd A, B, C, V, W;
    Eigen::VectorXd c, d;
    // Per coordinate: whether the mode maps it alone (row k of A is a_k e_k'), so that a bound on
    // it can stay a bound.
    std::vector<bool> maps_alone;
  };

  HybridModel model_;
  ImmBeliefUpdateOptions options_;
  CensoredRegionSplit split_;
  int per_group_ = 1;
  std::vector<ModeData> modes_;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> edges_;
  std::vector<int> non_edges_;  // Q: modes without an edge from each mode
  // Q: the modes whose dynamics differ from each mode's (the motions tried with epsilon).
  std::vector<std::vector<int>> other_dynamics_;
  GaussianRegionMass mass_;
};

}  // namespace hpomdp
