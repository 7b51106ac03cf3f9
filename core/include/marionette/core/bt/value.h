#pragma once
// Type-erased values held by blackboard entries and ports, with BehaviorTree.CPP's conversion
// rules (its `BT::Any`): integers are stored as int64 (uint64 only for uint64_t), floats as
// double, text as std::string; the declared C++ type is remembered. Conversions between numbers
// are checked (no silent truncation, only 0/1 become bool), text converts to numbers by parsing.
//
// Also: `Expected<T>` (a value or an error message), `StringConverter<T>` (text -> T for port
// literals such as "3", "true", "-0.1;0;0"; specialise it for your own types) and `TypeInfo`
// (a declared port/entry type with its converter).

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <limits>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "marionette/core/bt/status.h"

namespace marionette::bt {

// Declared type of an untyped port or of an entry created by a script (`x := 1`): any value
// may be stored; the first one fixes nothing.
struct AnyTypeAllowed {};

// A value or an error message (BehaviorTree.CPP's `Expected<T>` / `Result`).
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT: implicit, like std::optional
  static Expected Error(std::string message) {
    Expected e;
    e.error_ = std::move(message);
    return e;
  }
  bool has_value() const { return value_.has_value(); }
  explicit operator bool() const { return has_value(); }
  // Throws RuntimeError with the error message when empty.
  const T& value() const {
    if (!value_) throw RuntimeError(error_);
    return *value_;
  }
  const T& operator*() const { return value(); }
  const std::string& error() const { return error_; }

 private:
  Expected() = default;
  std::optional<T> value_;
  std::string error_;
};

// Success or an error message.
class [[nodiscard]] Result {
 public:
  Result() = default;
  static Result Error(std::string message) {
    Result r;
    r.ok_ = false;
    r.error_ = std::move(message);
    return r;
  }
  explicit operator bool() const { return ok_; }
  const std::string& error() const { return error_; }

 private:
  bool ok_ = true;
  std::string error_;
};

// Readable name of a C++ type ("int", "double", "std::string", "BT::NodeStatus", else the
// demangled name); used in error messages and in the TreeNodesModel that Groot2 reads.
std::string DemangledTypeName(const std::type_info& type);
template <typename T>
std::string TypeName() {
  return DemangledTypeName(typeid(T));
}

class Value {
 public:
  enum class Kind : uint8_t { kEmpty, kInt, kUInt, kDouble, kString, kObject };

  Value() = default;
  // Empty, but with a declared type (an entry created from a typed port before any write).
  explicit Value(const std::type_info& declared_type) : type_(&declared_type) {}
  explicit Value(double v) : kind_(Kind::kDouble), type_(&typeid(double)) { d_ = v; }
  explicit Value(float v) : kind_(Kind::kDouble), type_(&typeid(float)) { d_ = v; }
  explicit Value(uint64_t v) : kind_(Kind::kUInt), type_(&typeid(uint64_t)) { u_ = v; }
  explicit Value(const std::string& s) : kind_(Kind::kString), type_(&typeid(std::string)), s_(s) {}
  explicit Value(std::string&& s) : kind_(Kind::kString), type_(&typeid(std::string)), s_(std::move(s)) {}
  explicit Value(const char* s) : Value(std::string(s)) {}
  explicit Value(std::string_view s) : Value(std::string(s)) {}
  // bool, the other integers and enums: stored as int64, declared type kept.
  template <typename T, std::enable_if_t<(std::is_integral_v<T> || std::is_enum_v<T>) &&
                                             !std::is_same_v<T, uint64_t>,
                                         int> = 0>
  explicit Value(const T& v) : kind_(Kind::kInt), type_(&typeid(T)) {
    i_ = static_cast<int64_t>(v);
  }
  // Any other type, held by a shared immutable copy.
  template <typename T,
            std::enable_if_t<!std::is_arithmetic_v<T> && !std::is_enum_v<T> &&
                                 !std::is_same_v<T, std::string> && !std::is_same_v<T, Value> &&
                                 !std::is_same_v<T, std::string_view> && !std::is_array_v<T> &&
                                 !std::is_same_v<std::decay_t<T>, const char*>,
                             int> = 0>
  explicit Value(const T& v) : kind_(Kind::kObject), type_(&typeid(T)), obj_(std::make_shared<const T>(v)) {}

  bool empty() const { return kind_ == Kind::kEmpty; }
  Kind kind() const { return kind_; }
  bool IsNumber() const { return kind_ == Kind::kInt || kind_ == Kind::kUInt || kind_ == Kind::kDouble; }
  bool IsIntegral() const { return kind_ == Kind::kInt || kind_ == Kind::kUInt; }
  bool IsString() const { return kind_ == Kind::kString; }
  // The declared (original) C++ type.
  const std::type_info& type() const { return *type_; }
  template <typename T>
  bool IsType() const {
    return *type_ == typeid(T);
  }

  // Raw access; precondition: the matching kind.
  int64_t int_value() const { return i_; }
  uint64_t uint_value() const { return u_; }
  double double_value() const { return d_; }
  const std::string& string_value() const { return s_; }
  // The held object when it is exactly a T, else nullptr.
  template <typename T>
  const T* ObjectPtr() const {
    return kind_ == Kind::kObject && *type_ == typeid(T) ? static_cast<const T*>(obj_.get()) : nullptr;
  }

  // Converts with BehaviorTree.CPP's rules (`Any::tryCast`); an empty value is an error.
  template <typename T>
  Expected<T> TryCast() const;
  // Same, throwing RuntimeError.
  template <typename T>
  T Cast() const {
    Expected<T> r = TryCast<T>();
    if (!r) throw RuntimeError(r.error());
    return *r;
  }
  // Any number as double (precondition: IsNumber()).
  double NumberAsDouble() const {
    return kind_ == Kind::kDouble ? d_ : kind_ == Kind::kInt ? static_cast<double>(i_) : static_cast<double>(u_);
  }

  // Copies into `dst` keeping dst's stored kind and declared type (numbers are converted with
  // checks); an empty dst takes this value whole. Throws RuntimeError on a kind mismatch.
  void CopyInto(Value& dst) const;

  // Text form used by string conversion in scripts and ports: integers in decimal, doubles
  // as std::to_string ("3.500000"), text as is. Error for objects and empty values.
  Expected<std::string> ToText() const;

 private:
  Kind kind_ = Kind::kEmpty;
  const std::type_info* type_ = &typeid(std::nullptr_t);
  union {
    int64_t i_ = 0;
    uint64_t u_;
    double d_;
  };
  std::string s_;
  std::shared_ptr<const void> obj_;
};

namespace detail {

// Checked numeric conversion with BehaviorTree.CPP's rules (`convertNumber`).
template <typename Dst, typename Src>
Expected<Dst> ConvertNumber(Src v);

[[noreturn]] void ThrowConversionError(std::string_view text, const char* type_name);

}  // namespace detail

// Text -> T for port literals and string blackboard entries. Available for bool, the
// arithmetic types, std::string, NodeStatus, std::vector<double|int|bool|std::string> and
// fixed or dynamic Eigen vectors ("a;b;c"). Specialise for your own types:
//   template <> struct StringConverter<Pose> { static constexpr bool kAvailable = true;
//                                              static Pose Convert(std::string_view text); };
// Convert throws (any std::exception) on bad text.
template <typename T, typename Enable = void>
struct StringConverter {
  static constexpr bool kAvailable = false;
};

template <typename T>
T ConvertFromString(std::string_view text) {
  static_assert(StringConverter<T>::kAvailable, "no StringConverter<T> for this type: specialise it");
  return StringConverter<T>::Convert(text);
}

template <>
struct StringConverter<std::string> {
  static constexpr bool kAvailable = true;
  static std::string Convert(std::string_view text) { return std::string(text); }
};

template <>
struct StringConverter<bool> {
  static constexpr bool kAvailable = true;
  // "1"/"0", "true"/"false" (also "TRUE", "True", ...), like BehaviorTree.CPP.
  static bool Convert(std::string_view text);
};

template <>
struct StringConverter<NodeStatus> {
  static constexpr bool kAvailable = true;
  static NodeStatus Convert(std::string_view text);
};

// Integers: the leading number is parsed (as BehaviorTree.CPP's from_chars), then range-checked.
template <typename T>
struct StringConverter<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static constexpr bool kAvailable = true;
  static T Convert(std::string_view text) {
    if constexpr (std::is_same_v<T, uint64_t> || std::is_same_v<T, int64_t>) {
      T out{};
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
      (void)ptr;
      if (ec != std::errc()) detail::ThrowConversionError(text, "integer");
      return out;
    } else {
      int64_t wide = 0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), wide);
      (void)ptr;
      if (ec != std::errc()) detail::ThrowConversionError(text, "integer");
      if (wide < static_cast<int64_t>(std::numeric_limits<T>::lowest()) ||
          (wide > 0 && static_cast<uint64_t>(wide) > static_cast<uint64_t>(std::numeric_limits<T>::max())))
        throw RuntimeError("Value out of bound when converting [" + std::string(text) + "] to integer");
      return static_cast<T>(wide);
    }
  }
};

template <typename T>
struct StringConverter<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static constexpr bool kAvailable = true;
  static T Convert(std::string_view text) {
    T out{};
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    (void)ptr;
    if (ec != std::errc()) detail::ThrowConversionError(text, "double");
    return out;
  }
};

// Splits "a;b;c" (an empty string gives no parts).
std::vector<std::string_view> SplitString(std::string_view text, char delimiter);

template <typename T>
struct StringConverter<std::vector<T>, std::enable_if_t<StringConverter<T>::kAvailable>> {
  static constexpr bool kAvailable = true;
  static std::vector<T> Convert(std::string_view text) {
    std::vector<T> out;
    for (std::string_view part : SplitString(text, ';')) out.push_back(ConvertFromString<T>(part));
    return out;
  }
};

// Eigen vectors ("-0.1;0;0"); a fixed size must match the number of parts.
template <typename Scalar, int Rows>
struct StringConverter<Eigen::Matrix<Scalar, Rows, 1>> {
  static constexpr bool kAvailable = true;
  static Eigen::Matrix<Scalar, Rows, 1> Convert(std::string_view text) {
    const std::vector<std::string_view> parts = SplitString(text, ';');
    if (Rows != Eigen::Dynamic && static_cast<int>(parts.size()) != Rows)
      throw RuntimeError("Can't convert string [" + std::string(text) + "] to a vector of " +
                         std::to_string(Rows) + " numbers");
    Eigen::Matrix<Scalar, Rows, 1> out(static_cast<Eigen::Index>(parts.size()));
    for (std::size_t i = 0; i < parts.size(); ++i)
      out[static_cast<Eigen::Index>(i)] = ConvertFromString<Scalar>(parts[i]);
    return out;
  }
};

// Value -> text for default port values and exported models.
template <typename T>
std::string ToPortString(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return ToString(value);
  } else if constexpr (std::is_convertible_v<T, std::string_view>) {
    return std::string(std::string_view(value));
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<int64_t>(value));
  } else {
    static_assert(sizeof(T) == 0, "no text form for this default value type; pass a string");
  }
}

// A declared type with its text converter. Untyped (AnyTypeAllowed) has no converter.
struct TypeInfo {
  const std::type_info* type = &typeid(AnyTypeAllowed);
  std::string type_name;  // "" for AnyTypeAllowed
  std::function<Value(std::string_view)> converter;

  bool IsStronglyTyped() const { return *type != typeid(AnyTypeAllowed) && *type != typeid(Value); }
  // Value parsed from text, or empty when there is no converter. May throw on bad text.
  Value ParseString(std::string_view text) const { return converter ? converter(text) : Value(); }

  template <typename T>
  static TypeInfo Create() {
    TypeInfo info;
    info.type = &typeid(T);
    if constexpr (!std::is_same_v<T, AnyTypeAllowed> && !std::is_same_v<T, Value>) {
      info.type_name = TypeName<T>();
      if constexpr (StringConverter<T>::kAvailable) {
        info.converter = [](std::string_view text) { return Value(ConvertFromString<T>(text)); };
      }
    }
    return info;
  }
};

//------------------------------------------------------------------------------------------
// Implementation of the templates.

namespace detail {

template <typename Dst, typename Src>
Expected<Dst> ConvertNumber(Src v) {
  constexpr bool src_int = std::is_integral_v<Src>;
  constexpr bool dst_int = std::is_integral_v<Dst>;
  if constexpr (std::is_signed_v<Src> && !std::is_signed_v<Dst>) {
    if (v < 0) return Expected<Dst>::Error("Value is negative and can't be converted to unsigned");
  }
  if constexpr (std::is_same_v<Src, Dst> || (std::is_floating_point_v<Src> && std::is_same_v<Dst, bool>)) {
    return static_cast<Dst>(v);
  } else if constexpr (src_int && std::is_same_v<Dst, bool>) {
    if (v != 0 && v != 1) return Expected<Dst>::Error("Implicit casting to bool is not allowed");
    return static_cast<Dst>(v);
  } else if constexpr (src_int && dst_int) {
    if constexpr (sizeof(Src) == sizeof(Dst) && !std::is_signed_v<Src> && std::is_signed_v<Dst>) {
      if (v > static_cast<Src>(std::numeric_limits<Dst>::max()))
        return Expected<Dst>::Error("Value outside the max numerical limit.");
    } else if constexpr (sizeof(Src) > sizeof(Dst)) {
      if constexpr (std::is_signed_v<Src>) {
        if (v < static_cast<Src>(std::numeric_limits<Dst>::min()))
          return Expected<Dst>::Error("Value outside the lovest numerical limit.");
      }
      if (v > static_cast<Src>(std::numeric_limits<Dst>::max()))
        return Expected<Dst>::Error("Value outside the max numerical limit.");
    }
    return static_cast<Dst>(v);
  } else if constexpr (std::is_floating_point_v<Src> && std::is_floating_point_v<Dst>) {
    return static_cast<Dst>(v);
  } else if constexpr (src_int) {  // integer -> floating point: must be exact
    constexpr uint64_t kMaxExact = (uint64_t{1} << std::numeric_limits<double>::digits) - 1;
    const bool too_big = std::is_signed_v<Src> ? (static_cast<int64_t>(v) < 0 ? uint64_t(-static_cast<int64_t>(v))
                                                                              : uint64_t(v)) > kMaxExact
                                               : static_cast<uint64_t>(v) > kMaxExact;
    if (too_big)
      return Expected<Dst>::Error("Loss of precision when converting a large integer number to floating point:" +
                                  std::to_string(v));
    return static_cast<Dst>(v);
  } else {  // floating point -> integer: in range and integral
    constexpr bool max_rounds_up = std::numeric_limits<Dst>::digits > std::numeric_limits<Src>::digits;
    const Src max_limit = static_cast<Src>(std::numeric_limits<Dst>::max());
    const bool over = max_rounds_up ? (v >= max_limit) : (v > max_limit);
    if (over || v < static_cast<Src>(std::numeric_limits<Dst>::lowest()) || v != std::nearbyint(v))
      return Expected<Dst>::Error("Invalid floating point to integer conversion");
    return static_cast<Dst>(v);
  }
}

}  // namespace detail

template <typename T>
Expected<T> Value::TryCast() const {
  static_assert(!std::is_reference_v<T>);
  if constexpr (std::is_same_v<T, Value>) {
    return *this;
  } else {
    if (kind_ == Kind::kEmpty) return Expected<T>::Error("Any::cast failed because it is empty");
    if constexpr (std::is_same_v<T, int64_t>) {
      if (kind_ == Kind::kInt) return i_;
    } else if constexpr (std::is_same_v<T, uint64_t>) {
      if (kind_ == Kind::kUInt) return u_;
    } else if constexpr (std::is_same_v<T, double>) {
      if (kind_ == Kind::kDouble) return d_;
    }
    if constexpr (std::is_enum_v<T>) {
      if (IsNumber()) {
        Expected<int> as_int = kind_ == Kind::kInt    ? detail::ConvertNumber<int>(i_)
                               : kind_ == Kind::kUInt ? detail::ConvertNumber<int>(u_)
                                                      : detail::ConvertNumber<int>(d_);
        if (!as_int) return Expected<T>::Error(as_int.error());
        return static_cast<T>(*as_int);
      }
      if (IsString()) {
        int64_t out = 0;
        const auto [ptr, ec] = std::from_chars(s_.data(), s_.data() + s_.size(), out);
        (void)ptr;
        if (ec == std::errc()) return static_cast<T>(out);
      }
      return Expected<T>::Error("Any::cast failed to cast to enum type");
    } else if constexpr (std::is_same_v<T, std::string>) {
      Expected<std::string> text = ToText();
      if (!text) return Expected<T>::Error(text.error());
      return text;
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (IsString()) {
        if constexpr (!std::is_same_v<T, bool>) {
          T out{};
          const auto [ptr, ec] = std::from_chars(s_.data(), s_.data() + s_.size(), out);
          (void)ptr;
          if (ec == std::errc()) return out;
          return Expected<T>::Error("Any failed string to number conversion");
        }
      }
      if (kind_ == Kind::kInt) return detail::ConvertNumber<T>(i_);
      if (kind_ == Kind::kUInt) return detail::ConvertNumber<T>(u_);
      if (kind_ == Kind::kDouble) return detail::ConvertNumber<T>(d_);
      return Expected<T>::Error("[Any::convert]: no known safe conversion between [" + DemangledTypeName(type()) +
                                "] and [" + TypeName<T>() + "]");
    } else {
      if (const T* p = ObjectPtr<T>()) return *p;
      return Expected<T>::Error("[Any::convert]: no known safe conversion between [" + DemangledTypeName(type()) +
                                "] and [" + TypeName<T>() + "]");
    }
  }
}

}  // namespace marionette::bt
