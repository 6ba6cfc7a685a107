// Pictures (Cairo), rendered into memory: the functions return the bytes of
// an SVG or PNG file and write nothing; callers write them (the CLI through
// its atomic writer, docs/robustness.md#outputs).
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
  /// Hull options for what a picture computes itself (the support region
  /// when the analysis has no quality measures).
  HullOptions hull;
};

enum class PictureFormat { svg, png };

/// The format a picture path asks for: ".svg" or ".png".  Throws
/// UsageError(path, ...) for any other name.
PictureFormat picture_format_for_path(const std::string& path);

/// Verdict map over the parameter plane: grid cells coloured by the
/// combined verdict "stability / internal force", refined boundary
/// intervals (their midpoints) on top, labelled axes, a legend.
std::string draw_verdict_map(const SweepResult& r, PictureFormat format, const DrawOptions& options = {});
/// Heat map of z (diverging colours, +inf and infeasible marked apart).
std::string draw_z_map(const SweepResult& r, PictureFormat format, const DrawOptions& options = {});

/// The polyhedron of possible wrenches of a planar case in (fx, fy, m),
/// isometric view, truncated to default_box: the origin, the nearest facet
/// highlighted, the inscribed ellipsoid of radius z in the inertia metric
/// (projected outline) and the z1 cross-polytope (±z1 l_i).
/// Throws InputError for spatial or matrix-mode cases.
std::string draw_polyhedron(const Model& model, const Analysis& analysis, PictureFormat format,
                            const DrawOptions& options = {});

/// The static-equilibrium support region of the centre of mass
/// (docs/theory.md#support-region) in the region's axes (SupportRegion::axes):
/// the region shaded (the frame cut by the region's constraints, exactly;
/// an unbounded region's edges on the frame dashed; a planar task's
/// interval as a band over its axis; "empty" written when no centre of mass
/// balances), every contact projected (marked by kind), the centre of mass
/// marked inside, on the boundary or outside -- decided exactly from the
/// region's constraints, not from the picture's doubles --, a legend with
/// the exact vertices and rays, labelled axes.  The region is the
/// analysis's (AnalyzeOptions::quality) or, without it, computed from
/// analysis.polyhedron.  Throws InputError in matrix mode or when the region
/// is unavailable (gravity not along a coordinate axis), with the reason.
std::string draw_support_region(const Model& model, const Analysis& analysis, PictureFormat format,
                                const DrawOptions& options = {});

}  // namespace wrenchcert
