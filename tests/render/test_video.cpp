// The MP4: valid H.264 at the requested size with duration x fps frames whatever the physics
// step; the physics unchanged by recording; nothing left behind when a run does not complete.
#include <gtest/gtest.h>
#include <dirent.h>

#include "core/input_error.h"
#include "render/video_recorder.h"
#include "render_harness.h"
#include "sim/runner.h"
#include "sim/simulation.h"

namespace {

using namespace gs;
using namespace gs::test;

render::RecorderOptions tinyVideo(double fps = 10, bool threaded = true) {
  render::RecorderOptions o;
  o.video.width = 160;
  o.video.height = 90;
  o.video.fps = fps;
  o.video.quality = render::Quality::Draft;
  o.title = "test";
  o.threaded = threaded;
  return o;
}

struct Probe {
  std::string codec;
  int width = 0, height = 0;
  long frames = 0;
};

Probe ffprobe(const std::string& file) {
  const std::string out = shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + file + "'");
  Probe p;
  char codec[32] = "";
  if (std::sscanf(out.c_str(), "%31[^,],%d,%d,%ld", codec, &p.width, &p.height, &p.frames) == 4) p.codec = codec;
  return p;
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.push_back(e->d_name);
    closedir(d);
  }
  return names;
}

// Runs the scenario with a recorder; returns the frames written.
long record(const Scenario& sc, const std::string& outDir, const std::string& video,
            const render::RecorderOptions& o) {
  render::VideoRecorder rec(video, o);
  RunOptions opt;
  opt.out_dir = outDir;
  opt.observers.push_back(&rec);
  runScenario(sc, GRADER_SIM_MODELS_DIR, opt);
  return rec.framesWritten();
}

TEST(Video, Mp4IsH264AtTheSizeWithDurationTimesFpsFrames) {
  const std::string dir = scratchDir();
  const std::string video = dir + "/run.mp4";
  EXPECT_EQ(record(scenario(dir, 1.0), dir + "/out", video, tinyVideo(12)), 12);
  const Probe p = ffprobe(video);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 90);
  EXPECT_NEAR(p.frames, 1.0 * 12, 1);
  for (const std::string& n : listDir(dir)) EXPECT_EQ(n.find(".part"), std::string::npos) << n;
}

TEST(Video, FrameTimesDoNotDependOnThePhysicsStep) {
  const std::string dir = scratchDir();
  const long a = record(scenario(dir, 0.9, 0.002), dir + "/a", dir + "/a.mp4", tinyVideo(10, false));
  const long b = record(scenario(dir, 0.9, 0.001), dir + "/b", dir + "/b.mp4", tinyVideo(10, false));
  EXPECT_EQ(a, 9);
  EXPECT_EQ(b, 9);
  EXPECT_NEAR(ffprobe(dir + "/b.mp4").frames, 9, 1);
}

TEST(Video, RecordingDoesNotChangeThePhysics) {
  const std::string dir = scratchDir();
  const Scenario sc = scenario(dir, 1.0);
  RunOptions plain;
  plain.out_dir = dir + "/plain";
  runScenario(sc, GRADER_SIM_MODELS_DIR, plain);
  record(sc, dir + "/video", dir + "/v.mp4", tinyVideo(30));
  const std::string a = readAll(dir + "/plain/timeseries.csv"), b = readAll(dir + "/video/timeseries.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "timeseries.csv differs with --video";
}

TEST(Video, IncompleteRunLeavesNoFile) {
  const std::string dir = scratchDir();
  const Scenario sc = scenario(dir, 1.0);
  {
    render::VideoRecorder rec(dir + "/v.mp4", tinyVideo(30));
    Simulation sim(sc, GRADER_SIM_MODELS_DIR);
    sim.settle();
    rec.begin(sim);
    for (int i = 0; i < 100; ++i) {
      sim.step();
      rec.onStep(sim);
    }
    rec.end(sim, false);  // what the runner does when the simulation fails
  }
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"scenario.xml"});
}

TEST(Video, RecorderDestroyedWithoutEndLeavesNoFile) {
  const std::string dir = scratchDir();
  { render::VideoRecorder rec(dir + "/v.mp4", tinyVideo(30)); }  // e.g. runScenario threw InputError
  EXPECT_TRUE(listDir(dir).empty());
}

// A folder that does not exist yet is made, as -o makes its own (issue 31).
TEST(Video, MissingFolderIsMade) {
  const std::string dir = scratchDir() + "/new/deeper";
  { render::VideoRecorder rec(dir + "/v.mp4", tinyVideo(30)); }
  EXPECT_TRUE(listDir(dir).empty()) << "made, and nothing left in it by a recorder that never ended";
}

TEST(Video, UnwritablePathIsAFlagError) {
  try {
    render::VideoRecorder rec("/proc/grader_sim_no_such_dir/v.mp4", tinyVideo());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--video: cannot write the video (got /proc/grader_sim_no_such_dir/v.mp4", 0), 0u)
        << e.what();
  }
}

}  // namespace
