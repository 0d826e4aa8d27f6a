#pragma once
// Quantitative (robustness) semantics of bounded STL on a SignalTable's sample grid.
//
// rho(phi, t_i) for every sample i; phi holds at t_i when rho > 0 and fails when rho < 0.
//   e1 < e2, e1 <= e2        rho = e2 - e1        (strict and non-strict alike)
//   e1 > e2, e1 >= e2        rho = e1 - e2
//   s == c, s != c           +inf when the sample's category is (is not) c, else -inf; a sample
//                            whose category is unknown (-1) satisfies neither, so there
//                            `s != c` differs from `not s == c`
//   true, false              +inf, -inf
//   not p                    -rho(p)
//   p and q, p or q          min, max
//   p implies q              max(-rho(p), rho(q))
//   always[a,b] p            min of rho(p, t_j) over the future window a <= t_j - t_i <= b
//   eventually[a,b] p        max over the future window
//   historically[a,b] p      min over the past window a <= t_i - t_j <= b
//   once[a,b] p              max over the past window
//   p until[a,b] q           max_{j in future window} min(rho(q, t_j), min_{i<=k<j} rho(p, t_k))
// Windows are truncated at the ends of the trace: they hold the samples that exist. An empty
// window gives always/historically +inf, eventually/once/until -inf.
// Numeric expressions use IEEE arithmetic; a comparison whose robustness is NaN (0/0, inf-inf)
// is an error, so robustness values are always ordered and min/max are exact.
#include <optional>
#include <vector>

#include "stl/formula.hpp"
#include "stl/signals.hpp"
#include "stl/windows.hpp"

namespace handover {

// A formula whose signal and category names are resolved to a table's column and category
// indices. It keeps no reference to the table; it evaluates on any table with the same columns.
struct BoundFormula {
  Formula formula;
  std::vector<int> columns;     // per node: column index for signals and mode atoms, else -1
  std::vector<int> categories;  // per node: category index for mode atoms, else -1
};

// Throws FormulaError at the offending name: an unknown signal (listing the known ones), a
// mode signal used as a number or the reverse, or a category the mode signal does not have
// (listing the allowed ones).
BoundFormula bind(Formula formula, const SignalTable& table);

struct Robustness {
  std::vector<double> values;   // rho(phi, t_i) for every sample i
  double value_at_start = 0.0;  // rho(phi, t_0)
  // rho(phi, t_0) > 0. Zero robustness is on the boundary and counts as not satisfied.
  bool verdict = false;
  // Set exactly when the verdict is false. For `always[a,b] p` at the root: the earliest t_j
  // in the window of t_0 where rho(p, t_j) <= 0 (p is not strictly satisfied); for any other
  // root: t_0.
  std::optional<double> first_violation_time_s;
};

// Evaluates one bound formula on many tables, reusing its buffers: after the first table,
// tables of the same length allocate only when `result` has no storage of its own.
class RobustnessEvaluator {
 public:
  explicit RobustnessEvaluator(BoundFormula formula);

  // Throws std::invalid_argument when the table's columns differ from the bound ones, and
  // FormulaError when a comparison is NaN.
  void evaluate(const SignalTable& table, Robustness* result);
  Robustness evaluate(const SignalTable& table);

  const BoundFormula& formula() const { return bound_; }

 private:
  // A node's value per sample: a buffer, a table column, or one constant for every sample.
  struct Operand {
    const double* values = nullptr;  // nullptr: `constant` everywhere
    double constant = 0.0;
    int buffer = -1;  // index into buffers_ when the values are this evaluator's own
  };

  void check_columns(const SignalTable& table) const;
  int acquire(std::size_t size);
  void release(const Operand& operand);
  // Reuses the buffer of the first operand that has one, else takes a fresh buffer.
  int output_for(const Operand& first, const Operand& second, std::size_t size);
  void evaluate_node(int index, const SignalTable& table, Robustness* result);

  BoundFormula bound_;
  std::vector<Operand> operands_;  // per node
  std::vector<std::vector<double>> buffers_;
  std::vector<int> free_buffers_;
  WindowWorkspace windows_;
};

// Binds and evaluates once.
Robustness evaluate_robustness(const Formula& formula, const SignalTable& table);

}  // namespace handover
