#include "marionette_fw/json_reader.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace marionette_fw {
namespace {

constexpr int kMaxDepth = 8;

struct Tokeniser {
  const char* s;
  std::size_t n, i = 0;
  JsonToken* tokens;
  int capacity, count = 0;

  void SkipSpace() {
    while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  int New(JsonType type, std::size_t start) {
    if (count >= capacity) return -1;
    tokens[count] = JsonToken{type, static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(start), 0, 0};
    return count++;
  }
  bool Literal(const char* word) {
    const std::size_t len = std::strlen(word);
    if (n - i < len || std::memcmp(s + i, word, len) != 0) return false;
    i += len;
    return true;
  }
  bool String(int* index) {
    ++i;  // the opening quote
    const std::size_t start = i;
    while (i < n && s[i] != '"') {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c < 0x20) return false;  // control characters must be escaped
      if (c == '\\') {
        if (++i >= n) return false;
        if (std::strchr("\"\\/bfnrt", s[i]) == nullptr || s[i] == '\0') return false;  // no \u here
      }
      ++i;
    }
    if (i >= n) return false;
    *index = New(JsonType::kString, start);
    if (*index < 0) return false;
    tokens[*index].end = static_cast<std::uint16_t>(i);
    ++i;  // the closing quote
    return true;
  }
  bool Number(int* index) {
    const std::size_t start = i;
    if (s[i] == '-') ++i;
    if (i >= n) return false;
    if (s[i] == '0') ++i;
    else if (s[i] >= '1' && s[i] <= '9') while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    else return false;
    if (i < n && s[i] == '.') {
      ++i;
      if (i >= n || s[i] < '0' || s[i] > '9') return false;
      while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
      ++i;
      if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
      if (i >= n || s[i] < '0' || s[i] > '9') return false;
      while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    }
    *index = New(JsonType::kNumber, start);
    if (*index < 0) return false;
    tokens[*index].end = static_cast<std::uint16_t>(i);
    return true;
  }
  bool Value(int depth, int* index) {
    SkipSpace();
    if (i >= n) return false;
    const char c = s[i];
    if (c == '"') return String(index);
    if (c == '-' || (c >= '0' && c <= '9')) return Number(index);
    if (c == 't' || c == 'f' || c == 'n') {
      const std::size_t start = i;
      const JsonType type = c == 't' ? JsonType::kTrue : c == 'f' ? JsonType::kFalse : JsonType::kNull;
      if (!Literal(c == 't' ? "true" : c == 'f' ? "false" : "null")) return false;
      *index = New(type, start);
      if (*index < 0) return false;
      tokens[*index].end = static_cast<std::uint16_t>(i);
      return true;
    }
    if (c != '{' && c != '[') return false;
    if (depth >= kMaxDepth) return false;  // containers nested deeper than 8
    const bool object = c == '{';
    *index = New(object ? JsonType::kObject : JsonType::kArray, i);
    if (*index < 0) return false;
    const int me = *index;
    ++i;
    SkipSpace();
    const char close = object ? '}' : ']';
    if (i < n && s[i] == close) {
      ++i;
    } else {
      for (;;) {
        int child = -1;
        if (object) {
          SkipSpace();
          if (i >= n || s[i] != '"' || !String(&child)) return false;
          SkipSpace();
          if (i >= n || s[i] != ':') return false;
          ++i;
          int value = -1;
          if (!Value(depth + 1, &value)) return false;
        } else if (!Value(depth + 1, &child)) {
          return false;
        }
        ++tokens[me].size;
        SkipSpace();
        if (i >= n) return false;
        if (s[i] == ',') { ++i; continue; }
        if (s[i] == close) { ++i; break; }
        return false;
      }
    }
    tokens[me].end = static_cast<std::uint16_t>(i);
    return true;
  }
};

}  // namespace

int TokeniseJson(const char* text, std::size_t length, JsonToken* tokens, int capacity) {
  if (text == nullptr || tokens == nullptr || capacity <= 0 || length > 65535) return -1;
  Tokeniser t{text, length, 0, tokens, capacity, 0};
  int root = -1;
  if (!t.Value(0, &root)) return -1;
  t.SkipSpace();
  if (t.i != length) return -1;
  // `next`: tokens are laid out depth first, so a token's subtree ends where the first later
  // token starting past its end begins.
  for (int k = t.count - 1; k >= 0; --k) {
    int next = k + 1;
    while (next < t.count && tokens[next].start < tokens[k].end &&
           !(tokens[k].type == JsonType::kString || tokens[k].type == JsonType::kNumber))
      next = tokens[next].next;
    tokens[k].next = static_cast<std::uint16_t>(next);
  }
  return t.count;
}

bool JsonStringEquals(const char* text, const JsonToken& token, const char* literal) {
  if (token.type != JsonType::kString) return false;
  const std::size_t len = std::strlen(literal);
  return static_cast<std::size_t>(token.end - token.start) == len && std::memcmp(text + token.start, literal, len) == 0;
}

bool JsonNumber(const char* text, const JsonToken& token, double* value) {
  if (token.type != JsonType::kNumber) return false;
  // strtod on a NUL-terminated copy (the text need not be terminated): correctly rounded, and
  // 0e400 is 0, 1e400 is infinity (then out of range for every field).
  char copy[64];
  const std::size_t n = static_cast<std::size_t>(token.end - token.start);
  if (n >= sizeof copy) {  // a number this long: only its magnitude's order matters to the fields
    *value = text[token.start] == '-' ? -HUGE_VAL : HUGE_VAL;
    return true;
  }
  std::memcpy(copy, text + token.start, n);
  copy[n] = '\0';
  *value = std::strtod(copy, nullptr);
  return true;
}

int JsonFind(const char* text, const JsonToken* tokens, int object, const char* key) {
  if (tokens[object].type != JsonType::kObject) return -1;
  int found = -1;
  int k = object + 1;
  for (int m = 0; m < tokens[object].size; ++m) {
    const int value = k + 1;
    if (JsonStringEquals(text, tokens[k], key)) {
      if (found >= 0) return -2;
      found = value;
    }
    k = tokens[value].next;
  }
  return found;
}

}  // namespace marionette_fw
