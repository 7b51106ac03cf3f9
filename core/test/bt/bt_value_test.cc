// Values, conversions and blackboards: BehaviorTree.CPP's typing rules.

#include <gtest/gtest.h>

#include "marionette/core/bt/blackboard.h"
#include "marionette/core/bt/value.h"

namespace marionette::bt {
namespace {

TEST(BtValue, IntegersAreInt64AndRememberTheirType) {
  const Value v(42);
  EXPECT_EQ(v.kind(), Value::Kind::kInt);
  EXPECT_TRUE(v.IsType<int>());
  EXPECT_EQ(v.Cast<int64_t>(), 42);
  EXPECT_EQ(v.Cast<double>(), 42.0);
  EXPECT_EQ(v.Cast<std::string>(), "42");
  EXPECT_EQ(Value(uint64_t{7}).kind(), Value::Kind::kUInt);
  EXPECT_EQ(Value(true).kind(), Value::Kind::kInt);
  EXPECT_TRUE(Value(true).IsType<bool>());
}

TEST(BtValue, NumberConversionsAreChecked) {
  EXPECT_FALSE(Value(-1).TryCast<unsigned>());
  EXPECT_FALSE(Value(300).TryCast<uint8_t>());
  EXPECT_FALSE(Value(1.5).TryCast<int>());
  EXPECT_EQ(Value(2.0).Cast<int>(), 2);
  EXPECT_FALSE(Value(2).TryCast<bool>());  // only 0 and 1 become bool
  EXPECT_TRUE(Value(1).Cast<bool>());
  EXPECT_TRUE(Value(0.5).Cast<bool>());  // a double: non-zero is true
  EXPECT_EQ(Value(3.5).Cast<std::string>(), "3.500000");
  EXPECT_FALSE(Value().TryCast<int>());
}

TEST(BtValue, TextParsesIntoNumbers) {
  EXPECT_EQ(Value("12").Cast<int>(), 12);
  EXPECT_DOUBLE_EQ(Value("2.5").Cast<double>(), 2.5);
  EXPECT_FALSE(Value("abc").TryCast<int>());
  EXPECT_FALSE(Value("true").TryCast<bool>());  // text is not castable to bool (ports parse it)
}

TEST(BtValue, CopyIntoKeepsTheDestinationType) {
  Value dst(5);
  Value(7.0).CopyInto(dst);
  EXPECT_EQ(dst.kind(), Value::Kind::kInt);
  EXPECT_EQ(dst.int_value(), 7);
  EXPECT_THROW(Value(7.5).CopyInto(dst), RuntimeError);
  EXPECT_THROW(Value("x").CopyInto(dst), RuntimeError);
  Value empty;
  Value("x").CopyInto(empty);
  EXPECT_EQ(empty.string_value(), "x");
}

TEST(BtConvert, PortLiterals) {
  EXPECT_EQ(ConvertFromString<int>("42"), 42);
  EXPECT_EQ(ConvertFromString<int>("3abc"), 3);  // as the reference: the leading number
  EXPECT_THROW(ConvertFromString<int>("abc"), RuntimeError);
  EXPECT_THROW(ConvertFromString<unsigned>("-1"), RuntimeError);
  EXPECT_TRUE(ConvertFromString<bool>("true"));
  EXPECT_FALSE(ConvertFromString<bool>("0"));
  EXPECT_THROW(ConvertFromString<bool>("yes"), RuntimeError);
  EXPECT_EQ(ConvertFromString<NodeStatus>("SKIPPED"), NodeStatus::kSkipped);
  EXPECT_EQ(ConvertFromString<std::vector<double>>("-0.1;0;0"), (std::vector<double>{-0.1, 0, 0}));
  const Eigen::Vector3d v = ConvertFromString<Eigen::Vector3d>("-0.1;0;2");
  EXPECT_EQ(v, Eigen::Vector3d(-0.1, 0, 2));
  EXPECT_THROW(ConvertFromString<Eigen::Vector3d>("1;2"), RuntimeError);
  EXPECT_EQ(ConvertFromString<Eigen::VectorXd>("1;2").size(), 2);
}

TEST(BtBlackboard, UntypedEntryTakesTheFirstTypeWritten) {
  auto bb = Blackboard::Create();
  bb->Set("text", std::string("hello"));
  EXPECT_FALSE(bb->GetEntry("text")->info.IsStronglyTyped());  // text without a type stays untyped
  bb->Set("n", 3);
  EXPECT_TRUE(bb->GetEntry("n")->info.IsStronglyTyped());
  EXPECT_EQ(*bb->Get<int>("n"), 3);
  bb->Set("n", std::string("5"));  // text into an int entry is parsed
  EXPECT_EQ(bb->GetEntry("n")->value.kind(), Value::Kind::kInt);
  EXPECT_EQ(*bb->Get<int>("n"), 5);
  EXPECT_THROW(bb->Set("n", std::string("five")), RuntimeError);
  bb->Set("n", 2.0);  // a double that fits is accepted
  EXPECT_EQ(*bb->Get<int>("n"), 2);
  EXPECT_THROW(bb->Set("n", 2.5), RuntimeError);
}

TEST(BtBlackboard, SubtreeScopingRemappingAndRoot) {
  auto root = Blackboard::Create();
  root->Set("shared", 1);
  root->Set("hidden", 2);
  auto sub = Blackboard::Create(root);
  sub->AddSubtreeRemapping("inner", "shared");
  EXPECT_EQ(*sub->Get<int>("inner"), 1);
  EXPECT_EQ(sub->GetEntry("hidden"), nullptr);
  EXPECT_EQ(*sub->Get<int>("@hidden"), 2);
  sub->Set("inner", 10);
  EXPECT_EQ(*root->Get<int>("shared"), 10);
  sub->Set("local", 5);
  EXPECT_EQ(root->GetEntry("local"), nullptr);

  auto autoremapped = Blackboard::Create(root);
  autoremapped->EnableAutoRemapping(true);
  EXPECT_EQ(*autoremapped->Get<int>("hidden"), 2);
  autoremapped->Set("created", 1);  // not found locally: created in the parent
  EXPECT_NE(root->GetEntry("created"), nullptr);
  autoremapped->Set("_private", 1);  // private keys stay local
  EXPECT_EQ(root->GetEntry("_private"), nullptr);
}

TEST(BtBlackboard, StructureVersionChangesOnCreateAndUnset) {
  auto root = Blackboard::Create();
  auto sub = Blackboard::Create(root);
  const uint64_t v0 = sub->structure_version();
  root->Set("a", 1);
  EXPECT_NE(sub->structure_version(), v0);
  const uint64_t v1 = sub->structure_version();
  root->Set("a", 2);
  EXPECT_EQ(sub->structure_version(), v1);
  root->Unset("a");
  EXPECT_NE(sub->structure_version(), v1);
  EXPECT_EQ(root->GetEntry("a"), nullptr);
}

TEST(BtBlackboard, CreateEntryRejectsAnotherStrongType) {
  auto bb = Blackboard::Create();
  bb->CreateEntry("x", TypeInfo::Create<int>());
  EXPECT_NO_THROW(bb->CreateEntry("x", TypeInfo::Create<AnyTypeAllowed>()));
  EXPECT_THROW(bb->CreateEntry("x", TypeInfo::Create<double>()), RuntimeError);
}

}  // namespace
}  // namespace marionette::bt
