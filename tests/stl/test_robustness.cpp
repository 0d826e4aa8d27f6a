#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "stl/robustness.hpp"

namespace handover {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Values are dyadic, so every robustness below is exact.
SignalTable small_table() {
  SignalTable table({0.0, 0.5, 1.0, 1.5, 2.0});
  table.add_numeric("x", {0.25, 0.75, 0.375, 1.0, 0.125});
  table.add_numeric("y", {1.0, 1.0, 0.0, 0.0, 2.0});
  table.add_mode("m", {"empty", "WAM2", "both"}, {0, 2, 2, -1, 1});
  return table;
}

std::vector<double> rho(const std::string& text) {
  return evaluate_robustness(parse_formula(text), small_table()).values;
}

std::string bind_error(const std::string& text) {
  try {
    bind(parse_formula(text), small_table());
  } catch (const FormulaError& e) {
    return e.what();
  }
  return "no error";
}

using Values = std::vector<double>;

TEST(Robustness, Comparisons) {
  EXPECT_EQ(rho("x < 0.5"), (Values{0.25, -0.25, 0.125, -0.5, 0.375}));
  EXPECT_EQ(rho("x <= 0.5"), rho("x < 0.5"));
  EXPECT_EQ(rho("x > 0.5"), (Values{-0.25, 0.25, -0.125, 0.5, -0.375}));
  EXPECT_EQ(rho("x >= 0.5"), rho("x > 0.5"));
  EXPECT_EQ(rho("x <= y"), (Values{0.75, 0.25, -0.375, -1.0, 1.875}));
  EXPECT_EQ(rho("abs(x - 1) * 2 > y"), (Values{0.5, -0.5, 1.25, 0.0, -0.25}));
  EXPECT_EQ(rho("-x > -1"), (Values{0.75, 0.25, 0.625, 0.0, 0.875}));
  EXPECT_EQ(rho("x / 2 + 1 - 1 < 0.25"), (Values{0.125, -0.125, 0.0625, -0.25, 0.1875}));
  EXPECT_EQ(rho("1 < 2"), (Values(5, 1.0)));
}

TEST(Robustness, ModeAtomsAndConstants) {
  EXPECT_EQ(rho("m == both"), (Values{-kInfinity, kInfinity, kInfinity, -kInfinity, -kInfinity}));
  // An unknown sample (t = 1.5) satisfies neither atom.
  EXPECT_EQ(rho("m != both"), (Values{kInfinity, -kInfinity, -kInfinity, -kInfinity, kInfinity}));
  EXPECT_EQ(rho("true"), (Values(5, kInfinity)));
  EXPECT_EQ(rho("false"), (Values(5, -kInfinity)));
}

TEST(Robustness, BooleanConnectives) {
  EXPECT_EQ(rho("not x < 0.5"), (Values{-0.25, 0.25, -0.125, 0.5, -0.375}));
  EXPECT_EQ(rho("x < 0.5 and m == both"),
            (Values{-kInfinity, -0.25, 0.125, -kInfinity, -kInfinity}));
  EXPECT_EQ(rho("x < 0.5 or m == both"), (Values{0.25, kInfinity, kInfinity, -0.5, 0.375}));
  EXPECT_EQ(rho("m == both implies x < 0.5"),
            (Values{kInfinity, -0.25, 0.125, kInfinity, kInfinity}));
}

TEST(Robustness, FutureOperatorsTruncateAtTheEnd) {
  EXPECT_EQ(rho("always[0,1] x < 0.5"), (Values{-0.25, -0.5, -0.5, -0.5, 0.375}));
  EXPECT_EQ(rho("eventually[0.5,1] x < 0.5"), (Values{0.125, 0.125, 0.375, 0.375, -kInfinity}));
  EXPECT_EQ(rho("always[0.5,1] x < 0.5"), (Values{-0.25, -0.5, -0.5, 0.375, kInfinity}));
}

TEST(Robustness, PastOperatorsLookBackward) {
  EXPECT_EQ(rho("historically[0,0.5] x < 0.5"), (Values{0.25, -0.25, -0.25, -0.5, -0.5}));
  EXPECT_EQ(rho("once[1,2] x < 0.5"), (Values{-kInfinity, -kInfinity, 0.25, 0.25, 0.25}));
}

TEST(Robustness, Until) {
  EXPECT_EQ(rho("x < 0.5 until[0.5,1] m == both"),
            (Values{0.25, -0.25, -kInfinity, -kInfinity, -kInfinity}));
  // With a = 0 the right operand may hold at once, before the left is needed at all.
  EXPECT_EQ(rho("x < 0 until[0,0.5] m == both")[1], kInfinity);
}

TEST(Robustness, VerdictIsStrictlyPositiveRobustnessAtTheStart) {
  const SignalTable table = small_table();
  const Robustness boundary = evaluate_robustness(parse_formula("x < 0.25"), table);
  EXPECT_EQ(boundary.value_at_start, 0.0);
  EXPECT_FALSE(boundary.verdict);
  EXPECT_EQ(boundary.first_violation_time_s, 0.0);

  const Robustness holds = evaluate_robustness(parse_formula("always[0,2] x < 2"), table);
  EXPECT_TRUE(holds.verdict);
  EXPECT_EQ(holds.value_at_start, 1.0);
  EXPECT_FALSE(holds.first_violation_time_s);
}

TEST(Robustness, FirstViolationIsTheFirstFailingSampleOfTheRootWindow) {
  const SignalTable table = small_table();
  EXPECT_EQ(evaluate_robustness(parse_formula("always[0,1] x < 0.5"), table).first_violation_time_s,
            0.5);
  EXPECT_EQ(
      evaluate_robustness(parse_formula("always[0.5,2] x < 0.875"), table).first_violation_time_s,
      1.5);
  // Zero robustness is a failure too: x reaches 1 exactly at t = 1.5.
  EXPECT_EQ(evaluate_robustness(parse_formula("always[0,2] x < 1"), table).first_violation_time_s,
            1.5);
}

TEST(Robustness, BindingErrorsPointAtTheName) {
  EXPECT_EQ(bind_error("always[0,1] z < 1"),
            "formula:13: unknown signal 'z'; known signals: x, y, m (mode)");
  EXPECT_EQ(bind_error("q == both"),
            "formula:1: unknown signal 'q'; known signals: x, y, m (mode)");
  EXPECT_EQ(bind_error("x < 1 and m < 1"),
            "formula:11: signal 'm' is a mode signal; compare it with '==' or '!=' and one of its "
            "categories: empty, WAM2, both");
  EXPECT_EQ(bind_error("x == both"),
            "formula:1: signal 'x' is numeric; '==' and '!=' need a mode signal");
  EXPECT_EQ(bind_error("m == bth"),
            "formula:6: unknown category 'bth' for mode signal 'm'; allowed: empty, WAM2, both");
}

TEST(Robustness, UndefinedComparisonIsAnError) {
  try {
    rho("x / 0 * 0 < 1");
    FAIL() << "no error";
  } catch (const FormulaError& e) {
    EXPECT_EQ(std::string(e.what()), "formula:11: comparison is undefined (NaN) at t = 0 s");
  }
}

TEST(Robustness, EvaluatorIsReusable) {
  const SignalTable table = small_table();
  RobustnessEvaluator evaluator(
      bind(parse_formula("eventually[0,1] (x < 0.5 and m == both)"), table));
  Robustness result;
  evaluator.evaluate(table, &result);
  const Values first = result.values;
  evaluator.evaluate(table, &result);
  EXPECT_EQ(result.values, first);
  EXPECT_EQ(first, (Values{0.125, 0.125, 0.125, -kInfinity, -kInfinity}));
  // After an evaluation that threw, the next one still works.
  RobustnessEvaluator failing(bind(parse_formula("x < 1 and y / 0 * 0 < 1"), table));
  EXPECT_THROW(failing.evaluate(table), FormulaError);
  EXPECT_THROW(failing.evaluate(table), FormulaError);
}

TEST(Robustness, EvaluatorRejectsATableWithOtherColumns) {
  const SignalTable table = small_table();
  RobustnessEvaluator evaluator(bind(parse_formula("y < 1"), table));
  SignalTable other({0.0});
  other.add_numeric("y", {1.0});
  other.add_numeric("z", {1.0});
  EXPECT_THROW(evaluator.evaluate(other), std::invalid_argument);
  SignalTable same_layout({0.0, 3.0});
  same_layout.add_numeric("x", {0.0, 0.0});
  same_layout.add_numeric("y", {0.5, 2.0});
  EXPECT_EQ(evaluator.evaluate(same_layout).values, (Values{0.5, -1.0}));
}

}  // namespace
}  // namespace handover
