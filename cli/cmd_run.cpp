// grader-sim run SCENARIO.xml [-o DIR] [--video FILE.mp4 [--camera C] [--size WxH] [--fps N]
// [--quality draft|high]] [--plots] [--checkpoint-every S]: simulate; write DIR/timeseries.csv and
// DIR/summary.json, and optionally an MP4 rendered off-screen and PNG plots of the run.
// grader-sim run --resume DIR: go on with a killed run from DIR/checkpoint.gsck (sim/checkpoint.h).
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cli/commands.h"
#include "core/files.h"
#include "core/input_error.h"
#include "core/params.h"
#include "core/stop_signal.h"
#include "render/camera.h"
#include "render/hud.h"
#include "render/plots.h"
#include "render/video_recorder.h"
#include "sim/event_log.h"
#include "sim/runner.h"
#include "sim/scene_builder.h"
#include "sweep/sweep.h"

namespace gs::cli {

namespace {

struct RunArgs {
  std::string file, out;
  bool quiet = false;
  std::string video, camera = "chase", size = "1280x720", fps = "30", quality = "high";
  bool plots = false;
  std::string plots_format = "png";
  std::vector<std::string> sets;  // --set NAME=VALUE
  std::string duration;           // --duration S
  std::string checkpoint_every;   // --checkpoint-every S
  std::string resume;             // --resume DIR
};

// The checkpoint's context besides the files: the run's settings, which change what it computes.
std::string settingsContext(const std::vector<std::string>& sets) {
  std::string c = "run";
  for (const std::string& s : sets) c += '\0' + s;
  return c;
}

std::string absolutePath(const std::string& p) {
  char buf[PATH_MAX];
  return ::realpath(p.c_str(), buf) ? std::string(buf) : p;
}

// Checks the camera name against the compiled scene before anything is written, so a typo is a
// clean exit 2 rather than a failure after the first frames.
void checkCamera(const Scenario& sc, const std::string& camera) {
  if (render::isBuiltinCamera(camera)) return;
  mjModel* m = compileScene(sc, modelsDir(), MachineModel::Visual);  // the physics model has no cameras
  try {
    render::CameraRig rig(m, camera);
  } catch (...) {
    mj_deleteModel(m);
    throw;
  }
  mj_deleteModel(m);
}

int run(const RunArgs& a) {
  render::RecorderOptions ro;
  if (!a.video.empty()) {
    render::parseSize(a.size, ro.video.width, ro.video.height);
    ro.video.fps = render::parseFps(a.fps);
    ro.video.quality = render::parseQuality(a.quality);
    ro.video.camera = a.camera;
  }
  // --resume: the scenario, its settings and the interval are the checkpoint's (nothing to repeat
  // or to get wrong), read from its absolute path; the fingerprint then says the inputs are the same.
  Checkpoint resume;
  if (!a.resume.empty()) {
    resume = readCheckpoint(a.resume);
    if (!isRegularFile(resume.header.scenario_path))
      throw InputError(resume.header.scenario_path, 0, "the checkpoint's scenario cannot be read (expected the file the run was started with)");
  }
  const std::string file = a.resume.empty() ? a.file : resume.header.scenario_path;
  if (file.empty()) throw InputError("run", 0, "a scenario file is required (expected grader-sim run SCENARIO.xml, or run --resume DIR)");
  Scenario sc = loadScenario(file, modelsDir());
  std::vector<std::string> sets = a.resume.empty() ? a.sets : resume.header.settings;
  if (!a.duration.empty()) sets.push_back("duration=" + a.duration);
  if (!sets.empty()) applySettings(sc, sets);
  // By content: the absolute path a resume reads gives the fingerprint the run's own path gave.
  const std::string fingerprint = checkpointFingerprint(sc, modelsDir(), settingsContext(sets));
  const std::string scenarioPath = absolutePath(sc.file);
  if (!a.resume.empty()) {
    checkFingerprint(a.resume, resume, fingerprint);
    sc.file = resume.header.scenario_file;  // summary.json says what the run was given
  }
  // Before the run, so a missing gnuplot costs no simulation time.
  render::PlotFormat plotFormat;
  try {
    plotFormat = render::plotFormat(a.plots_format);
  } catch (const std::invalid_argument& e) {
    throw InputError("--plots-format", 0, e.what());
  }
  if (a.plots && !render::haveGnuplot())
    throw InputError("--plots", 0, "gnuplot not found on PATH (install it with scripts/setup.sh, or leave out --plots)");
  RunOptions opt;
  opt.out_dir = !a.resume.empty() ? a.resume : a.out.empty() ? "out/" + sc.name : a.out;
  opt.progress = !a.quiet;
  if (!a.checkpoint_every.empty()) {
    opt.checkpoint_every_s = parseNumber(a.checkpoint_every, "--checkpoint-every", 0, "checkpoint interval [s]");
    if (!(opt.checkpoint_every_s > 0))
      throw InputError("--checkpoint-every", 0, "not a positive interval (got " + a.checkpoint_every + " s, expected S > 0)");
  }
  if (!a.resume.empty()) {
    opt.checkpoint_every_s = resume.header.every_s;
    opt.resume = &resume;
  }
  opt.checkpoint.fingerprint = fingerprint;
  opt.checkpoint.scenario_file = sc.file;
  opt.checkpoint.scenario_path = scenarioPath;
  opt.checkpoint.settings = sets;
  std::unique_ptr<render::VideoRecorder> rec;
  if (!a.video.empty()) {
    checkCamera(sc, a.camera);
    ro.title = sc.name + "  |  " + a.camera + " camera";
    ro.progress = !a.quiet;
    rec = std::make_unique<render::VideoRecorder>(a.video, ro);  // checks the path, starts ffmpeg
    opt.observers.push_back(rec.get());
    opt.progress = false;  // the recorder's bar (frames, fps) replaces the runner's
  }
  std::vector<Event> events;
  opt.events = &events;
  installStopHandlers();  // SIGINT/SIGTERM: whole rows, an incomplete summary, exit 128 + signal
  const nlohmann::json s = runScenario(sc, modelsDir(), opt);
  // The run is complete and its files are written: a figure that cannot be drawn is a warning,
  // never a failed run (exit 3 means the simulation failed).
  render::PlotResult plots;
  if (a.plots) {
    try {
      plots = render::writePlots(opt.out_dir + "/timeseries.csv", opt.out_dir, sc.name, plotFormat);
    } catch (const std::exception& e) {
      plots.warnings.push_back(std::string(e.what()) + " (no plots written; the run itself is complete)");
    }
  }
  if (!a.quiet) {
    std::printf("%s: %.1f s simulated in %.2f s wall (%.1fx real time), %ld steps\n",
                sc.name.c_str(), s["duration_s"].get<double>(), s["wall_time_s"].get<double>(),
                s["real_time_factor"].get<double>(), s["steps"].get<long>());
    auto num = [&](const char* key, int decimals) { return render::fixed(s[key].get<double>(), decimals); };
    std::printf("  distance %s m, max speed %s km/h, final speed %s km/h, engine %s rpm\n",
                num("distance_m", 1).c_str(), num("max_speed_kmh", 2).c_str(), num("final_speed_kmh", 2).c_str(),
                num("final_engine_speed_rpm", 0).c_str());
    std::printf("  %s\n", eventsLine(events).c_str());
    std::printf("  wrote %s/timeseries.csv, events.csv and summary.json\n", opt.out_dir.c_str());
    if (rec)
      std::printf("  wrote %s (%ld frames, %dx%d at %g fps, %s, %s camera; %s)\n", a.video.c_str(),
                  rec->framesWritten(), ro.video.width, ro.video.height, ro.video.fps,
                  render::toString(ro.video.quality), a.camera.c_str(), rec->glName().c_str());
    if (!plots.files.empty()) std::printf("  wrote %zu plots in %s/plots/\n", plots.files.size(), opt.out_dir.c_str());
  }
  std::fflush(stdout);
  for (const std::string& w : plots.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  // Complete, but a model was used outside its stated validity: its figures are extrapolated.
  const int outside = s["events"]["counts"]["out_of_range"].get<int>();
  if (outside > 0) {
    std::fprintf(stderr, "warning: %d out_of_range event%s: a model was used outside its stated validity (%s; grader-sim events %s --kind out_of_range)\n",
                 outside, outside == 1 ? "" : "s", s["out_of_range"][0].get<std::string>().c_str(), opt.out_dir.c_str());
    return 6;
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "simulate a scenario; writes DIR/timeseries.csv and DIR/summary.json");
  CLI::Option* scenario = sub->add_option("scenario", a->file, "scenario XML file (not with --resume)");
  sub->add_option("-o,--out", a->out, "output directory (default out/<scenario name>)");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar or summary");
  CLI::Option* video = sub->add_option("--video", a->video, "render an H.264 MP4 of the run (off-screen, OSMesa)");
  sub->add_option("--camera", a->camera,
                  "chase (default), chase_level (horizon kept level: slopes show), front, side, top, wheel, or a camera of the model (track_side, track_iso, track_front)")
      ->needs(video);
  sub->add_option("--size", a->size, "frame size WxH (default 1280x720)")->needs(video);
  sub->add_option("--fps", a->fps, "video frame rate (default 30)")->needs(video);
  sub->add_option("--quality", a->quality, "high (default: shadows, anti-aliasing) or draft (fast)")->needs(video);
  CLI::Option* plots = sub->add_flag("--plots", a->plots, "write plots of the run to DIR/plots/ (gnuplot)");
  sub->add_option("--plots-format", a->plots_format, "png (default), svg or pdf")->needs(plots);
  sub->add_option("--set", a->sets,
                  "what-if without editing the file: NAME=VALUE, NAME a parameter (grader-sim params), a scenario "
                  "field (terrain.grade_percent, hydraulics.config, ...) or schedule.CHANNEL (every row); repeatable")
      ->take_first();
  CLI::Option* duration = sub->add_option("--duration", a->duration, "simulated time [s] instead of the file's (the same as --set duration=S)");
  CLI::Option* every = sub->add_option("--checkpoint-every", a->checkpoint_every,
                  "every S simulated seconds (a whole multiple of the output interval) keep the run's whole state in "
                  "DIR/checkpoint.gsck (format 1; also on SIGINT/SIGTERM; removed when the run is complete)");
  CLI::Option* resume = sub->add_option("--resume", a->resume,
                  "go on with a killed run from DIR/checkpoint.gsck: its scenario, settings and interval; timeseries.csv "
                  "cut back to the checkpoint; the same bytes as a run never stopped");
  resume->excludes(scenario)->excludes(duration)->excludes(every)->excludes(video)->excludes("--set")->excludes("--out");
  every->excludes(video);
  return {sub, [a] { return run(*a); }};
}

}  // namespace gs::cli
