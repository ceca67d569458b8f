#include "hpomdp/diagrams/plant_recorder.h"

#include "hpomdp/diagrams/closed_loop.h"

namespace hpomdp {

void PlantRecorder::Record(const ClosedLoop& loop, const Context& root, int, EpisodeStep* s) const {
  const Diagram& d = *loop.diagram;
  const OutputPort& state = *loop.plant.state_output;
  const OutputPort& mode = *loop.plant.mode_output;
  s->true_state = state.Eval(d.GetSubsystemContext(state.get_system(), root));
  s->true_mode = static_cast<int>(mode.Eval(d.GetSubsystemContext(mode.get_system(), root))(0));
}

PlantRunEnd PlantRecorder::Finish(const Scenario& scenario, const ClosedLoop&, const Context&,
                                  bool terminated, std::vector<EpisodeStep>* trajectory) const {
  PlantRunEnd end;
  end.final_error = trajectory->back().true_state - scenario.goal;
  end.success = terminated && end.final_error.norm() <= scenario.goal_tolerance;
  return end;
}

}  // namespace hpomdp
