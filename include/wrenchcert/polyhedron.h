// The exact polyhedron P of possible total wrenches (docs/theory.md §1–2):
//   P = q_known + cone(free columns) + sum_j { GC_j k : A_j k = tau_j, k >= 0 }.
//
// build_polyhedron computes both representations exactly:
//  * V: generators (points and rays), the Minkowski sum of the
//    force-controlled parts' vertex images and the free columns;
//  * H: facets a.w <= b (a primitive integer vector, outward), the equations
//    of the affine hull, and the lineality space.
// The H-representation is computed on the homogenised cone, quotiented by
// its lineality space and sliced by a hyperplane c.x = 1 (docs/theory.md#hull):
// qhull proposes the slice's facets in floating point, each is accepted only
// after an exact check, and completeness is proved (filtered_hull.h); if any
// of that fails, an exact CGAL hull (convex_hull_3 or the dD Triangulation,
// Epeck / Epeck_d) computes them instead.
#pragma once

#include "wrenchcert/input_limits.h"

#include "wrenchcert/model.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace wrenchcert {

/// A V-representation element of P.
struct Generator {
  bool is_point = false;   ///< a point of P (otherwise a ray of its recession cone)
  RVec w;                  ///< length n
  /// Which contact edges contribute: for rays, the single (contact, edge);
  /// for points, the force-controlled contacts' vertex choice (contact, vertex).
  std::vector<std::pair<int, int>> sources;
};

/// Facet a.w <= b of P.  a is a primitive integer vector; for a
/// lower-dimensional P, a lies in the direction space of aff(P).
struct Facet {
  RVec a;
  Rational b;
  std::vector<int> tight;  ///< indices of generators with a.g = b (points) / a.g = 0 (rays)
};

/// Equation a.w = b of the affine hull of P (a primitive integer).
struct Equation {
  RVec a;
  Rational b;
};

/// Which CGAL hull computes the sliced cone's facets.
enum class HullMethod {
  automatic,        ///< qhull candidates verified exactly; the CGAL hull if that fails
  cgal,             ///< CGAL only: convex_hull_3 when the slice is 3-D (planar tasks), dD triangulation otherwise
  triangulation_dd  ///< CGAL::Triangulation (dD) only; used to cross-check the 3-D route
};

/// Every route checks every facet against every generator exactly.
struct HullOptions {
  HullMethod method = HullMethod::automatic;
  /// build_polyhedron throws InputError (no file; "/contacts" or "/matrix/W")
  /// naming --max-facets when P has more facets, or when the exact hull's
  /// work bound for that many facets is passed first.
  std::size_t max_facets = InputLimits{}.max_facets;
};

/// Which route produced P's H-representation (the report words it:
/// construction_text in report.h).
enum class HullRoute {
  empty,                  ///< a force-controlled contact cannot realise its torque: no hull
  no_facets,              ///< the quotient cone is one ray: P is an affine subspace
  qhull_verified,         ///< qhull candidates, each verified exactly, completeness by ridge closure
  cgal_convex_hull_3,     ///< CGAL convex_hull_3 (Epeck) on the 3-D slice
  cgal_triangulation_dd   ///< CGAL dD Triangulation (Epeck_d) on the slice
};

/// How the lineality space of P's recession cone was decided (every route is exact).
enum class LinealityRoute {
  no_rays,          ///< P is bounded: nothing to decide
  pointed,          ///< a separator, verified exactly, proves the cone pointed (no lineality)
  float_verified,   ///< GLPK proposed the support; both witnesses verified exactly (hull/lineality.h)
  exact_lp          ///< the exact lineality LP (CGAL's QP solver), when the proposal did not verify
};

/// How the hull was computed: the route and the dimensions it worked in.
struct HullConstruction {
  HullRoute route = HullRoute::empty;
  LinealityRoute lineality = LinealityRoute::no_rays;
  std::size_t lineality_dimension = 0;  ///< dimension of the lineality space quotiented out
  std::size_t slice_dimension = 0;      ///< dimension of the slice of the pointed quotient cone
};

struct Polyhedron {
  int n = 0;                                ///< wrench-space dimension
  bool empty = false;                       ///< a force-controlled contact cannot realise its torque
  int empty_contact = -1;                   ///< which one (index into Model::contacts)
  std::vector<Generator> generators;
  std::vector<Facet> facets;                ///< sorted canonically
  std::vector<Equation> equations;          ///< empty iff P is full-dimensional
  std::vector<RVec> lineality;              ///< basis of the lineality space (primitive integer)
  int dimension = 0;                        ///< affine dimension of P (-1 if empty)
  bool bounded = true;
  bool whole_space() const { return !empty && facets.empty() && equations.empty(); }
  /// Vertices of P (points that are extreme), when P is pointed.
  std::vector<int> vertices;
  HullConstruction construction;            ///< how the hull was computed
};

/// Vertices and extreme rays of { k in R^s : A k = tau, k >= 0 } (exact,
/// by basis enumeration; s is a pyramid's edge count, so this is small).
/// Returns nullopt if the set is empty.
struct KPolyhedron {
  std::vector<RVec> vertices, rays;
};
std::optional<KPolyhedron> nonnegative_solutions(const RMat& A, const RVec& tau);

/// Build P from the model's wrench data.
Polyhedron build_polyhedron(const WrenchData& data, const HullOptions& options = {});

/// conv(points) + cone(rays) in R^n from its V-representation, by the same
/// exact routes as build_polyhedron (docs/theory.md#hull): `generators` are
/// the points (is_point) and rays, each of length n >= 1, at least one
/// point.  Repeated points become one generator (the first, with the
/// sources of all), zero rays are dropped; P.generators lists the points
/// first, then the rays, each in the given order, so facets' `tight` index
/// that list.  `sources` are carried along untouched.  Throws
/// std::invalid_argument on a wrong length, n < 1 or no point.
Polyhedron build_polyhedron_from_generators(int n, const std::vector<Generator>& generators,
                                            const HullOptions& options = {});

}  // namespace wrenchcert
