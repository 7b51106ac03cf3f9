#include "marionette/core/bt/script.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace marionette::bt {
namespace {

//------------------------------------------------------------------------------------------
// Tokens

enum class Tok : uint8_t {
  kEnd, kError, kInteger, kReal, kString, kBoolean, kName,
  kPlus, kMinus, kStar, kSlash, kAmp, kPipe, kCaret, kTilde, kBang, kLess, kGreater, kEqual,
  kQuestion, kColon, kLeftParen, kRightParen, kSemicolon,
  kDotDot, kAmpAmp, kPipePipe, kEqualEqual, kBangEqual, kLessEqual, kGreaterEqual,
  kColonEqual, kPlusEqual, kMinusEqual, kStarEqual, kSlashEqual,
};

struct Token {
  Tok type;
  std::string_view text;
  std::size_t pos;
};

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '@'; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsHexDigit(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

// Scans a number starting at s[i]; returns its token type (kError when malformed).
Tok ScanNumber(std::string_view s, std::size_t& i) {
  const std::size_t n = s.size();
  auto skip_garbage = [&] {
    while (i < n && (IsNameChar(s[i]) || s[i] == '.')) ++i;
  };
  if (s[i] == '0' && i + 1 < n && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
    i += 2;
    bool bad = i >= n || !IsHexDigit(s[i]);
    while (i < n && IsHexDigit(s[i])) ++i;
    if (i < n && (s[i] == '.' || IsNameChar(s[i]))) {
      bad = true;
      skip_garbage();
    }
    return bad ? Tok::kError : Tok::kInteger;
  }
  bool real = false;
  while (i < n && IsDigit(s[i])) ++i;
  if (i < n && s[i] == '.') {
    if (i + 1 < n && s[i + 1] == '.') {
      // "65..": integer followed by the concatenation operator
    } else if (i + 1 < n && IsDigit(s[i + 1])) {
      real = true;
      ++i;
      while (i < n && IsDigit(s[i])) ++i;
    } else {
      ++i;
      skip_garbage();
      return Tok::kError;  // "65." or "65.x"
    }
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    real = true;
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= n || !IsDigit(s[i])) return Tok::kError;
    while (i < n && IsDigit(s[i])) ++i;
  }
  if (i < n && IsNameStart(s[i])) {  // "3foo"
    while (i < n && IsNameChar(s[i])) ++i;
    return Tok::kError;
  }
  return real ? Tok::kReal : Tok::kInteger;
}

Tok TwoCharOperator(char a, char b) {
  switch (a) {
    case '.': return b == '.' ? Tok::kDotDot : Tok::kError;
    case '&': return b == '&' ? Tok::kAmpAmp : Tok::kError;
    case '|': return b == '|' ? Tok::kPipePipe : Tok::kError;
    case '=': return b == '=' ? Tok::kEqualEqual : Tok::kError;
    case '!': return b == '=' ? Tok::kBangEqual : Tok::kError;
    case '<': return b == '=' ? Tok::kLessEqual : Tok::kError;
    case '>': return b == '=' ? Tok::kGreaterEqual : Tok::kError;
    case ':': return b == '=' ? Tok::kColonEqual : Tok::kError;
    case '+': return b == '=' ? Tok::kPlusEqual : Tok::kError;
    case '-': return b == '=' ? Tok::kMinusEqual : Tok::kError;
    case '*': return b == '=' ? Tok::kStarEqual : Tok::kError;
    case '/': return b == '=' ? Tok::kSlashEqual : Tok::kError;
    default: return Tok::kError;
  }
}

Tok OneCharOperator(char c) {
  switch (c) {
    case '+': return Tok::kPlus;
    case '-': return Tok::kMinus;
    case '*': return Tok::kStar;
    case '/': return Tok::kSlash;
    case '&': return Tok::kAmp;
    case '|': return Tok::kPipe;
    case '^': return Tok::kCaret;
    case '~': return Tok::kTilde;
    case '!': return Tok::kBang;
    case '<': return Tok::kLess;
    case '>': return Tok::kGreater;
    case '=': return Tok::kEqual;
    case '?': return Tok::kQuestion;
    case ':': return Tok::kColon;
    case '(': return Tok::kLeftParen;
    case ')': return Tok::kRightParen;
    case ';': return Tok::kSemicolon;
    default: return Tok::kError;
  }
}

std::vector<Token> Tokenize(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (c == '\'') {
      ++i;
      while (i < s.size() && s[i] != '\'') ++i;
      if (i < s.size()) {
        tokens.push_back({Tok::kString, s.substr(start + 1, i - start - 1), start});
        ++i;
      } else {
        tokens.push_back({Tok::kError, s.substr(start, i - start), start});
      }
      continue;
    }
    if (IsDigit(c)) {
      const Tok type = ScanNumber(s, i);
      tokens.push_back({type, s.substr(start, i - start), start});
      continue;
    }
    if (IsNameStart(c)) {
      ++i;
      while (i < s.size() && IsNameChar(s[i])) ++i;
      const std::string_view text = s.substr(start, i - start);
      tokens.push_back({text == "true" || text == "false" ? Tok::kBoolean : Tok::kName, text, start});
      continue;
    }
    if (i + 1 < s.size()) {
      const Tok two = TwoCharOperator(c, s[i + 1]);
      if (two != Tok::kError) {
        tokens.push_back({two, s.substr(start, 2), start});
        i += 2;
        continue;
      }
    }
    tokens.push_back({OneCharOperator(c), s.substr(start, 1), start});
    ++i;
  }
  tokens.push_back({Tok::kEnd, {}, i});
  return tokens;
}

//------------------------------------------------------------------------------------------
// Expression tree and its evaluation (semantics of BehaviorTree.CPP's scripting/operators.hpp)

std::string NotInitialized(const char* side, const char* op) {
  return std::string("The ") + side + " operand of the operator [" + op + "] is not initialized";
}

// Text compared with a number: "true"/"false", an enum name, else parsed as a number.
double TextToNumber(const Value& v, const ScriptEnvironment& env) {
  const std::string& text = v.string_value();
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (env.enums != nullptr) {
    if (const auto it = env.enums->find(text); it != env.enums->end()) return it->second;
  }
  return v.Cast<double>();
}

struct Expr {
  virtual ~Expr() = default;
  virtual Value Eval(const ScriptEnvironment& env) const = 0;
  // The value without a copy when it already exists (a literal, a blackboard entry), else
  // evaluated into `scratch`. Valid until the next evaluation that may write the blackboard.
  virtual const Value& Ref(const ScriptEnvironment& env, Value& scratch) const {
    scratch = Eval(env);
    return scratch;
  }
  bool writes = false;  // contains an assignment
};
using ExprPtr = std::unique_ptr<Expr>;

struct Literal final : Expr {
  Value value;
  explicit Literal(Value v) : value(std::move(v)) {}
  Value Eval(const ScriptEnvironment&) const override { return value; }
  const Value& Ref(const ScriptEnvironment&, Value&) const override { return value; }
};

// A blackboard key or an enum name. The lookups are cached: the enum table is fixed for a
// tree, the entry pointer stays valid until the blackboard structure changes.
struct Name final : Expr {
  std::string name;
  mutable const EnumsTable* checked_enums = nullptr;
  mutable bool enum_checked = false;
  mutable std::optional<int> enum_value;
  mutable const Blackboard* cached_bb = nullptr;
  mutable uint64_t cached_version = 0;
  mutable Blackboard::Entry* cached_entry = nullptr;

  explicit Name(std::string n) : name(std::move(n)) {}

  const std::optional<int>& EnumValue(const ScriptEnvironment& env) const {
    if (!enum_checked || checked_enums != env.enums) {
      enum_value.reset();
      if (env.enums != nullptr) {
        if (const auto it = env.enums->find(name); it != env.enums->end()) enum_value = it->second;
      }
      checked_enums = env.enums;
      enum_checked = true;
    }
    return enum_value;
  }

  Blackboard::Entry* Lookup(const ScriptEnvironment& env) const {
    if (cached_bb != env.blackboard || cached_version != env.blackboard->structure_version()) {
      cached_entry = env.blackboard->GetEntry(name);
      cached_bb = env.blackboard;
      cached_version = env.blackboard->structure_version();
    }
    return cached_entry;
  }

  Value Eval(const ScriptEnvironment& env) const override {
    Value scratch;
    return Ref(env, scratch);
  }
  const Value& Ref(const ScriptEnvironment& env, Value& scratch) const override {
    if (const auto& e = EnumValue(env)) {
      scratch = Value(static_cast<double>(*e));
      return scratch;
    }
    const Blackboard::Entry* entry = Lookup(env);
    if (entry == nullptr) throw RuntimeError("Variable not found: " + name);
    return entry->value;
  }
};

struct Unary final : Expr {
  enum Op { kNegate, kComplement, kNot } op;
  ExprPtr rhs;
  Unary(Op o, ExprPtr r) : op(o), rhs(std::move(r)) { writes = rhs->writes; }
  Value Eval(const ScriptEnvironment& env) const override {
    const Value v = rhs->Eval(env);
    if (v.IsNumber()) {
      const double d = v.NumberAsDouble();
      switch (op) {
        case kNegate: return Value(-d);
        case kComplement:
          if (d > static_cast<double>(std::numeric_limits<int64_t>::max()) ||
              d < static_cast<double>(std::numeric_limits<int64_t>::min()))
            throw RuntimeError("Number out of range for bitwise operation");
          return Value(static_cast<double>(~static_cast<int64_t>(d)));
        case kNot: return Value(static_cast<double>(!static_cast<bool>(d)));
      }
    }
    if (v.IsString()) throw RuntimeError("Invalid operator for std::string");
    throw RuntimeError("ExprUnaryArithmetic: undefined");
  }
};

struct Binary final : Expr {
  enum Op { kPlus, kMinus, kTimes, kDiv, kConcat, kBitAnd, kBitOr, kBitXor, kAnd, kOr } op;
  ExprPtr lhs, rhs;
  Binary(ExprPtr l, Op o, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) {
    writes = lhs->writes || rhs->writes;
  }

  const char* OpText() const {
    static constexpr const char* kText[] = {"+", "-", "*", "/", "..", "&", "|", "^", "&&", "||"};
    return kText[op];
  }

  Value Eval(const ScriptEnvironment& env) const override {
    // The left value is copied only when evaluating the right one may change it.
    Value left_scratch, right_scratch, left_copy;
    const Value* lp = &lhs->Ref(env, left_scratch);
    if (rhs->writes) {
      left_copy = *lp;
      lp = &left_copy;
    }
    const Value& l = *lp;
    const Value& r = rhs->Ref(env, right_scratch);
    if (l.empty()) throw RuntimeError(NotInitialized("left", OpText()));
    if (r.empty()) throw RuntimeError(NotInitialized("right", OpText()));
    if (l.IsNumber() && r.IsNumber()) {
      const double lv = l.NumberAsDouble(), rv = r.NumberAsDouble();
      switch (op) {
        case kPlus: return Value(lv + rv);
        case kMinus: return Value(lv - rv);
        case kTimes: return Value(lv * rv);
        case kDiv: return Value(lv / rv);
        case kBitAnd:
        case kBitOr:
        case kBitXor: {
          const Expected<int64_t> li = l.TryCast<int64_t>(), ri = r.TryCast<int64_t>();
          if (!li || !ri)
            throw RuntimeError("Binary operators are not allowed if one of the operands is not an integer");
          const int64_t out = op == kBitAnd ? (*li & *ri) : op == kBitOr ? (*li | *ri) : (*li ^ *ri);
          return Value(static_cast<double>(out));
        }
        case kAnd:
        case kOr: {
          const Expected<bool> lb = l.TryCast<bool>(), rb = r.TryCast<bool>();
          if (!lb || !rb)
            throw RuntimeError("Logic operators are not allowed if one of the operands is not castable to bool");
          return Value(static_cast<double>(op == kAnd ? (*lb && *rb) : (*lb || *rb)));
        }
        case kConcat: break;
      }
    } else if (l.IsString() && r.IsString() && op == kPlus) {
      return Value(l.string_value() + r.string_value());
    }
    if (op == kConcat && ((l.IsString() && r.IsString()) || (l.IsString() && r.IsNumber()) ||
                          (l.IsNumber() && r.IsString()))) {
      return Value(l.Cast<std::string>() + r.Cast<std::string>());
    }
    throw RuntimeError("Operation not permitted");
  }
};

struct Comparison final : Expr {
  enum Op { kEq, kNe, kLt, kGt, kLe, kGe };
  std::vector<Op> ops;
  std::vector<ExprPtr> operands;

  static const char* OpText(Op op) {
    static constexpr const char* kText[] = {"==", "!=", "<", ">", "<=", ">="};
    return kText[op];
  }

  template <typename T>
  static bool Holds(const T& a, const T& b, Op op) {
    auto same = [](const T& x, const T& y) {
      if constexpr (std::is_same_v<T, double>) {
        return std::abs(x - y) <= static_cast<double>(std::numeric_limits<float>::epsilon());
      } else {
        return x == y;
      }
    };
    switch (op) {
      case kEq: return same(a, b);
      case kNe: return !same(a, b);
      case kLt: return a < b;
      case kGt: return a > b;
      case kLe: return a <= b;
      case kGe: return a >= b;
    }
    return false;
  }

  Value Eval(const ScriptEnvironment& env) const override {
    if (writes) return EvalCopying(env);
    // No operand writes the blackboard: compare references (no copies). The two scratch
    // values alternate, as the right operand of one step is the left of the next.
    Value scratch[2];
    const Value* l = &operands[0]->Ref(env, scratch[0]);
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const Value* r = &operands[i + 1]->Ref(env, scratch[(i + 1) % 2]);
      if (!Step(*l, *r, ops[i], env)) return Value(0.0);
      l = r;
    }
    return Value(1.0);
  }

  // Whether `l op r` holds; throws on empty or incomparable values.
  static bool Step(const Value& l, const Value& r, Op op, const ScriptEnvironment& env) {
    if (l.empty()) throw RuntimeError(NotInitialized("left", OpText(op)));
    if (r.empty()) throw RuntimeError(NotInitialized("right", OpText(op)));
    if (l.IsNumber() && r.IsNumber()) return Holds(l.NumberAsDouble(), r.NumberAsDouble(), op);
    if (l.IsString() && r.IsString()) return Holds(l.string_value(), r.string_value(), op);
    if (l.IsString() && r.IsNumber()) return Holds(TextToNumber(l, env), r.NumberAsDouble(), op);
    if (l.IsNumber() && r.IsString()) return Holds(l.NumberAsDouble(), TextToNumber(r, env), op);
    throw RuntimeError("Can't mix different types in Comparison. Left operand [" + DemangledTypeName(l.type()) +
                       "] right operand [" + DemangledTypeName(r.type()) + "]");
  }

  Value EvalCopying(const ScriptEnvironment& env) const {
    Value l = operands[0]->Eval(env);
    for (std::size_t i = 0; i < ops.size(); ++i) {
      Value r = operands[i + 1]->Eval(env);
      if (!Step(l, r, ops[i], env)) return Value(0.0);
      l = std::move(r);
    }
    return Value(1.0);
  }
};

struct Ternary final : Expr {
  ExprPtr condition, then_expr, else_expr;
  Value Eval(const ScriptEnvironment& env) const override {
    const Value c = condition->Eval(env);
    // As the reference: a condition must be a number (text is parsed as one).
    return c.Cast<double>() != 0.0 ? then_expr->Eval(env) : else_expr->Eval(env);
  }
};

struct Assignment final : Expr {
  enum Op { kCreate, kExisting, kPlus, kMinus, kTimes, kDiv } op;
  ExprPtr lhs, rhs;
  Assignment(ExprPtr l, Op o, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) { writes = true; }

  const char* OpText() const {
    static constexpr const char* kText[] = {":=", "=", "+=", "-=", "*=", "/="};
    return kText[op];
  }

  Value Eval(const ScriptEnvironment& env) const override {
    const auto* name = dynamic_cast<const Name*>(lhs.get());
    if (name == nullptr) throw RuntimeError("Assignment left operand not a blackboard entry");
    const std::string& key = name->name;
    Blackboard::Entry* entry = name->Lookup(env);
    if (entry == nullptr) {
      if (op != kCreate)
        throw RuntimeError("The blackboard entry [" + key +
                           "] doesn't exist, yet.\nIf you want to create a new one, use the operator [:=] "
                           "instead of [=]");
      entry = env.blackboard->CreateEntry(key, TypeInfo());
      name->cached_bb = nullptr;  // the structure changed
    }
    Value value = rhs->Eval(env);
    Value& dst = entry->value;
    auto error_prefix = [&] {
      return "Error assigning a value to entry [" + key + "] with type [" + DemangledTypeName(dst.type()) + "]. ";
    };
    if (value.empty()) throw RuntimeError(NotInitialized("right", OpText()));

    if (op == kCreate || op == kExisting) {
      if (dst.empty() && *entry->info.type == typeid(AnyTypeAllowed)) {
        dst = std::move(value);
      } else if (value.IsString() && !dst.IsString()) {
        // Text into a typed entry: parse it with the entry's converter, or as a number.
        if (entry->info.converter) {
          dst = entry->info.converter(value.string_value());
        } else if (dst.IsNumber()) {
          dst = Value(TextToNumber(value, env));
        } else {
          throw RuntimeError(error_prefix() + "\nThe right operand is a string, can't convert to " +
                             DemangledTypeName(dst.type()));
        }
      } else {
        try {
          value.CopyInto(dst);
        } catch (const std::exception&) {
          throw RuntimeError(error_prefix() + "\nThe right operand has type [" + DemangledTypeName(value.type()) +
                             "] and can't be converted to [" + DemangledTypeName(dst.type()) + "]");
        }
      }
      ++entry->sequence_id;
      return dst;
    }

    if (dst.empty()) throw RuntimeError(NotInitialized("left", OpText()));
    Value result = dst;
    if (value.IsNumber()) {
      if (!result.IsNumber()) throw RuntimeError("This Assignment operator can't be used with a non-numeric type");
      const double lv = result.NumberAsDouble(), rv = value.NumberAsDouble();
      switch (op) {
        case kPlus: result = Value(lv + rv); break;
        case kMinus: result = Value(lv - rv); break;
        case kTimes: result = Value(lv * rv); break;
        case kDiv: result = Value(lv / rv); break;
        default: break;
      }
    } else if (value.IsString()) {
      if (op != kPlus) throw RuntimeError("Operator not supported for strings");
      result = Value(result.Cast<std::string>() + value.string_value());
    }
    result.CopyInto(dst);
    ++entry->sequence_id;
    return dst;
  }
};

//------------------------------------------------------------------------------------------
// Pratt parser

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  std::vector<ExprPtr> ParseAll() {
    std::vector<ExprPtr> statements;
    while (!AtEnd()) {
      statements.push_back(ParseExpr(0));
      while (Peek().type == Tok::kSemicolon) Advance();
    }
    return statements;
  }

 private:
  static constexpr int kAssignmentBp = 2;
  static constexpr int kTernaryBp = 4;
  static constexpr int kComparisonBp = 10;
  static constexpr int kPrefixBp = 20;

  const Token& Peek() const { return tokens_[current_]; }
  bool AtEnd() const { return Peek().type == Tok::kEnd; }
  const Token& Advance() {
    const Token& t = tokens_[current_];
    if (!AtEnd()) ++current_;
    return t;
  }
  [[noreturn]] void Fail(const std::string& message, std::size_t pos) const { throw ScriptSyntaxError(message, pos); }
  static std::string Shown(const Token& t) { return t.type == Tok::kEnd ? "end of script" : "'" + std::string(t.text) + "'"; }

  static int LeftBindingPower(Tok t) {
    switch (t) {
      case Tok::kColonEqual: case Tok::kEqual: case Tok::kPlusEqual:
      case Tok::kMinusEqual: case Tok::kStarEqual: case Tok::kSlashEqual: return kAssignmentBp;
      case Tok::kQuestion: return kTernaryBp;
      case Tok::kPipePipe: return 6;
      case Tok::kAmpAmp: return 8;
      case Tok::kEqualEqual: case Tok::kBangEqual: case Tok::kLess:
      case Tok::kGreater: case Tok::kLessEqual: case Tok::kGreaterEqual: return kComparisonBp;
      case Tok::kPipe: case Tok::kCaret: return 12;
      case Tok::kAmp: return 14;
      case Tok::kPlus: case Tok::kMinus: case Tok::kDotDot: return 16;
      case Tok::kStar: case Tok::kSlash: return 18;
      default: return -1;
    }
  }
  static bool IsComparison(Tok t) { return LeftBindingPower(t) == kComparisonBp; }
  static bool IsAssignment(Tok t) { return LeftBindingPower(t) == kAssignmentBp; }

  ExprPtr ParsePrefix() {
    const Token tok = Peek();
    switch (tok.type) {
      case Tok::kMinus: Advance(); return std::make_unique<Unary>(Unary::kNegate, ParseExpr(kPrefixBp));
      case Tok::kTilde: Advance(); return std::make_unique<Unary>(Unary::kComplement, ParseExpr(kPrefixBp));
      case Tok::kBang: Advance(); return std::make_unique<Unary>(Unary::kNot, ParseExpr(kPrefixBp));
      case Tok::kLeftParen: {
        Advance();
        ExprPtr inner = ParseExpr(0);
        if (Peek().type != Tok::kRightParen)
          Fail("Parse error at position " + std::to_string(Peek().pos) + ": expected ')' (got " + Shown(Peek()) + ")",
               Peek().pos);
        Advance();
        return inner;
      }
      case Tok::kBoolean: Advance(); return std::make_unique<Literal>(Value(tok.text == "true" ? 1.0 : 0.0));
      case Tok::kInteger: {
        Advance();
        int64_t v = 0;
        const char* first = tok.text.data();
        const char* last = first + tok.text.size();
        if (tok.text.size() > 2 && (tok.text[1] == 'x' || tok.text[1] == 'X')) {
          std::from_chars(first + 2, last, v, 16);
        } else {
          std::from_chars(first, last, v, 10);
        }
        return std::make_unique<Literal>(Value(v));
      }
      case Tok::kReal: {
        Advance();
        double v = 0.0;
        std::from_chars(tok.text.data(), tok.text.data() + tok.text.size(), v);
        return std::make_unique<Literal>(Value(v));
      }
      case Tok::kString: Advance(); return std::make_unique<Literal>(Value(std::string(tok.text)));
      case Tok::kName: Advance(); return std::make_unique<Name>(std::string(tok.text));
      case Tok::kError:
        Fail("Invalid token '" + std::string(tok.text) + "' at position " + std::to_string(tok.pos), tok.pos);
      default:
        Fail("Expected operand at position " + std::to_string(tok.pos) + " (got " + Shown(tok) + ")", tok.pos);
    }
  }

  ExprPtr ParseExpr(int min_bp) {
    // Bounds recursion (parsing, evaluation, destruction) for any input.
    if (++depth_ > 200) Fail("Expression nested too deeply", Peek().pos);
    if (++nodes_ > 20000) Fail("Script too long", Peek().pos);
    ExprPtr left = ParsePrefix();
    while (true) {
      const Tok t = Peek().type;
      const int lbp = LeftBindingPower(t);
      if (lbp < 0 || lbp < min_bp) break;
      if (IsAssignment(t)) {
        left = ParseAssignment(std::move(left));
        break;
      }
      if (t == Tok::kQuestion) {
        left = ParseTernary(std::move(left));
        break;
      }
      if (IsComparison(t)) {
        left = ParseComparison(std::move(left));
        continue;
      }
      const Tok op = Advance().type;
      ExprPtr right = ParseExpr(lbp + 1);
      left = MakeBinary(std::move(left), op, std::move(right));
    }
    --depth_;
    return left;
  }

  ExprPtr ParseAssignment(ExprPtr left) {
    const Tok t = Advance().type;
    const Assignment::Op op = t == Tok::kColonEqual  ? Assignment::kCreate
                              : t == Tok::kEqual     ? Assignment::kExisting
                              : t == Tok::kPlusEqual ? Assignment::kPlus
                              : t == Tok::kMinusEqual ? Assignment::kMinus
                              : t == Tok::kStarEqual ? Assignment::kTimes
                                                     : Assignment::kDiv;
    ExprPtr right = ParseExpr(0);
    return std::make_unique<Assignment>(std::move(left), op, std::move(right));
  }

  ExprPtr ParseTernary(ExprPtr condition) {
    Advance();  // '?'
    auto node = std::make_unique<Ternary>();
    node->condition = std::move(condition);
    node->then_expr = ParseExpr(0);
    if (Peek().type != Tok::kColon)
      Fail("Parse error at position " + std::to_string(Peek().pos) + ": expected ':' in ternary expression (got " +
               Shown(Peek()) + ")",
           Peek().pos);
    Advance();
    node->else_expr = ParseExpr(kTernaryBp);
    node->writes = node->condition->writes || node->then_expr->writes || node->else_expr->writes;
    return node;
  }

  ExprPtr ParseComparison(ExprPtr first) {
    auto node = std::make_unique<Comparison>();
    node->operands.push_back(std::move(first));
    while (IsComparison(Peek().type)) {
      const Tok t = Advance().type;
      node->ops.push_back(t == Tok::kEqualEqual  ? Comparison::kEq
                          : t == Tok::kBangEqual ? Comparison::kNe
                          : t == Tok::kLess      ? Comparison::kLt
                          : t == Tok::kGreater   ? Comparison::kGt
                          : t == Tok::kLessEqual ? Comparison::kLe
                                                 : Comparison::kGe);
      node->operands.push_back(ParseExpr(kComparisonBp + 1));
    }
    for (const ExprPtr& operand : node->operands) node->writes = node->writes || operand->writes;
    return node;
  }

  static ExprPtr MakeBinary(ExprPtr l, Tok t, ExprPtr r) {
    Binary::Op op = Binary::kPlus;
    switch (t) {
      case Tok::kPlus: op = Binary::kPlus; break;
      case Tok::kMinus: op = Binary::kMinus; break;
      case Tok::kStar: op = Binary::kTimes; break;
      case Tok::kSlash: op = Binary::kDiv; break;
      case Tok::kDotDot: op = Binary::kConcat; break;
      case Tok::kAmp: op = Binary::kBitAnd; break;
      case Tok::kPipe: op = Binary::kBitOr; break;
      case Tok::kCaret: op = Binary::kBitXor; break;
      case Tok::kAmpAmp: op = Binary::kAnd; break;
      case Tok::kPipePipe: op = Binary::kOr; break;
      default: break;
    }
    return std::make_unique<Binary>(std::move(l), op, std::move(r));
  }

  std::vector<Token> tokens_;
  std::size_t current_ = 0;
  int depth_ = 0;
  int nodes_ = 0;
};

}  // namespace

struct Script::Impl {
  std::string code;
  std::vector<ExprPtr> statements;
};

Script::Script(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Script::Script(Script&&) noexcept = default;
Script& Script::operator=(Script&&) noexcept = default;
Script::~Script() = default;

Script Script::Parse(std::string_view code) {
  auto impl = std::make_unique<Impl>();
  impl->code = std::string(code);
  Parser parser(Tokenize(impl->code));
  impl->statements = parser.ParseAll();
  if (impl->statements.empty()) throw ScriptSyntaxError("Empty Script", 0);
  return Script(std::move(impl));
}

Value Script::Evaluate(const ScriptEnvironment& env) const {
  try {
    const std::size_t n = impl_->statements.size();
    for (std::size_t i = 0; i + 1 < n; ++i) impl_->statements[i]->Eval(env);
    return impl_->statements.back()->Eval(env);
  } catch (const std::exception& e) {
    throw RuntimeError("Error in script [" + impl_->code + "]\n" + e.what());
  }
}

bool Script::EvaluateAsBool(const ScriptEnvironment& env) const {
  const Value v = Evaluate(env);
  const Expected<bool> b = v.TryCast<bool>();
  if (!b) throw RuntimeError("Error in script [" + impl_->code + "]\n" + b.error());
  return *b;
}

const std::string& Script::code() const { return impl_->code; }

Result ValidateScript(std::string_view code) {
  try {
    Script::Parse(code);
    return {};
  } catch (const ScriptSyntaxError& e) {
    return Result::Error(e.what());
  }
}

}  // namespace marionette::bt
