// Writing a file so that readers see the old one or the whole new one, never a part, and so that no
// symbolic link planted in the folder is followed: the new file is written as a temporary file made
// for it (O_EXCL | O_NOFOLLOW: a link or a file already under that name is refused, not followed)
// and renamed onto its name, which replaces a link there as a link.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace robosim::report {

// Writes PATH.tmp-<pid>, flushes it and renames it onto PATH. Throws std::runtime_error naming
// the file and the reason ("No space left on device"); no temporary file is left behind.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

// The same for a file that a library writes by name (a plot, a CSV log): PATH.tmp-<pid> is made,
// empty, then `write(temporary_path)` fills it, and it is renamed onto PATH. What `write` throws is
// passed on, the temporary file removed.
void writeThroughTemporary(const std::filesystem::path& path, const std::function<void(const std::string&)>& write);

// `dir` as a real folder, made if absent (its parent must exist): a symbolic link, even to a folder,
// or a file of that name throws std::runtime_error naming it, so that nothing is written through it.
void requireRealFolder(const std::filesystem::path& dir);

}  // namespace robosim::report
