#pragma once
// The STL semantics written as directly as possible, for tests only: every window is found by
// scanning the whole trace, every until by a triple loop. Quadratic and slow, but obviously
// the definitions in stl/robustness.hpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "stl/formula.hpp"
#include "stl/signals.hpp"

namespace handover::reference {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double expression(const Formula& formula, int index, const SignalTable& table,
                         std::size_t i) {
  const FormulaNode& node = formula.node(index);
  const auto left = [&] { return expression(formula, node.left, table, i); };
  const auto right = [&] { return expression(formula, node.right, table, i); };
  switch (node.kind) {
    case NodeKind::constant:
      return node.constant;
    case NodeKind::signal:
      return table.numeric(node.name)[i];
    case NodeKind::negate:
      return -left();
    case NodeKind::absolute:
      return std::abs(left());
    case NodeKind::add:
      return left() + right();
    case NodeKind::subtract:
      return left() - right();
    case NodeKind::multiply:
      return left() * right();
    case NodeKind::divide:
      return left() / right();
    default:
      throw std::logic_error("not an expression");
  }
}

// Whether sample j is in sample i's window of a temporal node.
inline bool in_window(const FormulaNode& node, const SignalTable& table, std::size_t i,
                      std::size_t j) {
  const std::vector<double>& t = table.times_s();
  const bool past = node.kind == NodeKind::historically || node.kind == NodeKind::once;
  const double offset_s = past ? t[i] - t[j] : t[j] - t[i];
  // The tolerance of stl/windows.hpp, written out: the reference states the rule independently.
  constexpr double tolerance_s = 1e-9;
  return offset_s >= node.lower_s - tolerance_s && offset_s <= node.upper_s + tolerance_s;
}

inline bool mode_atom_holds(const FormulaNode& node, const SignalTable& table, std::size_t i) {
  const ModeColumn& column = table.mode(node.name);
  const int sample = column.indices[i];
  if (sample < 0) return false;
  return (sample == column.category(node.category)) == (node.kind == NodeKind::mode_equal);
}

// rho(formula node, t_i) for every i.
inline std::vector<double> robustness(const Formula& formula, int index, const SignalTable& table) {
  const FormulaNode& node = formula.node(index);
  const std::size_t n = table.size();
  std::vector<double> rho(n);
  std::vector<double> left, right;
  if (node.left >= 0 && !is_expression(formula.node(node.left).kind))
    left = robustness(formula, node.left, table);
  if (node.right >= 0 && !is_expression(formula.node(node.right).kind))
    right = robustness(formula, node.right, table);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = [&](int child) { return expression(formula, child, table, i); };
    switch (node.kind) {
      case NodeKind::true_value:
        rho[i] = kInfinity;
        break;
      case NodeKind::false_value:
        rho[i] = -kInfinity;
        break;
      case NodeKind::less:
      case NodeKind::less_equal:
        rho[i] = e(node.right) - e(node.left);
        break;
      case NodeKind::greater:
      case NodeKind::greater_equal:
        rho[i] = e(node.left) - e(node.right);
        break;
      case NodeKind::mode_equal:
      case NodeKind::mode_not_equal:
        rho[i] = mode_atom_holds(node, table, i) ? kInfinity : -kInfinity;
        break;
      case NodeKind::negation:
        rho[i] = -left[i];
        break;
      case NodeKind::conjunction:
        rho[i] = std::min(left[i], right[i]);
        break;
      case NodeKind::disjunction:
        rho[i] = std::max(left[i], right[i]);
        break;
      case NodeKind::implication:
        rho[i] = std::max(-left[i], right[i]);
        break;
      case NodeKind::always:
      case NodeKind::historically:
        rho[i] = kInfinity;
        for (std::size_t j = 0; j < n; ++j)
          if (in_window(node, table, i, j)) rho[i] = std::min(rho[i], left[j]);
        break;
      case NodeKind::eventually:
      case NodeKind::once:
        rho[i] = -kInfinity;
        for (std::size_t j = 0; j < n; ++j)
          if (in_window(node, table, i, j)) rho[i] = std::max(rho[i], left[j]);
        break;
      case NodeKind::until:
        rho[i] = -kInfinity;
        for (std::size_t j = 0; j < n; ++j) {
          if (!in_window(node, table, i, j)) continue;
          double before = kInfinity;
          for (std::size_t k = i; k < j; ++k) before = std::min(before, left[k]);
          rho[i] = std::max(rho[i], std::min(right[j], before));
        }
        break;
      default:
        throw std::logic_error("not a formula");
    }
  }
  return rho;
}

// Boolean satisfaction, with strict and non-strict comparisons told apart.
inline std::vector<bool> satisfied(const Formula& formula, int index, const SignalTable& table) {
  const FormulaNode& node = formula.node(index);
  const std::size_t n = table.size();
  std::vector<bool> holds(n);
  std::vector<bool> left, right;
  if (node.left >= 0 && !is_expression(formula.node(node.left).kind))
    left = satisfied(formula, node.left, table);
  if (node.right >= 0 && !is_expression(formula.node(node.right).kind))
    right = satisfied(formula, node.right, table);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = [&](int child) { return expression(formula, child, table, i); };
    switch (node.kind) {
      case NodeKind::true_value:
        holds[i] = true;
        break;
      case NodeKind::false_value:
        holds[i] = false;
        break;
      case NodeKind::less:
        holds[i] = e(node.left) < e(node.right);
        break;
      case NodeKind::less_equal:
        holds[i] = e(node.left) <= e(node.right);
        break;
      case NodeKind::greater:
        holds[i] = e(node.left) > e(node.right);
        break;
      case NodeKind::greater_equal:
        holds[i] = e(node.left) >= e(node.right);
        break;
      case NodeKind::mode_equal:
      case NodeKind::mode_not_equal:
        holds[i] = mode_atom_holds(node, table, i);
        break;
      case NodeKind::negation:
        holds[i] = !left[i];
        break;
      case NodeKind::conjunction:
        holds[i] = left[i] && right[i];
        break;
      case NodeKind::disjunction:
        holds[i] = left[i] || right[i];
        break;
      case NodeKind::implication:
        holds[i] = !left[i] || right[i];
        break;
      case NodeKind::always:
      case NodeKind::historically:
        holds[i] = true;
        for (std::size_t j = 0; j < n; ++j)
          if (in_window(node, table, i, j) && !left[j]) holds[i] = false;
        break;
      case NodeKind::eventually:
      case NodeKind::once:
        holds[i] = false;
        for (std::size_t j = 0; j < n; ++j)
          if (in_window(node, table, i, j) && left[j]) holds[i] = true;
        break;
      case NodeKind::until:
        holds[i] = false;
        for (std::size_t j = 0; j < n; ++j) {
          if (!in_window(node, table, i, j) || !right[j]) continue;
          bool before = true;
          for (std::size_t k = i; k < j; ++k) before = before && left[k];
          if (before) holds[i] = true;
        }
        break;
      default:
        throw std::logic_error("not a formula");
    }
  }
  return holds;
}

// For `always[a,b] p` at the root: the first t_j in t_0's window with rho(p, t_j) <= 0.
inline std::optional<double> first_violation_time_s(const Formula& formula,
                                                    const SignalTable& table) {
  const FormulaNode& root = formula.node(formula.root());
  const std::vector<double> operand = robustness(formula, root.left, table);
  for (std::size_t j = 0; j < table.size(); ++j)
    if (in_window(root, table, 0, j) && operand[j] <= 0.0) return table.times_s()[j];
  return std::nullopt;
}

}  // namespace handover::reference
