// valsalva.csv and valsalva.json: the data files of a study (run histories, metrics, study tables), as
// tables of columns and plain Lua values. Numbers are written so that they read back exactly.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "app/lua_internal.hpp"
#include "core/json.hpp"

namespace valsalva::lua {

namespace {

const char* const kObjectMeta = "valsalva.json.object";

/// Shortest "%.Ng" text that reads back to exactly v.
std::string real_text(double v) {
  char buf[40];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// A Lua number as text (integers without a decimal point); empty for NaN / infinity.
std::string number_text(lua_State* L, int i) {
  if (lua_isinteger(L, i)) return std::to_string(lua_tointeger(L, i));
  const double v = lua_tonumber(L, i);
  if (!std::isfinite(v)) return {};
  return real_text(v);
}

// ----- JSON encode --------------------------------------------------------------------------------
using core::append_json_string;  // UTF-8 passes through

/// Length n if the table's keys are exactly 1..n (n >= 0), else -1.
lua_Integer array_length(lua_State* L, int t) {
  lua_Integer count = 0, max = 0;
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1) {
      lua_pop(L, 1);
      return -1;
    }
    max = std::max(max, lua_tointeger(L, -1));
    ++count;
  }
  return count == max ? count : -1;
}

bool is_object_marked(lua_State* L, int t) {
  if (!lua_getmetatable(L, t)) return false;
  luaL_getmetatable(L, kObjectMeta);
  const bool yes = lua_rawequal(L, -1, -2);
  lua_pop(L, 2);
  return yes;
}

void encode(lua_State* L, int i, int indent, int depth, std::string& out) {
  i = lua_absindex(L, i);
  if (depth > 100) throw Error("json.encode: tables nested too deep (a cycle?)");
  auto newline = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  switch (lua_type(L, i)) {
    case LUA_TNIL: out += "null"; return;
    case LUA_TBOOLEAN: out += lua_toboolean(L, i) ? "true" : "false"; return;
    case LUA_TNUMBER: {
      const std::string t = number_text(L, i);
      out += t.empty() ? "null" : t;
      return;
    }
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(L, i, &n);
      append_json_string(out, std::string_view(s, n));
      return;
    }
    case LUA_TLIGHTUSERDATA:
      if (lua_touserdata(L, i) == nullptr) {  // valsalva.json.null
        out += "null";
        return;
      }
      break;
    case LUA_TTABLE: {
      const lua_Integer n = is_object_marked(L, i) ? -1 : array_length(L, i);
      if (n == 0 && is_object_marked(L, i)) {
        out += "{}";
        return;
      }
      if (n >= 0) {
        out += '[';
        for (lua_Integer k = 1; k <= n; ++k) {
          if (k > 1) out += ',';
          newline(depth + 1);
          lua_rawgeti(L, i, k);
          encode(L, -1, indent, depth + 1, out);
          lua_pop(L, 1);
        }
        if (n > 0) newline(depth);
        out += ']';
        return;
      }
      // Objects with sorted keys, so that the same table always gives the same text.
      std::vector<std::string> keys;
      lua_pushnil(L);
      while (lua_next(L, i)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) {
          keys.emplace_back(lua_tostring(L, -1));
        } else if (lua_isinteger(L, -1)) {
          keys.push_back(std::to_string(lua_tointeger(L, -1)));
        } else {
          const std::string tn = luaL_typename(L, -1);
          lua_pop(L, 1);
          throw Error(fmt::format("json.encode: a table key is a {} (keys must be strings or integers)", tn));
        }
      }
      std::sort(keys.begin(), keys.end());
      out += '{';
      bool first = true;
      for (const auto& k : keys) {
        lua_pushlstring(L, k.data(), k.size());
        lua_rawget(L, i);
        if (lua_isnil(L, -1)) {  // an integer key written as text
          lua_pop(L, 1);
          lua_Integer ik = 0;
          std::from_chars(k.data(), k.data() + k.size(), ik);
          lua_rawgeti(L, i, ik);
        }
        if (!first) out += ',';
        first = false;
        newline(depth + 1);
        append_json_string(out, k);
        out += indent > 0 ? ": " : ":";
        encode(L, -1, indent, depth + 1, out);
        lua_pop(L, 1);
      }
      if (!keys.empty()) newline(depth);
      out += '}';
      return;
    }
    default: break;
  }
  throw Error(fmt::format("json.encode: cannot encode a {}", luaL_typename(L, i)));
}

// ----- JSON decode --------------------------------------------------------------------------------
class Decoder {
 public:
  Decoder(lua_State* L, std::string_view s, const std::string& source) : L_(L), s_(s), source_(source) {}

  void run() {
    value(0);
    skip();
    if (p_ != s_.size()) fail("text after the value");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1, col = 1;
    for (std::size_t k = 0; k < p_ && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw Error(fmt::format("{}: json: {} at line {} column {}", source_, what, line, col));
  }
  void skip() {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\t' || s_[p_] == '\n' || s_[p_] == '\r')) ++p_;
  }
  bool literal(std::string_view w) {
    if (s_.substr(p_, w.size()) != w) return false;
    p_ += w.size();
    return true;
  }
  void value(int depth) {
    if (depth > 200) fail("nesting too deep");
    luaL_checkstack(L_, 4, "json");
    skip();
    if (p_ >= s_.size()) fail("unexpected end");
    const char c = s_[p_];
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return string();
    if (literal("true")) return lua_pushboolean(L_, 1);
    if (literal("false")) return lua_pushboolean(L_, 0);
    if (literal("null")) return lua_pushnil(L_);
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    fail(fmt::format("unexpected '{}'", c));
  }
  void number() {
    const std::size_t b = p_;
    bool real = false;
    if (s_[p_] == '-') ++p_;
    while (p_ < s_.size()) {
      const char c = s_[p_];
      if (c >= '0' && c <= '9') {
        ++p_;
      } else if (c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-') {
        real = true;
        ++p_;
      } else {
        break;
      }
    }
    const std::string t(s_.substr(b, p_ - b));
    if (!real) {
      lua_Integer v = 0;
      auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec == std::errc() && r.ptr == t.data() + t.size()) return lua_pushinteger(L_, v);
    }
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || t == "-") {
      p_ = b;
      fail("malformed number");
    }
    lua_pushnumber(L_, v);
  }
  unsigned hex4() {
    if (p_ + 4 > s_.size()) fail("short \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = s_[p_++];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= c - '0';
      else if (c >= 'a' && c <= 'f') v |= c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') v |= c - 'A' + 10;
      else fail("bad \\u escape");
    }
    return v;
  }
  void string() {
    std::string out;
    parse_string(out);
    lua_pushlstring(L_, out.data(), out.size());
  }
  void parse_string(std::string& out) {
    ++p_;  // opening quote
    while (true) {
      if (p_ >= s_.size()) fail("unterminated string");
      const char c = s_[p_++];
      if (c == '"') return;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (p_ >= s_.size()) fail("unterminated string");
      const char e = s_[p_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && s_.substr(p_, 2) == "\\u") {
            p_ += 2;
            const unsigned lo = hex4();
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(out, cp);
          break;
        }
        default: fail(fmt::format("bad escape \\{}", e));
      }
    }
  }
  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  void array(int depth) {
    ++p_;
    lua_newtable(L_);
    skip();
    if (p_ < s_.size() && s_[p_] == ']') {
      ++p_;
      return;
    }
    for (lua_Integer k = 1;; ++k) {
      value(depth + 1);
      lua_rawseti(L_, -2, k);  // null leaves a hole
      skip();
      if (p_ < s_.size() && s_[p_] == ',') {
        ++p_;
        continue;
      }
      if (p_ < s_.size() && s_[p_] == ']') {
        ++p_;
        return;
      }
      fail("expected ',' or ']'");
    }
  }
  void object(int depth) {
    ++p_;
    lua_newtable(L_);
    skip();
    if (p_ < s_.size() && s_[p_] == '}') {
      ++p_;
      return;
    }
    while (true) {
      skip();
      if (p_ >= s_.size() || s_[p_] != '"') fail("expected a key");
      std::string key;
      parse_string(key);
      skip();
      if (p_ >= s_.size() || s_[p_] != ':') fail("expected ':'");
      ++p_;
      lua_pushlstring(L_, key.data(), key.size());
      value(depth + 1);
      lua_rawset(L_, -3);
      skip();
      if (p_ < s_.size() && s_[p_] == ',') {
        ++p_;
        continue;
      }
      if (p_ < s_.size() && s_[p_] == '}') {
        ++p_;
        return;
      }
      fail("expected ',' or '}'");
    }
  }

  lua_State* L_;
  std::string_view s_;
  std::string source_;
  std::size_t p_ = 0;
};

int indent_option(lua_State* L, int t, int def) {
  check_keys(L, t, "json", {"indent"});
  if (auto v = opt_number(L, t, "indent")) return static_cast<int>(*v);
  return def;
}

int l_json_encode(lua_State* L) {
  const int indent = indent_option(L, 2, 0);
  const std::string s = json_encode(L, 1, indent);
  lua_pushlstring(L, s.data(), s.size());
  return 1;
}

int l_json_decode(lua_State* L) {
  const std::string s = arg_string(L, 1, "json.decode text");
  json_decode(L, s, "json.decode");
  return 1;
}

int l_json_write(lua_State* L) {
  const std::string path = arg_string(L, 1, "json.write path");
  const int indent = indent_option(L, 3, 2);
  write_file(path, json_encode(L, 2, indent) + "\n");
  lua_pushstring(L, path.c_str());
  return 1;
}

int l_json_read(lua_State* L) {
  const std::string path = arg_string(L, 1, "json.read path");
  json_decode(L, read_file(path), path);
  return 1;
}

/// valsalva.json.object([t]): marks a table to encode as an object even when empty or array-like.
int l_json_object(lua_State* L) {
  if (lua_isnoneornil(L, 1)) lua_newtable(L);
  if (lua_type(L, 1) != LUA_TTABLE) throw Error("json.object: expected a table");
  lua_settop(L, 1);
  luaL_setmetatable(L, kObjectMeta);
  return 1;
}

// ----- CSV ----------------------------------------------------------------------------------------
std::string csv_cell(lua_State* L, int i) {
  switch (lua_type(L, i)) {
    case LUA_TNIL: return {};
    case LUA_TNUMBER: return number_text(L, i);
    case LUA_TBOOLEAN: return lua_toboolean(L, i) ? "true" : "false";
    case LUA_TSTRING: {
      std::string s = lua_tostring(L, i);
      if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
      std::string q = "\"";
      for (char c : s) {
        if (c == '"') q += '"';
        q += c;
      }
      return q + '"';
    }
    default: throw Error(fmt::format("csv.write: cannot write a {}", luaL_typename(L, i)));
  }
}

/// csv.write(path, columns [, order]): columns = {name = {v1, v2, ...}}; order lists the names (default:
/// every column, sorted by name). Shorter columns leave empty cells.
int l_csv_write(lua_State* L) {
  const std::string path = arg_string(L, 1, "csv.write path");
  if (lua_type(L, 2) != LUA_TTABLE) throw Error("csv.write: expected a table of columns {name = {values}}");
  std::vector<std::string> names;
  if (lua_type(L, 3) == LUA_TTABLE) {
    for (lua_Integer k = 1; k <= static_cast<lua_Integer>(lua_rawlen(L, 3)); ++k) {
      lua_rawgeti(L, 3, k);
      names.push_back(arg_string(L, -1, "csv.write column name"));
      lua_pop(L, 1);
    }
  } else if (!lua_isnoneornil(L, 3)) {
    throw Error("csv.write: order must be a list of column names");
  } else {
    lua_pushnil(L);
    while (lua_next(L, 2)) {
      lua_pop(L, 1);
      names.push_back(arg_string(L, -1, "csv.write column name"));
    }
    std::sort(names.begin(), names.end());
  }
  std::size_t rows = 0;
  for (const auto& n : names) {
    lua_getfield(L, 2, n.c_str());
    if (lua_type(L, -1) != LUA_TTABLE) {
      std::vector<std::string> have;
      lua_pushnil(L);
      while (lua_next(L, 2)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) have.emplace_back(lua_tostring(L, -1));
      }
      lua_pop(L, 1);
      std::sort(have.begin(), have.end());
      throw Error(fmt::format("csv.write: no column '{}'; columns: {}", n, join(have, ", ")));
    }
    rows = std::max(rows, static_cast<std::size_t>(lua_rawlen(L, -1)));
    lua_pop(L, 1);
  }
  std::string out;
  for (std::size_t c = 0; c < names.size(); ++c) {
    lua_pushstring(L, names[c].c_str());
    if (c) out += ',';
    out += csv_cell(L, -1);
    lua_pop(L, 1);
  }
  out += '\n';
  for (const auto& n : names) lua_getfield(L, 2, n.c_str());
  const int base = lua_gettop(L) - static_cast<int>(names.size());
  for (std::size_t r = 1; r <= rows; ++r) {
    for (std::size_t c = 0; c < names.size(); ++c) {
      lua_rawgeti(L, base + 1 + static_cast<int>(c), static_cast<lua_Integer>(r));
      if (c) out += ',';
      out += csv_cell(L, -1);
      lua_pop(L, 1);
    }
    out += '\n';
  }
  lua_settop(L, base);
  write_file(path, out);
  lua_pushstring(L, path.c_str());
  return 1;
}

/// Splits CSV text into rows of cells (RFC 4180 quoting).
std::vector<std::vector<std::string>> csv_rows(const std::string& text, const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !cell.empty()) {
        row.push_back(std::move(cell));
        rows.push_back(std::move(row));
      }
      row.clear();
      cell.clear();
      any = false;
      ++line;
    } else {
      cell += c;
    }
  }
  if (quoted) throw Error(fmt::format("{}:{}: unterminated quoted cell", path, line));
  if (any || !cell.empty()) {
    row.push_back(std::move(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

void push_cell(lua_State* L, const std::string& raw) {
  std::string_view s = raw;
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return lua_pushnil(L);
  lua_Integer iv = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), iv);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return lua_pushinteger(L, iv);
  const std::string t(s);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() + t.size() && t.find_first_not_of("0123456789+-.eE") == std::string::npos)
    return lua_pushnumber(L, v);
  lua_pushlstring(L, raw.data(), raw.size());
}

int l_csv_read(lua_State* L) {
  csv_read(L, arg_string(L, 1, "csv.read path"));
  return 2;
}

}  // namespace

std::string json_encode(lua_State* L, int i, int indent) {
  std::string out;
  encode(L, i, indent, 0, out);
  return out;
}

void json_decode(lua_State* L, std::string_view text, const std::string& source) {
  const int top = lua_gettop(L);
  try {
    Decoder(L, text, source).run();
  } catch (...) {
    lua_settop(L, top);
    throw;
  }
}

void csv_read(lua_State* L, const std::string& path) {
  const auto rows = csv_rows(read_file(path), path);
  if (rows.empty()) throw Error(fmt::format("{}: empty CSV file (no header)", path));
  const auto& head = rows.front();
  lua_newtable(L);
  const int cols = lua_gettop(L);
  for (std::size_t c = 0; c < head.size(); ++c) {
    lua_createtable(L, static_cast<int>(rows.size() - 1), 0);
    for (std::size_t r = 1; r < rows.size(); ++r) {
      if (c >= rows[r].size()) continue;
      push_cell(L, rows[r][c]);
      lua_rawseti(L, -2, static_cast<lua_Integer>(r));
    }
    lua_setfield(L, cols, head[c].c_str());
  }
  lua_createtable(L, static_cast<int>(head.size()), 0);
  for (std::size_t c = 0; c < head.size(); ++c) {
    lua_pushstring(L, head[c].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(c + 1));
  }
}

void open_data(lua_State* L) {
  luaL_newmetatable(L, kObjectMeta);
  lua_pop(L, 1);
  lua_newtable(L);
  const luaL_Reg json[] = {{"encode", guarded<l_json_encode>}, {"decode", guarded<l_json_decode>},
                           {"write", guarded<l_json_write>},   {"read", guarded<l_json_read>},
                           {"object", guarded<l_json_object>}, {nullptr, nullptr}};
  luaL_setfuncs(L, json, 0);
  lua_pushlightuserdata(L, nullptr);
  lua_setfield(L, -2, "null");
  lua_setfield(L, -2, "json");
  lua_newtable(L);
  const luaL_Reg csv[] = {{"write", guarded<l_csv_write>}, {"read", guarded<l_csv_read>}, {nullptr, nullptr}};
  luaL_setfuncs(L, csv, 0);
  lua_setfield(L, -2, "csv");
}

}  // namespace valsalva::lua
