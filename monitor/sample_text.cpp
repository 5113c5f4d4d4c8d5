#include "monitor/sample_text.h"

#include <charconv>

namespace rovsim {

namespace {

template <typename T>
void append_number(std::string& text, T v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  text.append(buffer, result.ptr);
}

}  // namespace

void SampleText::start(const char* name) {
  text_ += name;
  text_ += ": ";
}

void SampleText::put(double v) {
  append_number(text_, v);
}
void SampleText::put(std::int64_t v) {
  append_number(text_, v);
}
void SampleText::put(std::uint64_t v) {
  append_number(text_, v);
}

void SampleText::put(const std::string& v) {
  text_ += '"';
  for (char c : v) {
    if (c == '"' || c == '\\') text_ += '\\';
    text_ += c;
  }
  text_ += '"';
}

void SampleText::put_enumerator(int value, std::initializer_list<const char*> names) {
  if (value >= 0 && static_cast<std::size_t>(value) < names.size()) {
    text_ += names.begin()[value];
  } else {
    text_ += "UNKNOWN(" + std::to_string(value) + ")";
  }
}

SampleText& SampleText::enumerator(const char* name, int value,
                                   std::initializer_list<const char*> names) {
  start(name);
  put_enumerator(value, names);
  text_ += '\n';
  return *this;
}

}  // namespace rovsim
