// The translation proper: plan each element (LS-DYNA nodes, material, thickness, part group), form
// the parts, then emit records, elements, sets and segments into a Deck.
#include "parser/cdb/translate.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>

#include "core/text.hpp"
#include "parser/cdb/element_types.hpp"
#include "parser/cdb/geometry.hpp"
#include "parser/cdb/reader.hpp"
#include "parser/cdb/segments.hpp"
#include "parser/cdb/shapes.hpp"

namespace valsalva::cdb {

std::string_view part_by_name(PartBy p) {
  switch (p) {
    case PartBy::Type: return "type";
    case PartBy::Mat: return "mat";
    case PartBy::Real: return "real";
    case PartBy::Component: return "component";
  }
  return "?";
}

std::optional<PartBy> parse_part_by(std::string_view s) {
  const std::string l = core::lower(s);
  for (PartBy p : {PartBy::Type, PartBy::Mat, PartBy::Real, PartBy::Component})
    if (l == part_by_name(p)) return p;
  return std::nullopt;
}

namespace {

using Thickness = std::array<double, 4>;

/// One element that goes into the deck.
struct Planned {
  const CdbElement* e = nullptr;
  const ElementType* type = nullptr;
  bool solid = false;
  DynaSolid sn;                  // solids
  std::array<Id, 4> qn{};        // shells
  int mat = 0;                   // after a layered section's material stands in for MAT 0
  std::optional<Thickness> thick;  // shells
  long group = 0;                // value of the --part-by attribute
  std::size_t part = 0;
};

struct Part {
  bool solid = false;
  long group = 0;
  int mat = 0;
  std::optional<Thickness> thick;
  std::string label;                // the group, e.g. "MAT 1"
  std::set<std::string> names;      // ANSYS element names in the part
  const CdbElement* first = nullptr;
  std::size_t count = 0;
  Id pid = 0;
  int mid = 0;
  std::string title;
};

class Translator {
 public:
  Translator(const CdbModel& m, const TranslateOptions& o) : m_(m), opt_(o) {}

  Translation run() {
    out_.warnings = m_.warnings;
    copy_nodes();
    plan_elements();
    orient_solids();
    form_parts();
    emit_parts();
    emit_elements();
    emit_component_sets();
    emit_segments();
    out_.deck.files = {m_.file};
    out_.deck.title = !m_.title.empty() ? m_.title : std::filesystem::path(m_.file).stem().string();
    out_.deck.reindex();
    header();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::uint32_t line, std::string text) const {
    throw CdbError(Message{Message::Severity::Error, m_.file, line, std::move(text)});
  }
  void warn(std::uint32_t line, std::string text) {
    out_.warnings.push_back(Message{Message::Severity::Warning, m_.file, line, std::move(text)});
  }

  const CdbNode& node(Id id) const { return m_.nodes[node_index_.at(id)]; }

  void copy_nodes() {
    deck::Nodes& n = out_.deck.nodes;
    const std::size_t count = m_.nodes.size();
    n.id.reserve(count);
    n.x.reserve(count);
    for (const CdbNode& c : m_.nodes) {
      node_index_[c.id] = n.id.size();
      n.id.push_back(c.id);
      n.x.push_back(c.x);
      n.loc.push_back({0, c.line});
    }
    n.tc.assign(count, 0);
    n.rc.assign(count, 0);
    out_.report.nodes = count;
  }

  std::string defined_types() const {
    std::string s;
    for (const auto& [itype, t] : m_.types) s += fmt::format("{}{}", s.empty() ? "" : ", ", itype);
    return s;
  }

  /// Thickness T1..T4 of a shell from its section, else its real constants, else the option.
  std::optional<Thickness> shell_thickness(const CdbElement& e, const ElementType& t) const {
    if (const Section* s = m_.section(e.section); s && s->type == "SHELL" && s->shell_thickness() > 0) {
      const double th = s->shell_thickness();
      return Thickness{th, th, th, th};
    }
    if (const RealSet* r = m_.real(e.real)) {
      // SHELL163 keeps SHRF and NIP before T1..T4; the others start with TK(I)..TK(L).
      const std::size_t first = t.number == 163 ? 2 : 0;
      if (r->values.size() > first && r->values[first] > 0) {
        Thickness th;
        for (std::size_t k = 0; k < 4; ++k) {
          const std::size_t i = first + k;
          // MAPDL: a blank TK(J), TK(K), TK(L) defaults to TK(I).
          th[k] = i < r->values.size() && r->values[i] > 0 ? r->values[i] : r->values[first];
        }
        return th;
      }
    }
    if (opt_.shell_thickness) {
      const double th = *opt_.shell_thickness;
      return Thickness{th, th, th, th};
    }
    return std::nullopt;
  }

  long group_of(const CdbElement& e, int mat) {
    switch (opt_.part_by) {
      case PartBy::Type: return e.type;
      case PartBy::Mat: return mat;
      case PartBy::Real: return e.real;
      case PartBy::Component: {
        auto it = element_component_.find(e.id);
        return it == element_component_.end() ? -1 : static_cast<long>(it->second);
      }
    }
    return 0;
  }

  void plan_elements() {
    if (opt_.part_by == PartBy::Component) {
      // An element in several components goes with the first one in the file.
      std::size_t shared = 0;
      for (std::size_t c = 0; c < m_.components.size(); ++c) {
        if (m_.components[c].entity != Component::Entity::Element) continue;
        for (Id id : m_.components[c].ids)
          if (!element_component_.emplace(id, c).second) ++shared;
      }
      if (shared)
        warn(0, fmt::format("--part-by component: {} element memberships overlap; an element in "
                            "several components goes to the part of the first one in the file",
                            shared));
    }
    std::map<std::string, std::pair<std::size_t, std::uint32_t>> skipped;
    struct ByShape {  // a type translated by its shape that is warned about: quadratic or not structural
      const ElementInfo* info = nullptr;
      std::size_t count = 0;
      std::uint32_t line = 0;
    };
    std::map<std::string, ByShape> by_shape;
    std::map<int, std::uint32_t> layered;  // section id -> its SECTYPE line
    for (const CdbElement& e : m_.elements) {
      const ElementType* t = m_.type(e.type);
      if (!t)
        fail(e.line, m_.types.empty()
                         ? fmt::format("EBLOCK: element {} has element type {}, but no ET or "
                                       "ETBLOCK defines any element type; expected ET,{},<number> "
                                       "before the EBLOCK",
                                       e.id, e.type, e.type)
                         : fmt::format("EBLOCK: element {} has element type {}, which no ET or "
                                       "ETBLOCK defines; expected one of the defined types {}",
                                       e.id, e.type, defined_types()));
      const ElementInfo* info = element_info(t->number);
      const Topology topo = info ? info->topology : Topology::Unsupported;
      if (topo == Topology::Unsupported) {
        auto& s = skipped[t->name];
        if (s.first++ == 0) s.second = e.line;
        continue;
      }
      Planned p;
      p.e = &e;
      p.type = t;
      p.solid = is_solid(topo);
      std::string why;
      if (p.solid) {
        auto s = dyna_solid(topo, e.nodes, &why);
        if (!s) fail(e.line, fmt::format("EBLOCK: element {} ({}) {}", e.id, t->name, why));
        p.sn = *s;
      } else {
        auto q = dyna_shell(topo, e.nodes, &why);
        if (!q) fail(e.line, fmt::format("EBLOCK: element {} ({}) {}", e.id, t->name, why));
        p.qn = *q;
      }
      for (Id n : e.nodes)
        if (n != 0 && !node_index_.count(n))
          fail(e.line, fmt::format("EBLOCK: element {} ({}) names node {}, which no NBLOCK "
                                   "defines; expected a node number from the NBLOCK",
                                   e.id, t->name, n));
      if (is_quadratic(topo)) ++out_.report.reduced;
      if (is_quadratic(topo) || !info->physics.empty()) {
        ByShape& b = by_shape[t->name];
        if (b.count == 0) b = {info, 0, e.line};
        ++b.count;
      }
      p.mat = e.mat;
      if (!p.solid) {
        const Section* sec = m_.section(e.section);
        if (sec && sec->type == "SHELL" && !sec->layers.empty()) {
          if (p.mat == 0) p.mat = sec->layers.front().mat;  // a layered shell's material
          if (sec->layers.size() > 1) layered.emplace(sec->id, sec->line);
        }
        p.thick = shell_thickness(e, *t);
      }
      p.group = group_of(e, p.mat);
      ++out_.report.translated[t->name];
      element_plan_[e.id] = plans_.size();
      plans_.push_back(p);
    }
    for (const auto& [name, b] : by_shape) {
      const Topology topo = b.info->topology;
      const std::string corners = fmt::format("reduced to their {} corner nodes ({}); mid-side "
                                              "nodes stay in *NODE, unattached",
                                              corner_count(topo), dyna_form(topo));
      if (b.info->physics.empty())  // structural, quadratic
        warn(b.line, fmt::format("{}: {} quadratic elements {}", name, b.count, corners));
      else
        warn(b.line, fmt::format("{} ({}): {} elements translated by their shape as {}{}; what "
                                 "ANSYS models with them (degrees of freedom, KEYOPTs, real "
                                 "constants other than a shell thickness) does not carry over, "
                                 "the deck's material and section decide",
                                 name, b.info->physics, b.count, dyna_kind(topo),
                                 is_quadratic(topo) ? ", " + corners
                                                    : fmt::format(" ({})", dyna_form(topo))));
    }
    for (const auto& [name, s] : skipped) {
      warn(s.second, fmt::format("{}: {} elements skipped (no LS-DYNA counterpart in translate); "
                                 "the deck is written without them",
                                 name, s.first));
      out_.report.skipped[name] = s.first;
    }
    for (const auto& [sec, line] : layered)
      warn(line, fmt::format("SECTYPE {}: a layered shell section becomes one homogeneous "
                             "*SECTION_SHELL of the total thickness and the first layer's material",
                             sec));
  }

  std::array<Point, 8> coords(const std::array<Id, 8>& n) const {
    std::array<Point, 8> x;
    for (int k = 0; k < 8; ++k) x[k] = node(n[k]).x;
    return x;
  }

  void orient_solids() {
    std::size_t irregular = 0, bad = 0;
    std::uint32_t first_irregular = 0, first_bad = 0, first_flip = 0;
    for (Planned& p : plans_) {
      if (!p.solid) continue;
      ++out_.report.shapes[std::string(shape_name(p.sn.shape))];
      if (p.sn.shape == SolidShape::Irregular) {
        if (irregular++ == 0) first_irregular = p.e->line;
        continue;
      }
      auto x = coords(p.sn.n);
      if (positively_oriented(x, p.sn.shape)) continue;
      // ANSYS orders nodes so that volumes are positive; an element that is inside out in the CDB
      // (or in our mapping) would stop an explicit run at once, so it is reordered.
      DynaSolid r = reversed(p.sn);
      if (solid_volume(x, p.sn.shape) < 0 && positively_oriented(coords(r.n), r.shape)) {
        p.sn = r;
        if (out_.report.flipped++ == 0) first_flip = p.e->line;
      } else if (bad++ == 0) {
        first_bad = p.e->line;
      }
    }
    if (irregular)
      warn(first_irregular, fmt::format("EBLOCK: {} solids repeat nodes in a pattern that is "
                                        "neither a tetrahedron, a wedge nor a pyramid; written as "
                                        "given",
                                        irregular));
    if (out_.report.flipped)
      warn(first_flip, fmt::format("EBLOCK: {} solids were inside out (negative volume) and were "
                                   "reordered",
                                   out_.report.flipped));
    if (bad)
      warn(first_bad, fmt::format("EBLOCK: {} solids are distorted (a negative corner Jacobian or "
                                  "no volume); written as given",
                                  bad));
  }

  std::string group_label(long g) const {
    switch (opt_.part_by) {
      case PartBy::Type: return fmt::format("TYPE {}", g);
      case PartBy::Mat: return fmt::format("MAT {}", g);
      case PartBy::Real: return fmt::format("REAL {}", g);
      case PartBy::Component:
        return g < 0 ? std::string("NOT IN A COMPONENT") : m_.components[g].name;
    }
    return "";
  }

  void form_parts() {
    using Key = std::tuple<bool, long, int, bool, Thickness>;
    std::map<Key, std::size_t> index;
    for (Planned& p : plans_) {
      Key k{p.solid, p.group, p.mat, p.thick.has_value(), p.thick.value_or(Thickness{})};
      auto [it, fresh] = index.emplace(k, parts_.size());
      if (fresh) {
        Part part;
        part.solid = p.solid;
        part.group = p.group;
        part.mat = p.mat;
        part.thick = p.thick;
        part.label = group_label(p.group);
        part.first = p.e;
        parts_.push_back(part);
      }
      p.part = it->second;
      Part& part = parts_[it->second];
      part.names.insert(p.type->name);
      ++part.count;
    }
    // Part ids: the group's number where it is one (TYPE/MAT/REAL n -> PID n), else the next free.
    std::map<long, std::size_t> per_group;
    for (const Part& p : parts_) ++per_group[p.group];
    std::set<Id> used;
    if (opt_.part_by != PartBy::Component)
      for (Part& p : parts_)
        if (p.group > 0 && !used.count(p.group)) {
          p.pid = p.group;
          used.insert(p.pid);
        }
    Id next = used.empty() ? 1 : *used.rbegin() + 1;
    for (Part& p : parts_)
      if (p.pid == 0) {
        while (used.count(next)) ++next;
        p.pid = next;
        used.insert(next++);
      }
    // Material ids: the ANSYS number; elements without one share a placeholder after the others.
    int max_mat = 0;
    for (const auto& [id, mat] : m_.materials) max_mat = std::max(max_mat, id);
    for (const Part& p : parts_) max_mat = std::max(max_mat, p.mat);
    for (Part& p : parts_) {
      p.mid = p.mat > 0 ? p.mat : max_mat + 1;
      std::string names;
      for (const std::string& n : p.names) names += (names.empty() ? "" : "/") + n;
      p.title = p.label + " " + names;
      if (per_group[p.group] > 1) {
        if (opt_.part_by != PartBy::Mat) p.title += fmt::format(" MAT {}", p.mat);
        if (p.thick) p.title += fmt::format(" T {}", (*p.thick)[0]);
      }
      if (p.title.size() > 70) p.title.resize(70);
      if (!p.solid && !p.thick)
        fail(p.first->line,
             fmt::format("EBLOCK: shell part {} ({}) has no thickness: its elements (the first is "
                         "element {}) have no SECTYPE/SECDATA shell section and no R/RLBLOCK "
                         "thickness; expected a section or real constant in the CDB, or "
                         "--shell-thickness T",
                         p.pid, p.title, p.first->id));
    }
    if (opt_.part_by == PartBy::Component) {
      std::size_t loose = 0;
      for (const Part& p : parts_)
        if (p.group < 0) loose += p.count;
      if (loose)
        warn(0, fmt::format("--part-by component: {} elements are in no element component; they "
                            "form the part(s) 'NOT IN A COMPONENT'",
                            loose));
    }
    out_.report.parts = parts_.size();
  }

  void emit_parts() {
    std::vector<deck::Record> sections, materials;
    std::set<int> mats_done;
    for (const Part& p : parts_) {
      deck::Record part = deck::new_record("*PART");
      part.title = p.title;
      part.set_text("HEADING", p.title);
      part.set("PID", static_cast<double>(p.pid));
      part.set("SECID", static_cast<double>(p.pid));
      part.set("MID", p.mid);
      part.loc = {0, p.first->line};
      out_.deck.records.push_back(std::move(part));

      deck::Record sec = deck::new_record(p.solid ? "*SECTION_SOLID" : "*SECTION_SHELL");
      sec.set("SECID", static_cast<double>(p.pid));
      sec.set("ELFORM", p.solid ? 1 : 2);
      if (p.thick)
        for (int k = 0; k < 4; ++k) sec.set(fmt::format("T{}", k + 1), (*p.thick)[k]);
      sec.loc = {0, p.first->line};
      sections.push_back(std::move(sec));

      if (mats_done.insert(p.mid).second) materials.push_back(material(p));
    }
    // Solid sections first, then shell sections, so that each keyword forms one block.
    std::stable_partition(sections.begin(), sections.end(),
                          [](const deck::Record& r) { return r.keyword == "*SECTION_SOLID"; });
    for (auto& r : sections) out_.deck.records.push_back(std::move(r));
    for (auto& r : materials) out_.deck.records.push_back(std::move(r));
  }

  deck::Record material(const Part& p) {
    const Material* m = p.mat > 0 ? m_.material(p.mat) : nullptr;
    auto prop = [&](const char* label) { return m ? m->find(label) : nullptr; };
    const MaterialProperty* ex = prop("EX");
    const MaterialProperty* dens = prop("DENS");
    const MaterialProperty* pr = prop("PRXY") ? prop("PRXY") : prop("NUXY");
    const std::uint32_t line = m && !m->props.empty() ? m->props.front().line : p.first->line;
    deck::Record r = deck::new_record("*MAT_ELASTIC");
    r.keyword = "*MAT_ELASTIC_TITLE";
    r.options |= deck::kOptTitle;
    r.set("MID", p.mid);
    r.loc = {0, line};
    std::string missing;
    if (!ex) missing += "EX";
    if (!dens) missing += missing.empty() ? "DENS" : ", DENS";
    // MAPDL's default Poisson ratio is 0.3 when none is given.
    const double nu = pr ? pr->value : 0.3;
    r.set("E", ex ? ex->value : 1.0);
    r.set("RO", dens ? dens->value : 1.0);
    r.set("PR", nu);
    if (missing.empty()) {
      r.title = p.mat > 0 ? fmt::format("ANSYS MAT {}", p.mat) : "ANSYS MAT 0";
      if (!pr)
        warn(line, fmt::format("MP: material {} has no PRXY/NUXY; PR = 0.3 (the MAPDL default)",
                               p.mat));
    } else {
      const std::string what = p.mat > 0 ? fmt::format("material {}", p.mat)
                                         : std::string("elements without a material (MAT 0)");
      r.title = fmt::format("PLACEHOLDER for {}: no {} in the CDB", what, missing);
      warn(line, fmt::format("MP: {} has no {}; *MAT_ELASTIC {} is a placeholder (E = {}, RO = {}, "
                             "PR = {}) to be replaced",
                             what, missing, p.mid, ex ? ex->value : 1.0,
                             dens ? dens->value : 1.0, nu));
      out_.report.placeholder_materials.push_back(p.mid);
      placeholder_notes_.push_back(fmt::format("MID {}: PLACEHOLDER for {} (no {} in the CDB); "
                                               "replace RO, E, PR before running",
                                               p.mid, what, missing));
    }
    if (m) {
      for (const MaterialProperty& q : m->props)
        if (q.temperatures > 1 && (q.label == "EX" || q.label == "DENS" || q.label == "PRXY" ||
                                   q.label == "NUXY")) {
          warn(q.line, fmt::format("MPDATA: {} of material {} is given at {} temperatures; the "
                                   "first is used",
                                   q.label, p.mat, q.temperatures));
        }
      std::string aniso;
      for (const char* l : {"EY", "EZ", "GXY", "GYZ", "GXZ", "PRYZ", "PRXZ", "NUYZ", "NUXZ"})
        if (const MaterialProperty* q = m->find(l); q && !(ex && q->label[0] == 'E' && q->value == ex->value))
          aniso += (aniso.empty() ? "" : ", ") + q->label;
      if (!aniso.empty())
        warn(line, fmt::format("MP: material {} also gives {}; *MAT_ELASTIC is isotropic and "
                               "uses EX, PRXY/NUXY and DENS only",
                               p.mat, aniso));
    }
    return r;
  }

  void emit_elements() {
    deck::Solids& s = out_.deck.solids;
    deck::Shells& q = out_.deck.shells;
    std::set<Id> used;
    for (const Planned& p : plans_) {
      const Id pid = parts_[p.part].pid;
      if (p.solid) {
        s.id.push_back(p.e->id);
        s.pid.push_back(pid);
        s.n.push_back(p.sn.n);
        s.loc.push_back({0, p.e->line});
        used.insert(p.sn.n.begin(), p.sn.n.end());
      } else {
        q.id.push_back(p.e->id);
        q.pid.push_back(pid);
        q.n.push_back(p.qn);
        q.loc.push_back({0, p.e->line});
        q.extra.push_back(deck::Shells::kNone);
        q.thick.push_back({0, 0, 0, 0});
        q.beta.push_back(0);
        used.insert(p.qn.begin(), p.qn.end());
      }
    }
    out_.report.solids = s.size();
    out_.report.shells = q.size();
    out_.report.corner_nodes = used.size();
  }

  void add_set(deck::SetKind kind, const char* keyword, const std::string& title,
               std::vector<Id> ids, std::uint32_t line) {
    deck::Set set;
    set.kind = kind;
    set.id = static_cast<deck::Id>(out_.deck.sets.size() + 1);
    set.title = title;
    set.keyword = keyword;
    set.ids = std::move(ids);
    set.loc = {0, line};
    out_.deck.sets.push_back(std::move(set));
    ++out_.report.sets;
  }

  void emit_component_sets() {
    for (const Component& c : m_.components) {
      if (c.entity == Component::Entity::Node) {
        std::vector<Id> ids;
        std::size_t missing = 0;
        for (Id id : c.ids) {
          if (node_index_.count(id)) ids.push_back(id);
          else ++missing;
        }
        if (missing)
          warn(c.line, fmt::format("CMBLOCK: {} of the {} nodes of component {} are not in the "
                                   "NBLOCK; left out of its set",
                                   missing, c.ids.size(), c.name));
        if (ids.empty()) {
          warn(c.line, fmt::format("CMBLOCK: component {} has no node of the deck; no set written",
                                   c.name));
          continue;
        }
        add_set(deck::SetKind::Node, "*SET_NODE_LIST_TITLE", c.name, std::move(ids), c.line);
        continue;
      }
      std::vector<Id> solids, shells;
      std::map<std::string, std::size_t> skipped;
      std::size_t missing = 0;
      for (Id id : c.ids) {
        auto it = element_plan_.find(id);
        if (it != element_plan_.end()) {
          (plans_[it->second].solid ? solids : shells).push_back(id);
          continue;
        }
        const CdbElement* e = element(id);
        if (!e) {
          ++missing;
          continue;
        }
        ++skipped[m_.type(e->type)->name];
      }
      for (const auto& [name, n] : skipped)
        warn(c.line, fmt::format("CMBLOCK: {} of the {} elements of component {} are {} (skipped); "
                                 "they are in no set",
                                 n, c.ids.size(), c.name, name));
      if (missing)
        warn(c.line, fmt::format("CMBLOCK: {} of the {} elements of component {} are not in the "
                                 "EBLOCK; left out",
                                 missing, c.ids.size(), c.name));
      if (solids.empty() && shells.empty())
        warn(c.line, fmt::format("CMBLOCK: component {} has no translated element; no set written",
                                 c.name));
      if (!solids.empty())
        add_set(deck::SetKind::Solid, "*SET_SOLID_TITLE", c.name, std::move(solids), c.line);
      if (!shells.empty())
        add_set(deck::SetKind::Shell, "*SET_SHELL_LIST_TITLE", c.name, std::move(shells), c.line);
    }
  }

  const CdbElement* element(Id id) {
    if (element_index_.empty())
      for (std::size_t k = 0; k < m_.elements.size(); ++k) element_index_[m_.elements[k].id] = k;
    auto it = element_index_.find(id);
    return it == element_index_.end() ? nullptr : &m_.elements[it->second];
  }

  void emit_segments() {
    for (const std::string& name : opt_.segments) {
      const Component* c = m_.component(name);
      if (!c || c->entity != Component::Entity::Element) {
        std::string names;
        for (const Component& k : m_.components)
          if (k.entity == Component::Entity::Element) names += (names.empty() ? "" : ", ") + k.name;
        fail(0, fmt::format("--segments {}: the CDB has no element component of that name; "
                            "expected one of: {}",
                            name, names.empty() ? "(none)" : names));
      }
      std::vector<DynaSolid> solids;
      std::vector<std::array<Id, 4>> shells;
      for (Id id : c->ids) {
        auto it = element_plan_.find(id);
        if (it == element_plan_.end()) continue;
        const Planned& p = plans_[it->second];
        if (p.solid) solids.push_back(p.sn);
        else shells.push_back(p.qn);
      }
      if (solids.empty() && shells.empty())
        fail(c->line, fmt::format("--segments {}: component {} has no translated solid or shell; "
                                  "expected an element component of solids",
                                  name, c->name));
      // Solids give their outer faces; a shell is a segment itself (its normal as written).
      std::vector<std::array<Id, 4>> segs = outer_faces(solids);
      segs.insert(segs.end(), shells.begin(), shells.end());
      deck::Set set;
      set.kind = deck::SetKind::Segment;
      set.id = static_cast<deck::Id>(out_.deck.sets.size() + 1);
      set.title = c->name;
      set.keyword = "*SET_SEGMENT_TITLE";
      set.segments = std::move(segs);
      set.seg_attr.assign(set.segments.size(), {0, 0, 0, 0});
      set.loc = {0, c->line};
      out_.report.segments += set.segments.size();
      out_.deck.sets.push_back(std::move(set));
      ++out_.report.sets;
    }
  }

  void header() {
    const TranslateReport& r = out_.report;
    std::string h = fmt::format("Translated by valsalva translate from {}\n", m_.file);
    if (!m_.origin.empty()) h += fmt::format("CDB written by: {}\n", m_.origin);
    if (!m_.title.empty()) h += fmt::format("ANSYS title: {}\n", m_.title);
    h += "Units: LS-DYNA has none; values are copied as the CDB gives them";
    if (!m_.units.empty()) h += fmt::format(" (/UNITS,{})", m_.units);
    h += "\n";
    for (const std::string& u : m_.unit_hints) h += fmt::format("  unit hint: {}\n", u);
    h += fmt::format("Nodes: {} (every NBLOCK node); {} of them are used by element corners\n",
                     r.nodes, r.corner_nodes);
    for (const auto& [name, n] : r.translated) h += fmt::format("Elements: {} {}\n", n, name);
    for (const auto& [name, n] : r.skipped) h += fmt::format("Skipped: {} {}\n", n, name);
    h += fmt::format("Parts (--part-by {}):\n", part_by_name(opt_.part_by));
    for (const Part& p : parts_)
      h += fmt::format("  PID {} SECID {} MID {}: {} ({} elements)\n", p.pid, p.pid, p.mid, p.title,
                       p.count);
    for (const std::string& n : placeholder_notes_) h += n + "\n";
    if (!out_.deck.sets.empty()) h += "Sets (from CMBLOCK components and --segments):\n";
    for (const deck::Set& s : out_.deck.sets)
      h += fmt::format("  SID {} {}: {} ({} {})\n", s.id, s.keyword, s.title,
                       s.kind == deck::SetKind::Segment ? s.segments.size() : s.ids.size(),
                       s.kind == deck::SetKind::Segment ? "segments" : "members");
    out_.write.header_comment = h;
  }

  const CdbModel& m_;
  const TranslateOptions& opt_;
  Translation out_;
  std::unordered_map<Id, std::size_t> node_index_;
  std::unordered_map<Id, std::size_t> element_plan_;   // element id -> plans_ index
  std::unordered_map<Id, std::size_t> element_index_;  // element id -> m_.elements index
  std::unordered_map<Id, std::size_t> element_component_;
  std::vector<Planned> plans_;
  std::vector<Part> parts_;
  std::vector<std::string> placeholder_notes_;
};

}  // namespace

Translation translate(const CdbModel& model, const TranslateOptions& opt) {
  return Translator(model, opt).run();
}

Translation translate_file(const TranslateOptions& opt) {
  CdbModel m = read_cdb(opt.input);
  return translate(m, opt);
}

}  // namespace valsalva::cdb
