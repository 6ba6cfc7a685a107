// Worker threads for the tools that analyse many independent inputs (sweep,
// batch, certify).  Results never depend on the thread count: they are
// stored or handed back in index order.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace wrenchcert::internal {

/// 0 means std::thread::hardware_concurrency() (at least 1).
int resolve_jobs(int jobs);

/// Runs task(i) for i in [0, count) on `jobs` threads (at most count).  The
/// first exception in index order is rethrown after all threads have
/// stopped, so errors are reproducible too.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

/// A streaming map in input order with a bounded window: `next()` (called on
/// the calling thread, in order) yields the next job or nullopt at the end;
/// a job is either a finished result (`done`) or work for a worker thread
/// (`work`, which must not throw); `emit(result)` is called on the calling
/// thread, strictly in job order.  At most `window` jobs are in flight, so
/// memory is bounded whatever the length of the input.  With jobs <= 1
/// everything runs on the calling thread.  An exception from next or emit
/// stops the workers and is rethrown.
struct OrderedJob {
  std::optional<std::string> done;
  std::function<std::string()> work;
};
void ordered_map(int jobs, std::size_t window, const std::function<std::optional<OrderedJob>()>& next,
                 const std::function<void(std::string&&)>& emit);

}  // namespace wrenchcert::internal
