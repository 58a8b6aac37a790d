// Reading CDB text: one pass over the lines; a block command (NBLOCK, EBLOCK, ...) consumes its
// format line(s) and rows, every other line is one command. Commands we do not need are read past.
#include "parser/cdb/reader.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include <fmt/format.h>

#include "core/text.hpp"
#include "parser/cdb/element_types.hpp"
#include "parser/cdb/fortran.hpp"

namespace valsalva::cdb {

namespace {

using core::upper;

std::string_view rtrim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A command line split at commas, fields trimmed; args[0] is the command as written.
struct Command {
  std::string name;  ///< canonical upper-case name ("KEYOP" -> "KEYOPT"), or the word as written
  std::vector<std::string_view> args;
  std::string_view comment;  ///< text after an inline '!'
  std::string_view rest;     ///< everything after the first comma (for /TITLE, /COM)
};

// Commands we read. MAPDL accepts a command abbreviated to its first four characters, and CDWRITE
// itself writes "KEYOP"; a word of four or more characters that starts a name below means it.
constexpr std::string_view kCommands[] = {
    "NBLOCK", "EBLOCK", "ET", "ETBLOCK", "KEYOPT", "MPTEMP", "MPDATA", "MP", "R", "RMORE",
    "RLBLOCK", "SECTYPE", "SECDATA", "SECBLOCK", "CMBLOCK", "/TITLE", "/UNITS", "/COM", "EMUNIT"};

std::string canonical(std::string_view word) {
  std::string w = upper(word);
  for (std::string_view c : kCommands)
    if (w == c) return w;
  if (w.size() >= 4)
    for (std::string_view c : kCommands)
      if (c.size() > w.size() && c.substr(0, w.size()) == w) return std::string(c);
  return w;
}

/// What a line inside a block is.
enum class Row { Data, Blank, Terminator, Command };

Row classify(std::string_view line, bool n_terminator) {
  std::string_view t = trim(line);
  if (t.empty()) return Row::Blank;
  if (t.front() == '-') return Row::Terminator;  // "-1": ids and attributes are never negative
  if (std::isalpha(static_cast<unsigned char>(t.front())) || t.front() == '/' || t.front() == '*') {
    if (n_terminator && (t.front() == 'N' || t.front() == 'n')) {
      std::string_view r = trim(t.substr(1));
      if (!r.empty() && r.front() == ',') return Row::Terminator;  // "N,R5.3,LOC,-1"
    }
    return Row::Command;
  }
  return Row::Data;
}

std::string_view first_word(std::string_view line) {
  std::string_view t = trim(line);
  std::size_t e = t.find_first_of(", \t");
  return t.substr(0, e);
}

class Reader {
 public:
  Reader(std::string_view text, std::string name) {
    m_.file = std::move(name);
    std::size_t b = 0;
    while (b <= text.size()) {
      std::size_t e = text.find('\n', b);
      if (e == std::string_view::npos) e = text.size();
      std::string_view l = text.substr(b, e - b);
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);  // DOS line ends
      if (e == text.size() && l.empty()) break;
      lines_.push_back(l);
      b = e + 1;
    }
  }

  CdbModel run() {
    while (!eof()) {
      std::uint32_t line = lineno();
      std::string_view l = take();
      std::string_view t = trim(l);
      if (t.empty() || t.front() == '!') continue;
      // Data lines outside a block belong to commands we skip (e.g. SECBLOCK of a beam mesh).
      if (!(std::isalpha(static_cast<unsigned char>(t.front())) || t.front() == '/' ||
            t.front() == '*' || t.front() == '~'))
        continue;
      std::string head = upper(first_word(t));
      if (head == "/COM" || head == "/TITLE" || head.rfind("/TIT", 0) == 0) {
        dispatch(split(t, false), line);
        continue;
      }
      // HyperMesh writes several commands on one line separated by '$'.
      std::size_t b = 0;
      while (b <= t.size()) {
        std::size_t e = t.find('$', b);
        if (e == std::string_view::npos) e = t.size();
        std::string_view part = trim(t.substr(b, e - b));
        if (!part.empty()) dispatch(split(part, true), line);
        b = e + 1;
      }
    }
    check_unique_ids();
    return std::move(m_);
  }

 private:
  bool eof() const { return next_ >= lines_.size(); }
  std::uint32_t lineno() const { return static_cast<std::uint32_t>(next_ + 1); }
  std::string_view take() { return lines_[next_++]; }
  std::uint32_t last_line() const { return static_cast<std::uint32_t>(lines_.size()); }

  [[noreturn]] void fail(std::uint32_t line, std::string text) const {
    throw CdbError(Message{Message::Severity::Error, m_.file, line, std::move(text)});
  }
  void warn(std::uint32_t line, std::string text) {
    m_.warnings.push_back(Message{Message::Severity::Warning, m_.file, line, std::move(text)});
  }

  static Command split(std::string_view t, bool strip_comment) {
    Command c;
    if (strip_comment) {
      std::size_t bang = t.find('!');
      if (bang != std::string_view::npos) {
        c.comment = trim(t.substr(bang + 1));
        t = rtrim(t.substr(0, bang));
      }
    }
    std::size_t comma = t.find(',');
    c.rest = comma == std::string_view::npos ? std::string_view{} : t.substr(comma + 1);
    std::size_t b = 0;
    while (b <= t.size()) {
      std::size_t e = t.find(',', b);
      if (e == std::string_view::npos) e = t.size();
      c.args.push_back(trim(t.substr(b, e - b)));
      b = e + 1;
    }
    c.name = canonical(c.args.empty() ? std::string_view{} : c.args[0]);
    return c;
  }

  static std::string_view arg(const Command& c, std::size_t i) {
    return i < c.args.size() ? c.args[i] : std::string_view{};
  }

  // Numeric command fields ("ET,1,185") and fixed-width block fields: a non-numeric one is
  // malformed input, reported with what the field should have held.
  template <class T>
  static std::optional<T> number(std::string_view s, T blank) {
    if constexpr (std::is_integral_v<T>) return parse_int(s, blank);
    else return parse_real(s, blank);
  }
  static constexpr std::string_view kind_of(bool integral) {
    return integral ? "an integer" : "a number";
  }

  template <class T>
  T arg_as(const Command& c, std::size_t i, std::uint32_t line, std::string_view what,
           T blank = 0) const {
    auto v = number<T>(arg(c, i), blank);
    if (!v)
      fail(line, fmt::format("{}: field {} '{}' is not {}; expected {}", c.name, i + 1, arg(c, i),
                             kind_of(std::is_integral_v<T>), what));
    return *v;
  }
  std::int64_t int_arg(const Command& c, std::size_t i, std::uint32_t line, std::string_view what,
                       std::int64_t blank = 0) const {
    return arg_as<std::int64_t>(c, i, line, what, blank);
  }
  double real_arg(const Command& c, std::size_t i, std::uint32_t line, std::string_view what) const {
    return arg_as<double>(c, i, line, what);
  }

  template <class T>
  T field_as(std::string_view row, const FortranFormat& f, std::size_t k, std::uint32_t line,
             std::string_view block, std::string_view what) const {
    const std::size_t col = f.column(k);
    const int w = f.fields[k].width;
    std::string_view s = fixed_field(row, col, w);
    auto v = number<T>(s, 0);
    if (!v)
      fail(line, fmt::format("{}: field {} (columns {}-{}) '{}' is not {}; expected {}", block,
                             k + 1, col + 1, col + w, trim(s), kind_of(std::is_integral_v<T>),
                             what));
    return *v;
  }
  std::int64_t int_field(std::string_view row, const FortranFormat& f, std::size_t k,
                         std::uint32_t line, std::string_view block, std::string_view what) const {
    return field_as<std::int64_t>(row, f, k, line, block, what);
  }
  double real_field(std::string_view row, const FortranFormat& f, std::size_t k, std::uint32_t line,
                    std::string_view block, std::string_view what) const {
    return field_as<double>(row, f, k, line, block, what);
  }

  void dispatch(const Command& c, std::uint32_t line) {
    const std::string& n = c.name;
    if (n == "NBLOCK") return read_nblock(c, line);
    if (n == "EBLOCK") return read_eblock(c, line);
    if (n == "ET") return read_et(c, line);
    if (n == "ETBLOCK") return read_etblock(c, line);
    if (n == "KEYOPT") return read_keyopt(c, line);
    if (n == "MP") return read_mp(c, line);
    if (n == "MPDATA") return read_mpdata(c, line);
    if (n == "R") return read_r(c, line);
    if (n == "RMORE") return read_rmore(c, line);
    if (n == "RLBLOCK") return read_rlblock(c, line);
    if (n == "SECTYPE") return read_sectype(c, line);
    if (n == "SECDATA") return read_secdata(c, line);
    if (n == "SECBLOCK") return read_secblock(c, line);
    if (n == "CMBLOCK") return read_cmblock(c, line);
    if (n == "/TITLE") {
      m_.title = std::string(trim(c.rest));
      return;
    }
    if (n == "/UNITS") {
      m_.units = upper(arg(c, 1));
      return;
    }
    if (n == "/COM") {
      if (m_.origin.empty()) m_.origin = std::string(trim(c.rest));
      return;
    }
    if (n == "EMUNIT" && !arg(c, 1).empty()) {
      m_.unit_hints.push_back(fmt::format("EMUNIT {}", upper(arg(c, 1))));
      return;
    }
    // MPTEMP and everything else: not needed for the deck.
  }

  // ---- block helpers ------------------------------------------------------------------------

  FortranFormat read_format(std::string_view block, std::uint32_t header, std::string_view example) {
    if (eof())
      fail(header, fmt::format("{}: the file ends after the {} line; expected a format line such "
                               "as {}",
                               block, block, example));
    std::uint32_t l = lineno();
    std::string_view s = take();
    std::string why;
    auto f = parse_fortran_format(s, &why);
    if (!f)
      fail(l, fmt::format("{}: bad format line '{}': {}; expected a Fortran format such as {}",
                          block, trim(s), why, example));
    return *f;
  }

  static std::size_t present(std::string_view row, const FortranFormat& f) {
    std::size_t len = rtrim(row).size(), n = 0, col = 0;
    for (const FortranField& fd : f.fields) {
      if (col >= len) break;
      col += fd.width;
      ++n;
    }
    return n;
  }

  [[noreturn]] void unterminated(std::string_view block, std::uint32_t header, std::size_t rows,
                                 std::string_view expected) const {
    if (eof())
      fail(last_line(), fmt::format("{}: the file ends inside the block started at line {} ({} "
                                    "records read); expected {}",
                                    block, header, rows, expected));
    fail(lineno(), fmt::format("{}: '{}' starts before the block started at line {} ends ({} "
                               "records read); expected {}",
                               block, first_word(lines_[next_]), header, rows, expected));
  }

  /// The next record of a block that ends with a terminator; false at the terminator. Blank lines
  /// are skipped; the end of the file or a command before the terminator is an error.
  bool next_record(std::string_view block, std::uint32_t header, std::size_t rows,
                   std::string_view expected, bool n_terminator, std::uint32_t& line,
                   std::string_view& row) {
    while (true) {
      if (eof()) unterminated(block, header, rows, expected);
      const Row kind = classify(lines_[next_], n_terminator);
      if (kind == Row::Command) unterminated(block, header, rows, expected);
      line = lineno();
      row = take();
      if (kind == Row::Terminator) return false;
      if (kind == Row::Data) return true;
    }
  }

  void check_count(std::string_view block, std::uint32_t header, std::optional<std::int64_t> declared,
                   std::size_t rows, std::string_view what) {
    if (declared && *declared >= 0 && static_cast<std::size_t>(*declared) != rows)
      warn(header, fmt::format("{}: the header declares {} {} but the block has {}", block,
                               *declared, what, rows));
  }

  // ---- NBLOCK -------------------------------------------------------------------------------

  void read_nblock(const Command& c, std::uint32_t header) {
    constexpr std::string_view kEnd = "'N,R5.3,LOC,-1' or '-1' after the last node";
    auto declared = parse_int(arg(c, 4), -1);
    FortranFormat f = read_format("NBLOCK", header, "(3i9,6e21.13e3)");
    std::size_t ni = 0;
    while (ni < f.fields.size() && f.fields[ni].kind == 'i') ++ni;
    std::size_t nr = 0;
    while (ni + nr < f.fields.size() && f.fields[ni + nr].kind != 'i' &&
           f.fields[ni + nr].kind != 'a' && f.fields[ni + nr].kind != 'x')
      ++nr;
    if (ni == 0 || nr == 0)
      fail(header + 1, "NBLOCK: bad format line: it must give integer fields (node number, ...) "
                       "then real fields (coordinates); expected a Fortran format such as "
                       "(3i9,6e21.13e3)");
    std::size_t rows = 0;
    static constexpr std::string_view kCoord[] = {"the X coordinate", "the Y coordinate",
                                                  "the Z coordinate", "a rotation angle",
                                                  "a rotation angle", "a rotation angle"};
    std::uint32_t line = 0;
    std::string_view row;
    while (next_record("NBLOCK", header, rows, kEnd, true, line, row)) {
      CdbNode n;
      n.line = line;
      n.id = int_field(row, f, 0, line, "NBLOCK", "the node number");
      if (n.id <= 0)
        fail(line, fmt::format("NBLOCK: node number {} is not positive; expected a node number >= 1",
                               n.id));
      for (std::size_t k = 1; k < ni; ++k) int_field(row, f, k, line, "NBLOCK", "an integer");
      for (std::size_t k = 0; k < nr && k < 6; ++k) {
        double v = real_field(row, f, ni + k, line, "NBLOCK", kCoord[k]);
        if (k < 3) n.x[k] = v;  // missing trailing coordinates are 0 (MAPDL omits zeros)
      }
      m_.nodes.push_back(n);
      ++rows;
    }
    check_count("NBLOCK", header, declared, rows, "nodes");
  }

  // ---- EBLOCK -------------------------------------------------------------------------------

  void read_eblock(const Command& c, std::uint32_t header) {
    constexpr std::string_view kEnd = "'-1' after the last element";
    const bool solid = upper(arg(c, 2)) == "SOLID";
    const auto per_line = parse_int(arg(c, 1), solid ? 19 : 10).value_or(solid ? 19 : 10);
    auto declared = parse_int(arg(c, 4), -1);
    FortranFormat f = read_format("EBLOCK", header, "(19i9)");
    for (const FortranField& fd : f.fields)
      if (fd.kind != 'i')
        fail(header + 1, "EBLOCK: bad format line: element records are integers; expected a "
                         "Fortran format such as (19i9)");
    const std::size_t width = f.fields.size();
    std::size_t rows = 0;
    std::uint32_t line = 0;
    std::string_view row;
    while (next_record("EBLOCK", header, rows, kEnd, false, line, row)) {
      std::size_t have = present(row, f);
      auto field = [&](std::size_t k, std::string_view what) {
        return k < have ? int_field(row, f, k, line, "EBLOCK", what) : 0;
      };
      CdbElement e;
      e.line = line;
      std::size_t nn = 0, first = 0;
      if (solid) {
        if (have < 11)
          fail(line, fmt::format("EBLOCK: record has {} fields; expected at least 11 (material, "
                                 "type, real, section, esys, birth/death, solid model, shape, "
                                 "number of nodes, unused, element number) before the nodes",
                                 have));
        e.mat = static_cast<int>(field(0, "the material number"));
        e.type = static_cast<int>(field(1, "the element type number"));
        e.real = static_cast<int>(field(2, "the real constant number"));
        e.section = static_cast<int>(field(3, "the section number"));
        e.esys = static_cast<int>(field(4, "the element coordinate system"));
        field(5, "the birth/death flag");
        field(6, "the solid model reference");
        e.shape = static_cast<int>(field(7, "the shape flag"));
        std::int64_t count = field(8, "the number of nodes");
        field(9, "an integer");
        e.id = field(10, "the element number");
        if (count < 1 || count > 64)
          fail(line, fmt::format("EBLOCK: element {} gives {} nodes (field 9); expected 1 to 64",
                                 e.id, count));
        nn = static_cast<std::size_t>(count);
        first = 11;
      } else {
        if (have < 6)
          fail(line, fmt::format("EBLOCK: record has {} fields; expected the element number, type, "
                                 "real, material, esys and at least one node",
                                 have));
        e.id = field(0, "the element number");
        e.type = static_cast<int>(field(1, "the element type number"));
        e.real = static_cast<int>(field(2, "the real constant number"));
        e.mat = static_cast<int>(field(3, "the material number"));
        e.esys = static_cast<int>(field(4, "the element coordinate system"));
        first = 5;
        nn = have - first;
        // This form does not say how many nodes follow: more than fit on the line continue on the
        // next one, which only the element type can tell.
        if (nn == static_cast<std::size_t>(per_line)) {
          const ElementType* t = m_.type(e.type);
          const ElementInfo* info = t ? element_info(t->number) : nullptr;
          if (info && info->max_nodes > static_cast<int>(nn)) nn = info->max_nodes;
        }
      }
      if (e.id <= 0)
        fail(line, fmt::format("EBLOCK: element number {} is not positive; expected an element "
                               "number >= 1",
                               e.id));
      for (std::size_t k = first; k < width && e.nodes.size() < nn; ++k)
        e.nodes.push_back(field(k, "a node number"));
      while (e.nodes.size() < nn) {
        // Continuation line(s): MAPDL leaves trailing zero (missing mid-side) nodes off the line.
        if (eof() || classify(lines_[next_], false) != Row::Data)
          fail(line, fmt::format("EBLOCK: element {} has {} nodes but the record ends after {}; "
                                 "expected a continuation line with the remaining node numbers",
                                 e.id, nn, e.nodes.size()));
        std::uint32_t cl = lineno();
        std::string_view cont = take();
        std::size_t ch = present(cont, f);
        for (std::size_t k = 0; k < width && e.nodes.size() < nn; ++k)
          e.nodes.push_back(k < ch ? int_field(cont, f, k, cl, "EBLOCK", "a node number") : 0);
      }
      for (Id n : e.nodes)
        if (n < 0)
          fail(line, fmt::format("EBLOCK: element {} names node {}; expected node numbers >= 1 "
                                 "(0 for a missing mid-side node)",
                                 e.id, n));
      m_.elements.push_back(std::move(e));
      ++rows;
    }
    check_count("EBLOCK", header, declared, rows, "elements");
  }

  // ---- element types ------------------------------------------------------------------------

  ElementType& define_type(int itype, int number, std::string_view by, std::uint32_t line) {
    ElementType& t = m_.types[itype];
    t = ElementType{};
    t.itype = itype;
    t.number = number;
    t.name = element_name(number);
    t.defined_by = std::string(by);
    t.line = line;
    return t;
  }

  void read_et(const Command& c, std::uint32_t line) {
    int itype = static_cast<int>(int_arg(c, 1, line, "the element type number"));
    std::string_view ename = arg(c, 2);
    // Ename is the element number ("185") or its name ("SOLID185"); both end in the number.
    std::size_t d = ename.size();
    while (d > 0 && std::isdigit(static_cast<unsigned char>(ename[d - 1]))) --d;
    auto number = parse_int(ename.substr(d), -1);
    if (ename.empty() || d == ename.size() || !number || *number <= 0 ||
        (d > 0 && !std::all_of(ename.begin(), ename.begin() + d,
                               [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)); })))
      fail(line, fmt::format("ET: field 3 '{}' is not an element; expected an element number or "
                             "name such as 185 or SOLID185",
                             ename));
    ElementType& t = define_type(itype, static_cast<int>(*number), "ET", line);
    for (std::size_t k = 3; k < 9 && k < c.args.size(); ++k)
      if (!arg(c, k).empty())
        t.keyopt[static_cast<int>(k - 2)] = static_cast<int>(int_arg(c, k, line, "a KEYOPT value"));
  }

  void read_etblock(const Command& c, std::uint32_t header) {
    FortranFormat f = read_format("ETBLOCK", header, "(2i9,19a9)");
    if (f.fields.size() < 2)
      fail(header + 1, "ETBLOCK: bad format line: expected at least the type number and the "
                       "element number, such as (2i9,19a9)");
    std::size_t rows = 0;
    std::uint32_t line = 0;
    std::string_view row;
    while (next_record("ETBLOCK", header, rows, "'-1' after the last element type", false, line,
                       row)) {
      int itype = static_cast<int>(int_field(row, f, 0, line, "ETBLOCK", "the element type number"));
      int number = static_cast<int>(int_field(row, f, 1, line, "ETBLOCK", "the element number"));
      ElementType& t = define_type(itype, number, "ETBLOCK", line);
      std::size_t have = present(row, f);
      for (std::size_t k = 2; k < have && k < 20; ++k) {
        auto v = parse_int(fixed_field(row, f.column(k), f.fields[k].width));
        if (v && *v != 0) t.keyopt[static_cast<int>(k - 1)] = static_cast<int>(*v);
      }
      ++rows;
    }
  }

  void read_keyopt(const Command& c, std::uint32_t line) {
    int itype = static_cast<int>(int_arg(c, 1, line, "the element type number"));
    int knum = static_cast<int>(int_arg(c, 2, line, "the KEYOPT number"));
    int value = static_cast<int>(int_arg(c, 3, line, "the KEYOPT value"));
    auto it = m_.types.find(itype);
    if (it == m_.types.end()) {
      warn(line, fmt::format("KEYOPT: element type {} is not defined (yet); ignored", itype));
      return;
    }
    it->second.keyopt[knum] = value;
  }

  // ---- materials ----------------------------------------------------------------------------

  void set_property(int mat, std::string label, double value, int temps, std::uint32_t line) {
    Material& m = m_.materials[mat];
    m.id = mat;
    m.props.push_back(MaterialProperty{std::move(label), value, temps, line});
  }

  MaterialProperty* find_property(int mat, const std::string& label) {
    auto it = m_.materials.find(mat);
    if (it == m_.materials.end()) return nullptr;
    for (auto p = it->second.props.rbegin(); p != it->second.props.rend(); ++p)
      if (p->label == label) return &*p;
    return nullptr;
  }

  void read_mp(const Command& c, std::uint32_t line) {
    std::string label = upper(arg(c, 1));
    int mat = static_cast<int>(int_arg(c, 2, line, "the material number"));
    double c0 = real_arg(c, 3, line, "the property value");
    for (std::size_t k = 4; k < c.args.size(); ++k)
      if (real_arg(c, k, line, "a temperature coefficient") != 0) {
        warn(line, fmt::format("MP: {} of material {} varies with temperature; only the constant "
                               "term is used",
                               label, mat));
        break;
      }
    if (!c.comment.empty()) m_.unit_hints.push_back(fmt::format("MP {}: {}", label, c.comment));
    set_property(mat, std::move(label), c0, 1, line);
  }

  void read_mpdata(const Command& c, std::uint32_t line) {
    // CDWRITE: MPDATA,R5.0,LENGTH,Lab,MAT,STLOC,V1,V2,V3; by hand: MPDATA,Lab,MAT,STLOC,C1,...
    bool versioned = c.args.size() > 3 && !parse_real(arg(c, 3)).has_value();
    std::size_t lab = versioned ? 3 : 1;
    std::string label = upper(arg(c, lab));
    int mat = static_cast<int>(int_arg(c, lab + 1, line, "the material number"));
    int stloc = static_cast<int>(int_arg(c, lab + 2, line, "the starting location", 1));
    int values = 0;
    double first = 0;
    for (std::size_t k = lab + 3; k < c.args.size(); ++k) {
      if (arg(c, k).empty()) continue;
      double v = real_arg(c, k, line, "a property value");
      if (values++ == 0) first = v;
    }
    int length = versioned ? static_cast<int>(int_arg(c, 2, line, "the number of values", 1)) : values;
    if (stloc > 1) {  // values at later temperatures of a property we already have
      if (MaterialProperty* p = find_property(mat, label)) {
        p->temperatures = std::max(p->temperatures, stloc - 1 + values);
        return;
      }
      warn(line, fmt::format("MPDATA: {} of material {} starts at temperature {}; no value at the "
                             "first temperature",
                             label, mat, stloc));
      return;
    }
    set_property(mat, std::move(label), first, std::max({length, values, 1}), line);
  }

  // ---- real constants -----------------------------------------------------------------------

  void read_r(const Command& c, std::uint32_t line) {
    int id = static_cast<int>(int_arg(c, 1, line, "the real constant set number"));
    RealSet& r = m_.reals[id];
    r = RealSet{id, {}, line};
    for (std::size_t k = 2; k < c.args.size() && k < 8; ++k)
      r.values.push_back(real_arg(c, k, line, "a real constant"));
    last_real_ = id;
  }

  void read_rmore(const Command& c, std::uint32_t line) {
    auto it = m_.reals.find(last_real_);
    if (it == m_.reals.end()) {
      warn(line, "RMORE: no R command before it; ignored");
      return;
    }
    RealSet& r = it->second;
    std::size_t base = r.values.size() <= 6 ? 6 : ((r.values.size() + 5) / 6) * 6;
    r.values.resize(base, 0.0);
    for (std::size_t k = 1; k < c.args.size() && k < 7; ++k)
      r.values.push_back(real_arg(c, k, line, "a real constant"));
  }

  void read_rlblock(const Command& c, std::uint32_t header) {
    int sets = static_cast<int>(int_arg(c, 1, header, "the number of real constant sets"));
    FortranFormat f1 = read_format("RLBLOCK", header, "(2i8,6g16.9)");
    FortranFormat f2 = read_format("RLBLOCK", header, "(7g16.9)");
    if (f1.fields.size() < 2 || f1.fields[0].kind != 'i' || f1.fields[1].kind != 'i')
      fail(header + 1, "RLBLOCK: bad format line: expected the set number and the value count "
                       "first, such as (2i8,6g16.9)");
    constexpr std::string_view kEnd = "the values of every set the RLBLOCK line announces";
    for (int s = 0; s < sets; ++s) {
      if (eof() || classify(lines_[next_], false) != Row::Data)
        unterminated("RLBLOCK", header, static_cast<std::size_t>(s), kEnd);
      std::uint32_t line = lineno();
      std::string_view row = take();
      RealSet r;
      r.line = line;
      r.id = static_cast<int>(int_field(row, f1, 0, line, "RLBLOCK", "the real constant set number"));
      std::int64_t count = int_field(row, f1, 1, line, "RLBLOCK", "the number of values");
      if (count < 0 || count > 100000)
        fail(line, fmt::format("RLBLOCK: set {} gives {} values; expected a count >= 0", r.id,
                               count));
      for (std::size_t k = 2; k < f1.fields.size() && r.values.size() < std::size_t(count); ++k)
        r.values.push_back(real_field(row, f1, k, line, "RLBLOCK", "a real constant"));
      while (r.values.size() < static_cast<std::size_t>(count)) {
        if (eof() || classify(lines_[next_], false) != Row::Data)
          unterminated("RLBLOCK", header, static_cast<std::size_t>(s), kEnd);
        std::uint32_t cl = lineno();
        std::string_view cont = take();
        for (std::size_t k = 0; k < f2.fields.size() && r.values.size() < std::size_t(count); ++k)
          r.values.push_back(real_field(cont, f2, k, cl, "RLBLOCK", "a real constant"));
      }
      m_.reals[r.id] = std::move(r);
    }
  }

  // ---- sections -----------------------------------------------------------------------------

  void read_sectype(const Command& c, std::uint32_t line) {
    int id = static_cast<int>(int_arg(c, 1, line, "the section id"));
    Section& s = m_.sections[id];
    s = Section{};
    s.id = id;
    s.type = upper(arg(c, 2));
    s.subtype = upper(arg(c, 3));
    s.name = std::string(arg(c, 4));
    s.line = line;
    current_section_ = id;
  }

  Section* current_section(std::string_view cmd, std::uint32_t line) {
    auto it = m_.sections.find(current_section_);
    if (it == m_.sections.end()) {
      warn(line, fmt::format("{}: no SECTYPE before it; ignored", cmd));
      return nullptr;
    }
    return &it->second;
  }

  ShellLayer layer(const Command& c, std::size_t first, std::uint32_t line) const {
    ShellLayer l;
    l.thickness = real_arg(c, first, line, "the layer thickness");
    l.mat = static_cast<int>(int_arg(c, first + 1, line, "the layer material"));
    l.theta = real_arg(c, first + 2, line, "the layer angle");
    l.points = static_cast<int>(int_arg(c, first + 3, line, "the number of integration points"));
    return l;
  }

  void read_secdata(const Command& c, std::uint32_t line) {
    Section* s = current_section("SECDATA", line);
    if (!s) return;
    if (s->type == "SHELL") {
      s->layers.push_back(layer(c, 1, line));  // one SECDATA per layer: TK, MAT, THETA, NUMPT
    } else if (s->data.empty()) {
      for (std::size_t k = 1; k < c.args.size(); ++k)
        s->data.push_back(real_arg(c, k, line, "a section value"));
    }
  }

  void read_secblock(const Command& c, std::uint32_t header) {
    Section* s = current_section("SECBLOCK", header);
    // Only a shell's SECBLOCK (layers) is needed; the data lines of others are read past as
    // lines that are not commands.
    if (!s || s->type != "SHELL") return;
    int layers = static_cast<int>(int_arg(c, 1, header, "the number of layers"));
    for (int k = 0; k < layers; ++k) {
      if (eof() || classify(lines_[next_], false) != Row::Data)
        unterminated("SECBLOCK", header, static_cast<std::size_t>(k),
                     "one line 'thickness, material, angle, points' per layer");
      std::uint32_t line = lineno();
      Command row = split(take(), true);
      row.name = "SECBLOCK";
      s->layers.push_back(layer(row, 0, line));
    }
  }

  // ---- components ---------------------------------------------------------------------------

  void read_cmblock(const Command& c, std::uint32_t header) {
    Component comp;
    comp.name = std::string(arg(c, 1));
    comp.line = header;
    std::string entity = upper(arg(c, 2));
    std::int64_t items = int_arg(c, 3, header, "the number of items");
    if (comp.name.empty())
      fail(header, "CMBLOCK: the component has no name; expected CMBLOCK,NAME,NODE|ELEM,COUNT");
    if (items < 0)
      fail(header, fmt::format("CMBLOCK: component {} gives {} items; expected a count >= 0",
                               comp.name, items));
    FortranFormat f = read_format("CMBLOCK", header, "(8i10)");
    for (const FortranField& fd : f.fields)
      if (fd.kind != 'i')
        fail(header + 1, "CMBLOCK: bad format line: items are integers; expected a Fortran format "
                         "such as (8i10)");
    std::vector<std::int64_t> raw;
    while (raw.size() < static_cast<std::size_t>(items)) {
      if (eof() || classify(lines_[next_], false) == Row::Command)
        fail(eof() ? last_line() : lineno(),
             fmt::format("CMBLOCK: component {} (line {}) declares {} items but the block ends "
                         "after {}; expected {} integers in {}-per-line rows",
                         comp.name, header, items, raw.size(), items, f.fields.size()));
      std::uint32_t line = lineno();
      std::string_view row = take();
      if (trim(row).empty()) continue;
      std::size_t have = present(row, f);
      for (std::size_t k = 0; k < have && raw.size() < std::size_t(items); ++k) {
        std::int64_t v = int_field(row, f, k, line, "CMBLOCK", "an entity number or a range end");
        if (v == 0)
          fail(line, fmt::format("CMBLOCK: field {} of component {} is 0; expected an entity "
                                 "number or a negative range end",
                                 k + 1, comp.name));
        if (v < 0) {
          // -k after j means j+1..k (j itself is already in the list).
          if (raw.empty() || raw.back() < 0)
            fail(line, fmt::format("CMBLOCK: range end {} of component {} does not follow a "
                                   "start; expected a positive number before it",
                                   v, comp.name));
          if (-v <= raw.back())
            fail(line, fmt::format("CMBLOCK: range {}..{} of component {} runs backwards; "
                                   "expected the end after the start",
                                   raw.back(), -v, comp.name));
          for (std::int64_t id = raw.back() + 1; id <= -v; ++id) comp.ids.push_back(id);
        } else {
          comp.ids.push_back(v);
        }
        raw.push_back(v);
      }
    }
    comp.items = raw.size();
    if (entity == "NODE") {
      comp.entity = Component::Entity::Node;
    } else if (entity == "ELEM" || entity == "ELEMENT" || entity == "ELEMENTS") {
      comp.entity = Component::Entity::Element;
    } else {
      warn(header, fmt::format("CMBLOCK: component {} is of {} (not NODE or ELEM); ignored",
                               comp.name, entity));
      return;
    }
    for (Component& old : m_.components)
      if (upper(old.name) == upper(comp.name)) {
        warn(header, fmt::format("CMBLOCK: component {} is defined again (first at line {}); the "
                                 "later definition is used",
                                 comp.name, old.line));
        old = std::move(comp);
        return;
      }
    m_.components.push_back(std::move(comp));
  }

  // ---- checks -------------------------------------------------------------------------------

  template <class Items>
  void check_unique(const Items& items, std::string_view block, std::string_view what) const {
    std::unordered_map<Id, std::uint32_t> seen;
    seen.reserve(items.size());
    for (const auto& item : items) {
      auto [it, fresh] = seen.emplace(item.id, item.line);
      if (!fresh)
        fail(item.line, fmt::format("{}: {} {} is defined twice (first at line {}); expected "
                                    "unique {} numbers",
                                    block, what, item.id, it->second, what));
    }
  }

  void check_unique_ids() const {
    check_unique(m_.nodes, "NBLOCK", "node");
    check_unique(m_.elements, "EBLOCK", "element");
  }

  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;
  CdbModel m_;
  int current_section_ = -1;
  int last_real_ = -1;
};

}  // namespace

CdbModel read_cdb_text(std::string_view text, const std::string& name) {
  return Reader(text, name).run();
}

CdbModel read_cdb(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CdbError(Message{Message::Severity::Error, path, 0,
                           "cannot open the file; expected a readable ANSYS archive (.cdb)"});
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  return read_cdb_text(text, path);
}

}  // namespace valsalva::cdb
