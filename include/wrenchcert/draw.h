// Pictures (Cairo; SVG or PNG chosen by the file extension) and the exact
// box truncation of a planar polyhedron they and the OFF export use.
//
// Doubles appear here only to place ink: every vertex is computed exactly
// and converted at the end (docs/sweep.md#pictures).
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/sweep.h"

#include <string>
#include <vector>

namespace wrenchcert {

struct DrawOptions {
  int width = 960;   ///< pixels (PNG) or points (SVG)
  int height = 720;
};

/// Verdict map over the parameter plane: grid cells coloured by the
/// combined verdict "stability / internal force", refined boundary
/// intervals (their midpoints) on top, labelled axes, a legend.
/// Throws InputError if the file cannot be written or the extension is
/// neither .svg nor .png.
void draw_verdict_map(const SweepResult& r, const std::string& path, const DrawOptions& options = {});
/// Heat map of z (diverging colours, +inf and infeasible marked apart).
void draw_z_map(const SweepResult& r, const std::string& path, const DrawOptions& options = {});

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

/// The polyhedron of possible wrenches of a planar case in (fx, fy, m),
/// isometric view, truncated to default_box: the origin, the nearest facet
/// highlighted, the inscribed ellipsoid of radius z in the inertia metric
/// (projected outline) and the z1 cross-polytope (±z1 l_i).
/// Throws InputError for spatial or matrix-mode cases or an unwritable file.
void draw_polyhedron(const Model& model, const Analysis& analysis, const std::string& path,
                     const DrawOptions& options = {});

}  // namespace wrenchcert
