// core/files.h: the atomic write leaves the old file or the new one, never a half or a stray
// temporary, and says so when the rename fails; dirOf at the edges.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/files.h"
#include "core/input_error.h"

namespace gs {
namespace {

std::string scratch(const char* name) {
  const std::string d = ::testing::TempDir() + "gs_files_" + std::to_string(::getpid()) + "_" + name;
  makeDirs(d);
  return d;
}

std::string read(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Files, AtomicWriteReplacesTheFileWhole) {
  const std::string d = scratch("replace"), p = d + "/out.csv";
  writeFileAtomic(p, "old\n");
  writeFileAtomic(p, std::string("new\0bytes\n", 10));
  EXPECT_EQ(read(p), std::string("new\0bytes\n", 10));
  EXPECT_FALSE(isRegularFile(p + ".tmp"));
}

TEST(Files, AtomicWriteReportsAFailedRenameAndLeavesNoTemporary) {
  // The target is a non-empty directory: the temporary is written, the rename over it fails.
  const std::string d = scratch("rename"), p = d + "/target";
  makeDirs(p + "/inside");
  try {
    writeFileAtomic(p, "x");
    FAIL() << "a rename over a directory was not reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write the output file"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(isRegularFile(p + ".tmp"));
}

TEST(Files, DirOf) {
  EXPECT_EQ(dirOf("a/b/c.xml"), "a/b");
  EXPECT_EQ(dirOf("c.xml"), ".");
  EXPECT_EQ(dirOf("/c.xml"), "/");
}

}  // namespace
}  // namespace gs
