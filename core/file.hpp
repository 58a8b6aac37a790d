// Whole-file writes that readers never see half done (a temporary beside the target, then a rename).
#pragma once

#include <string>
#include <string_view>

namespace valsalva::core {

/// Writes `text` to `path` through `path.tmp<pid>` (the pid keeps concurrent writers apart) and a
/// rename over the target. The folder must exist. Throws std::runtime_error "path: ..." and leaves
/// neither the temporary nor a partial target when it fails.
void write_file_atomic(const std::string& path, std::string_view text);

}  // namespace valsalva::core
