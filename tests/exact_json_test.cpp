// parse_json_exact's error pointers (built only when an error needs them)
// and survives_exact_round_trip (the certificate self-check's shortcut,
// docs/notes.md).  Expected pointers are written by hand from the texts.
#include "wrenchcert/exact_json.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace wrenchcert;
using json = nlohmann::json;

namespace {

std::string pointer_of_error(const std::string& text) {
  try {
    parse_json_exact(text, "t.json");
  } catch (const InputError& e) {
    return e.json_path();
  }
  return "(accepted)";
}

}  // namespace

TEST(ExactJsonPointers, DuplicateKeysAndMalformedTokensInNestedContainers) {
  EXPECT_EQ(pointer_of_error(R"({"a": [{}, {"b": 1, "b": 2}]})"), "/a/1/b");
  EXPECT_EQ(pointer_of_error(R"({"a": [{}, {"x": [1, 2, [3, {"k": 1, "k": 1}]]}]})"), "/a/1/x/2/1/k");
  EXPECT_EQ(pointer_of_error(R"({"a": {"b": [1, 2, nan]}})"), "/a/b");
  EXPECT_EQ(pointer_of_error(R"({"z": 1, "a": {"c": 0, "b": {"q": [0, 0, 0, [x]]}}})"), "/a/b/q/3");
  EXPECT_EQ(pointer_of_error(R"({"a": 1, "a": 2})"), "/a");
  EXPECT_EQ(pointer_of_error(R"([1, 2)"), "");
  EXPECT_EQ(pointer_of_error(R"({"a": [1, {"b": 2}], "c": {"d": [true]}})"), "(accepted)");
}

// read_rational's short-integer fast path gives parse_rational's value, and
// refuses (with the same message) what parse_rational refuses.
TEST(ExactJsonNumbers, ShortFormsAsParseRational) {
  const std::vector<std::string> texts = {
      "0", "-0", "+0", "7", "-7", "+7", "007", "3/4", "-3/4", "3/-4", "-3/-4", "+3/+4", "6/8", "-6/8", "0/5", "5/0",
      "0/0", "1/", "/1", "1/2/3", "--1", "+-1", "1.5", "1.5/2", "1e3", "3/4e1", "", "-", "+", "/", " 1", "1 ",
      "999999999999999999", "-999999999999999999/999999999999999998", "1000000000000000000", "12345678901234567890/3",
      "999999999999999999/1000000000000000000", "x", "1/x", "0x10"};
  for (const auto& t : texts) {
    SCOPED_TRACE(t);
    const auto want = parse_rational(t, 40);
    try {
      const Rational got = read_rational(json(t), "t.json", "/n");
      ASSERT_TRUE(want.has_value());
      EXPECT_EQ(got, *want);
      EXPECT_EQ(to_string(got), to_string(*want));
    } catch (const InputError& e) {
      EXPECT_FALSE(want.has_value()) << e.what();
      EXPECT_EQ(e.json_path(), "/n");
    }
  }
  InputLimits tight;
  tight.max_number_digits = 3;
  EXPECT_THROW(read_rational(json("1234"), "t.json", "/n", tight), InputError);
  EXPECT_THROW(read_rational(json("1/1234"), "t.json", "/n", tight), InputError);
  EXPECT_EQ(read_rational(json("-123/456"), "t.json", "/n", tight), Rational(-41, 152));
}

TEST(ExactJsonPointers, KeysKeepTheirValues) {
  const json v = parse_json_exact(R"({"b": [1, "2/3", 0.25, {"c": null}], "a": {"x": -7}})", "t.json");
  EXPECT_EQ(v["b"][0], 1);
  EXPECT_EQ(v["b"][1], "2/3");
  EXPECT_EQ(v["b"][2], "0.25");  // non-integers keep their text
  EXPECT_TRUE(v["b"][3]["c"].is_null());
  EXPECT_EQ(v["a"]["x"], -7);
  EXPECT_EQ(v.size(), 2u);
}

// Each condition of survives_exact_round_trip is needed: a tree outside it
// does not come back equal (or its dump is refused), so the predicate must
// say false there.
TEST(ExactRoundTrip, RefusesWhatDoesNotComeBack) {
  auto comes_back = [](const json& v) {
    try {
      return parse_json_exact(v.dump(), "t") == v;
    } catch (const std::exception&) {
      return false;
    }
  };
  json ok = {{"a", json::array({1, -2, "3/4", true, nullptr})}, {"b", {{"c", "text \" \\ \n \t"}}}};
  ok["d"] = -12345678901234567;  // 18 characters with the sign
  ok["e"] = "caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x99\x82 \xf4\x8f\xbf\xbf";  // 2-, 3- and 4-byte forms, U+10FFFF
  ok["f\xc2\xb5"] = "\xed\x9f\xbf\xee\x80\x80";                 // U+D7FF, U+E000 around the surrogates
  EXPECT_TRUE(survives_exact_round_trip(ok));
  EXPECT_TRUE(comes_back(ok));
  std::vector<json> bad;
  bad.push_back(json{{"x", 0.5}});                                // a float comes back as the string "0.5"
  bad.push_back(json{{"x", -1234567890123456789}});               // 20 characters: back as a string
  bad.push_back(json{{"x", 1234567890123456789u}});               // 19 characters
  bad.push_back(json{{"x", "\xc0\xaf"}});                         // overlong '/': dump() throws
  bad.push_back(json{{"x", "\xed\xa0\x80"}});                     // a surrogate
  bad.push_back(json{{"x", "\xff"}});                             // not UTF-8 at all
  bad.push_back(json{{"\xe2\x82", 1}});                           // a key cut short
  json deep = json::array();
  for (int i = 0; i < 64; ++i) deep = json::array({deep});       // 65 nested containers
  bad.push_back(deep);
  for (const json& v : bad) {
    EXPECT_FALSE(survives_exact_round_trip(v)) << v.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  // Those the parser gives back differently or refuses:
  for (std::size_t i = 0; i < bad.size(); ++i) EXPECT_FALSE(comes_back(bad[i])) << i;
  json edge = json::array();
  for (int i = 0; i < 63; ++i) edge = json::array({edge});       // 64 nested containers: the limit
  EXPECT_TRUE(survives_exact_round_trip(edge));
  EXPECT_TRUE(comes_back(edge));
}

