// Hostile and malformed inputs (docs/robustness.md#bad-input): each must be
// refused with an InputError whose message names the file, the JSON path of
// the offending field and what was expected there -- and, for the resource
// limits, the --max-* option that raises the bound.  The CLI must turn such
// an error into exit code 2 with nothing on stdout.
#include "wrenchcert/case_io.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

using namespace wrenchcert;
namespace fs = std::filesystem;
using wrenchcert::testing_support::CliRun;

namespace {

const char* const kFile = "hostile.json";

// A valid planar case with one placeholder "@" substituted by `field`s text.
std::string planar_with(const std::string& object_extra, const std::string& contact_extra = "",
                        const std::string& top_extra = "") {
  return std::string("{\"dimension\": 2, \"object\": {\"weight\": 1") + object_extra +
         "}, \"friction\": {\"mu\": \"1/4\"}, \"contacts\": [{\"name\": \"floor\", \"kind\": \"environment\", "
         "\"position\": [0, -1], \"normal\": [0, 1]" +
         contact_extra + "}]" + top_extra + "}";
}

// Expect parse_case(text) to throw InputError at `path` whose message holds
// the file name, the path (when not empty) and every string in `needles`.
void expect_refused(const std::string& text, const std::string& path, const std::vector<std::string>& needles,
                    const InputLimits& limits = {}) {
  try {
    parse_case(text, kFile, limits);
    ADD_FAILURE() << "accepted, expected refusal at " << path << "; input (first 300 bytes): " << text.substr(0, 300);
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_EQ(e.file(), kFile) << msg;
    EXPECT_NE(msg.find(kFile), std::string::npos) << msg;
    EXPECT_EQ(e.json_path(), path) << msg;
    if (!path.empty()) {
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
    }
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "missing \"" << n << "\" in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-InputError: " << e.what();
  }
}

TEST(BadInput, BaseCaseIsValid) { EXPECT_NO_THROW(parse_case(planar_with(""), kFile)); }

// ---------------------------------------------------------------- limits

TEST(ResourceLimits, HundredThousandContacts) {
  // Refused from the array size alone, before any contact is read.
  std::string cs;
  for (int i = 0; i < 100000; ++i) cs += i ? ",{}" : "{}";
  expect_refused("{\"dimension\": 2, \"contacts\": [" + cs + "]}", "/contacts", {"--max-contacts", "256"});
}

TEST(ResourceLimits, MillionDigitNumberAsString) {
  std::string big(1000000, '7');
  expect_refused(planar_with(", \"center_of_mass\": [\"" + big + "\", 0]"), "/object/center_of_mass/0",
                 {"--max-digits", "1000"});
}

TEST(ResourceLimits, MillionDigitNumberAsJsonLiteral) {
  // A 10^6-digit integer literal does not fit 64 bits, so it is kept as text
  // (case_io.h) and must meet the same digit bound.
  std::string big(1000000, '7');
  expect_refused(planar_with(", \"center_of_mass\": [" + big + ", 0]"), "/object/center_of_mass/0",
                 {"--max-digits"});
}

TEST(ResourceLimits, NumberJustWithinDigitLimitIsAccepted) {
  InputLimits lim;
  lim.max_number_digits = 50;
  std::string d50(50, '3');
  EXPECT_NO_THROW(parse_case(planar_with(", \"center_of_mass\": [\"" + d50 + "\", 0]"), kFile, lim));
  // One digit more: refused, and the message must say which limit (not just
  // "expected a number").
  expect_refused(planar_with(", \"center_of_mass\": [\"" + d50 + "3\", 0]"), "/object/center_of_mass/0",
                 {"--max-digits"}, lim);
}

TEST(ResourceLimits, HugeExponentString) {
  // "1e999999" is three characters of mantissa but 10^999999 in value.
  expect_refused(planar_with(", \"center_of_mass\": [\"1e999999\", 0]"), "/object/center_of_mass/0",
                 {"--max-digits"});
}

TEST(ResourceLimits, HugeExponentJsonLiteral) {
  // As a JSON literal the value overflows a double; it must still be refused
  // for its exponent (the limit), with the path, not as "malformed JSON".
  expect_refused(planar_with(", \"center_of_mass\": [1e999999, 0]"), "/object/center_of_mass/0",
                 {"--max-digits"});
}

TEST(ResourceLimits, LargeButAllowedExponentLiteralIsReadExactly) {
  // docs/case-format.md (numbers): a JSON float literal is read from its text, never via a double.
  // 1e400 overflows a double but is well within the digit/exponent bound.
  try {
    Model m = parse_case(planar_with(", \"center_of_mass\": [1e400, \"-1e-400\"]"), kFile);
    Integer p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, 400);
    EXPECT_EQ(m.center_of_mass[0], Rational(p));
    EXPECT_EQ(m.center_of_mass[1], -Rational(Integer(1), p));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "1e400 refused: " << e.what();
  }
}

TEST(ResourceLimits, ThousandEdgePyramidIn6D) {
  // A spatial (n = 6) case asking for a 1000-edge pyramid, by the default
  // and per contact; and 1000 explicit edge vectors.
  const std::string head = "{\"dimension\": 3, ";
  const std::string contact = "{\"kind\": \"environment\", \"position\": [0, 0, -1], \"normal\": [0, 0, 1]";
  expect_refused(head + "\"friction\": {\"mu\": 1, \"edges\": 1000}, \"contacts\": [" + contact + "}]}",
                 "/friction/edges", {"--max-edges", "64"});
  expect_refused(head + "\"friction\": {\"mu\": 1}, \"contacts\": [" + contact + ", \"edges\": 1000}]}",
                 "/contacts/0/edges", {"--max-edges", "64"});
  std::string ev;
  for (int i = 0; i < 1000; ++i) ev += std::string(i ? "," : "") + "[0, 0, 1]";
  expect_refused(head + "\"contacts\": [" + contact + ", \"edge_vectors\": [" + ev + "]}]}",
                 "/contacts/0/edge_vectors", {"--max-edges", "64"});
}

TEST(ResourceLimits, FileSizeAndGenerators) {
  InputLimits lim;
  lim.max_file_bytes = 64;
  expect_refused(planar_with(""), "", {"--max-file-bytes", "64"}, lim);
  InputLimits g;
  g.max_generators = 3;  // two contacts of two edges each = 4 columns
  std::string two = "{\"dimension\": 2, \"friction\": {\"mu\": 1}, \"contacts\": ["
                    "{\"name\": \"a\", \"kind\": \"environment\", \"position\": [0, -1], \"normal\": [0, 1]},"
                    "{\"name\": \"b\", \"kind\": \"environment\", \"position\": [1, -1], \"normal\": [0, 1]}]}";
  expect_refused(two, "/contacts", {"--max-generators"}, g);
}

// The long-number work bound (core/number_work.h, docs/robustness.md, "Long numbers without a hull").
// A rational whose numerator and denominator have `digits` digits each.
std::string long_rational(int digits, int salt) {
  std::string num(static_cast<std::size_t>(digits), '1'), den(static_cast<std::size_t>(digits), '3');
  num[0] = static_cast<char>('1' + salt % 8);
  den.back() = static_cast<char>('1' + (salt * 7) % 9);
  return "\"" + num + "/" + den + "\"";
}

// `count` spatial contacts round a ball, every coordinate a long rational.
std::string long_digit_ball(int count, int digits, int edges) {
  std::string cs;
  for (int i = 0; i < count; ++i) {
    const int sx = i % 2 ? 1 : -1, sy = (i / 2) % 2 ? 1 : -1;
    std::string p = "[" + std::string(sx < 0 ? "\"-" : "\"") + long_rational(digits, i).substr(1) + ", " +
                    (sy < 0 ? "\"-" : "\"") + long_rational(digits, i + 1).substr(1) + ", " + long_rational(digits, i + 2) + "]";
    std::string nrm = "[" + std::string(sx > 0 ? "\"-" : "\"") + long_rational(digits, i + 3).substr(1) + ", " +
                      (sy > 0 ? "\"-" : "\"") + long_rational(digits, i + 4).substr(1) + ", \"-" +
                      long_rational(digits, i + 5).substr(1) + "]";
    cs += std::string(i ? "," : "") + "{\"name\": \"c" + std::to_string(i) +
          "\", \"kind\": \"environment\", \"position\": " + p + ", \"normal\": " + nrm + "}";
  }
  return "{\"dimension\": 3, \"friction\": {\"mu\": \"1/3\", \"edges\": " + std::to_string(edges) +
         "}, \"contacts\": [" + cs + "]}";
}

TEST(ResourceLimits, LongNumberWorkOfManyContactsIsRefusedWhileReading) {
  // Each contact has six rationals of 400 + 400 digits (about 2658 bits
  // each, 15 950 in all with mu = 1/3 and the reference point 0): L = 250
  // limbs, so 8 edges cost 8 * 6^2 * 250^1.5 = 1.14e6 units.  Summed with
  // the exact bit counts (docs/derivations.md, "The long-number work
  // bound", in Python), the default budget of 1e8 is passed at contact 90,
  // before the last ten contacts (and their pyramids) are built.
  expect_refused(long_digit_ball(100, 400, 8), "/contacts/90", {"--max-number-work", "100000000 units"});
  InputLimits raised;
  raised.max_number_work = 1'000'000'000;
  EXPECT_NO_THROW(parse_case(long_digit_ball(100, 400, 8), kFile, raised));
}

TEST(ResourceLimits, LongNumberWorkCountsEdges) {
  // 1000 + 1000-digit rationals: L = 623 limbs, 6^2 * 623^1.5 = 5.6e5 units
  // per edge.  24 contacts of 4 edges (5.1e7) are read; with 8 edges the
  // budget is passed at the 24th contact (1.01e8).
  EXPECT_NO_THROW(parse_case(long_digit_ball(24, 1000, 4), kFile));
  expect_refused(long_digit_ball(24, 1000, 8), "/contacts/23", {"--max-number-work"});
  // A zero budget refuses the first contact.
  InputLimits none;
  none.max_number_work = 0;
  expect_refused(planar_with(""), "/contacts/0", {"--max-number-work", " 0 units"}, none);
}

// ------------------------------------------------------------- battery

TEST(BadInput, WrongVectorLengths) {
  expect_refused(planar_with(", \"center_of_mass\": [0, 0, 0]"), "/object/center_of_mass",
                 {"expected an array of 2 numbers", "3"});
  expect_refused(planar_with(", \"gravity_direction\": [0]"), "/object/gravity_direction",
                 {"expected an array of 2 numbers"});
  expect_refused(planar_with("", "", ", \"external_wrenches\": [{\"wrench\": [1, 2]}]"), "/external_wrenches/0/wrench",
                 {"expected an array of 3 numbers"});
  expect_refused(
      "{\"dimension\": 2, \"contacts\": [{\"kind\": \"environment\", \"position\": [0, -1, 0], \"normal\": [0, 1]}]}",
      "/contacts/0/position", {"expected an array of 2 numbers"});
  expect_refused(
      "{\"dimension\": 2, \"contacts\": [{\"kind\": \"force_controlled\", \"position\": [0, -1], \"normal\": [0, 1], "
      "\"force\": [0, 1, 0]}]}",
      "/contacts/0/force", {"expected an array of 2 numbers"});
}

TEST(BadInput, ZeroNormal) {
  expect_refused(
      "{\"dimension\": 2, \"contacts\": [{\"kind\": \"environment\", \"position\": [0, -1], \"normal\": [0, \"0/5\"]}]}",
      "/contacts/0/normal", {"nonzero normal"});
  expect_refused(
      "{\"dimension\": 3, \"contacts\": [{\"kind\": \"environment\", \"position\": [0, 0, 0], \"normal\": [0, 0, 0]}]}",
      "/contacts/0/normal", {"nonzero normal"});
}

TEST(BadInput, NegativeMu) {
  expect_refused("{\"dimension\": 2, \"friction\": {\"mu\": \"-1/4\"}, \"contacts\": []}", "/friction/mu", {"mu >= 0"});
  expect_refused(planar_with("", ", \"mu\": \"-0.000001\""), "/contacts/0/mu", {"mu >= 0"});
}

TEST(BadInput, InertiaNotSymmetric) {
  expect_refused(planar_with(", \"inertia\": [[1, 0, 0], [\"1/2\", 1, 0], [0, 0, 1]]"), "/object/inertia",
                 {"symmetric"});
}

TEST(BadInput, InertiaNotPositiveDefinite) {
  // Symmetric with eigenvalues 1 +- 2: indefinite.
  expect_refused(planar_with(", \"inertia\": [[1, 2, 0], [2, 1, 0], [0, 0, 1]]"), "/object/inertia",
                 {"positive definite"});
  // Positive semi-definite (singular) is not enough.
  expect_refused(planar_with(", \"inertia\": [[1, 1, 0], [1, 1, 0], [0, 0, 1]]"), "/object/inertia",
                 {"positive definite"});
  expect_refused(planar_with(", \"inertia\": [[1, 0], [0, 1]]"), "/object/inertia", {"3 rows"});
}

TEST(BadInput, UnknownKind) {
  expect_refused(
      "{\"dimension\": 2, \"contacts\": [{\"kind\": \"glued\", \"position\": [0, -1], \"normal\": [0, 1]}]}",
      "/contacts/0/kind", {"expected one of", "glued"});
}

TEST(BadInput, UnknownField) {
  expect_refused(planar_with("", ", \"colour\": \"red\""), "/contacts/0/colour", {"unknown field", "colour"});
  expect_refused(planar_with(", \"mass\": 1"), "/object/mass", {"unknown field", "mass"});
  expect_refused(planar_with("", "", ", \"dimensions\": 2"), "/dimensions", {"unknown field"});
}

TEST(BadInput, MalformedNumbers) {
  for (const char* bad : {"abc", "1/0", "nan", "inf", "0x10", "", " 1", "1.2.3", "--1", "1e", "1/2/3", "NaN", "Infinity"}) {
    SCOPED_TRACE(bad);
    expect_refused(planar_with(", \"center_of_mass\": [\"" + std::string(bad) + "\", 0]"), "/object/center_of_mass/0",
                   {"expected a number"});
  }
  expect_refused(planar_with(", \"center_of_mass\": [true, 0]"), "/object/center_of_mass/0", {"expected a number"});
  expect_refused(planar_with(", \"center_of_mass\": [null, 0]"), "/object/center_of_mass/0", {"expected a number"});
}

TEST(BadInput, JsonNaNAndInfinityLiteralsAreInvalidJson) {
  // NaN / Infinity are not JSON: a syntax error, reported with its byte offset
  // and the JSON pointer of the array it occurs in.
  for (const char* lit : {"NaN", "Infinity", "-Infinity", "nan"}) {
    SCOPED_TRACE(lit);
    expect_refused(planar_with(", \"center_of_mass\": [" + std::string(lit) + ", 0]"), "/object/center_of_mass",
                   {"malformed JSON", "byte"});
  }
}

TEST(BadInput, DuplicateKeys) {
  // The duplicate must be named, and where it is.
  expect_refused("{\"dimension\": 2, \"object\": {\"weight\": 1, \"weight\": 2}, \"contacts\": []}", "/object/weight",
                 {"duplicate key", "weight"});
  expect_refused("{\"dimension\": 2, \"dimension\": 3, \"contacts\": []}", "/dimension", {"duplicate key"});
}

TEST(BadInput, TrailingGarbage) {
  expect_refused(planar_with("") + " x", "", {"malformed JSON"});
  expect_refused(planar_with("") + "{}", "", {"malformed JSON"});
}

TEST(BadInput, EmptyFileAndNotAnObject) {
  expect_refused("", "", {"malformed JSON"});
  expect_refused("   \n", "", {"malformed JSON"});
  expect_refused("[1, 2]", "/", {"expected an object"});
  expect_refused("\"case\"", "/", {"expected an object"});
  expect_refused("42", "/", {"expected an object"});
}

TEST(BadInput, MatrixModeRaggedRows) {
  expect_refused("{\"matrix\": {\"W0\": [[1, 0, -1], [0, 1], [0, 0, 1]]}}", "/matrix/W0/1",
                 {"expected a row of 3 numbers", "2"});
  expect_refused("{\"matrix\": {\"W0\": [[1, 0], [0, 1]], \"W\": [[1, 0], [0, 1, 2]]}}", "/matrix/W/1",
                 {"expected a row of 2 numbers"});
  expect_refused("{\"matrix\": {\"W0\": [[], []]}}", "/matrix/W0/0", {"expected a row"});
}

TEST(BadInput, WrongTypes) {
  expect_refused("{\"dimension\": 4, \"contacts\": []}", "/dimension", {"[2, 3]"});
  expect_refused("{\"dimension\": \"2.5\", \"contacts\": []}", "/dimension", {"integer"});
  expect_refused("{\"dimension\": 2}", "/contacts", {"missing"});
  expect_refused("{\"dimension\": 2, \"contacts\": {}}", "/contacts", {"expected an array"});
  expect_refused("{\"dimension\": 2, \"contacts\": [{\"kind\": 1, \"position\": [0, 0], \"normal\": [0, 1]}]}",
                 "/contacts/0/kind", {"expected a string"});
}

TEST(BadInput, DeepNestingIsRefusedNotOverflowingTheStack) {
  // 10^5 nested arrays where a number is expected: a recursive dump or
  // destructor would overflow the stack; the error must be an InputError.
  // The reader refuses nesting beyond 64 levels while parsing, naming the
  // innermost container it reached (under /dimension).
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    parse_case("{\"dimension\": " + deep + ", \"contacts\": []}", kFile);
    ADD_FAILURE() << "deep nesting accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path().rfind("/dimension/0/0", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("nested deeper than"), std::string::npos) << e.what();
  }
}

TEST(BadInput, VeryDeepNestingInAnIgnoredField) {
  // 4 * 10^6 levels (8 MB, within the 16 MiB file limit) in "comment", a
  // field that is never read: any recursive copy, dump or destruction of the
  // DOM overflows the stack.  Must be accepted (the case itself is valid) or
  // refused with an InputError (e.g. a nesting limit), never crash.
  const std::size_t d = 4000000;
  std::string text = "{\"comment\": " + std::string(d, '[') + std::string(d, ']') + ", \"dimension\": 2, \"contacts\": []}";
  try {
    parse_case(text, kFile);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kFile);
  }
}

// ------------------------------------------------------------------ CLI

std::string slurp(const fs::path& p) { return wrenchcert::testing_support::read_file(p.string()); }

CliRun run_cli(const std::string& args, const fs::path& dir) {
  return wrenchcert::testing_support::run_shell(dir, dir, "exec \"$W\" " + args);
}

TEST(BadInputCli, ExitCodeTwoAndEmptyStdout) {
  fs::path dir = fs::temp_directory_path() / ("wrenchcert_bad_input_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Bad {
    std::string name, text, extra_args, needle;
  };
  std::string big_contacts;
  for (int i = 0; i < 300; ++i) big_contacts += i ? ",{}" : "{}";
  std::vector<Bad> bad = {
      {"zero_normal.json",
       "{\"dimension\": 2, \"contacts\": [{\"kind\": \"environment\", \"position\": [0, -1], \"normal\": [0, 0]}]}", "",
       "/contacts/0/normal"},
      {"trailing.json", planar_with("") + " ,", "", "malformed JSON"},
      {"empty.json", "", "", "malformed JSON"},
      {"unknown_field.json", planar_with("", ", \"colour\": 1"), "", "/contacts/0/colour"},
      {"too_many.json", "{\"dimension\": 2, \"contacts\": [" + big_contacts + "]}", "", "--max-contacts"},
      // A limit given on the command line takes effect: the longest number in
      // planar_with("") is "1/4" (2 digits in all); "0.25" has 3.
      {"limit_flag.json", planar_with(""), "--max-digits 2", ""},
      {"limit_flag2.json", planar_with(", \"center_of_mass\": [\"0.25\", 0]"), "--max-digits 2", "--max-digits"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.name);
    fs::path f = dir / b.name;
    std::ofstream(f, std::ios::binary) << b.text;
    CliRun r = run_cli("analyze \"" + f.string() + "\" --json " + b.extra_args, dir);
    if (b.needle.empty()) {  // control: within the limit
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_FALSE(r.out.empty());
      continue;
    }
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "") << "partial output on stdout";
    EXPECT_NE(r.err.find(b.name), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.needle), std::string::npos) << r.err;
  }
  // A file that does not exist.
  CliRun r = run_cli("analyze \"" + (dir / "missing.json").string() + "\" --json", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
