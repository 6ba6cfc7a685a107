// Which results `analyze` computes (docs/case-format.md#selecting-measures).
//
// The default is everything.  A selection without `polyhedron` and `z`
// takes the verdict-first route: the stability verdict and z1 from exact
// LPs (float-guided bases, verified exactly), the internal-force verdict
// from its LP side, and no hull (docs/theory.md#9-the-verdict-first-route).
#pragma once

#include <string>
#include <string_view>

namespace wrenchcert {

struct Measures {
  bool polyhedron = true;      ///< P itself: facets, equations, lineality (needs the hull)
  bool verdict = true;         ///< the stability verdict
  bool z = true;               ///< z with its weakest direction, nearest facet or point, contact motion (needs the hull)
  bool z1 = true;              ///< z1 and its direction
  bool internal_force = true;  ///< the internal-force verdict and its certificate

  /// Every measure (the default).
  bool is_all() const { return polyhedron && verdict && z && z1 && internal_force; }
  /// The exact hull of P is needed (P or z asked for); otherwise the
  /// verdict-first route runs.
  bool needs_hull() const { return polyhedron || z; }
  /// A stability section is computed (z and z1 include their verdict).
  bool stability() const { return verdict || z || z1; }
  bool operator==(const Measures& o) const {
    return polyhedron == o.polyhedron && verdict == o.verdict && z == o.z && z1 == o.z1 &&
           internal_force == o.internal_force;
  }
};

/// No measure selected; the start for building a selection by hand.
Measures no_measures();

/// Parse a comma-separated list of measure names: `polyhedron`, `verdict`,
/// `z`, `z1`, `internal_force`, or `all` (spaces around names are ignored,
/// a name may repeat).  Throws UsageError (error.h) naming the unknown name,
/// or for an empty list.
Measures parse_measures(std::string_view list);

/// The canonical list of the selected names, in the order above
/// ("verdict,z1,internal_force"); "all" for every measure.
std::string to_string(const Measures& m);

}  // namespace wrenchcert
