#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "stl/formula.hpp"

namespace handover {
namespace {

std::string canonical(const std::string& text) { return to_string(parse_formula(text)); }

std::string error_for(const std::string& text) {
  try {
    parse_formula(text);
  } catch (const FormulaError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Formula, ParsesTheHandOverProperties) {
  EXPECT_EQ(canonical("always[0,60] (mode == both implies eventually[0,1.5] map_mode == both)"),
            "(always[0,60] ((mode == both) implies (eventually[0,1.5] (map_mode == both))))");
  EXPECT_EQ(canonical("always[10,20] abs(pos_z - xd2_z) < 0.05"),
            "(always[10,20] (abs((pos_z - xd2_z)) < 0.05))");
  EXPECT_EQ(canonical("p_both >= 0.9 until[0,5] map_mode == WAM2"),
            "((p_both >= 0.9) until[0,5] (map_mode == WAM2))");
  EXPECT_EQ(canonical("historically[0,2] x > 1"), "(historically[0,2] (x > 1))");
  EXPECT_EQ(canonical("once[0,1] not command != WAM2-CLOSE"),
            "(once[0,1] (not (command != WAM2-CLOSE)))");
  EXPECT_EQ(canonical("true or false"), "(true or false)");
}

TEST(Formula, PrefixOperatorsBindTightest) {
  EXPECT_EQ(canonical("always[0,1] a > 0 and b > 0"), "((always[0,1] (a > 0)) and (b > 0))");
  EXPECT_EQ(canonical("not a > 0 or b > 0"), "((not (a > 0)) or (b > 0))");
}

TEST(Formula, PrecedenceAndAssociativity) {
  EXPECT_EQ(canonical("a > 0 implies b > 0 implies c > 0"),
            "((a > 0) implies ((b > 0) implies (c > 0)))");
  EXPECT_EQ(canonical("a > 0 or b > 0 and c > 0"), "((a > 0) or ((b > 0) and (c > 0)))");
  EXPECT_EQ(canonical("a > 0 and b > 0 until[0,1] c > 0"),
            "((a > 0) and ((b > 0) until[0,1] (c > 0)))");
  EXPECT_EQ(canonical("a - b - c < 1 + 2 * x / y"), "(((a - b) - c) < (1 + ((2 * x) / y)))");
  EXPECT_EQ(canonical("-x * 2 <= --y"), "(((-x) * 2) <= (-(-y)))");
}

TEST(Formula, ParenthesesOpenExpressionsOrFormulas) {
  EXPECT_EQ(canonical("(x + 1) < 2"), "((x + 1) < 2)");
  EXPECT_EQ(canonical("((x)) * 3 > 2"), "((x * 3) > 2)");
  EXPECT_EQ(canonical("((x < 1)) or (y > 2)"), "((x < 1) or (y > 2))");
  EXPECT_EQ(canonical("x < (y)"), "(x < y)");
}

TEST(Formula, NumbersRoundTrip) {
  EXPECT_EQ(canonical("x < 1e-3"), "(x < 0.001)");
  EXPECT_EQ(canonical("x < .5"), "(x < 0.5)");
  EXPECT_EQ(canonical("always[0.1,0.30000000000000004] x < 2.5E2"),
            "(always[0.1,0.30000000000000004] (x < 250))");
  const Formula formula = parse_formula("eventually[0.1,0.7] x < 0.1");
  EXPECT_EQ(formula.node(formula.root()).lower_s, 0.1);
  EXPECT_EQ(formula.node(formula.root()).upper_s, 0.7);
}

TEST(Formula, NodesComeBeforeTheirParents) {
  const Formula formula = parse_formula("always[0,1] (x < 1 and m == a)");
  ASSERT_EQ(formula.nodes.size(), 6u);
  for (int k = 0; k < static_cast<int>(formula.nodes.size()); ++k) {
    EXPECT_LT(formula.node(k).left, k);
    EXPECT_LT(formula.node(k).right, k);
  }
  EXPECT_EQ(formula.node(formula.root()).kind, NodeKind::always);
  EXPECT_EQ(formula.node(formula.root()).position, 1);
}

TEST(Formula, ErrorsNamePositionAndExpectation) {
  EXPECT_EQ(error_for("always[0,5 x > 1"), "formula:12: expected ']' after interval, found 'x'");
  EXPECT_EQ(error_for("always x > 1"), "formula:8: expected '[' after 'always', found 'x'");
  EXPECT_EQ(error_for("always[-1,2] x > 0"),
            "formula:8: expected a non-negative lower bound (seconds) in interval, found '-'");
  EXPECT_EQ(error_for("x until[0 1] y > 0"),
            "formula:3: expected a comparison ('<', '<=', '>', '>=') after the expression, "
            "found 'until'");
  EXPECT_EQ(error_for("x > 0 until[0 1] y > 0"),
            "formula:15: expected ',' between interval bounds, found '1'");
  EXPECT_EQ(error_for("always[5,2] x > 1"),
            "formula:7: interval [5, 2] has its lower bound above its upper bound");
  EXPECT_EQ(error_for("x >"),
            "formula:4: expected a signal, a number, 'abs' or '(', found end of formula");
  EXPECT_EQ(error_for("x < 1 and"),
            "formula:10: expected a signal, a number, 'abs' or '(', found end of formula");
  EXPECT_EQ(error_for("(x < 1"), "formula:7: expected ')' to close '(', found end of formula");
  EXPECT_EQ(error_for("abs x < 1"), "formula:5: expected '(' after 'abs', found 'x'");
  EXPECT_EQ(error_for("x < 1 )"),
            "formula:7: expected 'and', 'or', 'implies', 'until' or end of formula, found ')'");
  EXPECT_EQ(error_for("mode == 3"),
            "formula:9: expected a category name after '==' (numbers cannot be compared for "
            "equality; use abs(a - b) < tolerance), found '3'");
  EXPECT_EQ(error_for("x # 1"), "formula:3: unexpected character '#'");
  EXPECT_EQ(error_for("x = 1"), "formula:3: expected '==', found '='");
  EXPECT_EQ(error_for("x ! 1"), "formula:3: expected '!=', found '!'");
  EXPECT_EQ(error_for(""), "formula:1: expected a formula, found end of formula");
  EXPECT_EQ(error_for("   "), "formula:4: expected a formula, found end of formula");
  EXPECT_EQ(error_for("x < 1e999"), "formula:5: number '1e999' is out of range");
  EXPECT_EQ(error_for("and < 1"),
            "formula:1: expected a signal, a number, 'abs' or '(', found 'and'");
}

TEST(Formula, ErrorKnowsItsPosition) {
  try {
    parse_formula("x < 1 or or");
    FAIL() << "no error";
  } catch (const FormulaError& e) {
    EXPECT_EQ(e.position(), 10);
  }
}

TEST(Formula, RejectsDeepNestingInsteadOfOverflowing) {
  const std::string deep = std::string(100000, '(') + "x < 1" + std::string(100000, ')');
  EXPECT_NE(error_for(deep).find("nests deeper than 200 levels"), std::string::npos);
  std::string negations;
  for (int i = 0; i < 100000; ++i) negations += "not ";
  EXPECT_NE(error_for(negations + "x < 1").find("nests deeper"), std::string::npos);
}

// Found by fuzz_formula: 100 nested negations parsed, but their fully parenthesised text nested
// too deep to parse back, breaking to_string's round trip. The limit is now on the tree.
TEST(Formula, EveryAcceptedFormulaPrintsToTextThatParsesBack) {
  std::ifstream in(std::string(HANDOVER_TEST_DATA_DIR) + "/crashers/formula_deep_negation.txt");
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  const std::string printed = to_string(parse_formula(text.str()));
  EXPECT_EQ(to_string(parse_formula(printed)), printed);
  std::string chain = "x > 0";
  // 198 conjunctions over comparisons: a tree 200 levels deep.
  for (int i = 0; i < 198; ++i) chain += " and x > 0";
  const std::string chain_printed = to_string(parse_formula(chain));
  EXPECT_EQ(to_string(parse_formula(chain_printed)), chain_printed);
  EXPECT_NE(error_for(chain + " and x > 0").find("nests deeper than 200 levels"),
            std::string::npos);
}

}  // namespace
}  // namespace handover
