#include "hull/hull_limits.h"

#include "wrenchcert/error.h"

#include <algorithm>
#include <string>

namespace wrenchcert::internal {

void facet_limit_exceeded(std::size_t max_facets) {
  throw InputError("", "",
                   "P has more than " + std::to_string(max_facets) +
                       " facets, or its hull needs more work than that many would (the exact hull stopped there); "
                       "raise --max-facets to compute them");
}

void internal_force_hull_limit_exceeded(std::size_t max_facets) {
  throw InputError("", "",
                   "the hull side of the internal-force test (an exact triangulation of W0's columns, to locate the "
                   "origin) needs more work than --max-facets " + std::to_string(max_facets) +
                       " allows (it stopped there); raise --max-facets to compute it");
}

void exact_work_exceeded(std::size_t max_facets) {
  throw ExactWorkExceeded("", "",
                   "P's exact hull needs more work than --max-facets " + std::to_string(max_facets) +
                       " allows: its numbers are long (many digits make every exact facet expensive; the exact hull "
                       "stopped there); give the numbers with fewer digits, or raise --max-facets to compute it");
}

double exact_work_budget(std::size_t max_facets) { return static_cast<double>(max_facets) * 16384.0; }

namespace {

// max(base x max_facets, floor) x (5 / h)^3, at least 1, saturating.  The
// floor keeps a small --max-facets a bound on the facets, not on the work.
std::size_t scaled_budget(std::size_t max_facets, unsigned base, std::size_t floor, int h) {
  const unsigned __int128 hh = static_cast<unsigned __int128>(std::max(h, 1));
  const unsigned __int128 v = std::max<unsigned __int128>(static_cast<unsigned __int128>(max_facets) * base, floor) *
                              125 / (hh * hh * hh);
  return v > static_cast<std::size_t>(-1) ? static_cast<std::size_t>(-1) : std::max<std::size_t>(static_cast<std::size_t>(v), 1);
}

}  // namespace

std::size_t qhull_facet_budget(std::size_t max_facets, int h) { return scaled_budget(max_facets, 32, 1u << 18, h); }

QhullLimits qhull_limits(std::size_t max_facets, int h) {
  QhullLimits l;
  l.created_facets = qhull_facet_budget(max_facets, h);
  const double f = static_cast<double>(max_facets);
  l.facet_work = std::max(1.25 * f * f, 134217728.0);
  l.report_interval = std::max<std::size_t>(1, std::min(l.created_facets / 10, max_facets / 8));
  return l;
}

std::size_t triangulation_cell_budget(std::size_t max_facets, int h) { return scaled_budget(max_facets, 8, 1u << 16, h); }

std::size_t point_location_cell_budget(std::size_t max_facets, int h) {
  return std::max<std::size_t>(triangulation_cell_budget(max_facets, h) / 2, 1);
}

// The floor (2^21 units, about 1.6 s at the dearest measured unit) keeps a
// small --max-facets a bound on the facets, as in scaled_budget.
double triangulation_work_budget(std::size_t max_facets) {
  return std::max(static_cast<double>(max_facets) * 320.0, 2097152.0);
}

std::size_t triangulation_cell_limit(std::size_t max_facets, int h, std::size_t bits) {
  const double per_cell = static_cast<double>(std::max(h, 1)) * static_cast<double>(std::max<std::size_t>(bits, 64));
  const double by_work = triangulation_work_budget(max_facets) / per_cell;
  const std::size_t cells = triangulation_cell_budget(max_facets, h);
  // Compared in double: by_work may exceed size_t for an unlimited max_facets.
  return by_work >= static_cast<double>(cells) ? cells : std::max<std::size_t>(static_cast<std::size_t>(by_work), 1);
}

}  // namespace wrenchcert::internal
