// GWS_L1 in floating point as GraspIt! computes it (internal to the hull
// layer, called from src/tools/crosscheck.cpp; docs/crosscheck.md#grasp-and-balance-measures):
// qhull's hull of the wrenches in double, the facets' offsets and qhull's
// volume.  Nothing here decides anything: crosscheck judges these numbers
// against the exact ones (quality.h).  No qhull type crosses this header, so
// the tools layer may include it.
#pragma once

#include <string>
#include <vector>

namespace wrenchcert::internal {

/// The qhull options of the float GWS.
enum class GwsQhullMode {
  /// GraspIt!'s own string, "qhull Pp n Qx QJ C-0.0001" (src/gws.cpp,
  /// GWS::buildHyperplanesFromWrenches): the input is joggled (QJ: every
  /// coordinate moved by a seeded random amount of about 1e-11 of the data's
  /// width; qhull's default seed, so the run is repeatable) and premerged
  /// with a centrum radius 1e-4.
  graspit,
  /// "qhull Qt": qhull's default merging, triangulated output, no joggle: what
  /// double rounding alone does to the hull.
  triangulated,
};

/// The qhull command string of a mode (as passed to qh_new_qhull).
const char* qhull_command(GwsQhullMode mode);

struct FloatGwsHull {
  bool hull = false;          ///< qhull returned a hull (exit code 0)
  int qhull_exit = 0;         ///< qh_new_qhull's exit code (0 = hull)
  std::string message;        ///< qhull's first error line (empty when hull)
  std::size_t facets = 0;
  /// min over the facets of -offset: qhull's facet planes are n.x + offset = 0
  /// with unit outward n, so -offset is the signed distance of the origin
  /// from the plane (> 0 on the inner side).
  double min_minus_offset = 0;
  std::size_t positive_offsets = 0;  ///< facets with offset > 0 (the origin beyond them)
  double volume = 0;          ///< qh totvol (qh_getarea), as GraspIt!'s hullVolume
  double joggle = 0;          ///< the joggle qhull applied (QJ), 0 without
};

/// qhull on `points` (each of one length n >= 2; at least one point) with
/// `mode`'s options.  qhull's errors (too few points, a flat input, a
/// topology error) are results: hull = false with qhull's exit code and
/// message.  Non-finite coordinates are refused the same way (exit -1).
FloatGwsHull float_gws_hull(const std::vector<std::vector<double>>& points, GwsQhullMode mode);

}  // namespace wrenchcert::internal
