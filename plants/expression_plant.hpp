#pragma once
// A plant written in a scenario file: x' = f(x, p) + g(x, p) u, y_r = h(x, p) (2.68)-(2.69) with each
// f_i, g_i and h an Expression over the states and parameters, as a dynamics object for
// relative_degree.hpp (on any scalar type, variables in std::vector).
#include <vector>

#include "plants/expression.hpp"
#include "plants/input_affine_plant.hpp"

namespace smcv::plants {

struct ExpressionPlant {
  std::string name;
  std::vector<Variable> states, parameters;
  Variable output, input;
  std::vector<Expression> f_expr, g_expr;   // one per state
  Expression h_expr;

  // The symbols of the expressions: the states, then the parameters.
  template <class T>
  struct Vars {
    const std::vector<T>& x;
    const std::vector<T>& p;
    const T& operator[](std::size_t i) const { return i < x.size() ? x[i] : p[i - x.size()]; }
  };
  template <class T>
  std::vector<T> f(const std::vector<T>& x, const std::vector<T>& p) const { return all(f_expr, x, p); }
  template <class T>
  std::vector<T> g(const std::vector<T>& x, const std::vector<T>& p) const { return all(g_expr, x, p); }
  template <class T>
  T h(const std::vector<T>& x, const std::vector<T>& p) const { return h_expr.eval<T>(Vars<T>{x, p}); }

 private:
  template <class T>
  static std::vector<T> all(const std::vector<Expression>& es, const std::vector<T>& x, const std::vector<T>& p) {
    std::vector<T> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(e.eval<T>(Vars<T>{x, p}));
    return out;
  }
};

}  // namespace smcv::plants
