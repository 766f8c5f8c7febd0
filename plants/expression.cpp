#include "plants/expression.hpp"

#include <charconv>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace smcv::plants {

struct Expression::Parser {
  Expression& e;
  const std::vector<std::string>& symbols;
  std::size_t pos = 0;
  std::size_t depth = 0;

  const std::string& s() const { return e.text_; }
  std::size_t column() const { return pos + 1; }
  [[noreturn]] void fail(const std::string& what, std::size_t at, std::string symbol = "") const {
    throw ExpressionError(fmt::format("{} at column {}", what, at + 1), at + 1, std::move(symbol));
  }
  void skip() {
    while (pos < s().size() && (s()[pos] == ' ' || s()[pos] == '\t')) ++pos;
  }
  bool accept(char c) {
    skip();
    if (pos < s().size() && s()[pos] == c) return ++pos, true;
    return false;
  }
  int add(Node n) {
    if (e.nodes_.size() >= 10000) fail("more than 10000 terms", pos);
    e.nodes_.push_back(n);
    return static_cast<int>(e.nodes_.size()) - 1;
  }
  int binary(Op op, int a, int b, std::size_t at) { return add({op, a, b, 0, -1, at}); }

  int expression() {
    if (++depth > kMaxDepth) fail(fmt::format("nested deeper than {}", kMaxDepth), pos);
    int left = term();
    for (;;) {
      skip();
      const std::size_t at = pos;
      if (accept('+')) left = binary(Op::kAdd, left, term(), at);
      else if (accept('-')) left = binary(Op::kSub, left, term(), at);
      else break;
    }
    --depth;
    return left;
  }
  int term() {
    int left = unary();
    for (;;) {
      skip();
      const std::size_t at = pos;
      if (accept('*')) left = binary(Op::kMul, left, unary(), at);
      else if (accept('/')) left = binary(Op::kDiv, left, unary(), at);
      else break;
    }
    return left;
  }
  int unary() {
    skip();
    const std::size_t at = pos;
    if (accept('-')) {
      if (++depth > kMaxDepth) fail(fmt::format("nested deeper than {}", kMaxDepth), at);
      const int a = unary();
      --depth;
      return add({Op::kNeg, a, -1, 0, -1, at});
    }
    return power();
  }
  int power() {
    const int base = primary();
    skip();
    const std::size_t at = pos;
    if (!accept('^')) return base;
    skip();
    const std::size_t start = pos;
    while (pos < s().size() && std::isdigit(static_cast<unsigned char>(s()[pos]))) ++pos;
    int k = -1;
    if (pos > start && pos - start <= 2) std::from_chars(s().data() + start, s().data() + pos, k);
    if (k < 0 || k > 16 || (pos < s().size() && (s()[pos] == '.' || std::isalpha(static_cast<unsigned char>(s()[pos])))))
      fail("an exponent must be an integer literal from 0 to 16 (x^2, not x^0.5 or x^n)", start);
    return add({Op::kPow, base, -1, static_cast<double>(k), -1, at});
  }
  int primary() {
    skip();
    const std::size_t at = pos;
    if (pos >= s().size()) fail("an operand is missing", pos);
    const char c = s()[pos];
    if (accept('(')) {
      const int inner = expression();
      if (!accept(')')) fail("')' expected", pos);
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double v = 0;
      const auto r = std::from_chars(s().data() + pos, s().data() + s().size(), v);
      if (r.ec != std::errc() || !std::isfinite(v)) fail("not a finite number", at);
      pos = static_cast<std::size_t>(r.ptr - s().data());
      return add({Op::kConst, -1, -1, v, -1, at});
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (pos < s().size() && (std::isalnum(static_cast<unsigned char>(s()[pos])) || s()[pos] == '_')) ++pos;
      const std::string name = s().substr(at, pos - at);
      static const std::pair<const char*, Op> functions[] = {
          {"sin", Op::kSin}, {"cos", Op::kCos}, {"exp", Op::kExp}, {"log", Op::kLog}, {"sqrt", Op::kSqrt}};
      for (const auto& [fname, op] : functions)
        if (name == fname) {
          if (!accept('(')) fail(fmt::format("'{}' is a function: '(' expected", name), pos);
          const int a = expression();
          if (!accept(')')) fail("')' expected", pos);
          return add({op, a, -1, 0, -1, at});
        }
      for (std::size_t i = 0; i < symbols.size(); ++i)
        if (symbols[i] == name) return add({Op::kVar, -1, -1, 0, static_cast<int>(i), at});
      fail(fmt::format("unknown symbol '{}' (symbols: {}; functions: sin, cos, exp, log, sqrt)", name, fmt::join(symbols, ", ")),
           at, name);
    }
    fail(fmt::format("unexpected '{}'", c), at);
  }
};

Expression::Expression(const std::string& text, const std::vector<std::string>& symbols) : text_(text) {
  if (text.size() > kMaxLength) throw ExpressionError(fmt::format("longer than {} characters", kMaxLength), kMaxLength);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (static_cast<unsigned char>(text[i]) < 0x20 && text[i] != '\t')
      throw ExpressionError(fmt::format("a control character at column {}", i + 1), i + 1);
  Parser p{*this, symbols};
  root_ = p.expression();
  p.skip();
  if (p.pos != text.size()) p.fail(fmt::format("unexpected '{}'", text[p.pos]), p.pos);
}

void Expression::fail_domain(const Node& n, const std::string& what, double lo, double hi) const {
  throw ExpressionError(fmt::format("{} at column {}: its argument ranges over [{:.6g}, {:.6g}] on the operating box x the "
                                    "parameter box", what, n.column + 1, lo, hi), n.column + 1);
}

}  // namespace smcv::plants
