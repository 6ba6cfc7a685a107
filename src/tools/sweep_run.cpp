// Running a sweep: the grid, then the exact bisection of every boundary
// (docs/sweep.md).  Results are stored in grid / task order, so they do not
// depend on the thread count.
#include "wrenchcert/sweep.h"

#include "tools/parallel.h"
#include "tools/sweep_refine.h"

#include <algorithm>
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
  Analysis a = analyze(m, analyze_options(limits));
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

namespace internal {

std::vector<Rational> grid_values(const SweepSpec& spec, int i0, int i1) {
  std::vector<Rational> v{spec.parameters[0].value(i0)};
  if (spec.parameters.size() == 2) v.push_back(spec.parameters[1].value(i1));
  return v;
}

std::vector<BoundaryTask> boundary_tasks(const SweepResult& r) {
  const std::size_t dims = r.parameters.size();
  const int s0 = r.parameters[0].steps, s1 = dims == 2 ? r.parameters[1].steps : 1;
  std::vector<BoundaryTask> tasks;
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
  return tasks;
}

std::size_t cell_index(const SweepResult& r, const BoundaryTask& t) {
  const std::size_t s1 = r.parameters.size() == 2 ? static_cast<std::size_t>(r.parameters[1].steps) : 1;
  return static_cast<std::size_t>(t.i0) * s1 + static_cast<std::size_t>(t.i1);
}

std::vector<Rational> refine_targets(const SweepSpec& spec) {
  std::vector<Rational> target(spec.parameters.size());
  for (std::size_t d = 0; d < target.size(); ++d)
    target[d] = spec.refine_width * (spec.parameters[d].to - spec.parameters[d].from);
  return target;
}

std::size_t bisection_steps(const SweepSpec& spec, const std::vector<Rational>& target, int axis) {
  // Each bisection halves the grid spacing until it is below the target.
  const SweepParameter& p = spec.parameters[static_cast<std::size_t>(axis)];
  Rational w = (p.to - p.from) / (p.steps - 1);
  std::size_t steps = 0;
  while (w > target[static_cast<std::size_t>(axis)]) {
    w /= 2;
    ++steps;
  }
  return steps;
}

Boundary refine_boundary(const SweepSpec& spec, const SweepResult& grid, const BoundaryTask& t,
                         const std::vector<Rational>& target, const InputLimits& limits, std::size_t& analyses,
                         const std::function<void()>& tick) {
  analyses = 0;
  Boundary b;
  b.kind = t.kind;
  b.axis = t.axis;
  b.cell = {t.i0};
  if (spec.parameters.size() == 2) b.cell.push_back(t.i1);
  b.lo_sample = grid.at(t.i0, t.i1);
  b.hi_sample = grid.at(t.i0 + (t.axis == 0), t.i1 + (t.axis == 1));
  b.fixed = b.lo_sample.values;
  std::size_t ax = static_cast<std::size_t>(t.axis);
  b.lo = b.lo_sample.values[ax];
  b.hi = b.hi_sample.values[ax];
  const std::string lo_label = verdict_label(b.lo_sample, t.kind);
  while (b.hi - b.lo > target[ax]) {
    std::vector<Rational> v = b.fixed;
    v[ax] = (b.lo + b.hi) / 2;
    SweepSample mid = sample_at(spec, v, limits);
    ++analyses;
    if (tick) tick();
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
  return b;
}

}  // namespace internal

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  using namespace internal;
  const int jobs = resolve_jobs(options.jobs);
  SweepResult r;
  r.parameters = spec.parameters;
  r.refine_width = spec.refine_width;
  const std::size_t dims = spec.parameters.size();
  const std::size_t s1 = dims == 2 ? static_cast<std::size_t>(spec.parameters[1].steps) : 1;
  const std::size_t count = static_cast<std::size_t>(spec.parameters[0].steps) * s1;

  std::mutex progress_mutex;
  std::size_t done = 0, total = count;
  auto tick = [&] {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  };

  r.grid.resize(count);
  parallel_for(count, jobs, [&](std::size_t idx) {
    r.grid[idx] = sample_at(spec, grid_values(spec, static_cast<int>(idx / s1), static_cast<int>(idx % s1)), options.limits);
    tick();
  });

  const std::vector<BoundaryTask> tasks = boundary_tasks(r);
  const std::vector<Rational> target = refine_targets(spec);
  {
    std::lock_guard<std::mutex> lock(progress_mutex);
    for (const auto& t : tasks) total += bisection_steps(spec, target, t.axis);
  }
  std::vector<std::size_t> per_task_analyses(tasks.size());
  r.boundaries.resize(tasks.size());
  parallel_for(tasks.size(), jobs, [&](std::size_t ti) {
    r.boundaries[ti] = refine_boundary(spec, r, tasks[ti], target, options.limits, per_task_analyses[ti], tick);
  });
  r.analyses = count;
  for (auto n : per_task_analyses) r.analyses += n;
  return r;
}

}  // namespace wrenchcert
