// The exact geometry behind the support-region picture (internal to the draw
// layer; no Cairo here, so tests can include it): where a point lies
// relative to the region, the region cut to the picture's frame, and the
// frame itself.  Everything is rational; doubles appear only when the
// picture places ink.
#pragma once

#include "wrenchcert/model.h"
#include "wrenchcert/quality.h"

#include <vector>

namespace wrenchcert::internal {

enum class Placement { inside, boundary, outside };
const char* to_string(Placement p);

/// Where u (coordinates in r.axes) lies: outside when some constraint
/// a.u <= b fails (or the region is empty), on the boundary when every one
/// holds and one with a != 0 holds with equality, else inside.  Exact.
Placement place_in_region(const SupportRegion& r, const RVec& u);

/// The region cut to the box [lo, hi] (one or two coordinates, as r.axes):
/// the box clipped by every constraint of the region, exactly (the
/// intersection of half-spaces is the region, so nothing is approximated).
/// 1-D: the interval's ends (one if they coincide); 2-D: the vertices of a
/// convex polygon, counter-clockwise, without repeats (fewer than three for
/// a point or a segment).  Empty when the region misses the box.
std::vector<RVec> clip_region(const SupportRegion& r, const RVec& lo, const RVec& hi);

/// A point's coordinates in the region's axes.
RVec project(const RVec& point, const std::vector<int>& axes);

/// The frame of the picture, exact: it holds the region's vertices, a piece
/// of every ray, the contacts and the centre of mass, padded by an eighth
/// of its size on each side (a side of length 0 becomes 1).  In 2-D its
/// sides are in the ratio aspect = width / height (the shorter one
/// lengthened about its centre), so that the region is not distorted.
struct Frame {
  RVec lo, hi;
};
Frame region_frame(const Model& model, const SupportRegion& r, const Rational& aspect);

}  // namespace wrenchcert::internal
