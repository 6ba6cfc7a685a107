// The comparison methods of the benchmark: the V-representation of P handed
// to them, qhull's floating-point facet enumeration and cddlib's exact (GMP)
// one.  See bench/RESULTS.md ("What each method is given").
#pragma once

#include "wrenchcert/model.h"

#include <string>
#include <vector>

namespace wrenchcert_bench {

/// P = conv(points) + cone(rays), exactly: the points are Q_known plus the
/// Minkowski sum of the force-controlled contacts' vertex images (vertices
/// from wrenchcert::nonnegative_solutions, duplicates removed), the rays are
/// the nonzero free columns of W.  Built once per family, outside all timings.
struct VRep {
  int n = 0;
  std::vector<wrenchcert::RVec> points, rays;
};
VRep v_representation(const wrenchcert::WrenchData& data);

/// The same numbers rounded to double (row-major, n per generator).
struct DVRep {
  int n = 0;
  std::vector<double> points, rays;
  std::size_t num_points() const { return points.size() / static_cast<std::size_t>(n); }
  std::size_t num_rays() const { return rays.size() / static_cast<std::size_t>(n); }
};
DVRep to_double(const VRep& v);

struct HullCount {
  bool ok = false;
  int facets = -1;       ///< facets of P (the face at infinity excluded)
  int raw_facets = -1;   ///< what the library listed before that exclusion
  std::string note;
};

/// qhull (libqhull_r, options "Qx": non-triangulated output, exact-merge of
/// coplanar facets; qhull's default C-0 pre-merging stays on).  Input: the
/// homogenised cone {(p,1)} u {(r,0)} of P sliced by c.x = 1 with
/// c = (y, alpha), y = sum of the unit rays (checked y.r > 0), alpha = 1 +
/// max |y.p|; each generator g = (w, t) becomes w / (c.g) in R^n (dropping t
/// is a bijection of the slice hyperplane onto R^n since alpha != 0).  One
/// qhull facet per facet of the homogenised cone; the one without any
/// point generator among its vertices is the face at infinity.
HullCount qhull_facets(const DVRep& v);

/// cddlib with GMP rationals (libcddgmp, dd_DDMatrix2Poly on the
/// V-representation rows [1 p] and [0 r], then dd_CopyInequalities).
/// Counted: rows outside the linearity set with a nonzero coefficient on w
/// (the row "1 >= 0", the face at infinity, is not a facet of P).
HullCount cdd_facets(const VRep& v);
/// Same, and also checks with dd_MatrixCanonicalize that no counted row is
/// redundant (slow: one LP per row; used by --check only).
HullCount cdd_facets_canonical(const VRep& v);

/// lrslib 7.1 (GMP arithmetic, lrs_getfirstbasis / lrs_getnextbasis in hull
/// mode) on the rows [1 p] and [0 r]: the exact reverse-search anchor.
/// Counted: distinct primitive facet rows with a nonzero w-part (lrs may
/// list a facet of an unbounded polyhedron once per basis that finds it).
HullCount lrs_facets(const VRep& v);

/// Normaliz 3.9 (libnormaliz::Cone<mpz_class> from input types `vertices`
/// and `cone`, ConeProperty::SupportHyperplanes, one thread): the exact
/// anchor of a different algorithm (Fourier-Motzkin with pyramid
/// decomposition).  Counted: support hyperplanes with a nonzero w-part.
HullCount normaliz_facets(const VRep& v);

/// Library version strings for the report.
std::string qhull_version();
std::string cdd_version();
std::string lrs_version();
std::string normaliz_version();

}  // namespace wrenchcert_bench
