#include "tools/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace wrenchcert::internal {

int resolve_jobs(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      std::size_t i = next++;
      if (i >= count || failed) return;
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), std::max<std::size_t>(count, 1));
  if (n <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < n; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

namespace {

struct Slot {
  std::function<std::string()> work;
  std::string result;
  bool done = false;
};

}  // namespace

void ordered_map(int jobs, std::size_t window, const std::function<std::optional<OrderedJob>()>& next,
                 const std::function<void(std::string&&)>& emit) {
  window = std::max<std::size_t>(window, 1);
  if (jobs <= 1) {
    while (auto job = next()) emit(job->done ? std::move(*job->done) : job->work());
    return;
  }
  std::mutex m;
  std::condition_variable work_ready, result_ready;
  std::deque<std::shared_ptr<Slot>> queue;  // waiting for a worker
  bool stop = false;
  auto worker = [&] {
    for (;;) {
      std::shared_ptr<Slot> s;
      {
        std::unique_lock<std::mutex> lock(m);
        work_ready.wait(lock, [&] { return stop || !queue.empty(); });
        if (queue.empty()) return;
        s = std::move(queue.front());
        queue.pop_front();
      }
      std::string r = s->work();
      {
        std::lock_guard<std::mutex> lock(m);
        s->result = std::move(r);
        s->done = true;
      }
      result_ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
  auto shut_down = [&] {
    {
      std::lock_guard<std::mutex> lock(m);
      stop = true;
      queue.clear();
    }
    work_ready.notify_all();
    for (auto& t : threads) t.join();
  };
  std::deque<std::shared_ptr<Slot>> in_flight;  // in job order
  // Emit the finished jobs at the front; with `wait`, wait for the first.
  auto emit_ready = [&](bool wait) {
    while (!in_flight.empty()) {
      std::string r;
      {
        std::unique_lock<std::mutex> lock(m);
        if (wait) result_ready.wait(lock, [&] { return in_flight.front()->done; });
        if (!in_flight.front()->done) return;
        r = std::move(in_flight.front()->result);
      }
      in_flight.pop_front();
      emit(std::move(r));
      wait = false;
    }
  };
  try {
    for (;;) {
      if (in_flight.size() >= window) emit_ready(true);
      auto job = next();
      if (!job) break;
      auto s = std::make_shared<Slot>();
      if (job->done) {
        s->result = std::move(*job->done);
        s->done = true;
      } else {
        s->work = std::move(job->work);
        {
          std::lock_guard<std::mutex> lock(m);
          queue.push_back(s);
        }
        work_ready.notify_one();
      }
      in_flight.push_back(std::move(s));
      emit_ready(false);
    }
    while (!in_flight.empty()) emit_ready(true);
  } catch (...) {
    shut_down();
    throw;
  }
  shut_down();
}

}  // namespace wrenchcert::internal
