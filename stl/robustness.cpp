#include "stl/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

#include "core/csv.hpp"

namespace handover {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool is_mode_atom(NodeKind kind) {
  return kind == NodeKind::mode_equal || kind == NodeKind::mode_not_equal;
}

// Applies `op` sample by sample; the branch on constants is taken once, not per sample.
template <typename Op>
void elementwise(const double* a, double a_constant, const double* b, double b_constant,
                 double* out, std::size_t n, Op op) {
  if (a && b) {
    for (std::size_t i = 0; i < n; ++i) out[i] = op(a[i], b[i]);
  } else if (a) {
    for (std::size_t i = 0; i < n; ++i) out[i] = op(a[i], b_constant);
  } else if (b) {
    for (std::size_t i = 0; i < n; ++i) out[i] = op(a_constant, b[i]);
  } else {
    std::fill(out, out + n, op(a_constant, b_constant));
  }
}

}  // namespace

BoundFormula bind(Formula formula, const SignalTable& table) {
  BoundFormula bound;
  bound.columns.assign(formula.nodes.size(), -1);
  bound.categories.assign(formula.nodes.size(), -1);
  for (std::size_t k = 0; k < formula.nodes.size(); ++k) {
    const FormulaNode& node = formula.nodes[k];
    if (node.kind == NodeKind::signal) {
      bound.columns[k] = table.numeric_index(node.name);
      if (bound.columns[k] >= 0) continue;
      const int mode = table.mode_index(node.name);
      if (mode >= 0)
        throw FormulaError(node.position,
                           "signal '" + node.name +
                               "' is a mode signal; compare it with '==' or '!=' and one of "
                               "its categories: " +
                               table.mode(mode).category_names());
      throw FormulaError(node.position, "unknown signal '" + node.name +
                                            "'; known signals: " + table.signal_names());
    }
    if (!is_mode_atom(node.kind)) continue;
    bound.columns[k] = table.mode_index(node.name);
    if (bound.columns[k] < 0) {
      if (table.numeric_index(node.name) >= 0)
        throw FormulaError(node.position, "signal '" + node.name +
                                              "' is numeric; '==' and '!=' need a mode signal");
      throw FormulaError(node.position, "unknown signal '" + node.name +
                                            "'; known signals: " + table.signal_names());
    }
    const ModeColumn& column = table.mode(bound.columns[k]);
    bound.categories[k] = column.category(node.category);
    if (bound.categories[k] < 0)
      throw FormulaError(node.category_position, "unknown category '" + node.category +
                                                     "' for mode signal '" + node.name +
                                                     "'; allowed: " + column.category_names());
  }
  bound.formula = std::move(formula);
  return bound;
}

RobustnessEvaluator::RobustnessEvaluator(BoundFormula formula)
    : bound_(std::move(formula)), operands_(bound_.formula.nodes.size()) {}

void RobustnessEvaluator::check_columns(const SignalTable& table) const {
  const auto same_as_bound = [&](std::size_t k) {
    const FormulaNode& node = bound_.formula.nodes[k];
    const int column = bound_.columns[k];
    if (node.kind == NodeKind::signal)
      return column < table.numeric_count() && table.numeric_name(column) == node.name;
    if (!is_mode_atom(node.kind)) return true;
    if (column >= table.mode_count() || table.mode_name(column) != node.name) return false;
    const std::vector<std::string>& categories = table.mode(column).categories;
    const int category = bound_.categories[k];
    return category < static_cast<int>(categories.size()) && categories[category] == node.category;
  };
  for (std::size_t k = 0; k < bound_.formula.nodes.size(); ++k)
    if (!same_as_bound(k))
      throw std::invalid_argument(
          "table's columns differ from those the formula was bound to "
          "(signal '" +
          bound_.formula.nodes[k].name + "'); bind the formula again");
}

int RobustnessEvaluator::acquire(std::size_t size) {
  if (free_buffers_.empty()) {
    buffers_.emplace_back();
    free_buffers_.push_back(static_cast<int>(buffers_.size()) - 1);
  }
  const int buffer = free_buffers_.back();
  free_buffers_.pop_back();
  buffers_[buffer].resize(size);
  return buffer;
}

void RobustnessEvaluator::release(const Operand& operand) {
  if (operand.buffer >= 0) free_buffers_.push_back(operand.buffer);
}

int RobustnessEvaluator::output_for(const Operand& first, const Operand& second, std::size_t size) {
  if (first.buffer >= 0) return first.buffer;
  if (second.buffer >= 0) return second.buffer;
  return acquire(size);
}

void RobustnessEvaluator::evaluate_node(int index, const SignalTable& table, Robustness* result) {
  const FormulaNode& node = bound_.formula.nodes[index];
  const std::size_t n = table.size();
  const std::span<const double> times_s = table.times_s();
  static const Operand kNone;
  const Operand& left = node.left >= 0 ? operands_[node.left] : kNone;
  const Operand& right = node.right >= 0 ? operands_[node.right] : kNone;
  Operand& out = operands_[index];
  out = Operand{};

  // Elementwise nodes write over an operand's own buffer when it has one.
  const auto combine = [&](auto op) {
    if (is_expression(node.kind) && !left.values && !right.values) {
      out.constant = op(left.constant, right.constant);  // constant subexpression
      return;
    }
    out.buffer = output_for(left, right, n);
    double* values = buffers_[out.buffer].data();
    elementwise(left.values, left.constant, right.values, right.constant, values, n, op);
    if (left.buffer != out.buffer) release(left);
    if (right.buffer != out.buffer) release(right);
    out.values = values;
  };
  const auto fill = [&](double value) {
    out.buffer = acquire(n);
    std::fill(buffers_[out.buffer].begin(), buffers_[out.buffer].end(), value);
    out.values = buffers_[out.buffer].data();
  };
  // Windowed nodes need an output distinct from their operand.
  const auto windowed = [&](auto compute) {
    out.buffer = acquire(n);
    double* values = buffers_[out.buffer].data();
    compute(std::span<const double>(left.values, n), std::span<double>(values, n));
    out.values = values;
  };
  const auto comparison = [&](auto op) {
    combine(op);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isnan(out.values[i]))
        throw FormulaError(node.position, "comparison is undefined (NaN) at t = " +
                                              format_number(times_s[i]) + " s");
  };

  switch (node.kind) {
    case NodeKind::constant:
      out.constant = node.constant;
      return;
    case NodeKind::signal:
      out.values = table.numeric(bound_.columns[index]).data();
      return;
    case NodeKind::negate:
      return combine([](double a, double) { return -a; });
    case NodeKind::absolute:
      return combine([](double a, double) { return std::abs(a); });
    case NodeKind::add:
      return combine([](double a, double b) { return a + b; });
    case NodeKind::subtract:
      return combine([](double a, double b) { return a - b; });
    case NodeKind::multiply:
      return combine([](double a, double b) { return a * b; });
    case NodeKind::divide:
      return combine([](double a, double b) { return a / b; });
    case NodeKind::true_value:
      return fill(kInfinity);
    case NodeKind::false_value:
      return fill(-kInfinity);
    case NodeKind::less:
    case NodeKind::less_equal:
      return comparison([](double a, double b) { return b - a; });
    case NodeKind::greater:
    case NodeKind::greater_equal:
      return comparison([](double a, double b) { return a - b; });
    case NodeKind::mode_equal:
    case NodeKind::mode_not_equal: {
      fill(-kInfinity);
      const std::vector<int>& samples = table.mode(bound_.columns[index]).indices;
      const int category = bound_.categories[index];
      const bool equal = node.kind == NodeKind::mode_equal;
      double* values = buffers_[out.buffer].data();
      for (std::size_t i = 0; i < n; ++i)
        if (samples[i] >= 0 && (samples[i] == category) == equal) values[i] = kInfinity;
      return;
    }
    case NodeKind::negation:
      return combine([](double a, double) { return -a; });
    case NodeKind::conjunction:
      return combine([](double a, double b) { return std::min(a, b); });
    case NodeKind::disjunction:
      return combine([](double a, double b) { return std::max(a, b); });
    case NodeKind::implication:
      return combine([](double a, double b) { return std::max(-a, b); });
    case NodeKind::always:
    case NodeKind::eventually:
    case NodeKind::historically:
    case NodeKind::once: {
      const bool future = node.kind == NodeKind::always || node.kind == NodeKind::eventually;
      const bool minimum = node.kind == NodeKind::always || node.kind == NodeKind::historically;
      windowed([&](std::span<const double> operand, std::span<double> values) {
        compute_windows(times_s, node.lower_s, node.upper_s,
                        future ? TimeDirection::future : TimeDirection::past, windows_);
        if (minimum)
          sliding_minimum(operand, windows_.first, windows_.last, values, windows_.deque);
        else
          sliding_maximum(operand, windows_.first, windows_.last, values, windows_.deque);
      });
      if (index == bound_.formula.root() && node.kind == NodeKind::always) {
        // The first failing sample of the root's window: the window's own membership rule.
        for (std::size_t j = 0;
             j < n && times_s[j] - times_s[0] <= node.upper_s + kWindowTolerance_s; ++j)
          if (in_interval(times_s[j] - times_s[0], node.lower_s, node.upper_s) &&
              left.values[j] <= 0.0) {
            result->first_violation_time_s = times_s[j];
            break;
          }
      }
      release(left);
      return;
    }
    case NodeKind::until:
      windowed([&](std::span<const double> operand, std::span<double> values) {
        bounded_until(times_s, operand, std::span<const double>(right.values, n), node.lower_s,
                      node.upper_s, values, windows_);
      });
      release(left);
      release(right);
      return;
  }
}

void RobustnessEvaluator::evaluate(const SignalTable& table, Robustness* result) {
  check_columns(table);
  result->first_violation_time_s.reset();
  // Every buffer starts free, even after an evaluation that threw half-way.
  free_buffers_.clear();
  for (int b = static_cast<int>(buffers_.size()) - 1; b >= 0; --b) free_buffers_.push_back(b);
  for (int k = 0; k <= bound_.formula.root(); ++k) evaluate_node(k, table, result);

  // The root is a formula, so its values are in one of our buffers: hand it over and keep
  // the result's old storage for next time.
  const Operand& root = operands_[bound_.formula.root()];
  std::swap(result->values, buffers_[root.buffer]);
  result->value_at_start = result->values[0];
  result->verdict = result->value_at_start > 0.0;
  if (result->verdict)
    result->first_violation_time_s.reset();
  else if (!result->first_violation_time_s)
    result->first_violation_time_s = table.times_s()[0];
}

Robustness RobustnessEvaluator::evaluate(const SignalTable& table) {
  Robustness result;
  evaluate(table, &result);
  return result;
}

Robustness evaluate_robustness(const Formula& formula, const SignalTable& table) {
  return RobustnessEvaluator(bind(formula, table)).evaluate(table);
}

}  // namespace handover
