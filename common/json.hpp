// A small JSON value for machine-readable output (tables, summaries, reports).
// Keys keep their insertion order so that output is stable and diffable.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace regoseis::json {

class Value;
using Array = std::vector<Value>;
using Object = std::vector<std::pair<std::string, Value>>;

class Value {
 public:
  Value() : v_(nullptr) {}
  Value(std::nullptr_t) : v_(nullptr) {}
  Value(bool b) : v_(b) {}
  Value(double d) : v_(d) {}
  Value(int i) : v_(static_cast<std::int64_t>(i)) {}
  Value(long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(long long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(unsigned i) : v_(static_cast<std::int64_t>(i)) {}
  Value(unsigned long i) : v_(static_cast<std::int64_t>(i)) {}
  Value(const char* s) : v_(std::string(s)) {}
  Value(std::string s) : v_(std::move(s)) {}
  Value(Array a) : v_(std::make_shared<Array>(std::move(a))) {}
  Value(Object o) : v_(std::make_shared<Object>(std::move(o))) {}
  Value(const std::vector<double>& xs);

  static Value object() { return Value(Object{}); }
  static Value array() { return Value(Array{}); }

  /// Object access: inserts the key (at the end) if absent.
  Value& operator[](const std::string& key);
  /// Array append.
  void push_back(Value v);

  /// Serialises; indent < 0 gives one line. Non-finite numbers become null
  /// (JSON has no NaN), so a reader never chokes on our output.
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, std::shared_ptr<Array>,
               std::shared_ptr<Object>>
      v_;
};

/// JSON string escaping (quotes included).
std::string quote(const std::string& s);

}  // namespace regoseis::json
