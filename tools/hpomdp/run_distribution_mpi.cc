// The MPI transport (HPOMDP_WITH_MPI): the ranks of MPI_COMM_WORLD. Waits poll with a short
// sleep rather than block, because Open MPI's blocking calls spin a core, and on rank 0 that core
// is needed by the rank's own runs.
//
// MPI_Comm_rank and MPI_Finalize are called by their profiling names (PMPI_): Debian's sequential
// MUMPS (libdmumps_seq, which Ipopt links) exports dummy MPI_Comm_rank, MPI_Init, MPI_Finalize
// and MPI_Wtime, and being loaded before libmpi it shadows Open MPI's: MPI_Comm_rank then said
// rank 0 on every rank (docs/scaling.md). The PMPI_ names are libmpi's alone.
#include <mpi.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "tools/hpomdp/run_distribution.h"

namespace hpomdp {

namespace {

constexpr auto kPoll = std::chrono::milliseconds(2);
// A send waits for rank 0 to take the message, and rank 0's receive of a large message waits on
// the sender's next test: the sender tests more often (bench/diagrams/gather_bench.cc, 2 ranks,
// load 7 on 2 cores: 3.1 ms of wall time per gathered run with 2 ms, 2.3 ms with 50 us).
constexpr auto kSendPoll = std::chrono::microseconds(50);

void Check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string("MPI: ") + call + ": " + std::string(text, length));
}

// Waits for `request` without spinning a core, testing every `poll`.
void Wait(MPI_Request* request, std::chrono::microseconds poll) {
  for (int done = 0;;) {
    Check(MPI_Test(request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace

RunDistribution::RunDistribution() {
  if (LaunchSize() <= 1) return;  // on its own, or one process of one: no MPI at all
  int provided = 0;
  // Send is called from the runs' threads, one at a time.
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  initialized_ = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (provided < MPI_THREAD_SERIALIZED) {
    throw std::runtime_error("MPI: the library gives no MPI_THREAD_SERIALIZED support");
  }
  Check(PMPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

RunDistribution::~RunDistribution() {
  if (!initialized_) return;
  MPI_Request barrier;
  if (MPI_Ibarrier(MPI_COMM_WORLD, &barrier) == MPI_SUCCESS) {
    for (int done = 0; !done && MPI_Test(&barrier, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS;) {
      std::this_thread::sleep_for(kPoll);
    }
  }
  PMPI_Finalize();
}

bool RunDistribution::Agree(bool ok) {
  if (!initialized_) return ok;
  int value = ok ? 1 : 0;
  MPI_Request request;
  Check(MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  Wait(&request, kPoll);
  return value != 0;
}

void RunDistribution::Send(Tag tag, const std::string& bytes) {
  if (!initialized_ || rank_ == 0) {
    throw std::logic_error("RunDistribution::Send: only a rank other than 0 sends");
  }
  MPI_Request request;
  Check(MPI_Issend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD,
                   &request),
        "MPI_Issend");
  Wait(&request, kSendPoll);
}

bool RunDistribution::Receive(Message* message) {
  if (!initialized_) return false;
  int arrived = 0;
  MPI_Status status;
  Check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
  if (!arrived) return false;
  int count = 0;
  Check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  message->source = status.MPI_SOURCE;
  message->tag = status.MPI_TAG;
  message->bytes.resize(count);
  Check(MPI_Recv(message->bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return true;
}

void RunDistribution::Abort(int status) {
  if (initialized_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

}  // namespace hpomdp
