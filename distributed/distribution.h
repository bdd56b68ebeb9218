// Distributing a stream of independent work items over processes: the one
// loop that `dpmsr verify` and stream `dpmsr robustness` run their graphs
// through, in one process or on MPI ranks (docs/scale-out.md).
//
// The root (rank 0, or the only process) holds the items; each item's work
// turns its payload into a result, on whichever rank is free; the root
// emits every result in item order, so the output is the same whatever the
// number of processes. Items and results are opaque bytes: a command
// encodes what its work needs into the payload and what its emit needs into
// the result.
//
// Single process (LocalDistribution): the items run one after the other in
// the calling thread, each emitted as it ends.
//
// MPI (docs/scale-out.md, built with DPMSR_MPI and launched by mpirun or
// srun): rank 0 hands out items in small batches to whichever rank asks
// (guided: a batch is the remaining items over 4 per rank, at most
// kMaxBatch), computes its own share on a thread of its own, buffers the
// results that arrive early and emits them in order. The other ranks run
// the same command line, but read no input and write nothing: their
// standard output and error go to /dev/null, and whatever fails on them is
// reported by rank 0.
#ifndef DPMSR_DISTRIBUTED_DISTRIBUTION_H_
#define DPMSR_DISTRIBUTED_DISTRIBUTION_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dpmsr {

// The largest batch of items rank 0 hands to a rank at once.
inline constexpr int64_t kMaxBatch = 16;

// What the items of a run are and what becomes of their results; the
// functions run on the root only, but `work`, which runs on every rank.
struct WorkStream {
  // The items' payloads, in order (the root's; empty on the other ranks).
  std::vector<std::string> payloads;
  // The result of one payload. Copied to every thread that runs it, which
  // may outlive the run when the run ends abnormally (until the process
  // ends): it must own what it uses. An exception it throws ends the run:
  // on the root as itself, from another rank as RankFailed.
  std::function<std::string(const std::string& payload)> work;
  // Called on the root with each result, in item order (index into
  // payloads). An exception it throws ends the run.
  std::function<void(int64_t index, const std::string& result)> emit;
  // The text of the Interrupted error when a signal stops the run after
  // `emitted` results were emitted.
  std::function<std::string(int64_t emitted)> interrupted_where;
};

// A failure on another rank, reported by rank 0: what() is the text of its
// error ("rank 2: verifying graph 3 of 9 ...: REASON" without "error: "),
// status() the exit status it had.
class RankFailed : public std::runtime_error {
 public:
  RankFailed(int status, const std::string& what);
  int status() const { return status_; }

 private:
  int status_;
};

// Thrown on a rank other than 0 when rank 0 ends the run before it
// started (bad input on rank 0): the process exits with status() and
// prints nothing, rank 0 having printed the error.
class QuietExit : public std::runtime_error {
 public:
  explicit QuietExit(int status);
  int status() const { return status_; }

 private:
  int status_;
};

// Runs items over processes.
class Distribution {
 public:
  virtual ~Distribution() = default;
  // The number of processes (1 without MPI).
  virtual int size() const = 0;
  // Whether this process is the root: it reads the input, emits the
  // results and prints.
  virtual bool is_root() const = 0;
  // Runs every item of `stream` and emits the results in order. SIGINT or
  // SIGTERM (model/interrupt.h) stops it with Interrupted(signal,
  // interrupted_where(emitted)): in one process before the next item
  // starts, on MPI ranks as soon as the root or any rank received it
  // (results not yet emitted are dropped). On a rank other than the root,
  // returns when the root's run is complete.
  virtual void Run(const WorkStream& stream) = 0;
};

// One process: every item in the calling thread, in order.
class LocalDistribution : public Distribution {
 public:
  int size() const override { return 1; }
  bool is_root() const override { return true; }
  void Run(const WorkStream& stream) override;
};

// The distribution of this process: the MPI ranks when DistributedSession
// started MPI with more than one rank, else a LocalDistribution.
Distribution& CurrentDistribution();

// Whether this process was started by an MPI launcher (OpenMPI's mpirun
// sets OMPI_COMM_WORLD_SIZE, PMIx launchers such as srun --mpi=pmix
// PMIX_RANK, PMI-1 launchers PMI_RANK).
bool LaunchedByMpi();

// Whether this binary was built with MPI (DPMSR_MPI).
bool BuiltWithMpi();

// The MPI session of the dpmsr binary: constructed first in main, it
// starts MPI when LaunchedByMpi() and BuiltWithMpi() (else does nothing),
// and silences the standard output and error of the ranks other than 0.
// Finish(status) ends it with the command's exit status and returns the
// status the process exits with: it tells the other ranks to exit with it
// when rank 0 ended before its run started (bad input), aborts every rank
// (MPI_Abort, exit status `status`) when rank 0 ended abnormally during
// its run (an interrupt, a failed write, a lost rank), and finalizes MPI.
class DistributedSession {
 public:
  DistributedSession();
  ~DistributedSession();
  DistributedSession(const DistributedSession&) = delete;
  DistributedSession& operator=(const DistributedSession&) = delete;
  int Finish(int status);
};

namespace internal {
// The MPI distribution (distributed/mpi_distribution.cc), or null when not
// built with MPI or not launched by MPI; set up by DistributedSession.
std::unique_ptr<Distribution> StartMpi();
// Ends MPI as DistributedSession::Finish says.
int FinishMpi(int status);
}  // namespace internal

}  // namespace dpmsr

#endif  // DPMSR_DISTRIBUTED_DISTRIBUTION_H_
