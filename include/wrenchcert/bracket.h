// The true Coulomb cone, bracketed (docs/theory.md#10-the-true-coulomb-cone-bracketed).
//
// A spatial friction cone is circular; every measure is computed on a
// pyramid.  The inscribed pyramid lies inside the cone and the circumscribed
// one contains it, so P_inscribed ⊆ P_true ⊆ P_circumscribed (and likewise
// every grasp wrench space), and each measure that grows with the set is
// bracketed exactly: value(inscribed) <= value(true cone) <= value(circumscribed).
// bracket() builds both models, analyses both, and returns the exact ends,
// and each verdict with the side it is proved on.
//
// Only spatial contacts with friction (mu > 0) and no explicit edge_vectors
// are bracketed (of every kind, force-controlled too: their cone bounds P);
// planar cones are exact, a frictionless contact is its normal, and explicit
// edges have no true cone: those contacts are the same in both models.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/pyramid.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

struct BracketOptions {
  /// Edges of both pyramids of every bracketed contact: 0 (default) keeps
  /// each contact's own edge count; otherwise >= 3 (and within the input
  /// limits: the CLI's --bracket-edges checks --max-edges).  Edge counts s
  /// and s' with s dividing s' nest the pyramids (the s points of the unit
  /// circle are among the s' ones), so the interval can only shrink.
  int edges = 0;
  /// How both models are analysed (limits, quality).  Its measures must be
  /// all of them: the bracket compares complete analyses.
  AnalyzeOptions analyze;
};

/// Which side of the bracket proves a verdict for the true cone.
enum class BracketSide {
  inscribed,      ///< the inscribed pyramid's verdict carries over (it lies inside the cone)
  circumscribed,  ///< the circumscribed pyramid's verdict carries over (it contains the cone)
  both            ///< each side proves a part (e.g. 0 in P_inscribed, 0 on the boundary of P_circumscribed)
};
const char* to_string(BracketSide s);

/// One contact of the bracket.
struct BracketContact {
  int contact = -1;              ///< index into Model::contacts
  bool bracketed = false;        ///< false: the same edges in both models (reason says why)
  std::string reason;            ///< not bracketed: "planar: ...", "frictionless: ...", "explicit edge vectors: ..."
  PyramidEdges inscribed, circumscribed;  ///< bracketed only
};

/// A verdict of the true cone: proved when both pyramids agree (then
/// `proved_by` says which side's argument carries it), undecided otherwise.
template <class V>
struct VerdictBracket {
  V inscribed{}, circumscribed{};
  bool proved = false;
  BracketSide proved_by = BracketSide::both;  ///< meaningful only when proved
};

/// An exact interval [lower, upper] of a signed measure (sign * sqrt(squared)):
/// lower from the inscribed model, upper from the circumscribed one.
struct MeasureInterval {
  SignedMeasure lower, upper;
  /// Empty when both ends are known (each has `squared` or is infinite);
  /// otherwise why the interval (or one end) is missing.
  std::string unavailable;
  bool width_infinite = false;          ///< upper is +inf and lower is not
  /// upper - lower exactly, when both ends are rational (`value`) or equal.
  std::optional<Rational> width_exact;
  bool available() const { return unavailable.empty(); }
};

/// The width upper - lower of an available interval as decimal text, rounded
/// to `significant` digits from the exact ends (integer square roots refined
/// until both bounds of the width round alike; no floating point): "0",
/// "inf", or e.g. "0.42264973081037424".  "unavailable" when !available().
std::string interval_width_decimal(const MeasureInterval& m, int significant = 17);

/// Exact comparison of two signed measures (infinite > everything finite).
/// Both must have `squared` or be infinite.  Returns -1, 0, +1.
int compare_measures(const SignedMeasure& a, const SignedMeasure& b);

/// The grasp and balance measures (analyze --quality), bracketed.
struct QualityBracket {
  /// force closure of the true cone: yes if the inscribed grasp has it, no if
  /// the circumscribed one lacks it.  Absent (with the reason) when either
  /// side could not decide it.
  std::optional<VerdictBracket<bool>> force_closure;
  std::string force_closure_unavailable;
  MeasureInterval epsilon_l1, epsilon_linf;
  /// volume_l1 at both ends (exact rationals), and the exact width.
  Measured<Rational> volume_inscribed, volume_circumscribed;
  std::optional<Rational> volume_width;
  /// Not a bracket: the generator margin depends on the generators, not on
  /// the cone (docs/theory.md#10-the-true-coulomb-cone-bracketed); both
  /// pyramids' values are given side by side.
  Measured<GeneratorMargin> margin_inscribed, margin_circumscribed;
  /// inner ⊆ region of the true cone ⊆ outer.
  Measured<SupportRegion> region_inner, region_outer;
};

struct BracketResult {
  int edges = 0;                         ///< BracketOptions::edges (0: each contact's own)
  std::vector<BracketContact> contacts;  ///< one per Model::contacts entry
  /// Every bracketed pyramid is exactly inscribed in / circumscribed about
  /// the cone (PyramidEdges::exact_cone); false when some normal has an
  /// irrational length, whose safe-side tangent scale keeps the bracket
  /// valid, only slightly wider than the exact pyramids would make it.
  bool exact_cones = true;
  Model inscribed_model, circumscribed_model;
  Analysis inscribed, circumscribed;
  /// Stability: the verdicts are ordered infeasible < non_equilibrium <
  /// unstable_equilibrium < stable, and the true cone's lies between the
  /// inscribed's and the circumscribed's.
  VerdictBracket<Verdict> stability;
  MeasureInterval z, z1;
  /// may grows with the cones: may is proved by the inscribed pyramid,
  /// never by the circumscribed one.
  VerdictBracket<InternalForceVerdict> internal_force;
  std::optional<QualityBracket> quality;  ///< when options.analyze.quality
};

/// The model with every bracketable contact's pyramid rebuilt exactly with
/// `fit` and `edges` edges (0: its own count).  Other contacts are copied.
Model bracket_model(const Model& model, PyramidFit fit, int edges = 0);

/// Total pyramid edges of bracket_model(model, fit, edges), to check against
/// the input limits before computing (the same for both fits).
std::size_t bracket_edge_total(const Model& model, int edges);

/// Analyse both pyramids and bracket every measure.  `as_given`, when set,
/// must be analyze(model, options.analyze): a side whose model has exactly
/// the given model's edges reuses it instead of analysing again.
/// Throws std::invalid_argument for bad options (edges in 1..2 or < 0,
/// measures not all), what analyze throws otherwise, and InternalError if
/// the two sides contradict the nesting (e.g. z_inscribed > z_circumscribed).
BracketResult bracket(const Model& model, const BracketOptions& options = {}, const Analysis* as_given = nullptr);

/// The report's section "True Coulomb cone (bracket)" and the JSON object
/// "bracket" (docs/case-format.md#bracket); decimals to `digits` digits.
std::string bracket_text(const Model& model, const BracketResult& b, int digits = 17);
nlohmann::json bracket_json(const Model& model, const BracketResult& b, int digits = 17);

}  // namespace wrenchcert
