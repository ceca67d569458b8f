#include "hpomdp/planners/hierarchical_planner.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>
#include <utility>

#include "hpomdp/planners/belief_vector.h"

namespace hpomdp {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// One leg of the candidate tree: a direct plan from its parent's end belief (or the start belief)
// to a mode goal (target >= 0) or to the task goal (target -1).
struct Leg {
  int parent = -1;
  int target = -1;
  int depth = 0;
  bool direct = false;  // the direct candidate's only leg: the direct planner's own horizon
  bool ok = false;
  std::string error;
  BeliefPlan plan;
  Eigen::VectorXd end;  // belief vector at the leg's end
};

// The candidates as a tree of legs: chains[c] lists candidate c's legs in order.
struct LegTree {
  std::vector<Leg> legs;
  std::vector<std::vector<int>> chains;
  int depth = 0;
};

LegTree BuildLegTree(const ModeSequenceSet& set) {
  LegTree tree;
  std::map<std::vector<int>, int> index;  // prefix (final legs end in -1) -> leg
  for (const std::vector<int>& sequence : set.sequences) {
    std::vector<int> chain, prefix;
    std::vector<int> targets = sequence;
    targets.push_back(-1);
    for (int target : targets) {
      const int parent = chain.empty() ? -1 : chain.back();
      prefix.push_back(target);
      auto [it, inserted] = index.emplace(prefix, static_cast<int>(tree.legs.size()));
      if (inserted) {
        Leg leg;
        leg.parent = parent;
        leg.target = target;
        leg.depth = static_cast<int>(prefix.size()) - 1;
        leg.direct = sequence.empty();
        tree.depth = std::max(tree.depth, leg.depth + 1);
        tree.legs.push_back(std::move(leg));
      }
      chain.push_back(it->second);
    }
    tree.chains.push_back(std::move(chain));
  }
  return tree;
}

// What every leg solve needs.
struct LegContext {
  const DirectPlanner& direct;
  const DirectPlanner& leg_planner;
  const std::vector<ModeGoal>& mode_goals;
  const std::vector<std::string>& mode_names;
  const Eigen::VectorXd& b0;
  const Eigen::VectorXd& goal;
};

// Solves one leg (its parent, one depth up, is done). Failures are recorded, never thrown.
void SolveLeg(const LegContext& c, std::vector<Leg>* legs, int id) {
  Leg& leg = (*legs)[static_cast<std::size_t>(id)];
  if (leg.parent >= 0 && !(*legs)[static_cast<std::size_t>(leg.parent)].ok) {
    leg.error = (*legs)[static_cast<std::size_t>(leg.parent)].error;
    return;
  }
  const Eigen::VectorXd& start = leg.parent < 0 ? c.b0 : (*legs)[leg.parent].end;
  const Eigen::VectorXd& target = leg.target < 0 ? c.goal : c.mode_goals[leg.target].point;
  try {
    leg.plan = (leg.direct ? c.direct : c.leg_planner).Plan(start, target);
    leg.end = MakeBeliefVector(leg.plan.means.back(), leg.plan.covariances.back());
    leg.ok = true;
  } catch (const std::exception& e) {
    const std::string to =
        leg.target < 0 ? "the task goal" : "mode '" + c.mode_names[leg.target] + "'";
    leg.error = "leg to " + to + ": " + e.what();
  }
}

// Solves the legs depth by depth; the legs of one depth are spread over `threads` threads (leg k
// on thread k mod threads), each writing only its own legs, so the result is the serial one.
void SolveLegs(const LegContext& c, int threads, LegTree* tree) {
  for (int depth = 0; depth < tree->depth; ++depth) {
    std::vector<int> ids;
    for (std::size_t i = 0; i < tree->legs.size(); ++i) {
      if (tree->legs[i].depth == depth) ids.push_back(static_cast<int>(i));
    }
    const int workers = std::min<int>(threads, static_cast<int>(ids.size()));
    auto work = [&](int w) {
      for (std::size_t k = static_cast<std::size_t>(w); k < ids.size(); k += workers) {
        SolveLeg(c, &tree->legs, ids[k]);
      }
    };
    if (workers <= 1) {
      work(0);
      continue;
    }
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& t : pool) t.join();
  }
}

// Candidate c's record: feasibility, cost, final mode confidence, score, time.
PlanCandidate Evaluate(const LegTree& tree, const std::vector<int>& chain,
                       const std::vector<int>& sequence, const BeliefDynamics& dynamics,
                       const std::vector<std::string>& names, int start, int goal_mode,
                       double length_penalty) {
  PlanCandidate record;
  record.sequence.push_back(names[start]);
  for (int q : sequence) record.sequence.push_back(names[q]);
  record.sequence.push_back(names[goal_mode]);
  record.legs = static_cast<int>(chain.size());
  record.feasible = true;
  for (int id : chain) {
    const Leg& leg = tree.legs[static_cast<std::size_t>(id)];
    if (!leg.ok) {
      record.feasible = false;
      record.error = leg.error;
      return record;
    }
    record.cost += leg.plan.cost;
    record.time_s += leg.plan.stats.wall_time_s;
  }
  Eigen::VectorXd weights;
  dynamics.CalcModeWeights(tree.legs[static_cast<std::size_t>(chain.back())].end, &weights);
  record.hellinger = HellingerToOneHot(weights, goal_mode);
  record.score = record.hellinger + length_penalty * static_cast<double>(sequence.size());
  return record;
}

// The best feasible candidate: lowest score, ties (within tolerance) by cost; -1 if none.
int Choose(const std::vector<PlanCandidate>& candidates, double tolerance) {
  double best_score = 0.0;
  bool any = false;
  for (const PlanCandidate& c : candidates) {
    if (c.feasible && (!any || c.score < best_score)) best_score = c.score;
    any = any || c.feasible;
  }
  int chosen = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const PlanCandidate& c = candidates[i];
    if (!c.feasible || c.score > best_score + tolerance) continue;
    if (chosen < 0 || c.cost < candidates[static_cast<std::size_t>(chosen)].cost) {
      chosen = static_cast<int>(i);
    }
  }
  return chosen;
}

// Appends leg plan `leg` to `plan` (the first leg as it is, later legs without their first
// point, which is the previous leg's last).
void AppendLeg(const BeliefPlan& leg, BeliefPlan* plan) {
  const bool first = plan->means.empty();
  const std::size_t skip = first ? 0 : 1;
  const int offset = plan->horizon();
  for (std::size_t t = skip; t < leg.means.size(); ++t) {
    plan->times.push_back(offset + leg.times[t]);
    plan->means.push_back(leg.means[t]);
    plan->covariances.push_back(leg.covariances[t]);
    plan->mode_weights.push_back(leg.mode_weights[t]);
  }
  plan->controls.insert(plan->controls.end(), leg.controls.begin(), leg.controls.end());
  plan->knot_beliefs.insert(plan->knot_beliefs.end(),
                            leg.knot_beliefs.begin() + static_cast<std::ptrdiff_t>(skip),
                            leg.knot_beliefs.end());
  plan->segment_controls.insert(plan->segment_controls.end(), leg.segment_controls.begin(),
                                leg.segment_controls.end());
  if (first) plan->mode_names = leg.mode_names;
  plan->cost += leg.cost;
  plan->stats.max_constraint_violation =
      std::max(plan->stats.max_constraint_violation, leg.stats.max_constraint_violation);
  if (leg.stats.status != "Solve_Succeeded") plan->stats.status = leg.stats.status;
}

// Solver work of every leg solved in the call, summed.
void AddLegStats(const LegTree& tree, BeliefPlanStats* stats) {
  for (const Leg& leg : tree.legs) {
    if (!leg.ok) continue;
    const BeliefPlanStats& s = leg.plan.stats;
    stats->iterations += s.iterations;
    stats->objective_evaluations += s.objective_evaluations;
    stats->constraint_evaluations += s.constraint_evaluations;
    stats->gradient_evaluations += s.gradient_evaluations;
    stats->jacobian_evaluations += s.jacobian_evaluations;
    stats->dynamics_time_s += s.dynamics_time_s;
    stats->derivatives_time_s += s.derivatives_time_s;
    stats->hessian_time_s += s.hessian_time_s;
    stats->lock_wait_s += s.lock_wait_s;
    stats->child_process_solves += s.child_process_solves;
    stats->child_cpu_time_s += s.child_cpu_time_s;
  }
}

}  // namespace

HierarchicalPlanner::HierarchicalPlanner(const HybridModel& model,
                                         std::shared_ptr<const BeliefDynamics> dynamics,
                                         DirectPlannerOptions direct,
                                         HierarchicalPlannerOptions options)
    : options_(std::move(options)),
      graph_(ModeGraph::Of(model)),
      goal_mode_(model.FindMode(options_.goal_mode)),
      direct_(dynamics, direct),
      leg_planner_(dynamics, [&] {
        DirectPlannerOptions leg = direct;
        if (options_.leg_horizon > 0) leg.problem.horizon = options_.leg_horizon;
        if (options_.leg_segments > 0) leg.problem.num_segments = options_.leg_segments;
        return leg;
      }()) {
  if (dynamics->num_modes() != model.num_modes()) {
    throw std::invalid_argument("HierarchicalPlanner: the belief dynamics has " +
                                std::to_string(dynamics->num_modes()) + " modes, the model " +
                                std::to_string(model.num_modes()));
  }
  if (options_.threads < 1 || !(options_.length_penalty >= 0) ||
      !(options_.ranking_tolerance >= 0)) {
    throw std::invalid_argument(
        "HierarchicalPlannerOptions: threads >= 1, length_penalty >= 0 and ranking_tolerance >= 0 "
        "are required");
  }
  for (int q = 0; q < model.num_modes(); ++q) mode_names_.push_back(model.mode_name(q));
  ModeGoalOptions goals = options_.goals;
  if (goals.lower.size() == 0) goals.lower = direct.problem.x_lower;
  if (goals.upper.size() == 0) goals.upper = direct.problem.x_upper;
  const Clock::time_point start = Clock::now();
  mode_goals_.resize(model.num_modes());
  for (int q = 0; q < model.num_modes(); ++q) {
    if (q == goal_mode_ || q == model.default_mode()) continue;
    mode_goals_[q] = ComputeModeGoal(*dynamics, q, goals);
  }
  mode_goals_time_s_ = Seconds(Clock::now() - start);
}

BeliefPlan HierarchicalPlanner::Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                                     const BeliefPlan*, int) const {
  return Plan(belief.MixtureMean(), belief.MixtureCovariance(), goal, belief.MostLikelyMode());
}

BeliefPlan HierarchicalPlanner::Plan(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                     const Eigen::VectorXd& goal, int start_mode) const {
  const BeliefDynamics& dynamics = direct_.dynamics();
  const Eigen::VectorXd b0 = MakeBeliefVector(mean, cov);
  if (start_mode < 0) {
    Eigen::VectorXd weights;
    dynamics.CalcModeWeights(b0, &weights);
    weights.maxCoeff(&start_mode);
  }
  const ModeSequenceSet set =
      EnumerateModeSequences(graph_, start_mode, goal_mode_, options_.sequences);
  LegTree tree = BuildLegTree(set);
  SolveLegs({direct_, leg_planner_, mode_goals_, mode_names_, b0, goal}, options_.threads, &tree);
  const Clock::time_point ranking_start = Clock::now();

  HierarchicalPlanInfo info;
  for (std::size_t c = 0; c < set.sequences.size(); ++c) {
    info.candidates.push_back(Evaluate(tree, tree.chains[c], set.sequences[c], dynamics,
                                       mode_names_, start_mode, goal_mode_,
                                       options_.length_penalty));
  }
  info.chosen = Choose(info.candidates, options_.ranking_tolerance);
  if (info.chosen < 0) {
    throw std::runtime_error("HierarchicalPlanner: every candidate failed; the direct one: " +
                             info.candidates.front().error);
  }
  BeliefPlan plan;
  plan.goal = goal;
  plan.stats.status = "Solve_Succeeded";
  for (int id : tree.chains[static_cast<std::size_t>(info.chosen)]) {
    const Leg& leg = tree.legs[static_cast<std::size_t>(id)];
    info.leg_starts.push_back(plan.horizon());
    info.leg_goals.push_back(leg.target < 0 ? goal : mode_goals_[leg.target].point);
    AppendLeg(leg.plan, &plan);
  }
  info.mode_sequence = info.candidates[static_cast<std::size_t>(info.chosen)].sequence;
  for (const Leg& leg : tree.legs) {
    info.legs_solved += 1;
    info.legs_time_s += leg.ok ? leg.plan.stats.wall_time_s : 0.0;
  }
  if (set.capped) {
    info.note = "candidate cap reached (max_candidates = " +
                std::to_string(options_.sequences.max_candidates) +
                "): longer mode sequences were not considered";
  }
  AddLegStats(tree, &plan.stats);
  info.ranking_time_s = Seconds(Clock::now() - ranking_start);
  plan.stats.wall_time_s = info.legs_time_s + info.ranking_time_s;
  plan.stats.solver_time_s = plan.stats.wall_time_s - plan.stats.dynamics_time_s -
                             plan.stats.derivatives_time_s - plan.stats.hessian_time_s;
  plan.hierarchical = std::move(info);
  return plan;
}

}  // namespace hpomdp
