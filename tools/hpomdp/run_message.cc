#include "tools/hpomdp/run_message.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

namespace hpomdp {

namespace {

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

template <typename T>
T Field(const nlohmann::json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw std::runtime_error(std::string("run message: no field '") + name + "'");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("run message: field '") + name + "': " + e.what());
  }
}

}  // namespace

std::string EncodeRunMessage(const RunMessage& m) {
  const EpisodeResult& r = m.record;
  const nlohmann::json j{{"planner", m.planner},
                         {"run", r.run},
                         {"seed", r.seed},
                         {"error", r.error},
                         {"terminated", r.terminated},
                         {"success", r.success},
                         {"steps", r.steps},
                         {"replans", r.replans},
                         {"failed_replans", r.failed_replans},
                         {"first_plan_time_s", r.first_plan_time_s},
                         {"total_plan_time_s", r.total_plan_time_s},
                         {"plan_times_s", r.plan_times_s},
                         {"plan_cpu_times_s", r.plan_cpu_times_s},
                         {"wall_time_s", r.wall_time_s},
                         {"final_error", ToVector(r.final_error)},
                         {"final_max_cov_eig", r.final_max_cov_eig},
                         {"mode_sequence", r.mode_sequence},
                         {"chosen_sequence", r.first_plan.hierarchical.mode_sequence},
                         {"csv", m.csv},
                         {"figure_svg", m.figure_svg}};
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
  return std::string(bytes.begin(), bytes.end());
}

RunMessage DecodeRunMessage(const std::string& bytes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::from_cbor(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("run message: not CBOR: ") + e.what());
  }
  if (!j.is_object()) throw std::runtime_error("run message: not a CBOR map");
  RunMessage m;
  EpisodeResult& r = m.record;
  m.planner = Field<int>(j, "planner");
  r.run = Field<int>(j, "run");
  r.seed = Field<uint64_t>(j, "seed");
  r.error = Field<std::string>(j, "error");
  r.terminated = Field<bool>(j, "terminated");
  r.success = Field<bool>(j, "success");
  r.steps = Field<int>(j, "steps");
  r.replans = Field<int>(j, "replans");
  r.failed_replans = Field<int>(j, "failed_replans");
  r.first_plan_time_s = Field<double>(j, "first_plan_time_s");
  r.total_plan_time_s = Field<double>(j, "total_plan_time_s");
  r.plan_times_s = Field<std::vector<double>>(j, "plan_times_s");
  r.plan_cpu_times_s = Field<std::vector<double>>(j, "plan_cpu_times_s");
  r.wall_time_s = Field<double>(j, "wall_time_s");
  const auto error = Field<std::vector<double>>(j, "final_error");
  r.final_error = Eigen::Map<const Eigen::VectorXd>(error.data(), error.size());
  r.final_max_cov_eig = Field<double>(j, "final_max_cov_eig");
  r.mode_sequence = Field<std::vector<std::string>>(j, "mode_sequence");
  r.first_plan.hierarchical.mode_sequence = Field<std::vector<std::string>>(j, "chosen_sequence");
  m.csv = Field<std::string>(j, "csv");
  m.figure_svg = Field<std::string>(j, "figure_svg");
  return m;
}

}  // namespace hpomdp
