#include "stl/formula.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <utility>

#include "core/csv.hpp"

namespace handover {
namespace {

// Formulas whose tree is deeper than this are rejected.
constexpr int kMaximumNesting = 200;
// The parser's own recursion limit, which keeps its stack bounded whatever the text. It is
// counted in guarded calls, and to_string's fully parenthesised text of a tree spends at most 3
// of them per tree level, so every formula the parser accepts prints to text it accepts again.
constexpr int kMaximumRecursion = 4 * kMaximumNesting;

enum class TokenKind {
  identifier,
  category,  // the word after '==' or '!='
  number,
  left_parenthesis,
  right_parenthesis,
  left_bracket,
  right_bracket,
  comma,
  plus,
  minus,
  star,
  slash,
  less,
  less_equal,
  greater,
  greater_equal,
  equal,
  not_equal,
  end,
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;
  int position = 0;  // from 1
  double number = 0.0;
};

bool is_word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_word(char c) { return is_word_start(c) || std::isdigit(static_cast<unsigned char>(c)); }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

constexpr std::array<std::string_view, 12> kKeywords = {
    "true",   "false", "not",        "and",          "or",   "implies",
    "always", "until", "eventually", "historically", "once", "abs"};

bool is_keyword(std::string_view word) {
  for (std::string_view keyword : kKeywords)
    if (word == keyword) return true;
  return false;
}

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    Token token;
    token.position = static_cast<int>(i) + 1;
    if (i == text.size()) {
      tokens.push_back(token);
      return tokens;
    }
    const std::size_t start = i;
    const char c = text[i];
    const bool after_equality = !tokens.empty() && (tokens.back().kind == TokenKind::equal ||
                                                    tokens.back().kind == TokenKind::not_equal);
    if (after_equality && is_word_start(c)) {
      while (i < text.size() && (is_word(text[i]) || text[i] == '-')) ++i;
      token.kind = TokenKind::category;
    } else if (is_word_start(c)) {
      while (i < text.size() && is_word(text[i])) ++i;
      token.kind = TokenKind::identifier;
    } else if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      while (i < text.size() && is_digit(text[i])) ++i;
      if (i < text.size() && text[i] == '.') ++i;
      while (i < text.size() && is_digit(text[i])) ++i;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t exponent = i + 1;
        if (exponent < text.size() && (text[exponent] == '+' || text[exponent] == '-')) ++exponent;
        if (exponent < text.size() && is_digit(text[exponent])) {
          i = exponent;
          while (i < text.size() && is_digit(text[i])) ++i;
        }
      }
      token.kind = TokenKind::number;
      const auto [end, error] = std::from_chars(text.data() + start, text.data() + i, token.number);
      if (error != std::errc() || end != text.data() + i)
        throw FormulaError(token.position, "number '" + std::string(text.substr(start, i - start)) +
                                               "' is out of range");
    } else {
      const char next = i + 1 < text.size() ? text[i + 1] : '\0';
      i += 1;
      switch (c) {
        case '(':
          token.kind = TokenKind::left_parenthesis;
          break;
        case ')':
          token.kind = TokenKind::right_parenthesis;
          break;
        case '[':
          token.kind = TokenKind::left_bracket;
          break;
        case ']':
          token.kind = TokenKind::right_bracket;
          break;
        case ',':
          token.kind = TokenKind::comma;
          break;
        case '+':
          token.kind = TokenKind::plus;
          break;
        case '-':
          token.kind = TokenKind::minus;
          break;
        case '*':
          token.kind = TokenKind::star;
          break;
        case '/':
          token.kind = TokenKind::slash;
          break;
        case '<':
          token.kind = next == '=' ? TokenKind::less_equal : TokenKind::less;
          if (next == '=') ++i;
          break;
        case '>':
          token.kind = next == '=' ? TokenKind::greater_equal : TokenKind::greater;
          if (next == '=') ++i;
          break;
        case '=':
          if (next != '=') throw FormulaError(token.position, "expected '==', found '='");
          token.kind = TokenKind::equal;
          ++i;
          break;
        case '!':
          if (next != '=') throw FormulaError(token.position, "expected '!=', found '!'");
          token.kind = TokenKind::not_equal;
          ++i;
          break;
        default:
          throw FormulaError(token.position, "unexpected character '" + std::string(1, c) + "'");
      }
    }
    token.text = text.substr(start, i - start);
    tokens.push_back(token);
  }
}

std::string describe(const Token& token) {
  if (token.kind == TokenKind::end) return "end of formula";
  return "'" + std::string(token.text) + "'";
}

bool is_comparison(TokenKind kind) {
  return kind == TokenKind::less || kind == TokenKind::less_equal || kind == TokenKind::greater ||
         kind == TokenKind::greater_equal;
}

bool is_arithmetic(TokenKind kind) {
  return kind == TokenKind::plus || kind == TokenKind::minus || kind == TokenKind::star ||
         kind == TokenKind::slash;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : tokens_(tokenize(text)) { formula_.text = text; }

  Formula parse() {
    if (peek().kind == TokenKind::end) fail("expected a formula");
    parse_implication();
    if (peek().kind != TokenKind::end)
      fail("expected 'and', 'or', 'implies', 'until' or end of formula");
    return std::move(formula_);
  }

 private:
  // Keeps the recursion depth bounded, whatever the input.
  class Nesting {
   public:
    explicit Nesting(Parser& parser) : parser_(parser) {
      if (++parser_.depth_ > kMaximumRecursion)
        throw FormulaError(
            parser_.peek().position,
            "formula nests deeper than " + std::to_string(kMaximumNesting) + " levels");
    }
    ~Nesting() { --parser_.depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;

   private:
    Parser& parser_;
  };

  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(next_ + ahead, tokens_.size() - 1)];
  }
  Token take() { return tokens_[std::min(next_++, tokens_.size() - 1)]; }
  bool peek_word(std::string_view word) const {
    return peek().kind == TokenKind::identifier && peek().text == word;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw FormulaError(peek().position, expected + ", found " + describe(peek()));
  }
  Token expect(TokenKind kind, const std::string& expected) {
    if (peek().kind != kind) fail(expected);
    return take();
  }

  int add(FormulaNode node) {
    const auto depth_of = [&](int child) { return child < 0 ? 0 : tree_depths_[child]; };
    const int depth = 1 + std::max(depth_of(node.left), depth_of(node.right));
    if (depth > kMaximumNesting)
      throw FormulaError(node.position, "formula nests deeper than " +
                                            std::to_string(kMaximumNesting) + " levels");
    tree_depths_.push_back(depth);
    formula_.nodes.push_back(std::move(node));
    return formula_.root();
  }
  int add(NodeKind kind, int position, int left, int right = -1) {
    FormulaNode node;
    node.kind = kind;
    node.position = position;
    node.left = left;
    node.right = right;
    return add(std::move(node));
  }

  int parse_implication() {
    Nesting nesting(*this);
    const int left = parse_disjunction();
    if (!peek_word("implies")) return left;
    const int position = take().position;
    const int right = parse_implication();
    return add(NodeKind::implication, position, left, right);
  }

  int parse_disjunction() {
    int left = parse_conjunction();
    while (peek_word("or")) {
      const int position = take().position;
      const int right = parse_conjunction();
      left = add(NodeKind::disjunction, position, left, right);
    }
    return left;
  }

  int parse_conjunction() {
    int left = parse_until();
    while (peek_word("and")) {
      const int position = take().position;
      const int right = parse_until();
      left = add(NodeKind::conjunction, position, left, right);
    }
    return left;
  }

  int parse_until() {
    int left = parse_unary();
    while (peek_word("until")) {
      const int position = take().position;
      const auto [lower_s, upper_s] = parse_interval("until");
      const int right = parse_unary();
      left = add(NodeKind::until, position, left, right);
      formula_.nodes[left].lower_s = lower_s;
      formula_.nodes[left].upper_s = upper_s;
    }
    return left;
  }

  std::pair<double, double> parse_interval(const std::string& keyword) {
    const Token open = expect(TokenKind::left_bracket, "expected '[' after '" + keyword + "'");
    const double lower_s =
        expect(TokenKind::number, "expected a non-negative lower bound (seconds) in interval")
            .number;
    expect(TokenKind::comma, "expected ',' between interval bounds");
    const double upper_s =
        expect(TokenKind::number, "expected a non-negative upper bound (seconds) in interval")
            .number;
    expect(TokenKind::right_bracket, "expected ']' after interval");
    if (lower_s > upper_s)
      throw FormulaError(open.position, "interval [" + format_number(lower_s) + ", " +
                                            format_number(upper_s) +
                                            "] has its lower bound above its upper bound");
    return {lower_s, upper_s};
  }

  int parse_unary() {
    Nesting nesting(*this);
    if (peek_word("not")) {
      const int position = take().position;
      return add(NodeKind::negation, position, parse_unary());
    }
    static constexpr std::pair<std::string_view, NodeKind> kTemporal[] = {
        {"always", NodeKind::always},
        {"eventually", NodeKind::eventually},
        {"historically", NodeKind::historically},
        {"once", NodeKind::once}};
    for (const auto& [keyword, kind] : kTemporal) {
      if (!peek_word(keyword)) continue;
      const int position = take().position;
      const auto [lower_s, upper_s] = parse_interval(std::string(keyword));
      const int node = add(kind, position, parse_unary());
      formula_.nodes[node].lower_s = lower_s;
      formula_.nodes[node].upper_s = upper_s;
      return node;
    }
    return parse_primary();
  }

  // Whether the '(' at the next token opens a numeric expression: the token after its
  // matching ')' continues an expression or a comparison.
  bool parenthesis_opens_expression() const {
    int depth = 0;
    for (std::size_t i = next_; i < tokens_.size(); ++i) {
      if (tokens_[i].kind == TokenKind::left_parenthesis) ++depth;
      if (tokens_[i].kind == TokenKind::right_parenthesis && --depth == 0) {
        const TokenKind after = tokens_[std::min(i + 1, tokens_.size() - 1)].kind;
        return is_comparison(after) || is_arithmetic(after);
      }
    }
    return false;
  }

  int parse_primary() {
    if (peek_word("true") || peek_word("false")) {
      const Token token = take();
      return add(token.text == "true" ? NodeKind::true_value : NodeKind::false_value,
                 token.position, -1);
    }
    if (peek().kind == TokenKind::left_parenthesis && !parenthesis_opens_expression()) {
      take();
      const int inner = parse_implication();
      expect(TokenKind::right_parenthesis, "expected ')' to close '('");
      return inner;
    }
    if (peek().kind == TokenKind::identifier && !is_keyword(peek().text) &&
        (peek(1).kind == TokenKind::equal || peek(1).kind == TokenKind::not_equal))
      return parse_mode_atom();
    return parse_comparison();
  }

  int parse_mode_atom() {
    FormulaNode node;
    const Token signal = take();
    const Token equality = take();
    node.kind = equality.kind == TokenKind::equal ? NodeKind::mode_equal : NodeKind::mode_not_equal;
    node.name = signal.text;
    node.position = signal.position;
    const Token category = expect(TokenKind::category,
                                  "expected a category name after " + describe(equality) +
                                      " (numbers cannot be compared for equality; use abs(a - b) < "
                                      "tolerance)");
    node.category = category.text;
    node.category_position = category.position;
    return add(std::move(node));
  }

  int parse_comparison() {
    const int left = parse_expression();
    if (!is_comparison(peek().kind))
      fail("expected a comparison ('<', '<=', '>', '>=') after the expression");
    const Token comparison = take();
    const int right = parse_expression();
    NodeKind kind = NodeKind::less;
    if (comparison.kind == TokenKind::less_equal) kind = NodeKind::less_equal;
    if (comparison.kind == TokenKind::greater) kind = NodeKind::greater;
    if (comparison.kind == TokenKind::greater_equal) kind = NodeKind::greater_equal;
    return add(kind, comparison.position, left, right);
  }

  int parse_expression() {
    Nesting nesting(*this);
    int left = parse_term();
    while (peek().kind == TokenKind::plus || peek().kind == TokenKind::minus) {
      const Token op = take();
      const int right = parse_term();
      left = add(op.kind == TokenKind::plus ? NodeKind::add : NodeKind::subtract, op.position, left,
                 right);
    }
    return left;
  }

  int parse_term() {
    int left = parse_factor();
    while (peek().kind == TokenKind::star || peek().kind == TokenKind::slash) {
      const Token op = take();
      const int right = parse_factor();
      left = add(op.kind == TokenKind::star ? NodeKind::multiply : NodeKind::divide, op.position,
                 left, right);
    }
    return left;
  }

  int parse_factor() {
    Nesting nesting(*this);
    const Token& token = peek();
    if (token.kind == TokenKind::minus) {
      const int position = take().position;
      return add(NodeKind::negate, position, parse_factor());
    }
    if (token.kind == TokenKind::number) {
      FormulaNode node;
      node.kind = NodeKind::constant;
      node.constant = token.number;
      node.position = take().position;
      return add(std::move(node));
    }
    if (token.kind == TokenKind::left_parenthesis) {
      take();
      const int inner = parse_expression();
      expect(TokenKind::right_parenthesis, "expected ')' to close '('");
      return inner;
    }
    if (token.kind == TokenKind::identifier && token.text == "abs") {
      const int position = take().position;
      expect(TokenKind::left_parenthesis, "expected '(' after 'abs'");
      const int inner = parse_expression();
      expect(TokenKind::right_parenthesis, "expected ')' to close 'abs('");
      return add(NodeKind::absolute, position, inner);
    }
    if (token.kind == TokenKind::identifier && !is_keyword(token.text)) {
      FormulaNode node;
      node.kind = NodeKind::signal;
      node.name = token.text;
      node.position = take().position;
      return add(std::move(node));
    }
    fail("expected a signal, a number, 'abs' or '('");
  }

  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int depth_ = 0;
  Formula formula_;
  std::vector<int> tree_depths_;  // per node of formula_: levels of the subtree it roots
};

std::string_view operator_text(NodeKind kind) {
  switch (kind) {
    case NodeKind::add:
      return " + ";
    case NodeKind::subtract:
      return " - ";
    case NodeKind::multiply:
      return " * ";
    case NodeKind::divide:
      return " / ";
    case NodeKind::less:
      return " < ";
    case NodeKind::less_equal:
      return " <= ";
    case NodeKind::greater:
      return " > ";
    case NodeKind::greater_equal:
      return " >= ";
    case NodeKind::mode_equal:
      return " == ";
    case NodeKind::mode_not_equal:
      return " != ";
    case NodeKind::conjunction:
      return " and ";
    case NodeKind::disjunction:
      return " or ";
    case NodeKind::implication:
      return " implies ";
    case NodeKind::always:
      return "always";
    case NodeKind::eventually:
      return "eventually";
    case NodeKind::historically:
      return "historically";
    case NodeKind::once:
      return "once";
    default:
      return "";
  }
}

std::string to_string(const Formula& formula, int index) {
  const FormulaNode& node = formula.node(index);
  const auto interval = [&] {
    return "[" + format_number(node.lower_s) + "," + format_number(node.upper_s) + "]";
  };
  switch (node.kind) {
    case NodeKind::constant:
      return format_number(node.constant);
    case NodeKind::signal:
      return node.name;
    case NodeKind::negate:
      return "(-" + to_string(formula, node.left) + ")";
    case NodeKind::absolute:
      return "abs(" + to_string(formula, node.left) + ")";
    case NodeKind::true_value:
      return "true";
    case NodeKind::false_value:
      return "false";
    case NodeKind::mode_equal:
    case NodeKind::mode_not_equal:
      return "(" + node.name + std::string(operator_text(node.kind)) + node.category + ")";
    case NodeKind::negation:
      return "(not " + to_string(formula, node.left) + ")";
    case NodeKind::always:
    case NodeKind::eventually:
    case NodeKind::historically:
    case NodeKind::once:
      return "(" + std::string(operator_text(node.kind)) + interval() + " " +
             to_string(formula, node.left) + ")";
    case NodeKind::until:
      return "(" + to_string(formula, node.left) + " until" + interval() + " " +
             to_string(formula, node.right) + ")";
    default:
      return "(" + to_string(formula, node.left) + std::string(operator_text(node.kind)) +
             to_string(formula, node.right) + ")";
  }
}

}  // namespace

FormulaError::FormulaError(int position, const std::string& message)
    : std::runtime_error("formula:" + std::to_string(position) + ": " + message),
      position_(position) {}

bool is_expression(NodeKind kind) { return kind <= NodeKind::divide; }

bool is_temporal(NodeKind kind) {
  return kind == NodeKind::always || kind == NodeKind::eventually || kind == NodeKind::until ||
         kind == NodeKind::historically || kind == NodeKind::once;
}

Formula parse_formula(std::string_view text) { return Parser(text).parse(); }

std::string to_string(const Formula& formula) { return to_string(formula, formula.root()); }

}  // namespace handover
