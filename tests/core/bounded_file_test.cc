// Reads of a user's file never block and never grow without end: refused by kind and by size before a
// byte is read, a read error is an error (not an empty file), and a plain file reads whole.
#include "core/bounded_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace robosim::core {
namespace {

std::string refusal(const std::string& path, std::size_t max_bytes = 1 << 20) {
  try {
    readBoundedFile(path, max_bytes);
  } catch (const FileReadError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(BoundedFile, APlainFileReadsWholeAndAnEmptyOneIsEmpty) {
  const std::string path = ::testing::TempDir() + "/robosim_bounded_plain.txt";
  std::ofstream(path) << "a: 1\n";
  EXPECT_EQ(readBoundedFile(path, 5), "a: 1\n");
  std::ofstream(path).close();
  EXPECT_EQ(readBoundedFile(path, 5), "");
}

TEST(BoundedFile, EverythingButARegularFileOfDataIsRefusedUnread) {
  const std::string dir = ::testing::TempDir();
  const std::string fifo = dir + "/robosim_bounded_fifo";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(refusal(fifo), "a FIFO, not a regular file");  // before the fix: blocked in open()
  EXPECT_EQ(refusal(dir), "a folder, not a regular file");
  EXPECT_EQ(refusal("/dev/null"), "a device, not a regular file");
  EXPECT_EQ(refusal("/proc/kmsg"), "a file of the kernel's (/proc or /sys), not a file of data");
  EXPECT_EQ(refusal("/proc/self/mem"), "a file of the kernel's (/proc or /sys), not a file of data");
  EXPECT_EQ(refusal(dir + "/robosim_no_such_file"), "no such file");
  ::unlink(fifo.c_str());
}

TEST(BoundedFile, ALargeFileIsRefusedByItsSizeBeforeItIsRead) {
  const std::string path = ::testing::TempDir() + "/robosim_bounded_sparse";
  std::ofstream(path).close();
  ASSERT_EQ(::truncate(path.c_str(), 3LL << 30), 0);  // 3 GB, no disk
  EXPECT_EQ(refusal(path), "larger than 1 MB (3221225472 bytes)");
  std::ofstream(path) << "123456";
  EXPECT_EQ(refusal(path, 5), "larger than 5 bytes (6 bytes)");
  ::unlink(path.c_str());
}

}  // namespace
}  // namespace robosim::core
