// Reference answers for other projects' test fixtures (docs/crosscheck.md):
// `certify` writes exact reference files, `verify-fixtures` checks a user's
// expected values against the exact analysis.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wrenchcert {

/// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3),
/// over the bytes of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);
/// The same as 16 lower-case hex digits.
std::string fnv1a64_hex(std::string_view bytes);
/// FNV-1a 64 continued: the hash of (earlier bytes + `bytes`) from the hash
/// `state` of the earlier bytes, for inputs read in pieces; hex64 prints a
/// hash as 16 lower-case hex digits.
std::uint64_t fnv1a64_continue(std::uint64_t state, std::string_view bytes);
std::string hex64(std::uint64_t hash);

/// The reference file of one case: exact values (rational strings), signs,
/// verdicts, decimals, facet count, the internal-force certificate
/// (make_certificate), tool version and the case file's content hash.
/// `case_bytes` are the exact bytes of the case file.
nlohmann::json reference_json(const Model& model, const Analysis& analysis, const std::string& case_bytes);

/// The quantities a fixture may name (the last eight are the grasp and
/// balance measures of quality.h; their cases are analysed with them).
enum class FixtureQuantity {
  z, z_squared, z1, z1_squared, stability_verdict, internal_force_verdict, facets,
  force_closure, epsilon_l1, epsilon_l1_squared, epsilon_linf, epsilon_linf_squared, volume_l1, generator_margin,
  support_region_vertex_count
};
const char* to_string(FixtureQuantity q);
/// One of the grasp and balance measures (needs Analysis::quality).
bool is_quality_quantity(FixtureQuantity q);

/// One expected answer.
struct Fixture {
  std::string case_text;   ///< the "case" field as written
  std::string case_path;   ///< resolved (relative to the fixtures file's directory)
  FixtureQuantity quantity = FixtureQuantity::z;
  std::string value_text;  ///< the value as written ("0.186", "4489/129200", "stable", "inf", "true", "infeasible")
  std::optional<Rational> value;      ///< numeric quantities (absent for "inf" and verdicts)
  bool value_infinite = false;        ///< "inf" / "+inf" / "infinity"
  std::optional<Rational> tolerance;  ///< >= 0; absent: compare exactly
  std::string where;       ///< JSON pointer ("/fixtures/3") or "line 4" (CSV)
};

/// Read a fixtures file: JSON {"fixtures": [{"case", "quantity", "value",
/// "tolerance"?}]} or, when the name ends in .csv, CSV with the header
/// case,quantity,value[,tolerance].  Throws InputError (file, JSON path or
/// "line N/column") on anything malformed, e.g. an unknown quantity, a
/// verdict (or force_closure, or generator_margin "infeasible") with a
/// tolerance, a negative tolerance.  "-" reads standard input
/// (JSON; its relative case paths are relative to the working directory).
/// A file with no fixture is an InputError too: nothing checked is no pass.
std::vector<Fixture> load_fixtures(const std::string& path);

/// The same from the text of a fixtures file named `source` (CSV when `csv`):
/// relative case paths resolve against source's directory.
std::vector<Fixture> parse_fixtures(const std::string& text, const std::string& source, bool csv = false);

struct FixtureOutcome {
  Fixture fixture;
  bool pass = false;
  std::string reference;          ///< exact reference value ("4489/129200", "-sqrt(1/5)", "stable", "inf")
  std::string reference_decimal;  ///< decimal rounded from it ("" for verdicts)
  std::string reason;             ///< why it passed or failed (for a bad case: its InputError message)
  bool bad_input = false;         ///< the case file could not be read or is invalid (pass is false)
};

/// Compare one fixture with an analysis of its case, exactly.  A quality
/// quantity needs the analysis made with AnalyzeOptions::quality.
FixtureOutcome check_fixture(const Fixture& f, const Model& model, const Analysis& analysis);

/// Check every fixture (each case is loaded and analysed once).  A case file
/// that is invalid or unreadable does not stop the others: each of its
/// fixtures is an outcome with bad_input set and the InputError's message as
/// reason.
std::vector<FixtureOutcome> verify_fixtures(const std::vector<Fixture>& fixtures, const InputLimits& limits = {});

nlohmann::json to_json(const FixtureOutcome& o);

}  // namespace wrenchcert
