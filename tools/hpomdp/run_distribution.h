#pragma once

#include <string>

namespace hpomdp {

/// The processes of one experiment (docs/scaling.md): under `mpirun -n K` or `srun -n K`, the K
/// ranks of the MPI job; otherwise one process (rank 0 of 1). Rank 0 writes the outputs; every
/// other rank sends its finished runs to it. Built with MPI (HPOMDP_WITH_MPI) this is
/// run_distribution_mpi.cc; without, run_distribution_local.cc, which is always one process.
/// MPI is initialized only when the environment shows a launcher (LaunchSize), so a process
/// started on its own never touches MPI. One per process, made and used by the main thread (the
/// one exception: Send, from any thread, one call at a time).
class RunDistribution {
 public:
  /// What a rank sends to rank 0.
  enum Tag : int {
    /// A finished run (EncodeRunMessage).
    kRun = 1,
    /// The rank's share of one planner's runs is over; the text is "" or what failed.
    kDone = 2,
  };

  /// One message received by rank 0.
  struct Message {
    int source = 0;
    int tag = 0;
    std::string bytes;
  };

  /// Joins the MPI job of the environment (MPI_Init) when there is one. Throws
  /// std::invalid_argument when launched as one of K > 1 processes by a build without MPI.
  RunDistribution();
  /// MPI_Finalize, after waiting for every rank (without spinning), if MPI was initialized.
  ~RunDistribution();
  RunDistribution(const RunDistribution&) = delete;
  RunDistribution& operator=(const RunDistribution&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rank 0's verdict `ok` on every rank (collective: every rank calls it once, at the same
  /// point; the other ranks' argument is ignored).
  bool Agree(bool ok);
  /// Sends `bytes` with `tag` to rank 0 (a rank other than 0).
  void Send(Tag tag, const std::string& bytes);
  /// Rank 0: the next message from any rank into *message (true), or false at once when none
  /// has arrived.
  bool Receive(Message* message);
  /// Ends the job at once with `status` (MPI_Abort): every rank ends. Used by rank 0 after it
  /// wrote what it had, when the experiment was stopped or a rank is lost.
  [[noreturn]] void Abort(int status);

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialized_ = false;
};

/// The launcher's process count from the environment (Open MPI's mpirun: OMPI_COMM_WORLD_SIZE;
/// PMI launchers: PMI_SIZE; Slurm's srun: SLURM_STEP_NUM_TASKS), or 1 when there is none.
int LaunchSize();

/// This process's rank as the launcher's environment gives it (OMPI_COMM_WORLD_RANK, PMI_RANK,
/// PMIX_RANK; Slurm's srun: SLURM_PROCID), or 0 when there is none.
int LaunchRank();

}  // namespace hpomdp
