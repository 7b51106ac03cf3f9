#pragma once
// A strict, allocation-free JSON reader for one datagram (RFC 8259 subset that the haptics
// protocol needs: objects, arrays, strings without escapes beyond \" \\ \/ \b \f \n \r \t,
// numbers, true, false, null). It tokenises into a caller-sized token array, jsmn-style; the
// protocol parsers walk the tokens. Written by hand because the board has no heap to spare and
// no JSON library for it is packaged in Debian.

#include <cstddef>
#include <cstdint>

namespace marionette_fw {

enum class JsonType : std::uint8_t { kObject, kArray, kString, kNumber, kTrue, kFalse, kNull };

struct JsonToken {
  JsonType type = JsonType::kNull;
  std::uint16_t start = 0, end = 0;  // [start, end) in the text (strings: without the quotes)
  std::uint16_t size = 0;            // children: members of an object (key + value = 1), items of an array
  std::uint16_t next = 0;            // index of the token after this one and all it contains
};

// Tokenises `text[0, length)`; returns the number of tokens (the root first) or -1 when the text
// is not one well-formed JSON value (trailing bytes, containers nested deeper than 8, more than
// `capacity` tokens or texts over 65535 bytes count as malformed).
int TokeniseJson(const char* text, std::size_t length, JsonToken* tokens, int capacity);

// Helpers over a tokenised text.
bool JsonStringEquals(const char* text, const JsonToken& token, const char* literal);
// The number's value; false for a non-number token.
bool JsonNumber(const char* text, const JsonToken& token, double* value);
// Index of the value of `key` in the object at `object` (-1: absent; -2: the key appears twice).
int JsonFind(const char* text, const JsonToken* tokens, int object, const char* key);

}  // namespace marionette_fw
