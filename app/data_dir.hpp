// Where the binary finds what ships with it (decks/, scripts/ with scripts/lib, the valve waveforms):
// one lookup for the build tree and an install, so that every command finds the same files.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace valsalva::app {

/// The running executable (/proc/self/exe); empty when it cannot be read.
std::filesystem::path self_exe();

/// The folder holding the bundled decks/ and scripts/: $VALSALVA_DATA_DIR when set, else
/// <exe>/../share/valsalva (an install: `cmake --install`), else the source tree when `exe` lies in
/// the build tree it was built in. Empty when none of them exists.
std::filesystem::path data_dir(const std::filesystem::path& exe = self_exe());

/// An input file named on the command line: `path` itself when it exists (or is absolute), else the
/// bundled data_dir()/path, else data_dir()/subdir/path (`script c1_search.lua` finds
/// scripts/c1_search.lua), else `path` unchanged so that the caller's error names what was given.
std::string bundled_input(const std::string& path, std::string_view subdir = {});

}  // namespace valsalva::app
