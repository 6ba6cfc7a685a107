// The two passes of a sweep as separate pieces (docs/sweep.md#exact-boundaries,
// docs/scale-out.md#sweeps): the grid, the boundary tasks it implies, and
// the refinement of one task, which depends on the grid and its own task
// only -- so the tasks may be refined in any order, on any machine, and
// run_sweep, the sharded passes and merge give the same boundaries.
#pragma once

#include "wrenchcert/sweep.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace wrenchcert::internal {

/// A neighbouring pair of grid points whose verdicts of `kind` differ:
/// the cell (i0, i1) and its neighbour along `axis`.
struct BoundaryTask {
  BoundaryKind kind = BoundaryKind::stability;
  int axis = 0;
  int i0 = 0, i1 = 0;
};

/// Grid values of point (i0, i1) (i1 ignored for one parameter).
std::vector<Rational> grid_values(const SweepSpec& spec, int i0, int i1);

/// The tasks of a grid (r.parameters and r.grid filled), in (cell, axis,
/// kind) order: the order of SweepResult::boundaries.
std::vector<BoundaryTask> boundary_tasks(const SweepResult& r);

/// Row-major index of a task's cell (i0 * steps1 + i1).
std::size_t cell_index(const SweepResult& r, const BoundaryTask& t);

/// The bisection target hi - lo <= target[axis] (refine_width times the range).
std::vector<Rational> refine_targets(const SweepSpec& spec);
/// The number of bisection steps of a task along `axis` (for progress totals).
std::size_t bisection_steps(const SweepSpec& spec, const std::vector<Rational>& target, int axis);

/// Bisect one task exactly; `analyses` gets the number of analyze() calls,
/// `tick` is called after each.  Throws InputError as sample_at does.
Boundary refine_boundary(const SweepSpec& spec, const SweepResult& grid, const BoundaryTask& task,
                         const std::vector<Rational>& target, const InputLimits& limits, std::size_t& analyses,
                         const std::function<void()>& tick);

}  // namespace wrenchcert::internal
