// A minimal JSON writer for the CLI's machine-readable output (objects, arrays, numbers, strings).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "core/json.hpp"

namespace valsalva::app {

class Json {
 public:
  Json& begin_object() { sep(); out_ += '{'; first_ = true; return *this; }
  Json& end_object() { out_ += '}'; first_ = false; return *this; }
  Json& begin_array() { sep(); out_ += '['; first_ = true; return *this; }
  Json& end_array() { out_ += ']'; first_ = false; return *this; }
  Json& key(std::string_view k) {
    sep();
    str(k);
    out_ += ':';
    first_ = true;  // the value follows without a comma
    return *this;
  }
  Json& value(std::string_view s) { sep(); str(s); return *this; }
  Json& value(const char* s) { return value(std::string_view(s)); }
  Json& value(double v) {
    sep();
    if (!std::isfinite(v)) { out_ += "null"; return *this; }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ += buf;
    return *this;
  }
  Json& value(long long v) { sep(); out_ += std::to_string(v); return *this; }
  Json& value(int v) { return value(static_cast<long long>(v)); }
  Json& value(std::size_t v) { return value(static_cast<long long>(v)); }
  Json& value(bool v) { sep(); out_ += v ? "true" : "false"; return *this; }
  Json& null() { sep(); out_ += "null"; return *this; }
  template <class T>
  Json& kv(std::string_view k, T v) { key(k); return value(v); }
  const std::string& str() const { return out_; }

 private:
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  // Non-ASCII bytes (e.g. Latin-1 titles) as \u00XX so the output is always valid JSON.
  void str(std::string_view s) { core::append_json_string(out_, s, /*ascii_only=*/true); }
  std::string out_;
  bool first_ = true;
};

}  // namespace valsalva::app
