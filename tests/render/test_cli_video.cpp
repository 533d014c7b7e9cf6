// The video and plot options as a user meets them: a bad value is one line naming the flag,
// exit 2, and no output at all; a good run writes the MP4 and the plots.
#include <gtest/gtest.h>

#include "render_harness.h"

namespace {

using namespace gs::test;

struct Result {
  int rc;
  std::string err;
};

Result cli(const std::string& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir + "' && " + std::string(GRADER_SIM_BIN) + " run scenario.xml -q -o out " +
                          args + " >/dev/null 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  std::string err = readAll(dir + "/stderr.txt");
  std::remove((dir + "/stderr.txt").c_str());
  return {WEXITSTATUS(status), err};
}

struct BadFlag {
  const char* name;
  const char* args;
  const char* prefix;  // the whole stderr is one line starting with this
};

void PrintTo(const BadFlag& b, std::ostream* os) { *os << b.name; }

class CliBadVideoFlag : public ::testing::TestWithParam<BadFlag> {};

TEST_P(CliBadVideoFlag, ExitsTwoWithOneLineAndNoFiles) {
  const std::string dir = scratchDir();
  writeFile(dir + "/scenario.xml", scenarioXml(0.5));
  const Result r = cli(dir, GetParam().args);
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind(GetParam().prefix, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(exists(dir + "/out")) << "partial output";
  EXPECT_EQ(shell("ls -A '" + dir + "'"), "scenario.xml\n") << "partial output";
}

INSTANTIATE_TEST_SUITE_P(
    Render, CliBadVideoFlag,
    ::testing::Values(
        BadFlag{"SizeNoHeight", "--video v.mp4 --size 12x", "--size: not a frame size (got 12x, expected WxH"},
        BadFlag{"SizeWord", "--video v.mp4 --size big", "--size: not a frame size (got big, expected WxH"},
        BadFlag{"SizeOdd", "--video v.mp4 --size 161x90", "--size: frame size out of range (got 161x90"},
        BadFlag{"SizeTiny", "--video v.mp4 --size 8x8", "--size: frame size out of range (got 8x8"},
        BadFlag{"Fps", "--video v.mp4 --fps 0", "--fps: frame rate out of range (got 0"},
        BadFlag{"Quality", "--video v.mp4 --quality ultra", "--quality: unknown preset (got ultra"},
        BadFlag{"Camera", "--video v.mp4 --camera drone", "--camera: unknown camera (got drone"},
        BadFlag{"NotMp4", "--video v.avi", "--video: not an MP4 file name (got v.avi"},
        BadFlag{"Unwritable", "--video /proc/grader_sim_no_such_dir/v.mp4",
                "--video: cannot write the video (got /proc/grader_sim_no_such_dir/v.mp4"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CliVideo, RunWritesVideoAndPlots) {
  const std::string dir = scratchDir();
  writeFile(dir + "/scenario.xml", scenarioXml(0.5));
  const Result r = cli(dir, "--video v.mp4 --size 160x90 --fps 10 --quality draft --camera side --plots");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(exists(dir + "/v.mp4"));
  EXPECT_TRUE(exists(dir + "/out/timeseries.csv"));
  EXPECT_TRUE(exists(dir + "/out/plots/vehicle_speed.png"));  // (hydraulics none: no front figures)
  EXPECT_EQ(shell("ls -A '" + dir + "' | grep -c part"), "0\n");
}

}  // namespace
