// Writing a file so that readers see the old one or the whole new one, never a part.
#pragma once

#include <filesystem>
#include <string>

namespace robosim::report {

// Writes PATH.tmp-<pid>, flushes it and renames it onto PATH. Throws std::runtime_error naming
// the file and the reason ("No space left on device"); no temporary file is left behind.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace robosim::report
