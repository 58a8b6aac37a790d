// Declarations of the contact keywords (common layout: cards 1-3, optional cards A-G).
#include "parser/keyword_dsl.hpp"

namespace valsalva::deck {
using namespace dsl;

namespace {
std::vector<CardSpec> contact_cards() {
  return {
      card({I("SURFA", 0, Unit::Id, "tracked side (slave)"), I("SURFB", 0, Unit::Id, "reference side (master)"),
            I("SURFATYP", 0, Unit::None, "0 segment set, 1 shell set, 2 part set, 3 part, 4 node set, 5 all"),
            I("SURFBTYP", 0), I("SABOXID", 0, Unit::Id), I("SBBOXID", 0, Unit::Id), I("SAPR", 0), I("SBPR", 0)}),
      card({R("FS", 0, Unit::None, "static friction"), R("FD", 0, Unit::None, "dynamic friction"), R("DC", 0),
            R("VC", 0), R("VDC", 0, Unit::None, "normal viscous damping, % of critical"), I("PENCHK", 0),
            R("BT", 0, Unit::Time, "birth time"), R("DT", 1e20, Unit::Time, "death time (0 -> 1e20)")}),
      card({R("SFSA", 1, Unit::None, "penalty scale, side A"), R("SFSB", 1, Unit::None, "penalty scale, side B"),
            R("SAST", 0, Unit::Length, "contact thickness A"), R("SBST", 0, Unit::Length, "contact thickness B"),
            R("SFSAT", 1), R("SFSBT", 1), R("FSF", 1), R("VSF", 1)}),
      optional({I("SOFT", 0, Unit::None, "0 penalty, 1 soft constraint, 2 segment-based"), R("SOFSCL", 0.1),
                I("LCIDAB", 0, Unit::Id), R("MAXPAR", 1.025), R("SBOPT", 2), I("DEPTH", 2), I("BSORT", 0),
                I("FRCFRQ", 1)}),
      optional({R("PENMAX", 0), I("THKOPT", 0), I("SHLTHK", 0), I("SNLOG", 0), I("ISYM", 0), I("I2D3D", 0),
                R("SLDTHK", 0, Unit::Length), R("SLDSTF", 0)}),
      optional({I("IGAP", 1), I("IGNORE", 0), R("DPRFAC", 0), R("DTSTIF", 0), R("EDGEK", 0), Unused(),
                R("FLANGL", 0), I("CID_RCF", 0)}),
      optional({I("Q2TRI", 0), R("DTPCHK", 0), R("SFNBR", 0), R("FNLSCL", 0), R("DNLSCL", 0), I("TCSO", 0),
                I("TIEDID", 0), I("SHLEDG", 0)}),
      optional({I("SHAREC", 0), I("CPARM8", 0), I("IPBACK", 0), I("SRNDE", 0), R("FRICSF", 1), I("ICOR", 0),
                I("FTORQ", 0), I("REGION", 0)}),
      optional({R("PSTIFF", 0), I("IGNROFF", 0), Unused(), R("FSTOL", 2), I("2DBINR", 0), I("SSFTYP", 0),
                I("SWTPR", 0), R("TETFAC", 0)}),
      optional({Unused(), R("SHLOFF", 0)})};
}
}  // namespace

void register_contact_keywords(KeywordRegistry& reg) {
  for (const char* name : {"*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", "*CONTACT_AUTOMATIC_SINGLE_SURFACE",
                           "*CONTACT_NODES_TO_SURFACE", "*CONTACT_AUTOMATIC_NODES_TO_SURFACE",
                           "*CONTACT_SURFACE_TO_SURFACE"}) {
    reg.add({.name = name,
             .category = Category::Contact,
             .options = kIdTitle,
             .cards = contact_cards(),
             .summary = "penalty contact, frictionless or Coulomb"});
  }
}

}  // namespace valsalva::deck
