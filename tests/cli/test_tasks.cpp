// run_tasks (examples/shake/runs.hpp), the worker pool of `shake sweep` and `reproduce`:
// a thread that cannot be started (std::system_error, e.g. `--jobs` beyond the process's
// thread limit) used to terminate the process ("terminate called without an active
// exception": the std::thread objects already started were destroyed joinable).
#include <atomic>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <tuple>
#include <vector>

#include <doctest/doctest.h>

#include "runs.hpp"

namespace {

std::vector<shake::Task> counting_tasks(int n, std::atomic<int>& ran) {
  std::vector<shake::Task> tasks;
  for (int i = 0; i < n; ++i)
    tasks.push_back({"task " + std::to_string(i), static_cast<double>(i % 3), [i, &ran] {
                       ++ran;
                       return nlohmann::json{{"i", i}};
                     }});
  return tasks;
}

}  // namespace

TEST_CASE("run_tasks: threads that cannot be started leave their tasks to the others") {
  for (int can_start : {0, 1, 2}) {
    CAPTURE(can_start);
    int started = 0;
    auto start = [&](std::function<void()> f) {
      if (started >= can_start)
        throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                                "thread");
      ++started;
      return std::thread(std::move(f));
    };
    std::atomic<int> ran{0};
    const auto r = shake::run_tasks(counting_tasks(7, ran), 6, {}, start);
    CHECK(started == can_start);
    CHECK(ran == 7);
    REQUIRE(r.size() == 7);
    for (int i = 0; i < 7; ++i) CHECK(r[i].at("i") == i);  // in the order given
  }
}

TEST_CASE("run_tasks: at most one thread per task, at least one") {
  for (auto [jobs, n, want] : {std::tuple{1000, 3, 3}, std::tuple{2, 5, 2}, std::tuple{1, 0, 1}}) {
    CAPTURE(jobs);
    CAPTURE(n);
    int started = 0;
    auto start = [&](std::function<void()> f) {
      ++started;
      return std::thread(std::move(f));
    };
    std::atomic<int> ran{0};
    const auto r = shake::run_tasks(counting_tasks(n, ran), jobs, {}, start);
    CHECK(started == want);
    CHECK(ran == n);
    CHECK(r.size() == static_cast<std::size_t>(n));
  }
}

TEST_CASE("run_tasks: a failed task is reported by name after the others ran") {
  std::atomic<int> ran{0};
  auto tasks = counting_tasks(4, ran);
  tasks[2].run = [] () -> nlohmann::json { throw std::runtime_error("boom"); };
  try {
    shake::run_tasks(std::move(tasks), 2);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("1 run(s) failed:\n  task 2: boom") != std::string::npos);
  }
  CHECK(ran == 3);
}
