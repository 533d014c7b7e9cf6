// core/files.h: the atomic write leaves the old file or the new one, never a half or a stray
// temporary, says so (OutputError, with the reason) when the rename fails, and never writes
// through a symlink planted in the output folder; dirOf at the edges.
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
  } catch (const OutputError& e) {
    // exit 5, not 2: the input was good, the output could not be written; the reason is the system's.
    EXPECT_NE(std::string(e.what()).find("cannot write the output file (Is a directory)"), std::string::npos) << e.what();
    EXPECT_EQ(e.path, p);
  }
  EXPECT_FALSE(isRegularFile(p + ".tmp"));
}

TEST(Files, AtomicWriteNeverFollowsAPlantedSymlink) {
  // A symlink planted as the temporary and as the file itself: both are replaced, the file they
  // point at keeps its bytes.
  const std::string d = scratch("symlink"), p = d + "/summary.json", victim = d + "/victim";
  writeFileAtomic(victim, "precious\n");
  ASSERT_EQ(::symlink(victim.c_str(), (p + ".tmp").c_str()), 0);
  ASSERT_EQ(::symlink(victim.c_str(), p.c_str()), 0);
  writeFileAtomic(p, "new\n");
  EXPECT_EQ(read(victim), "precious\n");
  EXPECT_EQ(read(p), "new\n");
  struct stat st {};
  ASSERT_EQ(::lstat(p.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
}

TEST(Files, OutputFileReplacesASymlinkAndWritesWholeRecords) {
  const std::string d = scratch("outfile"), p = d + "/timeseries.csv", victim = d + "/victim";
  writeFileAtomic(victim, "precious\n");
  ASSERT_EQ(::symlink(victim.c_str(), p.c_str()), 0);
  {
    OutputFile f(p);
    for (int i = 0; i < 20000; ++i) f.write("a,b,c\n", 6);  // past the buffer: several flushes
    f.close();
  }
  EXPECT_EQ(read(victim), "precious\n");
  EXPECT_EQ(read(p).size(), 20000u * 6);
}

TEST(Files, DirOf) {
  EXPECT_EQ(dirOf("a/b/c.xml"), "a/b");
  EXPECT_EQ(dirOf("c.xml"), ".");
  EXPECT_EQ(dirOf("/c.xml"), "/");
}

}  // namespace
}  // namespace gs
