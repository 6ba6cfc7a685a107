// Checking a Model built in code (Pinocchio's check-model): the invariants
// that parse_case establishes for a case file (docs/case-format.md) and that
// wrench_data, analyze and the certificates rely on.  A model read by
// parse_case/load_case always passes.
#pragma once

#include "wrenchcert/error.h"
#include "wrenchcert/model.h"

namespace wrenchcert {

/// Throws InputError(file, pointer, expected) on the first inconsistency,
/// as case reading reports a bad file: `file` is model.source, or "<model>"
/// when empty; `pointer` is a JSON pointer to the offending member of the
/// Model ("/contacts/2/normal", "/inertia", "/matrix_W0", "/known_wrenches/1/wrench");
/// the message says what was expected and how to fix it.
///
/// Checked: dimension 2 or 3 with wrench_dim 3 or 6 (or matrix mode: W0 with
/// 1 to 64 rows, W of the same height, no geometry); every vector's length;
/// nonzero normals; mu >= 0 for generated pyramids; at least one edge vector
/// per contact, each of length d and pushing (positive along the normal);
/// force-controlled jacobians d x joints with a torque per joint, and no
/// jacobian on other contacts; unique contact names; the inertia M n x n,
/// symmetric and positive definite (every pivot of M = L D L^T > 0, decided in
/// rationals); inertia_factor K, when given, with K^T K = M exactly; every
/// matrix's storage matching its shape; torque_scale > 0 (exactly 1 in
/// matrix mode).  Not checked: the resource limits of
/// InputLimits (they guard against hostile files, not against code).
void validate(const Model& model);

}  // namespace wrenchcert
