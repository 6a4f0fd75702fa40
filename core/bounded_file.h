// Reading a user's file (a configuration, a model, an answer sheet, an earlier table) so that the read
// can neither block nor grow without end: the file is opened without blocking, must be a regular
// file, is refused by its size before a byte is read, and is read at most to its bound. /proc/kmsg
// (a "regular" file that blocks), a FIFO, a 3 GB sparse file and /proc/self/mem (a read error) are
// each refused with the reason, never taken as an empty file.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace robosim::core {

// Why a file could not be read: the message is the reason only ("a FIFO, not a regular file",
// "larger than 1 MB", "cannot be read: Input/output error"); the caller names the file and its role.
class FileReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The bytes of the regular file `path` (a link to one is followed), at most `max_bytes` of them.
// Throws FileReadError: missing, a folder or a special file, larger than max_bytes (by its size, or
// by what a read returns where the size says 0, as /proc's files do), or a read that fails or would
// block.
std::string readBoundedFile(const std::string& path, std::size_t max_bytes);

// "1 MB", "64 MB", "512 KB", "100 bytes": a bound as the messages print it.
std::string byteSize(std::size_t bytes);

}  // namespace robosim::core
