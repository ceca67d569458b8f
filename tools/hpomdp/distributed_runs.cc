#include "tools/hpomdp/distributed_runs.h"

#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>

namespace hpomdp {

namespace {

constexpr auto kPoll = std::chrono::milliseconds(2);

// A fault-injection variable's run index (docs/scaling.md), -1 when unset.
int FaultRun(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::atoi(value) : -1;
}

// kDone's text: "<planner index> <what failed, or nothing>".
std::string DoneText(int index, const std::string& error) {
  return std::to_string(index) + " " + error;
}

int DoneIndex(const std::string& text) { return std::atoi(text.c_str()); }

std::string DoneError(const std::string& text) {
  const std::size_t space = text.find(' ');
  return space == std::string::npos ? "" : text.substr(space + 1);
}

}  // namespace

// Rank 0's state of one planner's runs, shared with the thread that runs the rank's own share.
struct DistributedRuns::Planner {
  int index = 0;
  std::string name;
  WriteRun write;
  std::mutex mutex;
  // Set when rank 0 has taken the results: no run is written after it.
  bool closed = false;
  std::vector<char> finished;
  std::vector<EpisodeResult> records;
  std::vector<char> done;  // by rank: its share is over
  std::atomic<bool> local_done{false};
  std::string local_error;

  // Writes a finished run's outputs once, unless the results were taken.
  void Accept(RunMessage m) {
    std::lock_guard<std::mutex> lock(mutex);
    const int i = m.record.run;
    if (closed || i < 0 || i >= static_cast<int>(finished.size()) || finished[i]) return;
    write(m);
    records[i] = std::move(m.record);
    finished[i] = 1;
  }
};

DistributedRuns::DistributedRuns(RunDistribution* distribution, const std::atomic<bool>* stop)
    : distribution_(distribution),
      stop_(stop),
      throw_run_(FaultRun("HPOMDP_FAULT_RANK_THROW_RUN")),
      crash_run_(FaultRun("HPOMDP_FAULT_RANK_CRASH_RUN")) {}

DistributedRuns::~DistributedRuns() {
  for (auto& t : threads_) t.join();
}

EmitRun DistributedRuns::FaultHooks(EmitRun emit) const {
  if (throw_run_ < 0 && crash_run_ < 0) return emit;
  return [emit = std::move(emit), throw_run = throw_run_, crash_run = crash_run_](RunMessage m) {
    if (m.record.run == crash_run) std::abort();
    if (m.record.run == throw_run) {
      throw std::runtime_error("fault injection (HPOMDP_FAULT_RANK_THROW_RUN): run " +
                               std::to_string(throw_run) + " threw");
    }
    emit(std::move(m));
  };
}

// A rank other than 0: its share, each run sent as it finishes, then the end of the share.
PlannerRuns DistributedRuns::RunOnRank(int index, const ExperimentOptions& options,
                                       const RankRuns& runs) {
  PlannerRuns own;
  std::string error;
  try {
    own = runs(options, FaultHooks([this, index](RunMessage m) {
                 m.planner = index;
                 distribution_->Send(RunDistribution::kRun, EncodeRunMessage(m));
               }));
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "an exception that is not a std::exception";
  }
  distribution_->Send(RunDistribution::kDone, DoneText(index, error));
  return own;
}

void DistributedRuns::Handle(const RunDistribution::Message& message, Planner* planner) {
  const auto start = std::chrono::steady_clock::now();
  if (message.tag == RunDistribution::kRun) {
    RunMessage m = DecodeRunMessage(message.bytes);
    if (m.planner != planner->index) {
      pending_[m.planner].push_back(message);
      return;
    }
    planner->Accept(std::move(m));
    ++gather_.messages;
    gather_.bytes += static_cast<double>(message.bytes.size());
  } else if (message.tag == RunDistribution::kDone) {
    if (DoneIndex(message.bytes) != planner->index) {
      pending_[DoneIndex(message.bytes)].push_back(message);
      return;
    }
    planner->done.at(message.source) = 1;
    const std::string error = DoneError(message.bytes);
    if (!error.empty()) failures_.push_back({message.source, planner->name, error, {}});
  } else {
    throw std::runtime_error("rank " + std::to_string(message.source) + " sent a message of tag " +
                             std::to_string(message.tag));
  }
  gather_.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Rank 0 takes the results: every finished run in order, the others missing; the failed ranks'
// missing runs; after a stop, the ranks not done.
PlannerRuns DistributedRuns::Close(Planner* planner, bool stopped) {
  std::lock_guard<std::mutex> lock(planner->mutex);
  planner->closed = true;
  const int ranks = distribution_->size();
  PlannerRuns result;
  result.planner = planner->name;
  for (int i = 0; i < static_cast<int>(planner->finished.size()); ++i) {
    if (planner->finished[i]) {
      result.runs.push_back(std::move(planner->records[i]));
    } else {
      result.missing.push_back(i);
    }
  }
  if (planner->local_done && !planner->local_error.empty()) {
    failures_.push_back({0, planner->name, planner->local_error, {}});
  }
  for (RankFailure& f : failures_) {
    if (f.planner != planner->name || !f.missing_runs.empty()) continue;
    for (int i : result.missing) {
      if (RankOfRun(i, ranks) == f.rank) f.missing_runs.push_back(i);
    }
  }
  if (stopped) {
    if (!planner->local_done) unfinished_.push_back(0);
    for (int r = 1; r < ranks; ++r) {
      if (!planner->done[r]) unfinished_.push_back(r);
    }
  }
  return result;
}

PlannerRuns DistributedRuns::Run(int index, const std::string& name, ExperimentOptions options,
                                 const RankRuns& runs, const WriteRun& write) {
  options.rank = distribution_->rank();
  options.ranks = distribution_->size();
  if (options.rank != 0) return RunOnRank(index, options, runs);

  auto planner = std::make_shared<Planner>();
  planner->index = index;
  planner->name = name;
  planner->write = write;
  planner->finished.assign(options.runs, 0);
  planner->records.resize(options.runs);
  planner->done.assign(options.ranks, 0);
  planners_.push_back(planner);
  // Rank 0's own share on a thread of its own, so that this one can receive meanwhile.
  threads_.emplace_back([planner, options, runs, emit = FaultHooks([planner](RunMessage m) {
                                                   planner->Accept(std::move(m));
                                                 })] {
    try {
      runs(options, emit);
    } catch (const std::exception& e) {
      planner->local_error = e.what();
    } catch (...) {
      planner->local_error = "an exception that is not a std::exception";
    }
    planner->local_done = true;
  });

  for (const RunDistribution::Message& m : pending_[index]) Handle(m, planner.get());
  pending_.erase(index);
  auto others_done = [&] {
    for (int r = 1; r < options.ranks; ++r) {
      if (!planner->done[r]) return false;
    }
    return true;
  };
  for (RunDistribution::Message m;;) {
    if (stop_ != nullptr && stop_->load()) return Close(planner.get(), true);
    if (distribution_->Receive(&m)) {
      Handle(m, planner.get());
    } else if (planner->local_done && others_done()) {
      break;
    } else {
      std::this_thread::sleep_for(kPoll);
    }
  }
  threads_.back().join();
  threads_.pop_back();
  return Close(planner.get(), false);
}

}  // namespace hpomdp
