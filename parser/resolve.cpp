// Cross-reference checks: every id a keyword names must be defined (elements -> nodes and parts,
// parts -> section/material/EOS, loads -> curves and sets, ...), and ids must be unique.
#include <algorithm>
#include <functional>
#include <optional>
#include <unordered_set>

#include <fmt/format.h>

#include "parser/reader.hpp"

namespace valsalva::deck {

namespace {

enum class Target { Node, Part, Material, Section, Eos, Hourglass, Curve, NodeSet, PartSet, SegmentSet, ShellSet,
                    SolidSet, Shell, Solid, Vector, CoordSys };

std::string_view target_name(Target t) {
  switch (t) {
    case Target::Node: return "node";
    case Target::Part: return "part";
    case Target::Material: return "material";
    case Target::Section: return "section";
    case Target::Eos: return "equation of state";
    case Target::Hourglass: return "hourglass set";
    case Target::Curve: return "curve";
    case Target::NodeSet: return "node set";
    case Target::PartSet: return "part set";
    case Target::SegmentSet: return "segment set";
    case Target::ShellSet: return "shell set";
    case Target::SolidSet: return "solid set";
    case Target::Shell: return "shell element";
    case Target::Solid: return "solid element";
    case Target::Vector: return "vector (*DEFINE_VECTOR)";
    case Target::CoordSys: return "coordinate system (*DEFINE_COORDINATE_)";
  }
  return "id";
}

std::string_view target_keyword(Target t) {
  switch (t) {
    case Target::Node: return "*NODE";
    case Target::Part: return "*PART";
    case Target::Material: return "*MAT_";
    case Target::Section: return "*SECTION_";
    case Target::Eos: return "*EOS_";
    case Target::Hourglass: return "*HOURGLASS";
    case Target::Curve: return "*DEFINE_CURVE";
    case Target::NodeSet: return "*SET_NODE_";
    case Target::PartSet: return "*SET_PART_";
    case Target::SegmentSet: return "*SET_SEGMENT";
    case Target::ShellSet: return "*SET_SHELL_";
    case Target::SolidSet: return "*SET_SOLID";
    case Target::Shell: return "*ELEMENT_SHELL";
    case Target::Solid: return "*ELEMENT_SOLID";
    case Target::Vector: return "*DEFINE_VECTOR";
    case Target::CoordSys: return "*DEFINE_COORDINATE_";
  }
  return "";
}

/// A reference field: when `selector` is set it picks the target from the record (e.g. a contact's
/// SURFATYP), returning false when the field names nothing (e.g. "all parts").
struct Ref {
  std::string_view keyword;
  std::string_view field;
  Target target;
  bool required = false;  ///< 0 is an error (else 0 means "none" / "all")
  std::function<bool(const Record&, Target&)> selector = {};
};

double v(const Record& r, std::string_view f) {
  const int i = r.spec->field_index(f);
  return i >= 0 ? r.values[i] : 0.0;
}

bool contact_side(const Record& r, std::string_view type_field, Target& t) {
  switch (static_cast<int>(v(r, type_field))) {
    case 0: t = Target::SegmentSet; return true;
    case 1: t = Target::ShellSet; return true;
    case 2: case 6: t = Target::PartSet; return true;
    case 3: t = Target::Part; return true;
    case 4: t = Target::NodeSet; return true;
    default: return false;  // 5 all, 7 branch, ...
  }
}

const std::vector<Ref>& references() {
  static const std::vector<Ref> refs = {
      {"*PART", "SECID", Target::Section, true},
      {"*PART", "MID", Target::Material, true},
      {"*PART", "EOSID", Target::Eos},
      {"*PART", "HGID", Target::Hourglass},
      {"*PART_INERTIA", "SECID", Target::Section, true},
      {"*PART_INERTIA", "MID", Target::Material, true},
      {"*PART_INERTIA", "EOSID", Target::Eos},
      {"*PART_INERTIA", "HGID", Target::Hourglass},
      {"*PART_CONTACT", "SECID", Target::Section, true},
      {"*PART_CONTACT", "MID", Target::Material, true},
      {"*PART_CONTACT", "EOSID", Target::Eos},
      {"*PART_CONTACT", "HGID", Target::Hourglass},
      {"*MAT_MOONEY-RIVLIN_RUBBER", "LCID", Target::Curve},
      {"*LOAD_SEGMENT", "LCID", Target::Curve, true},
      {"*LOAD_SEGMENT", "N1", Target::Node, true},
      {"*LOAD_SEGMENT", "N2", Target::Node, true},
      {"*LOAD_SEGMENT", "N3", Target::Node, true},
      {"*LOAD_SEGMENT", "N4", Target::Node},
      {"*LOAD_SEGMENT_SET", "SSID", Target::SegmentSet, true},
      {"*LOAD_SEGMENT_SET", "LCID", Target::Curve, true},
      {"*LOAD_SHELL_SET", "ESID", Target::ShellSet, true},
      {"*LOAD_SHELL_SET", "LCID", Target::Curve, true},
      {"*LOAD_SHELL_ELEMENT", "EID", Target::Shell, true},
      {"*LOAD_SHELL_ELEMENT", "LCID", Target::Curve, true},
      {"*LOAD_NODE_POINT", "NID", Target::Node, true},
      {"*LOAD_NODE_POINT", "LCID", Target::Curve, true},
      {"*LOAD_NODE_SET", "NSID", Target::NodeSet, true},
      {"*LOAD_NODE_SET", "LCID", Target::Curve, true},
      {"*LOAD_BODY_X", "LCID", Target::Curve, true},
      {"*LOAD_BODY_Y", "LCID", Target::Curve, true},
      {"*LOAD_BODY_Z", "LCID", Target::Curve, true},
      {"*BOUNDARY_SPC_NODE", "NID", Target::Node, true},
      {"*BOUNDARY_SPC_SET", "NSID", Target::NodeSet, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_NODE", "NID", Target::Node, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_NODE", "LCID", Target::Curve, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_SET", "NSID", Target::NodeSet, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_SET", "LCID", Target::Curve, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_RIGID", "PID", Target::Part, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_RIGID", "LCID", Target::Curve, true},
      {"*BOUNDARY_PRESCRIBED_MOTION_NODE", "VID", Target::Vector, false,
       [](const Record& r, Target& t) { t = Target::Vector; return v(r, "VID") > 0; }},
      {"*BOUNDARY_PRESCRIBED_MOTION_SET", "VID", Target::Vector, false,
       [](const Record& r, Target& t) { t = Target::Vector; return v(r, "VID") > 0; }},
      {"*INITIAL_VELOCITY", "NSID", Target::NodeSet},
      {"*INITIAL_VELOCITY", "NSIDEX", Target::NodeSet},
      {"*INITIAL_VELOCITY_NODE", "NID", Target::Node, true},
      {"*INITIAL_VELOCITY_GENERATION", "ID", Target::PartSet, false,
       [](const Record& r, Target& t) {
         const int styp = static_cast<int>(v(r, "STYP"));
         t = styp == 2 ? Target::Part : styp == 3 ? Target::NodeSet : Target::PartSet;
         return v(r, "ID") != 0;
       }},
      {"*RIGIDWALL_PLANAR", "NSID", Target::NodeSet},
      {"*RIGIDWALL_PLANAR", "NSIDEX", Target::NodeSet},
      {"*RIGIDWALL_PLANAR_FINITE", "NSID", Target::NodeSet},
      {"*RIGIDWALL_PLANAR_FINITE", "NSIDEX", Target::NodeSet},
      {"*DAMPING_GLOBAL", "LCID", Target::Curve},
      {"*DAMPING_PART_MASS", "PID", Target::Part, true},
      {"*DAMPING_PART_MASS", "LCID", Target::Curve, true},
      {"*DAMPING_PART_MASS_SET", "PSID", Target::PartSet, true},
      {"*DAMPING_PART_MASS_SET", "LCID", Target::Curve, true},
      {"*CONTROL_TIMESTEP", "LCTM", Target::Curve},
      {"*DATABASE_BINARY_D3PLOT", "LCDT", Target::Curve},
      {"*DEFINE_VECTOR", "CID", Target::CoordSys},
      {"*CONSTRAINED_LAGRANGE_IN_SOLID", "LSTRSID", Target::PartSet, true,
       [](const Record& r, Target& t) {
         const int k = static_cast<int>(v(r, "LSTRSTYP"));
         t = k == 1 ? Target::Part : k == 2 ? Target::SegmentSet : Target::PartSet;
         return true;
       }},
      {"*CONSTRAINED_LAGRANGE_IN_SOLID", "ALESID", Target::PartSet, true,
       [](const Record& r, Target& t) {
         t = static_cast<int>(v(r, "ALESTYP")) == 1 ? Target::Part : Target::PartSet;
         return true;
       }},
      {"*ALE_MULTI-MATERIAL_GROUP", "SID", Target::PartSet, true,
       [](const Record& r, Target& t) {
         t = static_cast<int>(v(r, "IDTYPE")) == 1 ? Target::Part : Target::PartSet;
         return true;
       }},
  };
  return refs;
}

class Resolver {
 public:
  Resolver(const Deck& d, Diagnostics& diag) : d_(d), diag_(diag) {}

  void run() {
    index();
    duplicates();
    elements();
    records();
    sets();
  }

  /// Sets named by a load, constraint, contact or output request: their members must exist. An
  /// unused set naming missing entities only gets a warning (decks often carry stale sets).
  std::unordered_set<std::uint64_t> used_sets_;

 private:
  void err(SourceLoc loc, std::string msg) {
    diag_.error(loc.file < d_.files.size() ? d_.files[loc.file] : std::string(), loc.line, std::move(msg));
  }

  void index() {
    solid_ids_.build(d_.solids.id);
    shell_ids_.build(d_.shells.id);
    for (const auto& r : d_.raw)
      if (r.category != Category::Other && r.defined_id > 0)
        raw_ids_.insert(key(r.category, r.defined_id));
    for (const auto& c : d_.curves) curve_ids_.insert(c.id);
    for (const auto& s : d_.sets) set_ids_.insert(key(static_cast<Category>(100 + static_cast<int>(s.kind)), s.id));
  }

  static std::uint64_t key(Category c, Id id) {
    return (static_cast<std::uint64_t>(c) << 48) ^ static_cast<std::uint64_t>(id);
  }

  static std::optional<SetKind> set_kind(Target t) {
    switch (t) {
      case Target::NodeSet: return SetKind::Node;
      case Target::PartSet: return SetKind::Part;
      case Target::SegmentSet: return SetKind::Segment;
      case Target::ShellSet: return SetKind::Shell;
      case Target::SolidSet: return SetKind::Solid;
      default: return std::nullopt;
    }
  }
  void use(Target t, Id id) {
    if (auto k = set_kind(t)) used_sets_.insert(key(static_cast<Category>(100 + static_cast<int>(*k)), id));
  }

  bool exists(Target t, Id id) const {
    switch (t) {
      case Target::Node: return d_.node_index(id) >= 0;
      case Target::Part: return d_.part(id) || raw_ids_.count(key(Category::Part, id));
      case Target::Material: return d_.material(id) || raw_ids_.count(key(Category::Material, id));
      case Target::Section: return d_.section(id) || raw_ids_.count(key(Category::Section, id));
      case Target::Eos: return d_.eos(id) || raw_ids_.count(key(Category::Eos, id));
      case Target::Hourglass: return d_.hourglass(id) != nullptr;
      case Target::Curve: return curve_ids_.count(id) || raw_ids_.count(key(Category::Curve, id));
      case Target::NodeSet: return has_set(SetKind::Node, id);
      case Target::PartSet: return has_set(SetKind::Part, id);
      case Target::SegmentSet: return has_set(SetKind::Segment, id);
      case Target::ShellSet: return has_set(SetKind::Shell, id);
      case Target::SolidSet: return has_set(SetKind::Solid, id);
      case Target::Shell: return shell_ids_.find(id) >= 0;
      case Target::Solid: return solid_ids_.find(id) >= 0;
      case Target::Vector:
        for (const Record* r : d_.all("*DEFINE_VECTOR"))
          if (r->id() == id) return true;
        return false;
      case Target::CoordSys:
        for (const Record* r : d_.of(Category::Define))
          if (r->spec->name.rfind("*DEFINE_COORDINATE", 0) == 0 && r->id() == id) return true;
        return false;
    }
    return false;
  }
  bool has_set(SetKind k, Id id) const {
    return set_ids_.count(key(static_cast<Category>(100 + static_cast<int>(k)), id)) > 0;
  }

  void duplicates() {
    auto dup_nodes = d_.node_lookup.duplicate();
    if (dup_nodes)
      err(d_.nodes.loc[dup_nodes->second], fmt::format("*NODE: node id {} defined twice (first at {}); expected unique "
                                                       "node ids", d_.nodes.id[dup_nodes->second],
                                                       d_.location(d_.nodes.loc[dup_nodes->first])));
    auto element_dups = [&](const IdIndex& idx, const std::vector<Id>& ids, const std::vector<SourceLoc>& loc,
                            const char* kw) {
      if (auto dup = idx.duplicate())
        err(loc[dup->second], fmt::format("{}: element id {} defined twice (first at {}); expected unique element ids",
                                          kw, ids[dup->second], d_.location(loc[dup->first])));
    };
    element_dups(solid_ids_, d_.solids.id, d_.solids.loc, "*ELEMENT_SOLID");
    element_dups(shell_ids_, d_.shells.id, d_.shells.loc, "*ELEMENT_SHELL");
    // Records of one id space (parts, sections, materials, EOS, hourglass, curves, sets).
    std::map<std::uint64_t, SourceLoc> seen;
    auto check = [&](std::uint64_t k, SourceLoc loc, const std::string& what, Id id) {
      auto [it, fresh] = seen.insert({k, loc});
      if (!fresh)
        err(loc, fmt::format("{} {} defined twice (first at {}); expected unique ids", what, id,
                             d_.location(it->second)));
    };
    for (const auto& r : d_.records) {
      const Category c = r.spec->category;
      if (r.spec->id_field < 0) continue;
      if (c == Category::Part || c == Category::Material || c == Category::Section || c == Category::Eos ||
          c == Category::Hourglass)
        check(key(c, r.id()), r.loc, std::string(category_name(c)), r.id());
    }
    for (const auto& r : d_.raw)
      if (r.category != Category::Other && r.category != Category::Set && r.category != Category::Curve &&
          r.defined_id > 0)
        check(key(r.category, r.defined_id), r.loc, std::string(category_name(r.category)), r.defined_id);
    for (const auto& c : d_.curves) check(key(Category::Curve, c.id), c.loc, "curve", c.id);
    for (const auto& s : d_.sets)
      check(key(static_cast<Category>(100 + static_cast<int>(s.kind)), s.id), s.loc,
            std::string(set_kind_name(s.kind)) + " set", s.id);
  }

  void missing(SourceLoc loc, const std::string& who, std::string_view field, Target t, Id id) {
    err(loc, fmt::format("{} field {}: {} {} is not defined; expected a {} with that id", who, field, target_name(t), id,
                         target_keyword(t)));
  }

  void elements() {
    const Solids& s = d_.solids;
    for (std::size_t e = 0; e < s.size(); ++e) {
      const std::string who = fmt::format("*ELEMENT_SOLID {}", s.id[e]);
      if (!exists(Target::Part, s.pid[e])) missing(s.loc[e], who, "PID", Target::Part, s.pid[e]);
      for (int k = 0; k < 8; ++k) {
        const Id n = s.n[e][k];
        if (n == 0 && k >= 4) continue;  // degenerate: unused corner
        if (n == 0 || d_.node_index(n) < 0) missing(s.loc[e], who, fmt::format("N{}", k + 1), Target::Node, n);
      }
    }
    for (const auto& [e, nn] : s.extra)
      for (int k = 0; k < 2; ++k)
        if (nn[k] != 0 && d_.node_index(nn[k]) < 0)
          missing(s.loc[e], fmt::format("*ELEMENT_SOLID {}", s.id[e]), fmt::format("N{}", 9 + k), Target::Node, nn[k]);
    const Shells& sh = d_.shells;
    for (std::size_t e = 0; e < sh.size(); ++e) {
      const std::string who = fmt::format("*ELEMENT_SHELL {}", sh.id[e]);
      if (!exists(Target::Part, sh.pid[e])) missing(sh.loc[e], who, "PID", Target::Part, sh.pid[e]);
      for (int k = 0; k < 4; ++k) {
        const Id n = sh.n[e][k];
        if (n == 0 || d_.node_index(n) < 0) missing(sh.loc[e], who, fmt::format("N{}", k + 1), Target::Node, n);
      }
    }
    const Beams& b = d_.beams;
    for (std::size_t e = 0; e < b.size(); ++e) {
      const std::string who = fmt::format("*ELEMENT_BEAM {}", b.id[e]);
      if (!exists(Target::Part, b.pid[e])) missing(b.loc[e], who, "PID", Target::Part, b.pid[e]);
      for (int k = 0; k < 3; ++k) {
        const Id n = b.n[e][k];
        if (n == 0 && k == 2) continue;  // orientation node is optional
        if (n == 0 || d_.node_index(n) < 0) missing(b.loc[e], who, fmt::format("N{}", k + 1), Target::Node, n);
      }
    }
    const ThickShells& t = d_.tshells;
    for (std::size_t e = 0; e < t.size(); ++e) {
      const std::string who = fmt::format("*ELEMENT_TSHELL {}", t.id[e]);
      if (!exists(Target::Part, t.pid[e])) missing(t.loc[e], who, "PID", Target::Part, t.pid[e]);
      for (int k = 0; k < 8; ++k) {
        const Id n = t.n[e][k];
        if (n == 0 || d_.node_index(n) < 0) missing(t.loc[e], who, fmt::format("N{}", k + 1), Target::Node, n);
      }
    }
  }

  void records() {
    for (const auto& r : d_.records) {
      for (const Ref& ref : references()) {
        if (ref.keyword != r.spec->name) continue;
        const int i = r.spec->field_index(ref.field);
        if (i < 0) continue;
        const Id id = static_cast<Id>(r.values[i]);
        Target t = ref.target;
        if (ref.selector && !ref.selector(r, t)) continue;
        const std::string who = fmt::format("{}{}", r.keyword, r.id() ? fmt::format(" {}", r.id()) : std::string());
        if (id == 0) {
          if (ref.required)
            err(r.loc_of(ref.field),
                fmt::format("{} field {}: missing; expected the id of a {}", who, ref.field, target_name(t)));
          continue;
        }
        // Negative curve ids name *DEFINE_FUNCTION in some fields; negative set ids are not ids.
        const Id look = (t == Target::Curve) ? std::llabs(id) : id;
        use(t, look);
        if (!exists(t, look)) missing(r.loc_of(ref.field), who, ref.field, t, look);
      }
      if (r.spec->name == "*MAT_HEART_TISSUE") {
        const double aopt = v(r, "AOPT");
        if (aopt < 0 && !exists(Target::CoordSys, static_cast<Id>(-aopt)))
          missing(r.loc_of("AOPT"), fmt::format("{} {}", r.keyword, r.id()), "AOPT", Target::CoordSys, static_cast<Id>(-aopt));
      }
      if (r.spec->category == Category::Contact) contact(r);
      if (r.spec->name.rfind("*DATABASE_HISTORY_", 0) == 0) history(r);
    }
  }

  void contact(const Record& r) {
    const std::string who = r.keyword;
    Target t;
    for (auto [id_f, type_f] : {std::pair{"SURFA", "SURFATYP"}, std::pair{"SURFB", "SURFBTYP"}}) {
      const Id id = static_cast<Id>(v(r, id_f));
      if (!contact_side(r, type_f, t)) continue;
      if (id == 0) {
        // Single-surface contacts may leave SURFA = 0 (all parts) and always leave SURFB = 0.
        if (std::string_view(id_f) == "SURFA" && r.spec->name != "*CONTACT_AUTOMATIC_SINGLE_SURFACE")
          err(r.loc_of(id_f), fmt::format("{} field {}: missing; expected the id of a {}", who, id_f, target_name(t)));
        continue;
      }
      use(t, id);
      if (!exists(t, id)) missing(r.loc_of(id_f), who, id_f, t, id);
    }
  }

  void history(const Record& r) {
    const std::string& n = r.spec->name;
    Target t = Target::Node;
    if (n.find("_NODE_SET") != std::string::npos) t = Target::NodeSet;
    else if (n.find("_SOLID_SET") != std::string::npos) t = Target::SolidSet;
    else if (n.find("_SHELL_SET") != std::string::npos) t = Target::ShellSet;
    else if (n.find("_SOLID") != std::string::npos) t = Target::Solid;
    else if (n.find("_SHELL") != std::string::npos) t = Target::Shell;
    for (const auto& e : r.list)
      for (std::size_t k = 0; k < e.size(); ++k) {
        if (n.size() > 3 && n.substr(n.size() - 3) == "_ID" && k > 0) break;
        const Id id = static_cast<Id>(e[k]);
        if (id <= 0) continue;
        use(t, id);
        if (!exists(t, id)) missing(r.loc, r.keyword, "ID", t, id);
      }
  }

  void sets() {
    for (const auto& s : d_.sets) {
      if (s.unsupported) continue;
      const std::string who = fmt::format("{} {}", s.keyword, s.id);
      const bool used = used_sets_.count(key(static_cast<Category>(100 + static_cast<int>(s.kind)), s.id)) > 0;
      auto missing = [&](SourceLoc loc, const std::string& w, std::string_view field, Target t, Id id) {
        if (used) {
          this->missing(loc, w, field, t, id);
          return;
        }
        diag_.warning(loc.file < d_.files.size() ? d_.files[loc.file] : std::string(), loc.line,
                      fmt::format("{} field {}: {} {} is not defined (the set is not used)", w, field,
                                  target_name(t), id));
      };
      for (Id id : s.ids) {
        Target t = Target::Node;
        switch (s.kind) {
          case SetKind::Node: t = Target::Node; break;
          case SetKind::Part: t = Target::Part; break;
          case SetKind::Shell: t = Target::Shell; break;
          case SetKind::Solid: t = Target::Solid; break;
          default: continue;
        }
        if (!exists(t, id)) {
          missing(s.loc, who, "member", t, id);
          break;  // one message per set is enough
        }
      }
      bool reported = false;
      for (const auto& seg : s.segments) {
        for (int k = 0; k < 4 && !reported; ++k)
          if (d_.node_index(seg[k]) < 0) {
            missing(s.loc, who, fmt::format("N{}", k + 1), Target::Node, seg[k]);
            reported = true;
          }
        if (reported) break;
      }
    }
  }

  const Deck& d_;
  Diagnostics& diag_;
  IdIndex solid_ids_, shell_ids_;
  std::unordered_set<std::uint64_t> raw_ids_, set_ids_;
  std::unordered_set<Id> curve_ids_;
};

}  // namespace

void resolve_references(const Deck& deck, Diagnostics& diag) {
  Resolver r(deck, diag);
  try {
    r.run();
  } catch (const TooManyErrors&) {
  }
}

}  // namespace valsalva::deck
