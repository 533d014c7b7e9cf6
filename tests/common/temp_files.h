#pragma once
// Per-test temporary files: ctest runs tests in parallel, so every name carries the test's own.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace gs::test {

inline std::string testTag() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : tag)
    if (c == '/') c = '_';
  // The process id too: two suites on one machine (the Release and the sanitizer stage, or two
  // checkouts) must not meet in the shared temp directory (a sweep shard's shard.json records
  // its writers, and merge rightly refuses a shard two different builds wrote).
  return tag + "_" + std::to_string(static_cast<long>(getpid()));
}

// Writes `text` to a file in the test temp dir named after the current test; returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + testTag() + "_" + name;
  std::ofstream(path) << text;
  return path;
}

// Whole file as bytes ("" when unreadable).
inline std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Anything at `path`, a dangling link included (lstat): for "nothing left behind" checks.
inline bool exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

}  // namespace gs::test
