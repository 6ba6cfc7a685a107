// The static-equilibrium support region of the centre of mass (internal to
// the analysis layer; docs/theory.md#support-region): the centre-of-mass
// positions c at which the object, otherwise unchanged, is in equilibrium.
// With P' = P without the gravity wrench g(c) (the same contacts, external
// wrenches and force-controlled contacts), equilibrium holds iff
// -g(c) lies in P', and g(c) is affine in c: each facet of P' is one linear
// inequality on c.  The region is their intersection, in the coordinates
// orthogonal to gravity, computed exactly (a polar hull in R^3 for the
// spatial polygon, a max/min for the planar interval).
#pragma once

#include "wrenchcert/quality.h"

namespace wrenchcert::internal {

/// Unavailable (with the reason) unless gravity_direction is along a
/// coordinate axis.  Precondition: geometry mode, data = wrench_data(model);
/// P, when given, is build_polyhedron(data): P' is then its translate by
/// minus the gravity wrench, else it is built from data without gravity.
Measured<SupportRegion> support_region(const Model& model, const WrenchData& data, const HullOptions& hull,
                                       const Polyhedron* P = nullptr);

}  // namespace wrenchcert::internal
