#pragma once
// Entry points of the `shake` subcommands (one translation unit each), and run_tasks, the
// worker pool of `sweep` and `reproduce`.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "options.hpp"
#include "resume.hpp"

namespace shake {

/// Runs one MD point and writes its folder; returns the manifest.
nlohmann::json run_md(const MdOptions& o, bool show_progress = true);
/// Runs one continuum point and writes its folder; returns the manifest.
nlohmann::json run_hydro(const HydroOptions& o, bool show_progress = true);

struct SweepOptions {
  HydroOptions point;             ///< everything but Γ
  std::vector<double> gammas;     ///< the Γ values
  int jobs = 2;                   ///< points run at once
};
/// Runs the points of a sweep, `jobs` at a time; returns their manifests.
std::vector<nlohmann::json> run_sweep(const SweepOptions& o);

struct ReproduceOptions {
  std::string out = "out/reproduce";
  bool quick = true;
  int jobs = 2;
  std::uint64_t seed = 1;
  std::string scheme = "R", stepper = "explicit";  ///< of the continuum runs (HydroOptions)
  bool md = true, hydro = true, sweeps = true, figures = true;
  bool analyse_only = false;  ///< no runs: tables, claims and figures from existing folders
};
int run_reproduce(const ReproduceOptions& o);

/// "S8_G56.5"
std::string case_name(double S, double Gamma);

struct Task {
  std::string label;
  double cost;  ///< estimated relative cost, for longest-first ordering
  std::function<nlohmann::json()> run;
};

/// Runs tasks on `jobs` threads (at most one per task), longest first; a failed task is
/// reported and the others go on; after SIGINT/SIGTERM no further task is started. Threads
/// that cannot be started (std::system_error) are reported and the tasks run on the threads
/// that could, or on the calling thread. Returns the manifests (null for failed tasks) in the
/// order given; throws Interrupted(resume_dir) if a task was stopped by a signal.
/// `start` starts a thread running its argument (std::thread by default; tests/cli/
/// test_tasks.cpp makes it fail).
inline std::vector<nlohmann::json> run_tasks(
    std::vector<Task> tasks, int jobs, const std::string& resume_dir = {},
    const std::function<std::thread(std::function<void()>)>& start = {}) {
  std::vector<std::size_t> order(tasks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return tasks[a].cost > tasks[b].cost; });
  std::vector<nlohmann::json> results(tasks.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> interrupted{false};
  std::mutex print;
  std::vector<std::string> failures;
  // progress of the whole: elapsed time, and what is left by the tasks' estimated costs
  const auto t0 = std::chrono::steady_clock::now();
  double cost_all = 0.0, cost_done = 0.0;
  for (const auto& t : tasks) cost_all += std::max(0.0, t.cost);
  auto progress = [&](const Task& t) {  // under `print`
    cost_done += std::max(0.0, t.cost);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = cost_done > 0.0 ? el * (cost_all - cost_done) / cost_done : 0.0;
    return "; " + std::to_string(done.load()) + "/" + std::to_string(tasks.size()) + " done, " +
           std::to_string(static_cast<long long>(el)) + " s elapsed, ~" +
           std::to_string(static_cast<long long>(left)) + " s left";
  };
  auto worker = [&] {
    for (std::size_t n; !stop_requested() && (n = next.fetch_add(1)) < order.size();) {
      const Task& t = tasks[order[n]];
      {
        std::lock_guard lock(print);
        std::fprintf(stderr, "shake: start %s\n", t.label.c_str());
      }
      try {
        results[order[n]] = t.run();
        std::lock_guard lock(print);
        ++done;
        std::fprintf(stderr, "shake: done  %s (%.0f s%s)\n", t.label.c_str(),
                     results[order[n]].value("wall_time_s", 0.0), progress(t).c_str());
      } catch (const Interrupted&) {
        interrupted = true;
        std::lock_guard lock(print);
        ++done;
        std::fprintf(stderr, "shake: stopped %s (checkpoint written)\n", t.label.c_str());
      } catch (const std::exception& e) {
        std::lock_guard lock(print);
        ++done;
        failures.push_back(t.label + ": " + e.what());
        std::fprintf(stderr, "shake: FAILED %s: %s%s\n", t.label.c_str(), e.what(), progress(t).c_str());
      }
    }
  };
  install_stop_handlers();
  const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)),
                                                   std::max<std::size_t>(1, tasks.size()));
  std::vector<std::thread> pool;
  pool.reserve(wanted);
  try {
    while (pool.size() < wanted) pool.push_back(start ? start(worker) : std::thread(worker));
  } catch (const std::system_error& e) {  // e.g. --jobs beyond the process's thread limit
    std::fprintf(stderr, "shake: started %zu of %zu worker threads (%s); running on %s\n",
                 pool.size(), wanted, e.what(), pool.empty() ? "this thread" : "those");
  }
  if (pool.empty()) worker();
  for (auto& th : pool) th.join();
  if (!failures.empty()) {
    std::string all;
    for (auto& f : failures) all += "\n  " + f;
    throw std::runtime_error(std::to_string(failures.size()) + " run(s) failed:" + all);
  }
  if (interrupted || stop_requested())
    throw Interrupted(resume_dir.empty() ? std::string("(each point's folder)") : resume_dir);
  return results;
}

}  // namespace shake
