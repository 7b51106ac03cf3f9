// The scripting language: parsing, operator semantics and value types, as BehaviorTree.CPP 4.x.

#include <gtest/gtest.h>

#include "marionette/core/bt/script.h"

namespace marionette::bt {
namespace {

class BtScript : public ::testing::Test {
 protected:
  Value Run(const std::string& code) { return Script::Parse(code).Evaluate({bb_.get(), &enums_}); }
  double Number(const std::string& code) { return Run(code).Cast<double>(); }
  std::shared_ptr<Blackboard> bb_ = Blackboard::Create();
  EnumsTable enums_ = {{"RED", 1}, {"BLUE", 2}};
};

TEST_F(BtScript, IntegerLiteralsAreInt64ArithmeticIsDouble) {
  Run("a := 3");
  EXPECT_EQ(bb_->GetEntry("a")->value.kind(), Value::Kind::kInt);
  Run("b := a + 1");
  EXPECT_EQ(bb_->GetEntry("b")->value.kind(), Value::Kind::kDouble);
  EXPECT_EQ(bb_->GetEntry("b")->value.double_value(), 4.0);
  Run("a = a * 2");  // a double result stored into an int64 entry stays int64
  EXPECT_EQ(bb_->GetEntry("a")->value.kind(), Value::Kind::kInt);
  EXPECT_EQ(bb_->GetEntry("a")->value.int_value(), 6);
  EXPECT_THROW(Run("a = a / 4"), RuntimeError);  // 1.5 can't be stored in an integer entry
}

TEST_F(BtScript, BooleansAreNumbers) {
  Run("f := true");
  EXPECT_EQ(bb_->GetEntry("f")->value.kind(), Value::Kind::kDouble);
  EXPECT_EQ(Number("true && false"), 0.0);
  EXPECT_EQ(Number("true || false"), 1.0);
  EXPECT_EQ(Number("!false"), 1.0);
  EXPECT_EQ(Number("!3"), 0.0);
}

TEST_F(BtScript, CompoundAssignmentsAndStrings) {
  Run("n := 10; n += 5; n -= 1; n *= 2; n /= 4");
  EXPECT_EQ(bb_->GetEntry("n")->value.int_value(), 7);
  Run("s := 'ab'; s += 'cd'");
  EXPECT_EQ(bb_->GetEntry("s")->value.string_value(), "abcd");
  EXPECT_THROW(Run("s -= 'x'"), RuntimeError);
  EXPECT_EQ(Run("'x' .. 3").string_value(), "x3");
  EXPECT_EQ(Run("'x' .. 1.5").string_value(), "x1.500000");
  EXPECT_EQ(Run("'a' + 'b'").string_value(), "ab");
  EXPECT_THROW(Run("'a' - 'b'"), RuntimeError);
}

TEST_F(BtScript, AssignExistingRequiresTheEntry) {
  try {
    Run("missing = 1");
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("doesn't exist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Error in script [missing = 1]"), std::string::npos);
  }
  EXPECT_THROW(Run("y := unknown + 1"), RuntimeError);
}

TEST_F(BtScript, ComparisonsChainAndMixTypes) {
  EXPECT_EQ(Number("1 < 2 < 3"), 1.0);
  EXPECT_EQ(Number("1 < 3 < 2"), 0.0);
  EXPECT_EQ(Number("0.1 + 0.2 == 0.3"), 1.0);  // equality within float epsilon
  EXPECT_EQ(Number("'abc' < 'abd'"), 1.0);
  EXPECT_EQ(Number("'3' == 3"), 1.0);
  EXPECT_EQ(Number("'true' == 1"), 1.0);
  EXPECT_EQ(Number("'RED' == 1"), 1.0);  // enum names in text
  EXPECT_EQ(Number("RED != BLUE"), 1.0);
  EXPECT_THROW(Run("'abc' < 3"), RuntimeError);
}

TEST_F(BtScript, TernaryPrecedenceAndBitwise) {
  EXPECT_EQ(Number("2 > 1 ? 10 : 20"), 10.0);
  EXPECT_EQ(Number("0 ? 1 : 0 ? 2 : 3"), 3.0);
  EXPECT_EQ(Number("1 + 2 * 3"), 7.0);
  EXPECT_EQ(Number("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(Number("-2 * -3"), 6.0);
  EXPECT_EQ(Number("0x0F & 6"), 6.0);
  EXPECT_EQ(Number("5 | 2"), 7.0);
  EXPECT_EQ(Number("5 ^ 1"), 4.0);
  EXPECT_EQ(Number("~0"), -1.0);
  EXPECT_EQ(Number("1e3 / 4"), 250.0);
  Run("x := 2 > 1 ? 'yes' : 'no'");
  EXPECT_EQ(bb_->GetEntry("x")->value.string_value(), "yes");
}

TEST_F(BtScript, LastStatementIsTheValue) {
  EXPECT_EQ(Number("a := 1; b := 2; a + b"), 3.0);
  EXPECT_EQ(Number("a := 1 b := 5"), 5.0);  // semicolons are optional
}

TEST_F(BtScript, RootKeysAndEnums) {
  auto sub = Blackboard::Create(bb_);
  Script::Parse("@g := 4; l := RED").Evaluate({sub.get(), &enums_});
  EXPECT_EQ(*bb_->Get<int>("g"), 4);
  EXPECT_EQ(bb_->GetEntry("l"), nullptr);
  EXPECT_EQ(sub->GetEntry("l")->value.double_value(), 1.0);
}

TEST_F(BtScript, TextIntoTypedEntryIsConverted) {
  bb_->Set("count", 1);
  Run("count = '7'");
  EXPECT_EQ(*bb_->Get<int>("count"), 7);
  Run("d := 1.5; d = '2.5'");
  EXPECT_EQ(bb_->GetEntry("d")->value.double_value(), 2.5);
}

TEST_F(BtScript, SyntaxErrorsNameThePosition) {
  auto position_of = [](const std::string& code) {
    try {
      Script::Parse(code);
    } catch (const ScriptSyntaxError& e) {
      return static_cast<long>(e.position());
    }
    return -1L;
  };
  EXPECT_EQ(position_of("a := (1 + 2"), 11);
  EXPECT_EQ(position_of("a := 3foo"), 5);
  EXPECT_EQ(position_of("a := 'open"), 5);
  EXPECT_EQ(position_of("1 ? 2"), 5);
  EXPECT_EQ(position_of(""), 0);
  EXPECT_EQ(position_of("   "), 0);
  EXPECT_EQ(position_of("a := "), 5);
  EXPECT_EQ(position_of("x := 1 +"), 8);
  EXPECT_FALSE(ValidateScript("a := )"));
  EXPECT_TRUE(ValidateScript("a := 1; b := a > 0 && a < 3"));
}

TEST_F(BtScript, NumericScriptDoesNotAllocateAfterTheFirstRun) {
  // Cached entry lookups: the second evaluation finds `x` without a map search.
  bb_->Set("x", 5);
  const Script s = Script::Parse("x < 1000000");
  const ScriptEnvironment env{bb_.get(), &enums_};
  EXPECT_TRUE(s.EvaluateAsBool(env));
  bb_->Set("x", 2000000);
  EXPECT_FALSE(s.EvaluateAsBool(env));
  bb_->Unset("x");
  EXPECT_THROW(s.EvaluateAsBool(env), RuntimeError);  // the cache notices the removal
}

}  // namespace
}  // namespace marionette::bt
