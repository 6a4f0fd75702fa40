// Atomic writes follow no link: a link planted under the temporary file's name is refused (the
// target untouched), a link under the file's own name is replaced as a link, and a folder that is a
// link is refused.
#include "report/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_binary.h"

namespace robosim::report {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Planted {
  fs::path dir, victim;
};

Planted plantedFolder(const std::string& name) {
  Planted p{test::freshDir(name), fs::path(test::freshDir(name + "_victim")) / "file"};
  fs::create_directories(p.dir);
  fs::create_directories(p.victim.parent_path());
  std::ofstream(p.victim) << "not robosim's";
  return p;
}

TEST(AtomicFile, ALinkUnderTheTemporaryNameIsRefusedNotFollowed) {
  const Planted p = plantedFolder("atomic_tmp_link");
  const fs::path target = p.dir / "sweep.csv";
  fs::create_symlink(p.victim, target.string() + ".tmp-" + std::to_string(::getpid()));
  EXPECT_THROW(writeFileAtomically(target, "new"), std::runtime_error);
  EXPECT_THROW(writeThroughTemporary(target, [](const std::string& at) { std::ofstream(at) << "new"; }), std::runtime_error);
  EXPECT_EQ(slurp(p.victim), "not robosim's");
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, ALinkUnderTheFilesNameIsReplacedAsALink) {
  const Planted p = plantedFolder("atomic_name_link");
  fs::create_symlink(p.victim, p.dir / "a.csv");
  fs::create_symlink(p.victim, p.dir / "b.png");
  writeFileAtomically(p.dir / "a.csv", "new a");
  writeThroughTemporary(p.dir / "b.png", [](const std::string& at) { std::ofstream(at) << "new b"; });
  EXPECT_EQ(slurp(p.victim), "not robosim's");
  EXPECT_FALSE(fs::is_symlink(p.dir / "a.csv"));
  EXPECT_EQ(slurp(p.dir / "a.csv"), "new a");
  EXPECT_EQ(slurp(p.dir / "b.png"), "new b");
  // A writer that throws leaves no temporary file.
  EXPECT_THROW(writeThroughTemporary(p.dir / "c.png", [](const std::string&) { throw std::runtime_error("no"); }), std::runtime_error);
  EXPECT_FALSE(fs::exists(p.dir / ("c.png.tmp-" + std::to_string(::getpid()))));
}

TEST(AtomicFile, AFolderThatIsALinkIsRefused) {
  const Planted p = plantedFolder("atomic_folder_link");
  fs::create_directory_symlink(p.victim.parent_path(), p.dir / "plots");
  try {
    requireRealFolder(p.dir / "plots");
    ADD_FAILURE() << "a link accepted as a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
  }
  requireRealFolder(p.dir / "runs");  // absent: made
  EXPECT_TRUE(fs::is_directory(p.dir / "runs") && !fs::is_symlink(p.dir / "runs"));
  requireRealFolder(p.dir / "runs");  // there: accepted
  std::ofstream(p.dir / "file") << "x";
  EXPECT_THROW(requireRealFolder(p.dir / "file"), std::runtime_error);
}

}  // namespace
}  // namespace robosim::report
