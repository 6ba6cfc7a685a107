// The dD exact kernel and triangulation types shared by the hull's CGAL
// translation units (internal; include only from src/hull/*.cpp, as it
// brings CGAL's templates along).  Exact predicates (interval filter first)
// and exact constructions, any dimension.
#pragma once

#define CGAL_USE_GMPXX 1
#include "wrenchcert/linalg.h"

#include <CGAL/gmpxx.h>
#include <CGAL/Epeck_d.h>
#include <CGAL/Triangulation.h>
#include <CGAL/Spatial_sort_traits_adapter_d.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <numeric>
#include <vector>

namespace wrenchcert::internal::cgal_dd {

using Kernel = CGAL::Epeck_d<CGAL::Dynamic_dimension_tag>;
using TVertex = CGAL::Triangulation_vertex<Kernel>;
using TCell = CGAL::Triangulation_full_cell<Kernel>;
using TDS = CGAL::Triangulation_data_structure<CGAL::Dynamic_dimension_tag, TVertex, TCell>;
using Triangulation = CGAL::Triangulation<Kernel, TDS>;
using KPoint = Kernel::Point_d;

/// An exact rational vector as a point of the dD kernel.
inline KPoint to_point(const RVec& x) {
  std::vector<Kernel::FT> c;
  c.reserve(x.size());
  for (const auto& v : x) c.emplace_back(v);
  return KPoint(static_cast<int>(x.size()), c.begin(), c.end());
}

/// Indices of `pts` in Hilbert-curve order (CGAL spatial sort, exact
/// predicates): inserting in this order, each time starting the walk from the
/// last vertex, keeps point location short (what Triangulation::insert(range)
/// does) while the caller keeps the point -> index correspondence.
inline std::vector<std::size_t> spatial_order(const std::vector<KPoint>& pts) {
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0);
  using Map = CGAL::Pointer_property_map<KPoint>::const_type;
  using Traits = CGAL::Spatial_sort_traits_adapter_d<Kernel, Map>;
  CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(pts)));
  return order;
}

}  // namespace wrenchcert::internal::cgal_dd
