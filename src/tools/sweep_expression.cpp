// Sweep expressions: the exact arithmetic of a template's strings
// (docs/sweep.md).
#include "wrenchcert/sweep.h"

#include <cctype>
#include <stdexcept>

namespace wrenchcert {

namespace {

// Recursive descent over the grammar
//   expr  := term (('+'|'-') term)*
//   term  := unary (('*'|'/') unary)*
//   unary := ('-'|'+') unary | power
//   power := primary ('^' ['-'] integer)?
//   primary := number | name | '(' expr ')'
// so -t^2 = -(t^2), as in ordinary notation.
class ExpressionParser {
 public:
  ExpressionParser(const std::string& text, const std::map<std::string, Rational>& vars) : s_(text), vars_(vars) {}

  Rational parse() {
    Rational v = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("in expression \"" + s_ + "\" at character " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  Rational expr() {
    Rational v = term();
    for (;;) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else return v;
    }
  }
  Rational term() {
    Rational v = unary();
    for (;;) {
      if (eat('*')) {
        v *= unary();
      } else if (eat('/')) {
        std::size_t at = pos_;
        Rational d = unary();
        if (d == 0) {
          pos_ = at;
          fail("division by zero");
        }
        v /= d;
      } else {
        return v;
      }
    }
  }
  Rational unary() {
    if (++depth_ > 200) fail("expression nested too deeply");
    Rational v;
    if (eat('-')) v = -unary();
    else if (eat('+')) v = unary();
    else v = power();
    --depth_;
    return v;
  }
  Rational power() {
    Rational base = primary();
    if (!eat('^')) return base;
    bool negative = eat('-');
    skip();
    std::size_t start = pos_;
    while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    if (start == pos_) fail("expected an integer exponent after '^'");
    if (pos_ - start > 4) fail("exponent too large");
    long e = std::stol(s_.substr(start, pos_ - start));
    if (e > 1000) fail("exponent too large");
    if (negative && base == 0) fail("division by zero (0 to a negative power)");
    Rational r = 1;
    for (long i = 0; i < e; ++i) r *= base;
    return negative ? Rational(1 / r) : r;
  }
  Rational primary() {
    skip();
    if (pos_ >= s_.size()) fail("unexpected end of expression");
    char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      Rational v = expr();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
        std::size_t save = pos_++;
        if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
        if (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
          while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
        } else {
          pos_ = save;  // not an exponent after all
        }
      }
      std::string lit = s_.substr(start, pos_ - start);
      auto q = parse_rational(lit, 1000);
      if (!q) {
        pos_ = start;
        fail("malformed number \"" + lit + "\"");
      }
      return *q;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      std::string name = s_.substr(start, pos_ - start);
      auto it = vars_.find(name);
      if (it == vars_.end()) {
        pos_ = start;
        fail("unknown name \"" + name + "\"");
      }
      return it->second;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::map<std::string, Rational>& vars_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Rational evaluate_expression(const std::string& expression, const std::map<std::string, Rational>& variables) {
  if (expression.size() > 100000) throw std::invalid_argument("expression longer than 100000 characters");
  return ExpressionParser(expression, variables).parse();
}

}  // namespace wrenchcert
