// `valsalva check` and `valsalva keywords`: read a deck, resolve references, summarise.
#pragma once

#include <ostream>
#include <string>

#include "parser/deck.hpp"

namespace valsalva::app {

/// One JSON object: nodes, elements, parts, sections, materials, eos, curves, sets, keywords,
/// unsupported, warnings (and errors when the deck did not read).
std::string deck_summary_json(const deck::Deck& d, int errors, int warnings);
/// The human-readable summary `check` prints.
std::string deck_summary_text(const deck::Deck& d, int warnings);

/// What `run` would refuse before cycle 1, found by the same path (model builder, Solver::initialize)
/// and printed to stderr in run's words. Counts into `errors`/`warnings`; returns the exit status:
/// 0, 2 (an input error), 3 (refused at t = 0). What run does not implement, or an include
/// fragment (no elements, no end time), is a warning: check reads any valid deck.
int check_model(const deck::Deck& d, int& errors, int& warnings);

/// Prints every supported keyword with its cards and fields (the same table the reader uses);
/// `markdown` gives the README's keyword list.
void print_keywords(std::ostream& os, bool markdown, bool fields);

}  // namespace valsalva::app
