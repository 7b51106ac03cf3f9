#pragma once
// Blackboard: the key -> typed value store shared by the nodes of one (sub)tree, with
// BehaviorTree.CPP 4.x semantics:
//  - a SubTree gets its own blackboard whose parent is the caller's; keys are reached in the
//    parent only through explicit remapping (`internal -> external`) or, with `_autoremap`,
//    for every key not starting with '_';
//  - "@key" always names the root blackboard;
//  - once an entry has a declared (strong) type, writes of another type are converted when
//    safe (text parsed, numbers range-checked) or rejected (RuntimeError).
// Lookups return stable entry pointers; `structure_version()` changes whenever any entry of the
// tree is created or removed, so nodes may cache pointers and re-resolve only then.
// Not thread-safe: one tree is ticked by one thread (the Groot2 monitor locks the tree).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/core/bt/value.h"

namespace marionette::bt {

class Blackboard {
 public:
  struct Entry {
    Value value;
    TypeInfo info;
    uint64_t sequence_id = 0;  // incremented on every write
  };

  // A root blackboard, or the blackboard of a SubTree called from `parent`'s tree.
  static std::shared_ptr<Blackboard> Create(std::shared_ptr<Blackboard> parent = nullptr);

  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  // Finds the entry, following "@", remapping and autoremapping; nullptr when absent.
  Entry* GetEntry(std::string_view key);
  const Entry* GetEntry(std::string_view key) const;

  // Finds or creates the entry (following remapping); throws RuntimeError when an existing
  // strongly-typed entry has another strong type.
  Entry* CreateEntry(std::string_view key, const TypeInfo& info);

  // Writes a value (BehaviorTree.CPP's Blackboard::set). Throws RuntimeError on a type clash.
  template <typename T>
  void Set(std::string_view key, const T& value);

  // Reads and converts; error when absent, empty or not convertible.
  template <typename T>
  Expected<T> Get(std::string_view key) const;

  // Removes a local entry (no-op when absent).
  void Unset(std::string_view key);

  void AddSubtreeRemapping(std::string_view internal, std::string_view external);
  void EnableAutoRemapping(bool enable) { autoremapping_ = enable; }

  // Keys of the local entries, sorted.
  std::vector<std::string> Keys() const;
  const std::map<std::string, std::shared_ptr<Entry>, std::less<>>& entries() const { return storage_; }

  Blackboard* parent() const { return parent_.get(); }
  Blackboard* Root();
  const Blackboard* Root() const;

  uint64_t structure_version() const { return *version_; }

 private:
  explicit Blackboard(std::shared_ptr<Blackboard> parent);
  Entry* CreateEntryImpl(std::string_view key, const TypeInfo& info);
  // The non-template part of Set: `static_type` is typeid(T) (nullptr when T is Value).
  void SetImpl(std::string_view key, Value new_value, const std::type_info* static_type,
               TypeInfo (*make_info)(), bool is_text_type, bool is_arithmetic);

  std::map<std::string, std::shared_ptr<Entry>, std::less<>> storage_;
  std::shared_ptr<Blackboard> parent_;
  std::map<std::string, std::string, std::less<>> internal_to_external_;
  bool autoremapping_ = false;
  std::shared_ptr<uint64_t> version_;  // shared by the whole blackboard hierarchy
};

// True when a number can be stored in an entry of `target` type without loss
// (BehaviorTree.CPP's isCastingSafe).
bool IsCastingSafe(const std::type_info& target, const Value& number);

template <typename T>
void Blackboard::Set(std::string_view key, const T& value) {
  if constexpr (std::is_same_v<T, Value>) {
    SetImpl(key, value, nullptr, nullptr, false, false);
  } else if constexpr (std::is_convertible_v<T, std::string_view> && !std::is_same_v<T, std::string>) {
    Set(key, std::string(std::string_view(value)));
  } else {
    SetImpl(key, Value(value), &typeid(T), [] { return TypeInfo::Create<T>(); }, std::is_same_v<T, std::string>,
            std::is_arithmetic_v<T>);
  }
}

template <typename T>
Expected<T> Blackboard::Get(std::string_view key) const {
  const Entry* entry = GetEntry(key);
  if (entry == nullptr) return Expected<T>::Error("Blackboard::get() error. Missing key [" + std::string(key) + "]");
  if (entry->value.empty())
    return Expected<T>::Error("Blackboard::get() error. Entry [" + std::string(key) + "] hasn't been initialized, yet");
  return entry->value.TryCast<T>();
}

}  // namespace marionette::bt
