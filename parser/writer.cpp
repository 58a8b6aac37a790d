// The deck writer: every keyword written from its declaration, losslessly (a block whose values do
// not fit the standard widths is written in long format with the '+' suffix).
#include "parser/writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "core/file.hpp"
#include "parser/fields.hpp"

namespace valsalva::deck {

namespace {

using Format = WriteOptions::Format;

/// Renders cards of one keyword block; `overflow` is set when a value does not fit its width.
class CardWriter {
 public:
  CardWriter(Format f, bool long_block) : free_(f == Format::Free), long_(long_block || f == Format::Long) {}

  bool overflow = false;

  int width(const FieldSpec& f) const {
    if (!long_) return f.width;
    return std::max<int>(f.width, 20);
  }

  /// One card: `vals[i]` is the text of field i, empty for blank.
  std::string card(const std::vector<FieldSpec>& fields, const std::vector<std::string>& vals) {
    std::string line;
    if (free_) {
      std::size_t last = 0;
      for (std::size_t i = 0; i < vals.size(); ++i)
        if (!vals[i].empty()) last = i + 1;
      last = std::max<std::size_t>(last, 2);  // always a comma, so the card reads as free format
      last = std::min(last, std::max<std::size_t>(fields.size(), 1));
      for (std::size_t i = 0; i < last; ++i) {
        if (i) line += ',';
        if (i < vals.size()) {
          if (static_cast<int>(vals[i].size()) > width(fields[i])) overflow = true;
          line += vals[i];
        }
      }
      if (last == 1) line += ',';
      return line;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const int w = width(fields[i]);
      const std::string& v = i < vals.size() ? vals[i] : std::string();
      if (static_cast<int>(v.size()) > w) overflow = true;
      if (fields[i].type == FieldType::Text)
        line += fmt::format("{:<{}}", v.substr(0, w), w);
      else
        line += fmt::format("{:>{}}", v, w);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line;
  }

  /// Text of a number for a field; marks overflow if it cannot be written exactly.
  std::string number(double v, const FieldSpec& f) {
    const int w = width(f);
    std::string s = format_number(v, w, f.type == FieldType::Int);
    if (!s.empty()) return s;
    overflow = true;
    // Lossy fallback for values that fit no width (only reached in long format).
    for (int prec = 16; prec >= 1; --prec) {
      s = fmt::format("{:.{}e}", v, prec);
      if (static_cast<int>(s.size()) <= w) return s;
    }
    return fmt::format("{}", v);
  }

  bool is_long() const { return long_; }

 private:
  bool free_;
  bool long_;
};

struct Out {
  std::ostream& os;
  const WriteOptions& opt;
  const Deck& deck;

  /// Writes one block: renders it in the deck's format, then in long format if a value did not fit.
  template <class Render>
  void block(const std::string& keyword, Render render) {
    const bool deck_long = opt.format == Format::Long;
    std::vector<std::string> lines;
    CardWriter cw(opt.format, false);
    render(cw, lines);
    std::string suffix;
    if (cw.overflow && !deck_long) {
      lines.clear();
      CardWriter lw(opt.format, true);
      render(lw, lines);
      suffix = "+";
    }
    os << keyword << suffix << '\n';
    for (const auto& l : lines) os << l << '\n';
  }
};

std::string param_text(const ParamUse& p) { return (p.negate ? "-&" : "&") + p.name; }

/// Field texts of one card of a record.
std::vector<std::string> record_card(CardWriter& cw, const Record& r, const CardSpec& cs, int offset,
                                     bool keep_params) {
  std::vector<std::string> vals(cs.fields.size());
  for (std::size_t k = 0; k < cs.fields.size(); ++k) {
    const int i = offset + static_cast<int>(k);
    const FieldSpec& f = cs.fields[k];
    const ParamUse* pu = nullptr;
    if (keep_params)
      for (const auto& p : r.params)
        if (p.field == i) pu = &p;
    if (pu) {
      vals[k] = param_text(*pu);
      continue;
    }
    if (!r.given[i]) continue;
    if (f.type == FieldType::Text) {
      for (const auto& [idx, t] : r.texts)
        if (idx == i) vals[k] = t;
      continue;
    }
    vals[k] = cw.number(r.values[i], f);
  }
  return vals;
}

void render_record(CardWriter& cw, const Record& r, std::vector<std::string>& lines, bool keep_params) {
  const KeywordSpec& spec = *r.spec;
  static const std::vector<FieldSpec> id_card = {FieldSpec{"ID", 10, FieldType::Int, 0, Unit::Id, {}},
                                                 FieldSpec{"HEADING", 70, FieldType::Text, 0, Unit::Text, {}}};
  if (r.options & kOptTitle) lines.push_back(r.title);
  if (r.options & kOptId)
    lines.push_back(cw.card(id_card, {r.option_id ? cw.number(static_cast<double>(r.option_id), id_card[0])
                                                  : std::string(),
                                      r.title}));
  if (r.options & kOptMpp) lines.emplace_back();
  int offset = 0;
  int last_present = -1;
  for (std::size_t c = 0; c < spec.cards.size(); ++c)
    if (r.has_card(static_cast<int>(c))) last_present = static_cast<int>(c);
  for (std::size_t c = 0; c < spec.cards.size(); ++c) {
    const CardSpec& cs = spec.cards[c];
    const int nf = static_cast<int>(cs.fields.size());
    const bool write = cs.presence == CardSpec::Presence::Required ||
                       (cs.presence == CardSpec::Presence::Conditional && cs.when(r)) ||
                       (cs.presence == CardSpec::Presence::Optional && static_cast<int>(c) <= last_present);
    if (write) lines.push_back(cw.card(cs.fields, record_card(cw, r, cs, offset, keep_params)));
    offset += nf;
  }
  for (const auto& e : r.list) {
    std::vector<std::string> vals(spec.list_card.size());
    for (std::size_t k = 0; k < e.size() && k < vals.size(); ++k)
      if (spec.list_card[k].type != FieldType::Text && (e[k] != 0 || k == 0)) vals[k] = cw.number(e[k], spec.list_card[k]);
    lines.push_back(cw.card(spec.list_card, vals));
  }
}

FieldSpec fi(std::string_view name, std::uint8_t w) { return {name, w, FieldType::Int, 0, Unit::Id, {}}; }
FieldSpec fr(std::string_view name, std::uint8_t w) { return {name, w, FieldType::Real, 0, Unit::None, {}}; }
FieldSpec ft(std::string_view name, std::uint8_t w) { return {name, w, FieldType::Text, 0, Unit::Text, {}}; }

void write_nodes(Out& o) {
  const Nodes& n = o.deck.nodes;
  if (!n.size()) return;
  static const std::vector<FieldSpec> f = {fi("NID", 8), fr("X", 16), fr("Y", 16), fr("Z", 16), fi("TC", 8), fi("RC", 8)};
  o.block("*NODE", [&](CardWriter& cw, std::vector<std::string>& lines) {
    lines.reserve(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::vector<std::string> v = {cw.number(static_cast<double>(n.id[i]), f[0]), cw.number(n.x[i][0], f[1]),
                                    cw.number(n.x[i][1], f[2]), cw.number(n.x[i][2], f[3]),
                                    n.tc[i] ? cw.number(n.tc[i], f[4]) : std::string(),
                                    n.rc[i] ? cw.number(n.rc[i], f[5]) : std::string()};
      lines.push_back(cw.card(f, v));
    }
  });
}

std::vector<FieldSpec> element_fields(int nodes) {
  static const char* names[] = {"EID", "PID", "N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10"};
  std::vector<FieldSpec> f;
  for (int k = 0; k < 2 + nodes; ++k) f.push_back(fi(names[k], 8));
  return f;
}

std::string id_text(CardWriter& cw, Id v, const FieldSpec& f) {
  return v ? cw.number(static_cast<double>(v), f) : std::string();
}

void write_solids(Out& o) {
  const Solids& s = o.deck.solids;
  if (!s.size()) return;
  std::vector<int> ortho(s.size(), -1), extra(s.size(), -1);
  for (std::size_t k = 0; k < s.ortho.size(); ++k) ortho[s.ortho[k].first] = static_cast<int>(k);
  for (std::size_t k = 0; k < s.extra.size(); ++k) extra[s.extra[k].first] = static_cast<int>(k);
  static const auto f8 = element_fields(8);
  static const auto f2 = element_fields(0);
  static const std::vector<FieldSpec> nodes10 = [] {
    auto f = element_fields(10);
    return std::vector<FieldSpec>(f.begin() + 2, f.end());
  }();
  static const std::vector<FieldSpec> vec = {fr("A1", 16), fr("A2", 16), fr("A3", 16)};
  // Consecutive runs of the same layout form one block, so element order is kept.
  std::size_t i = 0;
  while (i < s.size()) {
    const bool is_ortho = ortho[i] >= 0;
    std::size_t j = i;
    while (j < s.size() && (ortho[j] >= 0) == is_ortho) ++j;
    o.block(is_ortho ? "*ELEMENT_SOLID_ORTHO" : "*ELEMENT_SOLID", [&](CardWriter& cw, std::vector<std::string>& lines) {
      for (std::size_t e = i; e < j; ++e) {
        if (extra[e] >= 0) {
          lines.push_back(cw.card(f2, {id_text(cw, s.id[e], f2[0]), id_text(cw, s.pid[e], f2[1])}));
          std::vector<std::string> v;
          for (int k = 0; k < 8; ++k) v.push_back(id_text(cw, s.n[e][k], nodes10[k]));
          for (int k = 0; k < 2; ++k) v.push_back(id_text(cw, s.extra[extra[e]].second[k], nodes10[8 + k]));
          lines.push_back(cw.card(nodes10, v));
        } else {
          std::vector<std::string> v = {id_text(cw, s.id[e], f8[0]), id_text(cw, s.pid[e], f8[1])};
          for (int k = 0; k < 8; ++k) v.push_back(id_text(cw, s.n[e][k], f8[2 + k]));
          lines.push_back(cw.card(f8, v));
        }
        if (is_ortho) {
          const auto& ad = s.ortho[ortho[e]].second;
          lines.push_back(cw.card(vec, {cw.number(ad[0], vec[0]), cw.number(ad[1], vec[1]), cw.number(ad[2], vec[2])}));
          lines.push_back(cw.card(vec, {cw.number(ad[3], vec[0]), cw.number(ad[4], vec[1]), cw.number(ad[5], vec[2])}));
        }
      }
    });
    i = j;
  }
}

void write_shells(Out& o) {
  const Shells& s = o.deck.shells;
  if (!s.size()) return;
  static const auto f = element_fields(4);
  static const std::vector<FieldSpec> t = {fr("THIC1", 16), fr("THIC2", 16), fr("THIC3", 16), fr("THIC4", 16),
                                           fr("BETA", 16)};
  std::size_t i = 0;
  while (i < s.size()) {
    const std::uint8_t kind = s.extra[i];
    std::size_t j = i;
    while (j < s.size() && s.extra[j] == kind) ++j;
    const char* kw = kind == Shells::kBeta        ? "*ELEMENT_SHELL_BETA"
                     : kind == Shells::kThickness ? "*ELEMENT_SHELL_THICKNESS"
                                                  : "*ELEMENT_SHELL";
    o.block(kw, [&](CardWriter& cw, std::vector<std::string>& lines) {
      for (std::size_t e = i; e < j; ++e) {
        std::vector<std::string> v = {id_text(cw, s.id[e], f[0]), id_text(cw, s.pid[e], f[1])};
        for (int k = 0; k < 4; ++k) v.push_back(id_text(cw, s.n[e][k], f[2 + k]));
        lines.push_back(cw.card(f, v));
        if (kind != Shells::kNone) {
          std::vector<std::string> tv;
          for (int k = 0; k < 4; ++k) tv.push_back(s.thick[e][k] != 0 ? cw.number(s.thick[e][k], t[k]) : std::string());
          tv.push_back(s.beta[e] != 0 ? cw.number(s.beta[e], t[4]) : std::string());
          lines.push_back(cw.card(t, tv));
        }
      }
    });
    i = j;
  }
}

void write_beams_tshells(Out& o) {
  static const auto fb = element_fields(3);
  static const auto ft8 = element_fields(8);
  const Beams& b = o.deck.beams;
  if (b.size())
    o.block("*ELEMENT_BEAM", [&](CardWriter& cw, std::vector<std::string>& lines) {
      for (std::size_t e = 0; e < b.size(); ++e) {
        std::vector<std::string> v = {id_text(cw, b.id[e], fb[0]), id_text(cw, b.pid[e], fb[1])};
        for (int k = 0; k < 3; ++k) v.push_back(id_text(cw, b.n[e][k], fb[2 + k]));
        lines.push_back(cw.card(fb, v));
      }
    });
  const ThickShells& t = o.deck.tshells;
  if (t.size())
    o.block("*ELEMENT_TSHELL", [&](CardWriter& cw, std::vector<std::string>& lines) {
      for (std::size_t e = 0; e < t.size(); ++e) {
        std::vector<std::string> v = {id_text(cw, t.id[e], ft8[0]), id_text(cw, t.pid[e], ft8[1])};
        for (int k = 0; k < 8; ++k) v.push_back(id_text(cw, t.n[e][k], ft8[2 + k]));
        lines.push_back(cw.card(ft8, v));
      }
    });
}

void write_sets(Out& o) {
  static const std::vector<FieldSpec> head = {fi("SID", 10), fr("DA1", 10), fr("DA2", 10), fr("DA3", 10),
                                              fr("DA4", 10), ft("SOLVER", 10)};
  static const std::vector<FieldSpec> solid_head = {fi("SID", 10), ft("SOLVER", 10)};
  static const std::vector<FieldSpec> ids = {fi("ID1", 10), fi("ID2", 10), fi("ID3", 10), fi("ID4", 10),
                                             fi("ID5", 10), fi("ID6", 10), fi("ID7", 10), fi("ID8", 10)};
  static const std::vector<FieldSpec> seg = {fi("N1", 10), fi("N2", 10), fi("N3", 10), fi("N4", 10),
                                             fr("A1", 10), fr("A2", 10), fr("A3", 10), fr("A4", 10)};
  for (const Set& s : o.deck.sets) {
    if (s.unsupported) continue;
    std::string kw;
    switch (s.kind) {
      case SetKind::Node: kw = "*SET_NODE_LIST"; break;
      case SetKind::Part: kw = "*SET_PART_LIST"; break;
      case SetKind::Shell: kw = "*SET_SHELL_LIST"; break;
      case SetKind::Solid: kw = "*SET_SOLID"; break;
      case SetKind::Segment: kw = "*SET_SEGMENT"; break;
      case SetKind::Beam: continue;
    }
    const bool title = !s.title.empty();
    if (title) kw += "_TITLE";
    o.block(kw, [&](CardWriter& cw, std::vector<std::string>& lines) {
      if (title) lines.push_back(s.title);
      if (s.kind == SetKind::Solid) {
        lines.push_back(cw.card(solid_head, {cw.number(static_cast<double>(s.id), solid_head[0]), s.solver}));
      } else {
        std::vector<std::string> h = {cw.number(static_cast<double>(s.id), head[0])};
        for (int k = 0; k < 4; ++k) h.push_back(s.da[k] != 0 ? cw.number(s.da[k], head[1 + k]) : std::string());
        if (s.kind != SetKind::Shell) h.push_back(s.solver);
        lines.push_back(cw.card(std::vector<FieldSpec>(head.begin(), head.begin() + static_cast<long>(h.size())), h));
      }
      if (s.kind == SetKind::Segment) {
        for (std::size_t k = 0; k < s.segments.size(); ++k) {
          std::vector<std::string> v;
          for (int q = 0; q < 4; ++q) v.push_back(cw.number(static_cast<double>(s.segments[k][q]), seg[q]));
          for (int q = 0; q < 4; ++q)
            v.push_back(s.seg_attr[k][q] != 0 ? cw.number(s.seg_attr[k][q], seg[4 + q]) : std::string());
          lines.push_back(cw.card(seg, v));
        }
      } else {
        for (std::size_t k = 0; k < s.ids.size(); k += 8) {
          std::vector<std::string> v;
          for (std::size_t q = k; q < std::min(k + 8, s.ids.size()); ++q)
            v.push_back(cw.number(static_cast<double>(s.ids[q]), ids[0]));
          lines.push_back(cw.card(ids, v));
        }
      }
    });
  }
}

void write_curves(Out& o) {
  static const std::vector<FieldSpec> head = [] {
    std::vector<FieldSpec> h;
    for (const CurveField& f : kCurveHeader) h.push_back(f.integer ? fi(f.name, 10) : fr(f.name, 10));
    return h;
  }();
  static const std::vector<FieldSpec> pt = {fr("A1", 20), fr("O1", 20)};
  for (const Curve& c : o.deck.curves) {
    const bool title = !c.title.empty();
    o.block(title ? "*DEFINE_CURVE_TITLE" : "*DEFINE_CURVE", [&](CardWriter& cw, std::vector<std::string>& lines) {
      if (title) lines.push_back(c.title);
      // LCID always as a number; the other fields as their parameter reference, or blank for their default.
      std::vector<std::string> v = {cw.number(c.header(0), head[0])};
      for (int field = 1; field < static_cast<int>(kCurveHeader.size()); ++field) {
        const auto p = std::find_if(c.params.begin(), c.params.end(), [&](const ParamUse& u) { return u.field == field; });
        const double value = c.header(field);
        if (o.opt.keep_parameters && p != c.params.end())
          v.push_back(param_text(*p));
        else
          v.push_back(value == kCurveHeader[field].blank ? std::string() : cw.number(value, head[field]));
      }
      lines.push_back(cw.card(head, v));
      for (std::size_t k = 0; k < c.a.size(); ++k)
        lines.push_back(cw.card(pt, {cw.number(c.a[k], pt[0]), cw.number(c.o[k], pt[1])}));
    });
  }
}

void write_parameters(Out& o) {
  for (const Parameter& p : o.deck.parameters) {
    const std::string head = p.name.size() <= 8 ? fmt::format("{} {}", p.type, p.name) : fmt::format("{}{}", p.type, p.name);
    if (!p.expression.empty()) {
      o.os << "*PARAMETER_EXPRESSION\n" << fmt::format("{:<10}", head) << ' ' << p.expression << '\n';
      continue;
    }
    std::string val = p.type == 'C' ? p.text : format_number(p.num, 10, p.type == 'I');
    if (val.empty()) {
      // Too long for a 10-wide field: an expression card holds up to 70 characters exactly.
      o.os << "*PARAMETER_EXPRESSION\n" << fmt::format("{:<10}", head) << ' ' << format_number(p.num, 40, false) << '\n';
      continue;
    }
    if (o.opt.format == Format::Free)
      o.os << "*PARAMETER\n" << head << ',' << val << '\n';
    else
      o.os << "*PARAMETER\n" << fmt::format("{:<10}{:>10}", head, val) << '\n';
  }
}

void write_raw(Out& o) {
  for (const RawBlock& r : o.deck.raw) {
    std::string kw = r.keyword_line;
    // Keep the block's own format: add the suffix that restores it inside a deck of the other format.
    const std::size_t sp0 = kw.find_first_of(" \t");
    const std::string first = kw.substr(0, sp0);
    const std::string rest = sp0 == std::string::npos ? std::string() : std::string(trim(kw.substr(sp0)));
    const bool has_suffix = (!first.empty() && (first.back() == '+' || first.back() == '-' || first.back() == '%')) ||
                            (!rest.empty() && (rest[0] == '+' || rest[0] == '-' || rest[0] == '%') &&
                             (rest.size() == 1 || rest[1] == ' '));
    const bool out_long = o.opt.format == Format::Long;
    if (!has_suffix && out_long != o.deck.long_format) {
      const std::size_t sp = kw.find_first_of(" \t");
      kw.insert(sp == std::string::npos ? kw.size() : sp, out_long ? "-" : "+");
    }
    o.os << kw << '\n';
    for (const auto& l : r.lines) o.os << l << '\n';
  }
}

}  // namespace

void write_deck(const Deck& deck, std::ostream& os, const WriteOptions& opt) {
  Out o{os, opt, deck};
  if (!opt.header_comment.empty()) {
    std::istringstream hs(opt.header_comment);
    std::string l;
    while (std::getline(hs, l)) os << "$ " << l << '\n';
  }
  os << "*KEYWORD" << (opt.format == Format::Long ? " LONG=Y" : "") << '\n';
  if (!deck.title.empty()) os << "*TITLE\n" << deck.title << '\n';
  if (opt.keep_parameters) write_parameters(o);
  // Consecutive records of one repeatable keyword share a block.
  for (std::size_t i = 0; i < deck.records.size();) {
    const Record& r = deck.records[i];
    std::size_t j = i + 1;
    if (r.spec->repeat)
      while (j < deck.records.size() && deck.records[j].keyword == r.keyword && deck.records[j].spec == r.spec) ++j;
    o.block(r.keyword, [&](CardWriter& cw, std::vector<std::string>& lines) {
      for (std::size_t k = i; k < j; ++k) render_record(cw, deck.records[k], lines, opt.keep_parameters);
    });
    i = j;
  }
  write_curves(o);
  write_sets(o);
  write_nodes(o);
  write_solids(o);
  write_shells(o);
  write_beams_tshells(o);
  write_raw(o);
  os << "*END\n";
}

std::string deck_to_text(const Deck& deck, const WriteOptions& opt) {
  std::ostringstream s;
  write_deck(deck, s, opt);
  return std::move(s).str();
}

void write_deck_file(const Deck& deck, const std::string& path, const WriteOptions& opt) {
  // Through a temporary and a rename, so that a failed write leaves no partial deck.
  core::write_file_atomic(path, deck_to_text(deck, opt));
}

Record new_record(std::string_view keyword) {
  const KeywordSpec* spec = KeywordRegistry::standard().find(keyword);
  if (!spec) throw std::invalid_argument(fmt::format("unknown keyword {}", keyword));
  Record r;
  r.spec = spec;
  r.keyword = spec->name;
  const int n = spec->field_count();
  r.values.resize(n);
  r.given.assign(n, 0);
  for (int i = 0; i < n; ++i) r.values[i] = spec->field(i).def;
  // Required cards are present by definition.
  for (std::size_t c = 0; c < spec->cards.size(); ++c)
    if (spec->cards[c].presence == CardSpec::Presence::Required) r.cards_present |= (1ull << c);
  return r;
}

}  // namespace valsalva::deck
