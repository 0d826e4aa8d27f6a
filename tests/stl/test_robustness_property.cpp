// Random formulas on random traces: the linear-time evaluator against the nested-loop
// definitions, and robustness against Boolean satisfaction.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/csv.hpp"
#include "reference_robustness.hpp"
#include "stl/robustness.hpp"

namespace handover {
namespace {

// Uniform in [lower, upper): rc::gen::inRange alone scales with the test size, and would
// make most early formulas single atoms. Shrinking still works.
int pick(int lower, int upper) { return *rc::gen::resize(100, rc::gen::inRange(lower, upper)); }

// Multiples of 1/4 in [-3, 3]: ties and exact zeros are common, so boundary cases are hit.
double draw_value() { return pick(-12, 13) / 4.0; }

// Steps of 0.05 s to 0.5 s: sums of them round, so window edges fall between and on samples.
SignalTable draw_table() {
  const int n = pick(1, 30);
  std::vector<double> times_s(n);
  times_s[0] = pick(0, 4) * 0.1;
  for (int i = 1; i < n; ++i) times_s[i] = times_s[i - 1] + pick(1, 11) * 0.05;
  SignalTable table(times_s);
  for (const char* name : {"x", "y"}) {
    std::vector<double> values(n);
    for (double& value : values) value = draw_value();
    table.add_numeric(name, values);
  }
  std::vector<int> modes(n);
  for (int& mode : modes) mode = pick(-1, 3);
  table.add_mode("m", {"a", "b", "c"}, modes);
  return table;
}

std::string draw_interval() {
  const int lower = pick(0, 8);
  const int width = pick(0, 8);
  return "[" + format_number(lower * 0.1) + "," + format_number((lower + width) * 0.1) + "]";
}

std::string draw_expression(int depth) {
  switch (pick(0, depth > 0 ? 8 : 3)) {
    case 0:
      return format_number(std::abs(draw_value()));  // '-' comes from case 3
    case 1:
      return "x";
    case 2:
      return "y";
    case 3:
      return "-" + draw_expression(depth - 1);
    case 4:
      return "abs(" + draw_expression(depth - 1) + ")";
    case 5:
      return "(" + draw_expression(depth - 1) + " + " + draw_expression(depth - 1) + ")";
    case 6:
      return "(" + draw_expression(depth - 1) + " - " + draw_expression(depth - 1) + ")";
    default:
      return "(" + draw_expression(depth - 1) + " * 2 / 4)";
  }
}

std::string draw_formula(int depth) {
  static const char* kComparisons[] = {" < ", " <= ", " > ", " >= "};
  static const char* kTemporal[] = {"always", "eventually", "historically", "once"};
  static const char* kBinary[] = {" and ", " or ", " implies "};
  const auto sub = [&] { return "(" + draw_formula(depth - 1) + ")"; };
  // Past depth 0, nine draws in sixteen are temporal (four of them until): windows get hard use.
  switch (pick(0, depth > 0 ? 16 : 4)) {
    case 0:
    case 1:
      return draw_expression(1) + kComparisons[pick(0, 4)] + draw_expression(1);
    case 2:
      return std::string("m") + (pick(0, 2) ? " == " : " != ") + "abc"[pick(0, 3)];
    case 3:
      return pick(0, 2) ? "true" : "false";
    case 4:
      return "not " + sub();
    case 5:
    case 6:
      return sub() + kBinary[pick(0, 3)] + sub();
    case 7:
    case 8:
    case 9:
    case 10:
      return sub() + " until" + draw_interval() + " " + sub();
    default:
      return std::string(kTemporal[pick(0, 4)]) + draw_interval() + " " + sub();
  }
}

RC_GTEST_PROP(RobustnessProperty, MatchesReferenceExactly, ()) {
  const SignalTable table = draw_table();
  const std::string text = draw_formula(pick(0, 5));
  RC_LOG() << "formula: " << text << "\n";
  const Formula formula = parse_formula(text);
  int temporal_count = 0;
  for (const FormulaNode& node : formula.nodes) temporal_count += is_temporal(node.kind);
  RC_TAG(temporal_count);
  RC_ASSERT(to_string(parse_formula(to_string(formula))) == to_string(formula));

  const Robustness fast = evaluate_robustness(formula, table);
  const std::vector<double> expected = reference::robustness(formula, formula.root(), table);
  RC_ASSERT(fast.values == expected);
  RC_ASSERT(fast.value_at_start == expected[0]);
  RC_ASSERT(fast.verdict == (expected[0] > 0.0));

  // Soundness: positive robustness means satisfied, negative means violated.
  const std::vector<bool> holds = reference::satisfied(formula, formula.root(), table);
  for (std::size_t i = 0; i < table.size(); ++i)
    if (expected[i] != 0.0) RC_ASSERT(holds[i] == (expected[i] > 0.0));

  RC_ASSERT(fast.first_violation_time_s.has_value() == !fast.verdict);
  if (formula.node(formula.root()).kind == NodeKind::always)
    RC_ASSERT(fast.first_violation_time_s == reference::first_violation_time_s(formula, table));
}

// The same evaluator reused across tables of different lengths gives the same answers.
RC_GTEST_PROP(RobustnessProperty, ReusedEvaluatorMatchesFreshOne, ()) {
  const std::string text = draw_formula(pick(1, 4));
  const SignalTable first = draw_table();
  const SignalTable second = draw_table();
  RobustnessEvaluator evaluator(bind(parse_formula(text), first));
  Robustness result;
  evaluator.evaluate(first, &result);
  RC_ASSERT(result.values == evaluate_robustness(parse_formula(text), first).values);
  evaluator.evaluate(second, &result);
  RC_ASSERT(result.values == evaluate_robustness(parse_formula(text), second).values);
}

}  // namespace
}  // namespace handover
