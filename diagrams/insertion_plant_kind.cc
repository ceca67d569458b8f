#include "hpomdp/diagrams/insertion_plant_kind.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/systems/insertion/insertion_contact_mode.h"
#include "hpomdp/systems/matrix_gain.h"

namespace hpomdp {

namespace {

// The columns of InsertionStepValues, in order.
enum Column { kZ, kContact, kSeated, kPhase, kMotionX, kMotionY, kMotionZ, kColumns };

std::string ContactName(double code) {
  return InsertionContactName(static_cast<InsertionContact>(static_cast<int>(code)));
}

int ContactMode(int code) {
  return code == static_cast<int>(InsertionContact::kSurface) ? 0 : code;
}

// The scene's part of a step's record, from its context.
void RecordScene(const InsertionScene& scene, const Context& context, int phase, EpisodeStep* s,
                 InsertionStepValues* values) {
  const Eigen::VectorXd pose = scene.pose_output().Eval(context);
  const int contact = static_cast<int>(scene.contact_output().Eval(context)(0));
  s->true_state = pose.head<2>();
  s->true_mode = ContactMode(contact);
  values->z = pose(2);
  values->contact = contact;
  values->seated = scene.seated_output().Eval(context)(0) > 0.5;
  values->phase = phase;
}

// Phase 2's hand motions from the estimated (x, y): lift, transit, descent (InsertionTask).
std::vector<Eigen::Vector3d> InsertionMotions(const InsertionTask& task,
                                              const Eigen::Vector2d& estimate) {
  std::vector<Eigen::Vector3d> motions;
  motions.emplace_back(0.0, 0.0, task.lift);
  const Eigen::Vector2d d = task.scene.hole_center - estimate;
  const int n =
      std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / task.max_transit_step)));
  for (int i = 0; i < n; ++i) motions.emplace_back(d.x() / n, d.y() / n, 0.0);
  const double drop = task.localization_z + task.lift + task.scene.wing_thickness + task.press;
  for (int i = 0; i < task.descent_steps; ++i) {
    motions.emplace_back(0.0, 0.0, -drop / task.descent_steps);
  }
  return motions;
}

// Phase 2 on the scene alone, from the loop's scene state: the robot's estimate is the handoff
// belief moved by the commanded displacements (dead reckoning; nothing is observed).
void RunInsertionPhase(const InsertionTask& task, const InsertionScene& scene, double period,
                       const Context& scene_context, std::vector<EpisodeStep>* trajectory) {
  Simulator simulator(scene);
  Context& context = simulator.get_mutable_context();
  context.get_mutable_discrete_state(0) = scene_context.get_discrete_state(0);
  context.get_mutable_discrete_state(1) = scene_context.get_discrete_state(1);
  const EpisodeStep handoff = trajectory->back();
  EpisodeStep s = handoff;
  for (const Eigen::Vector3d& motion : InsertionMotions(task, handoff.belief_mean)) {
    scene.motion_input().FixValue(&context, Eigen::VectorXd(motion));
    simulator.AdvanceTo(context.get_time() + period);
    InsertionStepValues values;
    s.step += 1;
    s.control = motion.head<2>();
    s.belief_mean += motion.head<2>();
    RecordScene(scene, context, 2, &s, &values);
    values.motion = motion;
    s.plant_values = values.Values();
    trajectory->push_back(s);
  }
}

// The insertion's recorder: the scene's columns; after the localization, the insertion.
class InsertionRecorder final : public PlantRecorder {
 public:
  std::vector<PlantColumn> columns() const override {
    return {
        {"true_z"},  {"contact", ContactName}, {"seated"}, {"phase"}, {"motion_x"}, {"motion_y"},
        {"motion_z"}};
  }

  // The insertion's log has never filled the plan's and the observation's columns; filling them
  // changes its CSV logs (a change of outputs, for a commit that regenerates the golden ones).
  bool logs_plan() const override { return false; }

  void Record(const ClosedLoop& loop, const Context& root, int step,
              EpisodeStep* s) const override {
    const InsertionScene& scene = InsertionPlantKind::Scene(loop.plant);
    InsertionStepValues values;
    RecordScene(scene, loop.diagram->GetSubsystemContext(scene, root), 1, s, &values);
    if (step > 0) values.motion << s->control, 0.0;
    s->plant_values = values.Values();
  }

  PlantRunEnd Finish(const Scenario& scenario, const ClosedLoop& loop, const Context& root,
                     bool terminated, std::vector<EpisodeStep>* trajectory) const override {
    const InsertionTask& task = InsertionTaskOf(scenario);
    if (terminated) {
      const InsertionScene& scene = InsertionPlantKind::Scene(loop.plant);
      RunInsertionPhase(task, scene, loop.period, loop.diagram->GetSubsystemContext(scene, root),
                        trajectory);
    }
    PlantRunEnd end;
    end.final_error = trajectory->back().true_state - task.scene.hole_center;
    end.success = terminated && InsertionStepValues::Of(trajectory->back()).seated;
    return end;
  }
};

}  // namespace

InsertionStepValues InsertionStepValues::Of(const EpisodeStep& step) {
  const Eigen::VectorXd& v = step.plant_values;
  if (v.size() != kColumns) {
    throw std::logic_error("InsertionStepValues: step " + std::to_string(step.step) + " has " +
                           std::to_string(v.size()) + " plant values, not the insertion's " +
                           std::to_string(kColumns));
  }
  InsertionStepValues values;
  values.z = v(kZ);
  values.contact = static_cast<int>(v(kContact));
  values.seated = v(kSeated) > 0.5;
  values.phase = static_cast<int>(v(kPhase));
  values.motion << v(kMotionX), v(kMotionY), v(kMotionZ);
  return values;
}

Eigen::VectorXd InsertionStepValues::Values() const {
  Eigen::VectorXd v(kColumns);
  v << z, contact, seated ? 1.0 : 0.0, phase, motion.x(), motion.y(), motion.z();
  return v;
}

double InsertionPlantKind::period(const Scenario& scenario) const {
  return InsertionTaskOf(scenario).scene.step_period;
}

PlantBlocks InsertionPlantKind::AddBlocks(const Scenario& scenario, double offset,
                                          DiagramBuilder* builder) const {
  const InsertionTask& task = InsertionTaskOf(scenario);
  InsertionSceneOptions options = task.scene;
  options.initial_position << scenario.true_start(0), scenario.true_start(1), task.localization_z;
  options.offset = offset;
  auto* scene = builder->AddSystem(std::make_unique<InsertionScene>(options));
  scene->set_name("scene");
  Eigen::MatrixXd to_motion = Eigen::MatrixXd::Zero(3, 2);
  to_motion.topRows<2>().setIdentity();
  auto* motion = builder->AddSystem(std::make_unique<MatrixGain>(to_motion));
  motion->set_name("to_motion");
  auto* planar = builder->AddSystem(std::make_unique<MatrixGain>(to_motion.transpose()));
  planar->set_name("planar");
  auto* contact_mode = builder->AddSystem(std::make_unique<InsertionContactMode>());
  contact_mode->set_name("contact_mode");
  builder->Connect(motion->output(), scene->motion_input());
  builder->Connect(scene->pose_output(), planar->input());
  builder->Connect(scene->contact_output(), contact_mode->contact_input());
  builder->ExportOutput(scene->pose_output(), "pose");
  builder->ExportOutput(scene->contact_output(), "contact");
  builder->ExportOutput(scene->seated_output(), "seated");
  return {scene, &motion->input(), &planar->output(), &contact_mode->mode_output()};
}

void InsertionPlantKind::StartRun(const PlantBlocks& blocks, const Diagram& diagram, Context* root,
                                  uint64_t, const Eigen::VectorXd* true_start) const {
  if (true_start == nullptr) return;
  const InsertionScene& scene = Scene(blocks);
  scene.SetGearPosition(
      &diagram.GetMutableSubsystemContext(scene, root),
      Eigen::Vector3d((*true_start)(0), (*true_start)(1), scene.options().initial_position.z()));
}

const PlantRecorder& InsertionPlantKind::recorder() const {
  static const InsertionRecorder recorder;
  return recorder;
}

const InsertionScene& InsertionPlantKind::Scene(const PlantBlocks& blocks) {
  const auto* scene = dynamic_cast<const InsertionScene*>(blocks.block);
  if (scene == nullptr) throw std::logic_error("InsertionPlantKind: the blocks are not its own");
  return *scene;
}

}  // namespace hpomdp
