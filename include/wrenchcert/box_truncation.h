// The exact box truncation of a planar task's polyhedron P (n = 3): the
// bounded piece P ∩ [lo, hi] that the pictures (draw.h) and the OFF export
// (export.h) show.  Every vertex is exact; conversion to double happens only
// where ink is placed or decimals are printed.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <utility>
#include <vector>

namespace wrenchcert {

/// One face of P ∩ box: a convex polygon, vertices in counter-clockwise
/// order seen from outside (along `outward`).
struct BoxFace {
  enum class Source { facet, box, equation } source = Source::facet;
  int index = -1;               ///< facet index into Polyhedron::facets, box wall 0..5 (-x,+x,-y,+y,-z,+z), or equation
  RVec outward;                 ///< length 3
  std::vector<int> vertices;    ///< indices into BoxedPolytope::vertices
};

struct BoxedPolytope {
  RVec lo, hi;                  ///< the box [lo, hi] (length 3)
  std::vector<RVec> vertices;   ///< exact, sorted lexicographically, distinct
  std::vector<BoxFace> faces;   ///< faces with >= 3 vertices (none if P ∩ box is lower than 2-dimensional)
  bool empty() const { return vertices.empty(); }
};

/// A box showing the origin and every point of P (and of the model's
/// inscribed measures), padded by half its largest side (>= 1/2 per side).
/// Precondition: P.n == 3.
std::pair<RVec, RVec> default_box(const Polyhedron& P);

/// P ∩ [lo, hi], exactly: the vertices are the feasible solutions of every
/// triple of planes among the box's 6, P's facets and P's equations (brute
/// force; planar P has few facets).  Precondition: P.n == 3, lo < hi.
BoxedPolytope truncate_to_box(const Polyhedron& P, const RVec& lo, const RVec& hi);

}  // namespace wrenchcert
