#include "marionette/core/bt/blackboard.h"

#include <cmath>
#include <limits>
#include <typeindex>

namespace marionette::bt {
namespace {

bool IsPrivateKey(std::string_view key) { return !key.empty() && key.front() == '_'; }

template <typename To>
bool FitsInteger(const Value& v) {
  if (v.kind() == Value::Kind::kDouble) {
    const double d = v.double_value();
    return d == std::nearbyint(d) && d >= static_cast<double>(std::numeric_limits<To>::lowest()) &&
           d < static_cast<double>(std::numeric_limits<To>::max()) + 1.0;
  }
  if (v.kind() == Value::Kind::kUInt) return v.uint_value() <= static_cast<uint64_t>(std::numeric_limits<To>::max());
  const int64_t i = v.int_value();
  if (i < 0) return std::numeric_limits<To>::is_signed && i >= static_cast<int64_t>(std::numeric_limits<To>::lowest());
  return static_cast<uint64_t>(i) <= static_cast<uint64_t>(std::numeric_limits<To>::max());
}

template <typename To>
bool FitsFloating(const Value& v) {
  if (v.kind() == Value::Kind::kDouble) return static_cast<double>(static_cast<To>(v.double_value())) == v.double_value();
  if (v.kind() == Value::Kind::kUInt) return static_cast<uint64_t>(static_cast<To>(v.uint_value())) == v.uint_value();
  return static_cast<int64_t>(static_cast<To>(v.int_value())) == v.int_value();
}

}  // namespace

bool IsCastingSafe(const std::type_info& target, const Value& number) {
  if (!number.IsNumber()) return false;
  if (target == number.type()) return true;
  const std::type_index t(target);
  if (t == typeid(uint8_t)) return FitsInteger<uint8_t>(number);
  if (t == typeid(uint16_t)) return FitsInteger<uint16_t>(number);
  if (t == typeid(uint32_t)) return FitsInteger<uint32_t>(number);
  if (t == typeid(uint64_t)) return FitsInteger<uint64_t>(number);
  if (t == typeid(int8_t)) return FitsInteger<int8_t>(number);
  if (t == typeid(int16_t)) return FitsInteger<int16_t>(number);
  if (t == typeid(int32_t)) return FitsInteger<int32_t>(number);
  if (t == typeid(int64_t)) return FitsInteger<int64_t>(number);
  if (t == typeid(float)) return FitsFloating<float>(number);
  if (t == typeid(double)) return FitsFloating<double>(number);
  return false;
}

std::shared_ptr<Blackboard> Blackboard::Create(std::shared_ptr<Blackboard> parent) {
  return std::shared_ptr<Blackboard>(new Blackboard(std::move(parent)));
}

Blackboard::Blackboard(std::shared_ptr<Blackboard> parent)
    : parent_(std::move(parent)), version_(parent_ ? parent_->version_ : std::make_shared<uint64_t>(0)) {}

Blackboard* Blackboard::Root() {
  Blackboard* bb = this;
  while (bb->parent_) bb = bb->parent_.get();
  return bb;
}

const Blackboard* Blackboard::Root() const {
  const Blackboard* bb = this;
  while (bb->parent_) bb = bb->parent_.get();
  return bb;
}

const Blackboard::Entry* Blackboard::GetEntry(std::string_view key) const {
  if (!key.empty() && key.front() == '@') return Root()->GetEntry(key.substr(1));
  if (const auto it = storage_.find(key); it != storage_.end()) return it->second.get();
  if (parent_) {
    if (const auto it = internal_to_external_.find(key); it != internal_to_external_.end())
      return static_cast<const Blackboard&>(*parent_).GetEntry(it->second);
    if (autoremapping_ && !IsPrivateKey(key)) return static_cast<const Blackboard&>(*parent_).GetEntry(key);
  }
  return nullptr;
}

Blackboard::Entry* Blackboard::GetEntry(std::string_view key) {
  return const_cast<Entry*>(static_cast<const Blackboard&>(*this).GetEntry(key));
}

Blackboard::Entry* Blackboard::CreateEntry(std::string_view key, const TypeInfo& info) {
  if (!key.empty() && key.front() == '@') {
    if (key.find('@', 1) != std::string_view::npos) throw RuntimeError("Character '@' used multiple times in the key");
    return Root()->CreateEntryImpl(key.substr(1), info);
  }
  return CreateEntryImpl(key, info);
}

Blackboard::Entry* Blackboard::CreateEntryImpl(std::string_view key, const TypeInfo& info) {
  if (const auto it = storage_.find(key); it != storage_.end()) {
    const TypeInfo& prev = it->second->info;
    if (*prev.type != *info.type && prev.IsStronglyTyped() && info.IsStronglyTyped())
      throw RuntimeError("Blackboard entry [" + std::string(key) +
                         "]: once declared, the type of a port shall not change. Previously declared type [" +
                         DemangledTypeName(*prev.type) + "], current type [" + DemangledTypeName(*info.type) + "]");
    return it->second.get();
  }
  if (const auto it = internal_to_external_.find(key); it != internal_to_external_.end()) {
    if (!parent_) throw RuntimeError("Missing parent blackboard");
    return parent_->CreateEntryImpl(it->second, info);
  }
  if (autoremapping_ && !IsPrivateKey(key)) {
    if (!parent_) throw RuntimeError("Missing parent blackboard");
    return parent_->CreateEntryImpl(key, info);
  }
  auto entry = std::make_shared<Entry>();
  entry->info = info;
  entry->value = Value(*info.type);
  Entry* raw = entry.get();
  storage_.emplace(std::string(key), std::move(entry));
  ++*version_;
  return raw;
}

void Blackboard::SetImpl(std::string_view key, Value new_value, const std::type_info* static_type,
                         TypeInfo (*make_info)(), bool is_text_type, bool is_arithmetic) {
  if (!key.empty() && key.front() == '@') {
    Root()->SetImpl(key.substr(1), std::move(new_value), static_type, make_info, is_text_type, is_arithmetic);
    return;
  }
  const auto it = storage_.find(key);
  if (it == storage_.end()) {
    // A new entry: text written without a declared type stays untyped.
    TypeInfo info;
    if (static_type == nullptr) {
      info.type = &new_value.type();
      info.type_name = DemangledTypeName(new_value.type());
    } else if (!is_text_type) {
      info = make_info();
    }
    Entry* entry = CreateEntryImpl(key, info);
    entry->value = std::move(new_value);
    ++entry->sequence_id;
    return;
  }
  Entry& entry = *it->second;
  if (!entry.info.IsStronglyTyped()) {
    // First typed write into an untyped entry: it takes the new type.
    if (static_type != nullptr) {
      entry.info = make_info();
    } else {
      entry.info = TypeInfo::Create<Value>();
    }
    entry.value = std::move(new_value);
    ++entry.sequence_id;
    return;
  }
  const std::type_info& previous_type = *entry.info.type;
  if ((static_type == nullptr || previous_type != *static_type) && previous_type != new_value.type()) {
    bool mismatching = true;
    if (is_text_type) {
      Value parsed = entry.info.ParseString(new_value.string_value());
      if (!parsed.empty()) {
        mismatching = false;
        new_value = std::move(parsed);
      }
    }
    if (is_arithmetic && mismatching && IsCastingSafe(previous_type, new_value)) mismatching = false;
    if (mismatching)
      throw RuntimeError("Blackboard::set(" + std::string(key) +
                         "): once declared, the type of a port shall not change. Previously declared type [" +
                         DemangledTypeName(previous_type) + "], current type [" +
                         DemangledTypeName(static_type ? *static_type : new_value.type()) + "]");
  }
  if (static_type == nullptr) {
    entry.value = std::move(new_value);
  } else {
    new_value.CopyInto(entry.value);
  }
  ++entry.sequence_id;
}

void Blackboard::Unset(std::string_view key) {
  if (const auto it = storage_.find(key); it != storage_.end()) {
    storage_.erase(it);
    ++*version_;
  }
}

void Blackboard::AddSubtreeRemapping(std::string_view internal, std::string_view external) {
  internal_to_external_.emplace(std::string(internal), std::string(external));
}

std::vector<std::string> Blackboard::Keys() const {
  std::vector<std::string> keys;
  keys.reserve(storage_.size());
  for (const auto& [key, entry] : storage_) keys.push_back(key);
  return keys;
}

}  // namespace marionette::bt
