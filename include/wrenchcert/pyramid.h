// Exact friction pyramids (docs/theory.md#pyramids).
//
// Planar contacts: the Coulomb cone IS a 2-edge cone, built exactly as
// n ± mu t (t = n turned by +90°); no normalisation is needed because scaling
// an edge by a positive factor does not change the cone.
//
// Spatial contacts: an s-edge pyramid inscribed in (or circumscribed about)
// the true circular cone.  When |n|^2 is the square of a rational, the unit
// normal and a tangent frame (by a Householder reflection) are rational, the
// s directions are rational points of the unit circle near the regular s-gon,
// and the edges lie exactly on the cone (inscribed) or its faces touch it
// (circumscribed).  Otherwise the tangent scale is an irrational
// sqrt; it is replaced by a rational bound on the safe side (below for
// inscribed, above for circumscribed) within a relative 2^-64, and the
// construction string says so.
#pragma once

#include "wrenchcert/model.h"

namespace wrenchcert {

struct PyramidEdges {
  std::vector<RVec> edges;    ///< length-d force vectors, duplicates removed (mu = 0 gives one edge)
  std::string construction;   ///< how they were built, for the report
  bool exact_cone = true;     ///< edges exactly on (inscribed) / faces exactly tangent to (circumscribed) the true cone
};

/// Edges of contact normal `normal` (length 2 or 3, nonzero), friction mu >= 0,
/// s edges (2 for planar, >= 3 for spatial).
PyramidEdges friction_pyramid(const RVec& normal, const Rational& mu, int s, PyramidFit fit);

/// Rational points (c, s) on the unit circle c^2 + s^2 = 1, exactly, at
/// angles within about 1e-4 rad of 2*pi*j/count, j = 0..count-1 (exact at
/// multiples of 90°), with the smallest denominators that achieve it (short
/// coordinates keep the exact hull fast).  Deterministic: computed in
/// rational arithmetic.
std::vector<std::pair<Rational, Rational>> rational_circle_points(int count);

}  // namespace wrenchcert
