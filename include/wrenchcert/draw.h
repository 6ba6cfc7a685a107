// Pictures (Cairo; SVG or PNG chosen by the file extension).
//
// Doubles appear here only to place ink: every vertex is computed exactly
// and converted at the end (docs/sweep.md#pictures).
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/box_truncation.h"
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

/// The polyhedron of possible wrenches of a planar case in (fx, fy, m),
/// isometric view, truncated to default_box: the origin, the nearest facet
/// highlighted, the inscribed ellipsoid of radius z in the inertia metric
/// (projected outline) and the z1 cross-polytope (±z1 l_i).
/// Throws InputError for spatial or matrix-mode cases or an unwritable file.
void draw_polyhedron(const Model& model, const Analysis& analysis, const std::string& path,
                     const DrawOptions& options = {});

}  // namespace wrenchcert
