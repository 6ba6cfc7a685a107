// Exporting P for other tools: cddlib/lrs V- and H-representations with
// exact rationals, and the box-truncated planar polytope as an OFF mesh.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/box_truncation.h"

#include <string>

namespace wrenchcert {

enum class ExportFormat { ext, ine, off };

/// cddlib/lrs V-representation: one row per generator, "1 w" for points and
/// "0 w" for rays, rationals "p/q"; the lineality basis is appended as rays
/// listed on the "linearity" line.  An empty P gives 0 rows.
std::string to_cdd_ext(const Polyhedron& P, const std::string& comment = "");

/// cddlib/lrs H-representation: a row "b -a" (meaning b - a.x >= 0) per
/// facet, then each equation of the affine hull as a row listed on the
/// "linearity" line.  P = R^n gives the single trivial row "1 0 ... 0";
/// an empty P the infeasible row "-1 0 ... 0".
std::string to_cdd_ine(const Polyhedron& P, const std::string& comment = "");

/// OFF mesh of a box-truncated polytope: decimals rounded from the exact
/// vertices (`digits` significant digits), faces counter-clockwise seen from
/// outside.
std::string to_off(const BoxedPolytope& B, int digits = 17, const std::string& comment = "");

/// The export of a case's P in `format`.  Throws InputError when the format
/// needs what the case lacks (a P: matrix mode without W; OFF: a planar case).
std::string export_polyhedron(const Model& model, const Analysis& analysis, ExportFormat format);

}  // namespace wrenchcert
