// Card splitting and LS-DYNA number reading/writing.
#include "parser/fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace valsalva::deck {

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

int split_card(std::string_view line, const std::vector<std::uint8_t>& widths, std::vector<FieldText>& out,
               std::string_view* beyond) {
  out.clear();
  if (beyond) *beyond = {};
  if (line.find(',') != std::string_view::npos) {
    int count = 0;
    std::size_t pos = 0;
    while (true) {
      std::size_t comma = line.find(',', pos);
      std::string_view tok = line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
      if (static_cast<std::size_t>(count) < widths.size())
        out.push_back({tok, static_cast<int>(pos) + 1, static_cast<int>(pos + tok.size())});
      ++count;
      if (comma == std::string_view::npos) break;
      pos = comma + 1;
    }
    // A trailing comma does not add a value.
    if (!line.empty() && trim(line.substr(line.rfind(',') + 1)).empty() && count > 0) {
      // "1,2," has 3 tokens of which the last is empty: keep it only if it is inside the card.
      if (count > static_cast<int>(widths.size())) --count;
    }
    while (out.size() < widths.size()) out.push_back({{}, 0, 0});
    return count;
  }
  std::size_t pos = 0;
  for (std::uint8_t w : widths) {
    FieldText f;
    f.col_begin = static_cast<int>(pos) + 1;
    f.col_end = static_cast<int>(pos) + w;
    if (pos < line.size()) f.text = line.substr(pos, w);
    out.push_back(f);
    pos += w;
  }
  if (beyond && pos < line.size()) *beyond = line.substr(pos);
  return static_cast<int>(widths.size());
}

bool parse_real(std::string_view s, double& out, bool* out_of_range) {
  s = trim(s);
  if (s.empty()) return false;
  // Fast path: the usual forms.
  const char* b = s.data();
  const char* e = b + s.size();
  const char* start = (*b == '+') ? b + 1 : b;
  // from_chars also takes "inf" and "nan"; a deck field must start like a number.
  const char* first = (*start == '-') ? start + 1 : start;
  if (first == e || !((*first >= '0' && *first <= '9') || *first == '.')) return false;
  auto [p, ec] = std::from_chars(start, e, out);
  if (ec == std::errc() && p == e) return true;
  // Slow path: Fortran exponents (D, or a sign without a letter), "1." forms from_chars rejects.
  std::string buf;
  buf.reserve(s.size() + 2);
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) buf += s[i++];
  bool digits = false, dot = false;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (c >= '0' && c <= '9') {
      digits = true;
      buf += c;
    } else if (c == '.' && !dot) {
      dot = true;
      buf += c;
    } else {
      break;
    }
  }
  if (!digits) return false;
  if (i < s.size()) {
    char c = s[i];
    if (c == 'e' || c == 'E' || c == 'd' || c == 'D') ++i;
    else if (c != '+' && c != '-') return false;
    buf += 'e';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) buf += s[i++];
    bool exp_digits = false;
    for (; i < s.size(); ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      exp_digits = true;
      buf += s[i];
    }
    if (!exp_digits) return false;
  }
  const char* bb = buf.data();
  if (*bb == '+') ++bb;
  auto [p2, ec2] = std::from_chars(bb, buf.data() + buf.size(), out);
  if (ec2 == std::errc::result_out_of_range) {
    if (out_of_range) *out_of_range = p2 == buf.data() + buf.size();
    return false;
  }
  return ec2 == std::errc() && p2 == buf.data() + buf.size();
}

bool parse_int(std::string_view s, std::int64_t& out) {
  s = trim(s);
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  if (ec == std::errc() && p == e) return true;
  if (ec == std::errc::result_out_of_range) return false;
  double d;
  if (!parse_real(s, d)) return false;
  if (!(std::fabs(d) < 9.2e18) || d != std::floor(d)) return false;
  out = static_cast<std::int64_t>(d);
  return true;
}

namespace {
// Makes exponent notation compact: "1.5e-05" -> "1.5e-5", "1e+20" -> "1e20".
std::string compact_exponent(std::string s) {
  std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e);
  std::string ex = s.substr(e + 1);
  bool neg = !ex.empty() && ex[0] == '-';
  if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) ex.erase(0, 1);
  while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
  return mant + "e" + (neg ? "-" : "") + ex;
}
}  // namespace

std::string format_number(double v, int width, bool integer) {
  char buf[64];
  if (integer && std::fabs(v) < 9.2e18 && v == std::floor(v)) {
    int n = std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
    return n <= width ? std::string(buf, n) : std::string();
  }
  // Plain decimal notation when it fits (readable: "210000.", "0.5"), else the shortest exact
  // spelling ("2.1e5", ".5", "1.5e-7").
  {
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    if (ec == std::errc()) {
      std::string f(buf, p);
      if (f.find('.') == std::string::npos) f += '.';
      double back;
      if (static_cast<int>(f.size()) <= width && parse_real(f, back) && back == v) return f;
    }
  }
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, p);
  std::string best;
  auto consider = [&](std::string cand) {
    double back;
    if (!parse_real(cand, back) || back != v) return;
    if (best.empty() || cand.size() < best.size()) best = std::move(cand);
  };
  consider(s);
  consider(compact_exponent(s));
  if (s.find_first_of(".e") == std::string::npos) consider(s + ".");
  if (s.rfind("0.", 0) == 0) consider(s.substr(1));
  if (s.rfind("-0.", 0) == 0) consider("-" + s.substr(2));
  for (int prec = 0; prec <= 17; ++prec) {
    int n = std::snprintf(buf, sizeof buf, "%.*e", prec, v);
    std::string c = compact_exponent(std::string(buf, n));
    double back;
    if (parse_real(c, back) && back == v) {
      consider(c);
      break;
    }
  }
  return static_cast<int>(best.size()) <= width ? best : std::string();
}

}  // namespace valsalva::deck
