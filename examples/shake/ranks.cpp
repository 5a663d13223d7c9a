// The ranks of an MPI job (ranks.hpp): the session, the barrier and the dispatcher of
// run_tasks_over_ranks. Compiled with MPI when SHAKE_WITH_MPI is defined (CMake option
// SHAKEN_WITH_MPI); without it, shake is one process and refuses to be several.
#include "ranks.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include <shaken/core/error.hpp>

#ifdef SHAKE_WITH_MPI
#include <mpi.h>

#include <shaken/mpi/exchange.hpp>
#endif

namespace shake {

namespace {

Ranks the_ranks;
bool one_run = false;  // divide_the_run()

/// The size a launcher announces in the environment: Open MPI's mpirun
/// (OMPI_COMM_WORLD_SIZE), MPICH's and Slurm's PMI (PMI_SIZE); 0 if only PMIx says a
/// launcher started the process (PMIX_RANK); -1 if none did.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return std::getenv("PMIX_RANK") ? 0 : -1;
}

}  // namespace

const Ranks& ranks() noexcept { return the_ranks; }
void divide_the_run() noexcept { one_run = true; }
bool run_divided() noexcept { return one_run && the_ranks.distributed(); }
bool writes_run_files() noexcept { return !one_run || the_ranks.leader(); }
bool end_together() {
  if (!run_divided()) return false;
  rank_barrier();
  return true;
}

#ifndef SHAKE_WITH_MPI

bool built_with_mpi() noexcept { return false; }

RankSession::RankSession() {
  if (const int k = launcher_size(); k > 1)
    throw shaken::InvalidParameter("mpirun -np", std::to_string(k),
                                   "1: this shake was built without MPI (configure with -DSHAKEN_WITH_MPI=ON "
                                   "and install libopenmpi-dev; scripts/deps.sh)");
}
RankSession::~RankSession() = default;
void rank_barrier() {}
std::shared_ptr<shaken::hydro::Exchange> grid_exchange(std::array<int, 2>, int) { return nullptr; }
void check_divisible(std::array<int, 2>) {}
std::vector<nlohmann::json> run_tasks_over_ranks(const std::vector<Task>& tasks, const std::string& resume_dir) {
  return run_tasks(tasks, 1, resume_dir);  // never reached: ranks() is 0 of 1
}

#else

bool built_with_mpi() noexcept { return true; }

namespace {

bool job_agreed = false;  ///< every rank has reached the agreed end of the job
constexpr int tag_ask = 1;   ///< rank r -> 0: the report of r's last task, and a request
constexpr int tag_task = 2;  ///< 0 -> r: the index of r's next task, or -1: none left
constexpr int tag_end = 3;   ///< 0 -> r: the job's exit status

/// Waits for a request by testing it every millisecond: a blocking MPI wait spins on a
/// core, which on a machine with as many ranks as cores takes it from a rank's run.
void wait_for(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

/// A fingerprint of the task list, so that rank 0 can check that every rank built the
/// same one (the same command line gives the same list; anything else is refused).
std::string fingerprint(const std::vector<Task>& tasks) {
  std::string all = std::to_string(tasks.size());
  for (const auto& t : tasks) all += "\n" + t.label;
  return std::to_string(std::hash<std::string>{}(all));
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

/// Rank 0: hands out the tasks, longest first, to its own task thread and to every rank
/// that asks, records what each rank reports, and ends the job with the same status for all.
std::vector<nlohmann::json> lead(const std::vector<Task>& tasks, const std::string& resume_dir) {
  const std::vector<std::size_t> order = longest_first(tasks);
  std::mutex mutex;
  std::size_t next = 0;
  bool halted = false;  // a task was stopped by a signal: no further task starts
  auto claim = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(mutex);
    if (halted || stop_requested() || next >= order.size()) return std::nullopt;
    return order[next++];
  };
  auto halt_if_stopped = [&](const Outcome& o) {
    std::lock_guard lock(mutex);
    if (o.kind == Outcome::stopped) halted = true;
  };
  TaskBoard board(tasks);
  std::vector<nlohmann::json> results(tasks.size());
  auto own = [&] {  // rank 0's share, on a thread: the main thread stays free for MPI
    while (const auto i = claim()) {
      board.started(tasks[*i], " on rank 0");
      Outcome o = execute(tasks[*i]);
      halt_if_stopped(o);
      board.ended(tasks[*i], o, " on rank 0");
      results[*i] = std::move(o.manifest);
    }
  };
  std::thread local;
  try {
    local = std::thread(own);
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "shake: rank 0 runs no task itself (its task thread did not start: %s)\n", e.what());
  }
  const std::string mine = fingerprint(tasks);
  for (int released = 0, others = the_ranks.size - 1; released < others;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_ask, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    const int from = status.MPI_SOURCE;
    MPI_Recv(text.data(), length, MPI_CHAR, from, tag_ask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::string where = " on rank " + std::to_string(from);
    const auto report = nlohmann::json::parse(text);
    if (report.contains("fingerprint") && report["fingerprint"] != mine) {
      std::fprintf(stderr, "shake: rank %d built another list of runs than rank 0 (a different command "
                   "line or binary); the job stops\n", from);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (report.contains("index")) {
      const Task& t = tasks.at(report["index"].get<std::size_t>());
      Outcome o;
      o.kind = static_cast<Outcome::Kind>(report["kind"].get<int>());
      o.message = report["message"].get<std::string>();
      o.manifest = {{"wall_time_s", report["wall_time_s"].get<double>()}};
      halt_if_stopped(o);
      board.ended(t, o, where);
    }
    const auto i = claim();
    const int index = i ? static_cast<int>(*i) : -1;
    if (i)
      board.started(tasks[*i], where);
    else
      ++released;
    MPI_Send(&index, 1, MPI_INT, from, tag_task, MPI_COMM_WORLD);
  }
  if (local.joinable()) local.join();
  const int status = board.status();
  for (int r = 1; r < the_ranks.size; ++r) MPI_Send(&status, 1, MPI_INT, r, tag_end, MPI_COMM_WORLD);
  job_agreed = true;
  board.conclude(resume_dir);
  return results;
}

/// Rank r > 0: asks rank 0 for a task, runs it, reports, until there is none left; then
/// waits for the job's status.
std::vector<nlohmann::json> follow(const std::vector<Task>& tasks) {
  std::vector<nlohmann::json> results(tasks.size());
  nlohmann::json report = {{"fingerprint", fingerprint(tasks)}};
  for (;;) {
    send_text(report.dump(), 0, tag_ask);
    int index = -1;
    MPI_Request request;
    MPI_Irecv(&index, 1, MPI_INT, 0, tag_task, MPI_COMM_WORLD, &request);
    wait_for(request);
    if (index < 0) break;
    const auto i = static_cast<std::size_t>(index);
    Outcome o = execute(tasks.at(i));
    report = {{"index", i},
              {"kind", static_cast<int>(o.kind)},
              {"message", o.message},
              {"wall_time_s", o.manifest.is_object() ? o.manifest.value("wall_time_s", 0.0) : 0.0}};
    results[i] = std::move(o.manifest);
  }
  int status = 0;
  MPI_Request request;
  MPI_Irecv(&status, 1, MPI_INT, 0, tag_end, MPI_COMM_WORLD, &request);
  wait_for(request);
  job_agreed = true;
  if (status != 0) throw RankExit{status};
  return results;
}

}  // namespace

RankSession::RankSession() {
  if (launcher_size() < 0) return;  // started alone: no MPI at all
  int provided = 0;
  // funneled: only the main thread calls MPI (rank 0's task thread and the engines' threads
  // never do)
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &the_ranks.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &the_ranks.size);
}

RankSession::~RankSession() {
  if (!active_ || !(job_agreed || agreed_)) return;  // see ranks.hpp: the exit ends the job
  rank_barrier();  // sleeping, where MPI_Finalize's own wait would not
  MPI_Finalize();
}

void rank_barrier() {
  if (!the_ranks.distributed()) return;
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  wait_for(request);
}

std::shared_ptr<shaken::hydro::Exchange> grid_exchange(std::array<int, 2> counts, int nz) {
  if (!the_ranks.distributed() || !one_run) return nullptr;
  return std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, counts, nz);
}

void check_divisible(std::array<int, 2> counts) {
  shaken::mpi::CartesianExchange::process_grid(the_ranks.size, counts);
}

std::vector<nlohmann::json> run_tasks_over_ranks(const std::vector<Task>& tasks, const std::string& resume_dir) {
  install_stop_handlers();
  return the_ranks.leader() ? lead(tasks, resume_dir) : follow(tasks);
}

#endif

}  // namespace shake
