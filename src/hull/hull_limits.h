// The work bound of the exact hull (HullOptions::max_facets, --max-facets):
// facet counts are known only while a hull is built, so each route checks
// its own count as it goes and stops with the same message.
#pragma once

#include "wrenchcert/error.h"

#include <cstddef>

namespace wrenchcert::internal {

/// Throws InputError (no file, no pointer: analyze() names the case) saying
/// that P has more than `max_facets` facets and naming --max-facets.
[[noreturn]] void facet_limit_exceeded(std::size_t max_facets);

/// Throws InputError (no file, no pointer: analyze() names the case's W0)
/// saying that the hull side of the internal-force test (a triangulation of
/// W0's columns) needs more work than --max-facets allows.
[[noreturn]] void internal_force_hull_limit_exceeded(std::size_t max_facets);

/// The facets qhull may create on the way in dimension h (it deletes most
/// of them again) before the route gives up: 32 x max_facets (at least
/// 2^18) at h = 5, scaled by (5 / h)^3 as each costs more in higher dimension.
std::size_t qhull_facet_budget(std::size_t max_facets, int h);

/// What one qhull run may spend before the route gives up (0: no bound).
/// qhull reports its progress every `report_interval` created facets; at
/// each report the watch adds (merges since the last report) x (facets the
/// hull holds now) to its work.  The created-facet count alone does not
/// bound the time: on near-degenerate input (points on a sphere rounded to
/// two digits, moment curves with rational t) qhull merges most facets it
/// creates, each merge costs in proportion to the hull it joins, and the
/// time follows this product (docs/robustness.md#input-limits).  Runs that
/// hardly merge (joggled input, general position) are bounded by the count.
struct QhullLimits {
  std::size_t created_facets = 0;  ///< facets qhull may create (qhull_facet_budget)
  double facet_work = 0;           ///< merges x facets held, summed over the reports
  std::size_t report_interval = 0; ///< created facets between two looks (0: created_facets / 10)
};

/// The limits of a qhull run in dimension h for --max-facets max_facets:
/// created_facets = qhull_facet_budget(max_facets, h); facet_work =
/// 1.25 x max_facets^2, at least 2^27 (so that a small --max-facets still
/// bounds the facets, not the work); a look every max(1, min(created / 10,
/// max_facets / 8)) facets.  Measured on the merged route (h = 4..8), a unit
/// costs 0.8-1.3 x 10^-8 s, so the default (5 x 10^8) stops qhull within
/// about 4-6.5 s; the largest hull measured that finishes (15 871 facets)
/// needs 4.2 x 10^8.
QhullLimits qhull_limits(std::size_t max_facets, int h);

/// The cells a dD triangulation in dimension h may hold before the route
/// gives up: a triangulation's cells, unlike its boundary, are not bounded
/// by the facet count, and each costs about h^3 (its orientation tests are
/// h x h determinants), so the budget is 8 x max_facets cells (at least
/// 2^16) at h = 5, scaled by (5 / h)^3.
std::size_t triangulation_cell_budget(std::size_t max_facets, int h);

/// The cells the hull side of the internal-force test (a triangulation of
/// W0's columns and an exact point location of the origin) may hold in
/// dimension h: half of triangulation_cell_budget.  Not the CGAL fallback's
/// cells x h x bits model: there the interval filter fails on every cell, here
/// it mostly succeeds, and that model refused W0s that finish in a second.
/// Measured (one process, machine otherwise idle), a cell costs 5 us (4-D
/// moment curve, small integers) to 43 us (5-D moment curve, t = k/97), so
/// the default stops within about 3.5 s (docs/robustness.md#input-limits).
std::size_t point_location_cell_budget(std::size_t max_facets, int h);

/// The exact work a dD triangulation may spend, in cells x h x bits (bits:
/// the longest coordinate's numerator plus denominator bit length, at least
/// 64): 320 units per facet of max_facets, at least 2^21.  The CGAL route is the fallback
/// for near-degenerate inputs, where the interval filter fails and the
/// orientation tests are exact: measured on moment curves (h = 5..24), a unit
/// costs 1.5-8 x 10^-7 s, so the default budget (6.4 x 10^6) stops within
/// about 5 s, half the 10 s target (docs/robustness.md#input-limits).
double triangulation_work_budget(std::size_t max_facets);

/// The cells a dD triangulation in dimension h of points whose longest
/// coordinate has `bits` bits may hold: the smaller of
/// triangulation_cell_budget and triangulation_work_budget / (h x max(bits, 64)).
std::size_t triangulation_cell_limit(std::size_t max_facets, int h, std::size_t bits);

/// The exact integer work (FilteredSigns::work units: one product of x- and
/// y-limb integers counts max(x, y) sqrt(min(x, y))) the filtered hull may
/// spend before it gives up: 2^14 units per facet of max_facets.  Numbers of
/// a few limbs never come near it (a facet of small integers costs about
/// 10^3); it binds on long-digit inputs, whose generators' entries reach
/// tens of thousands of bits and make each exact facet cost seconds.
double exact_work_budget(std::size_t max_facets);

/// The InputError of a hull stopped by exact_work_budget (a type of its own,
/// so that build_polyhedron can restate it with P's bound).
struct ExactWorkExceeded : InputError {
  using InputError::InputError;
};

/// Throws ExactWorkExceeded.
[[noreturn]] void exact_work_exceeded(std::size_t max_facets);

}  // namespace wrenchcert::internal
