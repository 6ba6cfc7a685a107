// The immutable model of a contact task, as parsed and validated from a case
// file (see docs/case-format.md).  Computed data (the polyhedron, the
// stability measure, certificates) lives elsewhere; nothing here changes after
// parsing.
//
// Coordinates: dimension d = 2 (planar; wrench (fx, fy, mz), n = 3) or d = 3
// (spatial; wrench (fx, fy, fz, mx, my, mz), n = 6).  Moments are about the
// reference point O.  Contact normals point into the object.
#pragma once

#include "wrenchcert/linalg.h"
#include "wrenchcert/rational.h"

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

enum class ContactKind { environment, position_controlled, force_controlled };
const char* to_string(ContactKind k);

/// How the friction pyramid relates to the true Coulomb cone.
enum class PyramidFit { inscribed, circumscribed };
const char* to_string(PyramidFit f);

struct Contact {
  std::string name;
  std::string json_path;       ///< e.g. "/contacts/2", for messages
  ContactKind kind = ContactKind::environment;
  RVec position;               ///< length d (empty in matrix mode)
  RVec normal;                 ///< length d, nonzero, into the object
  Rational mu;                 ///< >= 0
  int edges = 0;               ///< s, the number of pyramid edges
  bool explicit_edges = false; ///< edge_vectors were given by the user
  /// The pyramid's edge vectors c_i1..c_is (force space, length d), exact.
  /// Positive scaling of an edge does not change the cone, so they are not
  /// normalised (see docs/theory.md).
  std::vector<RVec> edge_vectors;
  /// Human-readable statement of the exact construction that produced the
  /// edges (empty for explicit edges).
  std::string edge_construction;
  /// Force-controlled contacts only: tau = J^T f with f = C k.
  /// jacobian is d x joints (rows: force components, columns: joints).
  RMat jacobian;
  RVec torque;                 ///< length joints
  bool force_shorthand = false;///< given as "force" (J = I, tau = force)
};

struct KnownWrench {
  std::string name;
  RVec wrench;                 ///< length n
};

struct Model {
  std::string name;
  std::string description;
  std::string source;          ///< file path the case was read from ("<stdin>" for "-")
  /// The exact text the case was parsed from, read once: certificates and
  /// reference files embed and hash it, so a file replaced after reading
  /// cannot make them disagree with the analysis.
  std::string source_text;
  int dimension = 0;           ///< d: 2 or 3; 0 in matrix mode
  int wrench_dim = 0;          ///< n: 3, 6, or the matrix row count
  RVec center_of_mass, reference_point, gravity_direction;
  Rational weight;
  RMat inertia;                ///< n x n, symmetric positive definite (M)
  /// K with K^T K = M when given or when M is diagonal with square entries;
  /// otherwise empty and z1 uses the construction documented in theory.md.
  std::optional<RMat> inertia_factor;
  PyramidFit pyramid_fit = PyramidFit::inscribed;
  std::vector<Contact> contacts;
  std::vector<KnownWrench> known_wrenches;  ///< gravity first, then external
  /// The case's quality.torque_scale: the factor lambda of the moments in the
  /// grasp measures' wrenches (docs/theory.md#9-grasp-and-balance-measures);
  /// > 0, default 1; always 1 in matrix mode (W is used as given).
  Rational torque_scale = 1;

  /// Matrix mode (docs/case-format.md#matrix-mode): the user gives W0
  /// (internal force) and optionally W (stability, all columns free k >= 0).
  bool matrix_mode = false;
  RMat matrix_W0;
  std::optional<RMat> matrix_W;
};

/// One column of W: the wrench of one pyramid edge of one contact.
struct WrenchColumn {
  int contact = -1;  ///< index into Model::contacts (-1 in matrix mode)
  int edge = -1;     ///< edge index within the contact (column index in matrix mode)
  RVec wrench;       ///< length n
};

/// A force-controlled contact's share of P: { GC k : A k = tau, k >= 0 }.
struct ForceControlledPart {
  int contact = -1;
  RMat A;            ///< joints x s, = J^T C
  RVec tau;          ///< joints
  RMat GC;           ///< n x s, wrenches of the edges
};

/// Exact wrench data derived from a model: P = q_known + cone(free)
/// + sum of the force-controlled parts.
struct WrenchData {
  int n = 0;
  RVec q_known;                          ///< sum of the known wrenches
  std::vector<WrenchColumn> free;        ///< env + position-controlled (W0's columns in geometry mode)
  std::vector<ForceControlledPart> force_controlled;
  std::vector<WrenchColumn> w0;          ///< columns of W0
  bool has_stability = true;             ///< false in matrix mode without W
};

/// Wrench on the object of a force f (length d) applied at point p:
/// (f, (p - O) x f).
RVec contact_wrench(const Model& m, const RVec& position, const RVec& force);

/// Build W, W0, q_known and the force-controlled parts exactly.
WrenchData wrench_data(const Model& m);

/// A rational K with K^T K = M: the model's inertia_factor, diag(sqrt M_ii)
/// when those roots are rational, or sqrt(D) L^T from M = L D L^T when every
/// pivot of D is a rational square; otherwise nullopt.
std::optional<RMat> rational_inertia_factor(const Model& model);

}  // namespace wrenchcert
