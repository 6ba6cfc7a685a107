// Running a sweep: the grid, then the exact bisection of every boundary
// (docs/sweep.md).  Results are stored in grid / task order, so they do not
// depend on the thread count.
#include "wrenchcert/sweep.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace wrenchcert {

const char* to_string(BoundaryKind k) { return k == BoundaryKind::stability ? "stability" : "internal_force"; }

std::string stability_label(const SweepSample& s) { return s.has_stability ? to_string(s.stability) : "n/a"; }
std::string internal_force_label(const SweepSample& s) { return to_string(s.internal_force); }
std::string verdict_label(const SweepSample& s, BoundaryKind k) {
  return k == BoundaryKind::stability ? stability_label(s) : internal_force_label(s);
}

SweepSample sample_at(const SweepSpec& spec, const std::vector<Rational>& values, const InputLimits& limits) {
  Model m = instantiate_model(spec, values, limits);
  Analysis a = analyze(m);
  SweepSample s;
  s.values = values;
  if (a.stability) {
    s.has_stability = true;
    s.stability = a.stability->verdict;
    s.z = a.stability->z;
  }
  s.internal_force = a.internal_force.verdict;
  return s;
}

const SweepSample& SweepResult::at(int i0, int i1) const {
  std::size_t idx = static_cast<std::size_t>(i0);
  if (parameters.size() == 2) idx = idx * static_cast<std::size_t>(parameters[1].steps) + static_cast<std::size_t>(i1);
  return grid.at(idx);
}

namespace {

// Runs task(i) for i in [0, count) on `jobs` threads.  The first exception
// in index order is rethrown, so errors are reproducible too.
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

}  // namespace

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SweepResult r;
  r.parameters = spec.parameters;
  r.refine_width = spec.refine_width;
  const std::size_t dims = spec.parameters.size();
  const int s0 = spec.parameters[0].steps, s1 = dims == 2 ? spec.parameters[1].steps : 1;
  const std::size_t count = static_cast<std::size_t>(s0) * static_cast<std::size_t>(s1);

  std::mutex progress_mutex;
  std::size_t done = 0, total = count;
  auto tick = [&] {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  };

  auto grid_values = [&](int i0, int i1) {
    std::vector<Rational> v{spec.parameters[0].value(i0)};
    if (dims == 2) v.push_back(spec.parameters[1].value(i1));
    return v;
  };
  r.grid.resize(count);
  parallel_for(count, jobs, [&](std::size_t idx) {
    int i0 = static_cast<int>(idx / static_cast<std::size_t>(s1)), i1 = static_cast<int>(idx % static_cast<std::size_t>(s1));
    r.grid[idx] = sample_at(spec, grid_values(i0, i1), options.limits);
    tick();
  });

  // Neighbouring pairs with different verdicts, in (cell, axis, kind) order.
  struct Task {
    BoundaryKind kind;
    int axis;
    int i0, i1;
  };
  std::vector<Task> tasks;
  for (int i0 = 0; i0 < s0; ++i0)
    for (int i1 = 0; i1 < s1; ++i1)
      for (int axis = 0; axis < static_cast<int>(dims); ++axis) {
        int j0 = i0 + (axis == 0), j1 = i1 + (axis == 1);
        if (j0 >= s0 || j1 >= s1) continue;
        const SweepSample &a = r.at(i0, i1), &b = r.at(j0, j1);
        for (BoundaryKind k : {BoundaryKind::stability, BoundaryKind::internal_force}) {
          if (k == BoundaryKind::stability && (!a.has_stability || !b.has_stability)) continue;
          if (verdict_label(a, k) != verdict_label(b, k)) tasks.push_back({k, axis, i0, i1});
        }
      }

  const Rational& width_rel = spec.refine_width;
  std::vector<Rational> target(dims);
  for (std::size_t d = 0; d < dims; ++d) target[d] = width_rel * (spec.parameters[d].to - spec.parameters[d].from);
  {
    std::lock_guard<std::mutex> lock(progress_mutex);
    for (std::size_t d = 0; d < dims; ++d) {
      // Each bisection halves the grid spacing until it is below the target.
      Rational w = (spec.parameters[d].to - spec.parameters[d].from) / (spec.parameters[d].steps - 1);
      std::size_t steps = 0;
      while (w > target[d]) {
        w /= 2;
        ++steps;
      }
      for (const auto& t : tasks)
        if (t.axis == static_cast<int>(d)) total += steps;
    }
  }
  std::vector<std::size_t> per_task_analyses(tasks.size());

  r.boundaries.resize(tasks.size());
  parallel_for(tasks.size(), jobs, [&](std::size_t ti) {
    const Task& t = tasks[ti];
    Boundary b;
    b.kind = t.kind;
    b.axis = t.axis;
    b.cell = {t.i0};
    if (dims == 2) b.cell.push_back(t.i1);
    b.lo_sample = r.at(t.i0, t.i1);
    b.hi_sample = r.at(t.i0 + (t.axis == 0), t.i1 + (t.axis == 1));
    b.fixed = b.lo_sample.values;
    std::size_t ax = static_cast<std::size_t>(t.axis);
    b.lo = b.lo_sample.values[ax];
    b.hi = b.hi_sample.values[ax];
    const std::string lo_label = verdict_label(b.lo_sample, t.kind);
    while (b.hi - b.lo > target[ax]) {
      std::vector<Rational> v = b.fixed;
      v[ax] = (b.lo + b.hi) / 2;
      SweepSample mid = sample_at(spec, v, options.limits);
      ++per_task_analyses[ti];
      tick();
      // Keep lo's verdict at lo; whatever differs from it moves hi, so the
      // two ends always carry different verdicts.
      if (verdict_label(mid, t.kind) == lo_label) {
        b.lo = v[ax];
        b.lo_sample = std::move(mid);
      } else {
        b.hi = v[ax];
        b.hi_sample = std::move(mid);
      }
    }
    r.boundaries[ti] = std::move(b);
  });
  r.analyses = count;
  for (auto n : per_task_analyses) r.analyses += n;
  return r;
}

}  // namespace wrenchcert
