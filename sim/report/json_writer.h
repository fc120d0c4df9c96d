// A small JSON writer for the result records (no dependency beyond the standard library).
#pragma once

#include <string>
#include <vector>

namespace hexbench::sim {

/// Builds one JSON value. Objects and arrays are opened and closed explicitly; keys are given
/// before every value inside an object. Non-finite numbers are written as null.
class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(double number);
  JsonWriter& value(int number);
  JsonWriter& value(bool flag);
  JsonWriter& null();
  /// key(name).value(v) in one call.
  template <typename T>
  JsonWriter& field(const std::string& name, const T& v) {
    key(name);
    return value(v);
  }
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

/// `text` as a JSON string literal with quotes and escapes.
std::string jsonQuote(const std::string& text);

}  // namespace hexbench::sim
