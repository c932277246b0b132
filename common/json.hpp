#pragma once
// The JSON writer of --json output and reports, on nlohmann-json. Callers say what goes
// in, in order (keys keep the order written); the writer places the commas:
//
//   JsonWriter j;  j.begin_object(); j.key("link").value("tweezers_tip");
//   j.key("q").begin_array(); for (double x : q) j.value(x); j.end_array(); j.end_object();
//   std::puts(j.str().c_str());
//
// Doubles are written in the shortest form that reads back to the same double;
// non-finite numbers as null (JSON has no NaN). Strings that are not valid UTF-8 have
// each invalid byte replaced by U+FFFD, so the output is always valid JSON.
#include <cmath>  // (kept for the files that took these from here)
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tweezers::common {

class JsonWriter {
 public:
  JsonWriter();
  ~JsonWriter();
  JsonWriter(JsonWriter&&) noexcept;
  JsonWriter& operator=(JsonWriter&&) noexcept;

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();

  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b);
  JsonWriter& value(double d);
  JsonWriter& value(float f) { return value(static_cast<double>(f)); }
  JsonWriter& value(long long i);
  JsonWriter& value(unsigned long long i);
  JsonWriter& value(int i) { return value(static_cast<long long>(i)); }
  JsonWriter& value(unsigned i) { return value(static_cast<unsigned long long>(i)); }
  JsonWriter& value(long i) { return value(static_cast<long long>(i)); }
  JsonWriter& value(unsigned long i) { return value(static_cast<unsigned long long>(i)); }
  JsonWriter& null();
  // Inserts already-serialised JSON (e.g. a nested object built by another writer);
  // throws std::invalid_argument if it is not JSON.
  JsonWriter& raw(std::string_view json);
  template <class Range>
  JsonWriter& array(const Range& values) {
    begin_array();
    for (const auto& v : values) value(v);
    return end_array();
  }

  // The document so far, compact (a container still open shows what it holds so far).
  const std::string& str() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tweezers::common
