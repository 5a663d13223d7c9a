#pragma once
// The ranks of an MPI job: `mpirun -np K shake sweep|reproduce ...` spreads the points over
// K processes (docs/parallel.md, "Distributed sweeps"). The library's headers know nothing
// of MPI; only this part of the command line does, in ranks.cpp, and only when shake was
// built with MPI (CMake option SHAKEN_WITH_MPI). Started without a launcher, shake never
// initialises MPI and runs as one process, as before.
//
// The protocol: every rank builds the same list of tasks from the same command line (the
// list is pure: nothing on disk is touched while it is built); after a barrier rank 0 alone
// prepares the folders; then rank 0 hands out task indices, longest first, to whichever
// rank asks (itself included, on a thread beside its dispatcher), so that the runs, which
// differ in cost by 100x, balance dynamically. A task writes the same files whichever rank
// runs it, so the output is the single-process command's whatever K. At the end rank 0
// sends every rank the job's exit status.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <shaken/hydro/partition.hpp>

#include <nlohmann/json.hpp>

#include "runs.hpp"

namespace shake {

struct Ranks {
  int rank = 0;  ///< this process's rank
  int size = 1;  ///< the job's number of ranks (1 without MPI)
  bool distributed() const noexcept { return size > 1; }
  bool leader() const noexcept { return rank == 0; }
};

/// The MPI session of the process: MPI_Init_thread in the constructor if a launcher
/// (mpirun, srun) started the process, MPI_Finalize in the destructor once the job has
/// agreed on its end (finish()). A rank that leaves without that agreement (an error on it
/// alone) does not finalize: its exit ends the job (mpirun stops the other ranks and says
/// which rank failed with which status), where MPI_Finalize would wait for ranks that wait
/// for it. Throws InvalidParameter if a launcher started several ranks of a shake built
/// without MPI (each would run the whole command into the same folders).
class RankSession {
 public:
  RankSession();
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;
  /// The job ends normally here: every rank has finished its part.
  void finish() noexcept { agreed_ = true; }

 private:
  bool active_ = false, agreed_ = false;
};

/// This process's place in the job (rank 0 of 1 until a RankSession has started MPI).
const Ranks& ranks() noexcept;

/// Whether this shake was built with MPI.
bool built_with_mpi() noexcept;

/// The job's ranks compute one run together (`mpirun -np K shake hydro`: main says so
/// before the run) rather than one run each (sweeps).
void divide_the_run() noexcept;
/// Whether the job divides one run over its ranks (divide_the_run, in a job of several).
bool run_divided() noexcept;
/// Whether this process writes its run's files: in a divided run rank 0 alone does.
bool writes_run_files() noexcept;
/// In a divided run that ends on a decision every rank took together (a stop signal, the
/// watchdog, a bad parameter), after rank 0 has said why: every rank waits for the others
/// here, so that none leaves first and has mpirun stop rank 0 before it has written its
/// checkpoint and its message. Nothing otherwise. Returns whether it waited: the job has
/// then agreed on its end, and may finalize MPI (RankSession::finish).
bool end_together();

/// The ranks of this job as the processes of a decomposed continuum grid of counts (nx, ny)
/// columns of nz points (shaken/mpi/exchange.hpp, MPI_Dims_create's process grid) when they
/// compute one run together (divide_the_run); null otherwise, and in a job of one rank.
/// InvalidParameter if the grid is too narrow for the ranks.
std::shared_ptr<shaken::hydro::Exchange> grid_exchange(std::array<int, 2> counts, int nz);

/// InvalidParameter (naming the ranks and the process grid) unless the job's ranks can
/// divide a grid of counts (nx, ny) columns among them (grid_exchange's rule).
void check_divisible(std::array<int, 2> counts);

/// Every rank waits here until all have arrived (sleeping, not spinning); nothing alone.
void rank_barrier();

/// Thrown on ranks other than 0 at the end of run_tasks_over_ranks when the job ends with
/// a non-zero status: rank 0 says why; the others leave with its status, silently.
struct RankExit {
  int status;
};

/// run_tasks over the ranks of the job, one task at a time per rank, longest first, handed
/// out dynamically by rank 0. Rank 0 prints the progress of all ranks (TaskBoard) and ends
/// as run_tasks does (runtime_error naming the failures, Interrupted after a stop signal,
/// which mpirun passes to every rank); the other ranks end quietly, or with RankExit.
/// Returns the manifests of the tasks this rank ran (null for the others).
std::vector<nlohmann::json> run_tasks_over_ranks(const std::vector<Task>& tasks,
                                                 const std::string& resume_dir);

/// run_tasks_over_ranks in an MPI job of several ranks, run_tasks otherwise.
inline std::vector<nlohmann::json> run_all(std::vector<Task> tasks, int jobs,
                                           const std::string& resume_dir) {
  if (ranks().distributed()) return run_tasks_over_ranks(tasks, resume_dir);
  return run_tasks(std::move(tasks), jobs, resume_dir);
}

}  // namespace shake
