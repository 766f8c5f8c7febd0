#pragma once
// An arithmetic expression of a plant written in a scenario file ("(F - b*v)/(M + m*sin(theta)^2)"),
// parsed once and evaluated on any scalar type the suite runs a plant on: double (runs), the certified
// interval type (bounds over boxes) and Dual numbers (the Lie derivatives of relative_degree.hpp).
//
// Grammar: + - * / with the usual precedence, unary -, parentheses, x^k for an integer literal
// 0 <= k <= 16 (x^2 is square(x), tight on intervals), numbers (1, 0.5, 9.81, 1e-3), the symbols the
// plant declares, and sin, cos, exp, log, sqrt of one argument. Smooth on its domain by construction
// (no abs, min, max or branches: the Lie derivatives need derivatives).
//
// Why not muParser (packaged in Debian, libmuparser-dev): it evaluates on double only (its value type
// is fixed when it is built), so it can give neither the interval enclosures the certified bounds
// need nor the Dual numbers of the relative-degree form; tests/test_expression_plant.cpp checks this
// evaluator against muParser on double.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dual.hpp"

namespace smcv::plants {

// A parse error or a domain error: `column` (1-based) in `text`; `symbol`: an unknown name, else "".
struct ExpressionError : std::invalid_argument {
  ExpressionError(const std::string& what, std::size_t column_, std::string symbol_ = "")
      : std::invalid_argument(what), column(column_), symbol(std::move(symbol_)) {}
  std::size_t column;
  std::string symbol;
};

class Expression {
 public:
  static constexpr std::size_t kMaxLength = 4096, kMaxDepth = 100;

  Expression() = default;
  // `symbols`: the names variable i of eval() is called by. Throws ExpressionError.
  Expression(const std::string& text, const std::vector<std::string>& symbols);

  const std::string& text() const { return text_; }
  std::size_t size() const { return nodes_.size(); }   // terms: the cost of one evaluation

  // The value at variables `v` (v[i] is symbols[i]); any scalar type with + - * / and the functions
  // found by argument-dependent lookup or in plant_math.
  template <class T, class Vars>
  T eval(const Vars& v) const {
    return eval_node<T>(root_, v);
  }

  // The domain check before any run: throws ExpressionError naming the column of the first division,
  // sqrt or log whose argument can reach its excluded set over the box (the variables' enclosures, of
  // the interval type); returns normally when none can.
  template <class Interval, class Vars>
  void check_domain(const Vars& box) const {
    check_node<Interval>(root_, box);
  }

 private:
  enum class Op { kConst, kVar, kAdd, kSub, kMul, kDiv, kNeg, kPow, kSin, kCos, kExp, kLog, kSqrt };
  struct Node {
    Op op = Op::kConst;
    int a = -1, b = -1;
    double value = 0;   // kConst; kPow: the exponent
    int var = -1;       // kVar
    std::size_t column = 0;
  };

  template <class T, class Vars>
  T eval_node(int i, const Vars& v) const {
    using namespace smcv::plant_math;
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    switch (n.op) {
      case Op::kConst: return T(n.value);
      case Op::kVar: return v[static_cast<std::size_t>(n.var)];
      case Op::kAdd: return eval_node<T>(n.a, v) + eval_node<T>(n.b, v);
      case Op::kSub: return eval_node<T>(n.a, v) - eval_node<T>(n.b, v);
      case Op::kMul: return eval_node<T>(n.a, v) * eval_node<T>(n.b, v);
      case Op::kDiv: return eval_node<T>(n.a, v) / eval_node<T>(n.b, v);
      case Op::kNeg: return -eval_node<T>(n.a, v);
      case Op::kPow: return power(eval_node<T>(n.a, v), static_cast<int>(n.value));
      case Op::kSin: return sin(eval_node<T>(n.a, v));
      case Op::kCos: return cos(eval_node<T>(n.a, v));
      case Op::kExp: return exp(eval_node<T>(n.a, v));
      case Op::kLog: return log(eval_node<T>(n.a, v));
      case Op::kSqrt: return sqrt(eval_node<T>(n.a, v));
    }
    return T(0.0);
  }

  // x^k by squaring; x^2 as square(x), x^0 as 1.
  template <class T>
  static T power(const T& x, int k) {
    using namespace smcv::plant_math;
    if (k == 0) return T(1.0);
    if (k == 1) return x;
    const T half = power(x, k / 2);
    const T sq = square(half);
    return k % 2 ? sq * x : sq;
  }

  template <class Interval, class Vars>
  Interval check_node(int i, const Vars& box) const {
    using namespace smcv::plant_math;
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    auto arg = [&] { return check_node<Interval>(n.a, box); };
    switch (n.op) {
      case Op::kDiv: {
        const Interval num = arg(), den = check_node<Interval>(n.b, box);
        if (!(den.lower() > 0 || den.upper() < 0)) fail_domain(n, "a division by a value that can be zero", den.lower(), den.upper());
        return num / den;
      }
      case Op::kSqrt: {
        const Interval x = arg();
        if (!(x.lower() > 0)) fail_domain(n, "sqrt of a value that can be <= 0 (its derivative is infinite at 0)", x.lower(), x.upper());
        return sqrt(x);
      }
      case Op::kLog: {
        const Interval x = arg();
        if (!(x.lower() > 0)) fail_domain(n, "log of a value that can be <= 0", x.lower(), x.upper());
        return log(x);
      }
      case Op::kConst: case Op::kVar: return eval_node<Interval>(i, box);
      case Op::kAdd: return arg() + check_node<Interval>(n.b, box);
      case Op::kSub: return arg() - check_node<Interval>(n.b, box);
      case Op::kMul: return arg() * check_node<Interval>(n.b, box);
      case Op::kNeg: return -arg();
      case Op::kPow: return power(arg(), static_cast<int>(n.value));
      case Op::kSin: return sin(arg());
      case Op::kCos: return cos(arg());
      case Op::kExp: return exp(arg());
    }
    return Interval(0.0);
  }
  [[noreturn]] void fail_domain(const Node& n, const std::string& what, double lo, double hi) const;

  struct Parser;
  std::string text_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

}  // namespace smcv::plants
