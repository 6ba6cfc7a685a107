// Exact JSON (docs/case-format.md#numbers): parsing that never turns a number
// into a double, and exact rationals read from and written to JSON.
#include "wrenchcert/exact_json.h"

#include <sstream>
#include <string_view>

namespace wrenchcert {

using nlohmann::json;

namespace {

// No valid case nests deeper than a few levels (see ExactDomBuilder).
constexpr std::size_t kMaxJsonDepth = 64;

// SAX handler building a DOM in which non-integer numbers keep their text.
class ExactDomBuilder : public nlohmann::json_sax<json> {
 public:
  explicit ExactDomBuilder(std::string source) : source_(std::move(source)) {}
  json root;
  std::string error, error_path;

  // JSON pointer of the container being filled (for messages).  Built only
  // when a message needs it: from the open containers, each the last element
  // of its array parent or the value of one key of its object parent.
  std::string here() const {
    std::string p;
    for (std::size_t i = 1; i < stack_.size(); ++i) {
      const json* parent = stack_[i - 1];
      if (parent->is_array()) {
        p += "/" + std::to_string(parent->size() - 1);
      } else {
        for (auto it = parent->begin(); it != parent->end(); ++it)
          if (&it.value() == stack_[i]) p += "/" + it.key();
      }
    }
    return p;
  }

  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t, const string_t& s) override { return put(json(s)); }
  bool string(string_t& s) override { return put(json(std::move(s))); }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override {
    if (stack_.size() >= kMaxDepth) return too_deep();
    if (!put(json::object())) return false;
    stack_.push_back(last_);
    return true;
  }
  bool key(string_t& k) override {
    // The open object holds every key read so far (each value is stored as
    // soon as it is read), so a duplicate is one already present.
    if (stack_.back()->contains(k)) {
      error_path = here() + "/" + k;
      return fail("duplicate key \"" + k + "\" (each field may appear once)");
    }
    key_ = std::move(k);
    return true;
  }
  bool end_object() override { stack_.pop_back(); return true; }
  bool start_array(std::size_t) override {
    if (stack_.size() >= kMaxDepth) return too_deep();
    if (!put(json::array())) return false;
    stack_.push_back(last_);
    return true;
  }
  bool end_array() override { stack_.pop_back(); return true; }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
    error_path = here();
    std::ostringstream os;
    // Drop the library's "[json.exception.parse_error.101] parse error "
    // prefix: the user needs the place and the reason, not its id.
    std::string what = ex.what();
    if (!what.empty() && what[0] == '[') {
      const auto close = what.find("] ");
      if (close != std::string::npos) what.erase(0, close + 2);
    }
    if (what.rfind("parse error ", 0) == 0) what.erase(0, 12);
    os << "malformed JSON near byte " << pos << " (" << what << ")";
    return fail(os.str());
  }

 private:
  bool fail(std::string m) { error = std::move(m); return false; }
  bool put(json v) {
    if (stack_.empty()) {
      root = std::move(v);
      last_ = &root;
      return true;
    }
    json* parent = stack_.back();
    if (parent->is_object()) {
      last_ = &(*parent->get_ptr<json::object_t*>()->emplace(std::move(key_), std::move(v)).first).second;
    } else {
      parent->push_back(std::move(v));
      last_ = &parent->back();
    }
    return true;
  }
  // No valid case nests deeper than a few levels; refusing deep nesting up
  // front keeps every later (recursive) use of the tree within the stack.
  static constexpr std::size_t kMaxDepth = kMaxJsonDepth;
  bool too_deep() {
    error_path = here();
    return fail("JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  std::string source_;
  std::vector<json*> stack_;
  json* last_ = nullptr;
  std::string key_;
};

// JSON number token grammar (RFC 8259): -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
bool is_json_number(std::string_view t) {
  std::size_t i = 0;
  auto digits = [&] {
    std::size_t s = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i > s;
  };
  if (i < t.size() && t[i] == '-') ++i;
  if (i < t.size() && t[i] == '0') ++i;
  else if (!digits()) return false;
  if (i < t.size() && t[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}

// Quote every well-formed non-integer (or huge) number literal in a value
// position, so that the
// JSON library hands its exact text to us and never converts it to a double
// (which would also refuse literals beyond the double range, such as 1e400).
// Strings, keys and malformed tokens are left untouched for the parser to
// judge, so the transformation accepts exactly the same documents.
std::string quote_number_literals(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  std::vector<char> stack;  // '{' or '['
  bool expect_key = false;
  for (std::size_t i = 0; i < text.size();) {
    char ch = text[i];
    if (ch == '"') {  // copy a string verbatim, honouring escapes
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, text.size());
      out.append(text, i, j - i);
      i = j;
      expect_key = false;
      continue;
    }
    if (ch == '-' || (ch >= '0' && ch <= '9')) {
      std::size_t j = i;
      while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '-' || text[j] == '+' ||
                                 text[j] == '.' || text[j] == 'e' || text[j] == 'E'))
        ++j;
      std::string_view tok(text.data() + i, j - i);
      // Integers that surely fit 64 bits stay JSON integers (read exactly by
      // the library); every other literal becomes a string of its text.
      bool small_integer = tok.find_first_of(".eE") == std::string_view::npos && tok.size() <= 18;
      if (!expect_key && !small_integer && is_json_number(tok)) {
        out += '"';
        out.append(tok);
        out += '"';
      } else {
        out.append(tok);
      }
      i = j;
      continue;
    }
    if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r') {
      out += ch;
      ++i;
      continue;
    }
    if (ch == '{' || ch == '[') stack.push_back(ch);
    if ((ch == '}' || ch == ']') && !stack.empty()) stack.pop_back();
    expect_key = (ch == '{') || (ch == ',' && !stack.empty() && stack.back() == '{');
    out += ch;
    ++i;
  }
  return out;
}


// Well-formed UTF-8 (RFC 3629, Table 3-7 of Unicode: no overlong forms, no
// surrogates, nothing above U+10FFFF): exactly what dump() accepts; it
// throws on anything else.  The parser gives the same bytes back.
bool valid_utf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else return false;
    if (i + len > n) return false;
    if (p[i + 1] < lo || p[i + 1] > hi) return false;
    for (std::size_t k = 2; k < len; ++k)
      if (p[i + k] < 0x80 || p[i + k] > 0xBF) return false;
    i += len;
  }
  return true;
}

// Iterative (an explicit stack), like the parser's limit: `depth` counts the
// open containers, the root container being 1.
bool round_trip_closed(const json& root) {
  std::vector<std::pair<const json*, std::size_t>> todo{{&root, 0}};
  while (!todo.empty()) {
    const auto [v, outer] = todo.back();
    todo.pop_back();
    switch (v->type()) {
      case json::value_t::null:
      case json::value_t::boolean:
        break;
      case json::value_t::string:
        if (!valid_utf8(v->get_ref<const std::string&>())) return false;
        break;
      case json::value_t::number_integer:
        // quote_number_literals keeps integer tokens of at most 18 characters
        // (sign included) as integers; longer ones would come back as strings.
        if (std::to_string(v->get<std::int64_t>()).size() > 18) return false;
        break;
      case json::value_t::number_unsigned:
        if (std::to_string(v->get<std::uint64_t>()).size() > 18) return false;
        break;
      case json::value_t::object:
        if (outer + 1 > kMaxJsonDepth) return false;
        for (auto it = v->begin(); it != v->end(); ++it) {
          if (!valid_utf8(it.key())) return false;
          todo.emplace_back(&it.value(), outer + 1);
        }
        break;
      case json::value_t::array:
        if (outer + 1 > kMaxJsonDepth) return false;
        for (const auto& e : *v) todo.emplace_back(&e, outer + 1);
        break;
      default:  // number_float (would come back as a string), binary, discarded
        return false;
    }
  }
  return true;
}

// A signed integer part of at most 18 digits ("+"/"-" allowed, as in
// parse_decimal): false for anything else (decimals, exponents, empty).
bool small_integer_part(std::string_view t, long& out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  if (i == t.size() || t.size() - i > 18) return false;
  long v = 0;
  for (; i < t.size(); ++i) {
    if (t[i] < '0' || t[i] > '9') return false;
    v = 10 * v + (t[i] - '0');
  }
  out = negative ? -v : v;
  return true;
}

// "p" or "p/q" with integer parts of at most 18 digits (and within
// max_digits): the value parse_rational gives (its canonical p/q), without
// its digit strings and powers of ten.  false: let parse_rational decide
// (and word any refusal), e.g. for q = 0.
bool small_rational(const std::string& s, std::size_t max_digits, Rational& out) {
  const std::string_view t(s);
  const auto slash = t.find('/');
  long p = 0, q = 1;
  auto digits = [](std::string_view part) { return part.size() - (!part.empty() && (part[0] == '+' || part[0] == '-')); };
  if (slash == std::string_view::npos) {
    if (!small_integer_part(t, p) || digits(t) > max_digits) return false;
  } else {
    const std::string_view a = t.substr(0, slash), b = t.substr(slash + 1);
    if (!small_integer_part(a, p) || !small_integer_part(b, q) || q == 0) return false;
    if (digits(a) > max_digits || digits(b) > max_digits) return false;
  }
  if (q < 0) p = -p, q = -q;  // |p|, |q| < 10^18: no overflow
  mpq_set_si(out.get_mpq_t(), p, static_cast<unsigned long>(q));
  out.canonicalize();
  return true;
}

}  // namespace

bool survives_exact_round_trip(const json& v) { return round_trip_closed(v); }

std::string describe_json(const json& v) {
  // Containers are described, not dumped: dump() recurses, and hostile
  // input may nest 10^5 levels deep.
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " entries";
  if (v.is_object()) return "an object with " + std::to_string(v.size()) + " fields";
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

nlohmann::json parse_json_exact(const std::string& text, const std::string& source) {
  ExactDomBuilder b(source);
  bool ok = json::sax_parse(quote_number_literals(text), &b, json::input_format_t::json, /*strict=*/true);
  if (!ok || !b.error.empty()) throw InputError(source, b.error_path, b.error.empty() ? "malformed JSON" : b.error);
  return std::move(b.root);  // no copy: copying recurses through the tree
}

Rational read_rational(const json& node, const std::string& source, const std::string& path, const InputLimits& limits) {
  const char* what = "expected a number (a JSON number or a string such as \"0.25\" or \"-3/10\")";
  if (node.is_number_integer()) {
    if (node.is_number_unsigned()) return Rational(Integer(std::to_string(node.get<std::uint64_t>())));
    return Rational(Integer(std::to_string(node.get<std::int64_t>())));
  }
  if (!node.is_string()) throw InputError(source, path, std::string(what) + ", got " + describe_json(node));
  const std::string& s = node.get_ref<const std::string&>();
  // Resource limits first, so the message names the limit rather than the syntax.
  // Digits are counted per part of a fraction, as parse_rational bounds them.
  std::size_t digits = 0, part_digits = 0, exp_start = std::string::npos;
  for (std::size_t i = 0; i < s.size(); ++i) {
    char ch = s[i];
    if (ch == 'e' || ch == 'E') exp_start = i + 1;
    else if (ch == '/') exp_start = std::string::npos, part_digits = 0;
    else if (ch >= '0' && ch <= '9' && exp_start == std::string::npos) digits = std::max(digits, ++part_digits);
    else if (ch >= '0' && ch <= '9' && exp_start != std::string::npos) {
      // exponent digits: bound the exponent's magnitude, not its length
      std::size_t j = i;
      while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j;
      std::string e = s.substr(i, j - i);
      while (e.size() > 1 && e[0] == '0') e.erase(0, 1);
      if (e.size() > 9 || std::stoul(e) > limits.max_number_digits)
        throw InputError(source, path, "number's exponent " + s.substr(exp_start, j - exp_start).substr(0, 20) +
                                           " exceeds the limit of " + std::to_string(limits.max_number_digits) +
                                           " (--max-digits)");
      i = j - 1;
    }
  }
  if (digits > limits.max_number_digits)
    throw InputError(source, path, "number has " + std::to_string(digits) + " digits, more than the limit of " +
                                       std::to_string(limits.max_number_digits) + " (--max-digits)");
  if (Rational fast; small_rational(s, limits.max_number_digits, fast)) return fast;
  auto q = parse_rational(s, limits.max_number_digits);
  if (!q) throw InputError(source, path, std::string(what) + ", got \"" + s.substr(0, 40) + "\"");
  return *q;
}

RVec read_exact_vector(const json& node, const std::string& source, const std::string& path, const InputLimits& limits) {
  if (!node.is_array()) throw InputError(source, path, "expected an array of numbers, got " + describe_json(node));
  RVec v;
  v.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i)
    v.push_back(read_rational(node[i], source, path + "/" + std::to_string(i), limits));
  return v;
}

nlohmann::json exact_vector(const RVec& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back(to_string(x));
  return a;
}

}  // namespace wrenchcert
