#pragma once
// The BehaviorTree.CPP 4.x scripting language (Script, ScriptCondition, Precondition and the
// _skipIf/_onSuccess/... attributes), parsed once and evaluated against a blackboard.
//
//   statements:  expr (';' expr)*           the value of a script is its last statement
//   assignment:  key := expr  (creates)     key = expr (must exist)   += -= *= /=
//   ternary:     cond ? a : b
//   logic:       || && !        comparison (chainable): == != < > <= >=
//   bitwise:     | ^ & ~        arithmetic: + - * /        text concatenation: ..
//   literals:    42 0x2A 3.5 1e-3 'text' true false          names: blackboard keys, enums
//
// Numbers follow the reference exactly: integer literals are int64, booleans and every
// arithmetic/comparison/logic result are double (true == 1.0), text compares with text and
// converts to a number when compared with one. Evaluation never allocates for numeric
// scripts in steady state (blackboard entries are cached by pointer).

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

#include "marionette/core/bt/blackboard.h"
#include "marionette/core/bt/value.h"

namespace marionette::bt {

// Names usable in scripts as integer constants (BehaviorTree.CPP's scripting enums).
using EnumsTable = std::unordered_map<std::string, int>;

struct ScriptEnvironment {
  Blackboard* blackboard = nullptr;
  const EnumsTable* enums = nullptr;  // may be null
};

// A script that does not parse; `position` is the byte offset of the offending token.
class ScriptSyntaxError : public std::invalid_argument {
 public:
  ScriptSyntaxError(const std::string& message, std::size_t position)
      : std::invalid_argument(message), position_(position) {}
  std::size_t position() const { return position_; }

 private:
  std::size_t position_;
};

class Script {
 public:
  // Throws ScriptSyntaxError (also for an empty script: "Empty Script").
  static Script Parse(std::string_view code);

  Script(Script&&) noexcept;
  Script& operator=(Script&&) noexcept;
  ~Script();

  // Runs every statement, returns the value of the last one. Throws RuntimeError
  // ("Error in script [code]\n<reason>") on a missing key, a type clash, ...
  Value Evaluate(const ScriptEnvironment& env) const;

  // Evaluate() converted to bool (non-zero number; an integer must be 0 or 1).
  bool EvaluateAsBool(const ScriptEnvironment& env) const;

  const std::string& code() const;

 private:
  struct Impl;
  explicit Script(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Empty result when the script parses, else the syntax error message.
Result ValidateScript(std::string_view code);

}  // namespace marionette::bt
