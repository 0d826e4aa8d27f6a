#pragma once
// Bounded signal temporal logic (STL): the syntax tree and its parser.
//
// Grammar, loosest binding first (all binary operators but `implies` associate to the left):
//   formula     := disjunction [ 'implies' formula ]              (right-associative)
//   disjunction := conjunction { 'or' conjunction }
//   conjunction := until { 'and' until }
//   until       := unary { 'until' interval unary }
//   unary       := 'not' unary | temporal interval unary | primary
//   temporal    := 'always' | 'eventually' | 'historically' | 'once'
//   interval    := '[' number ',' number ']'                      (seconds, 0 <= a <= b)
//   primary     := 'true' | 'false' | '(' formula ')'
//                | identifier ('==' | '!=') category              (mode atom)
//                | expression ('<' | '<=' | '>' | '>=') expression
//   expression  := term { ('+' | '-') term }
//   term        := factor { ('*' | '/') factor }
//   factor      := '-' factor | number | identifier | 'abs' '(' expression ')'
//                | '(' expression ')'
// Prefix operators bind tightest: `always[0,1] a > 0 and b > 0` is `(always[0,1] a > 0) and
// (b > 0)`. A category is [A-Za-z_][A-Za-z0-9_-]* (hand commands are named WAM2-CLOSE).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace handover {

// A syntax or binding error in a formula; what() reads "formula:<position>: <message>", the
// position counting characters from 1 (one past the last character means "at the end").
class FormulaError : public std::runtime_error {
 public:
  FormulaError(int position, const std::string& message);
  int position() const { return position_; }

 private:
  int position_;
};

enum class NodeKind {
  // Numeric expressions: a value per sample.
  constant,
  signal,
  negate,
  absolute,
  add,
  subtract,
  multiply,
  divide,
  // Formulas: a robustness per sample.
  true_value,
  false_value,
  less,
  less_equal,
  greater,
  greater_equal,
  mode_equal,
  mode_not_equal,
  negation,
  conjunction,
  disjunction,
  implication,
  always,
  eventually,
  until,
  historically,
  once,
};

bool is_expression(NodeKind kind);
bool is_temporal(NodeKind kind);  // the five operators with an interval

struct FormulaNode {
  NodeKind kind = NodeKind::true_value;
  int left = -1;          // index of the first (or only) operand in Formula::nodes, -1 if none
  int right = -1;         // index of the second operand, -1 if none
  double constant = 0.0;  // NodeKind::constant
  double lower_s = 0.0;   // temporal interval [lower_s, upper_s]
  double upper_s = 0.0;
  std::string name;           // signal name (signal, mode_equal, mode_not_equal)
  std::string category;       // mode_equal, mode_not_equal
  int position = 0;           // where the node's operator or name starts in the text, from 1
  int category_position = 0;  // where a mode atom's category starts
};

// Nodes are stored children before parents, so a single forward pass can evaluate them; the
// root is the last node.
struct Formula {
  std::string text;
  std::vector<FormulaNode> nodes;

  int root() const { return static_cast<int>(nodes.size()) - 1; }
  const FormulaNode& node(int index) const { return nodes[index]; }
};

// Throws FormulaError naming the position and what was expected.
Formula parse_formula(std::string_view text);

// Fully parenthesised text that parses back to the same tree; numbers round-trip exactly.
std::string to_string(const Formula& formula);

}  // namespace handover
