// Runs a sweep's share of runs on threads (bisecting each when asked) and writes sweep.csv,
// timing.csv and shard.json.
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/dir_lock.h"
#include "core/files.h"
#include "core/input_error.h"
#include "core/progress.h"
#include "core/stop_signal.h"
#include "sim/checkpoint.h"
#include "sim/runner.h"
#include "sweep/sweep.h"
#include "sim/event_log.h"
#include "sweep/sweep_common.h"

namespace gs {

using namespace sweep_detail;

namespace {

std::string cell(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) return "";
  const auto& v = j[key];
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmtNum(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// Who wrote a shard: the host and, under Slurm, the job, array task and restart count (a requeued
// task keeps its job id and counts up SLURM_RESTART_COUNT).
nlohmann::json shardWriter(const std::string& csvHash) {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  nlohmann::json w = {{"host", host}, {"sweep_csv_fnv1a64", csvHash}};
  for (const char* v : {"SLURM_JOB_ID", "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID", "SLURM_RESTART_COUNT"})
    if (const char* e = std::getenv(v)) {
      std::string key = v;
      std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
      w[key] = e;
    }
  return w;
}

// What a run of this sweep reads, as one fingerprint: the sweep file, its base scenario, every
// parameter file a parameter was set from (the models' params/*.xml and the scenario's <params
// file>s, with those they name), the machine model (grader.xml) and the program's version. Files
// are hashed by content in a sorted order of their hashes, so the same files at other paths (an
// other checkout, a cluster's copy) give the same fingerprint.
std::string inputsFingerprint(const SweepSpec& sp, const std::string& modelsDir) {
  std::set<std::string> files = {sp.base_path};
  addInputFiles(files, sp.base.params, modelsDir);
  for (const auto& [name, sc] : sp.scenarios) {  // <vary name="scenario">: each file and what it sets
    files.insert(sc.file);
    addInputFiles(files, sc.params, modelsDir);
  }
  const std::set<std::string> hashes = fileHashes(files);
  std::string all = readBytes(sp.file) + '\0' + programVersion();
  for (const std::string& h : hashes) all += '\0' + h;
  return fnv1a64(all);
}

// What a finished run of a checkpointed sweep leaves in its folder: its result, under the
// fingerprint of its inputs, so a requeued task takes it instead of running it again.
constexpr const char* kRunResultFile = "sweep_result.json";

bool readRunResult(const std::string& dir, const std::string& fingerprint, nlohmann::json& out) {
  std::ifstream f(dir + "/" + kRunResultFile);
  if (!f) return false;
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  if (field(j, "fingerprint") != fingerprint || !j.contains("result") || !j["result"].is_object()) return false;
  out = j["result"];
  return true;
}

bool isSymlink(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

bool passes(const SweepBisect& b, const nlohmann::json& j) {
  for (const SweepBisect::Condition& c : b.pass) {
    if (!j.contains(c.column)) return false;
    const auto& v = j[c.column];
    const double x = v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.is_number() ? v.get<double>() : NAN;
    if (c.op == 0 ? !(x != 0 && !std::isnan(x)) : c.op == '<' ? !(x < c.value) : !(x > c.value)) return false;
  }
  return true;
}

std::string headerLine(const SweepSpec& sp) {
  std::string h = "run,name";
  for (const SweepVary& v : sp.vary) h += "," + v.name;
  if (sp.bisect.active()) h += "," + sp.bisect.name + "," + sp.bisect.name + "_fail,bisect_result,bisect_runs,bisect_failed";
  h += ",complete";
  for (const std::string& c : sp.outputs) h += "," + c;
  for (const std::string& c : eventColumns()) h += "," + c;  // every run's event counts (docs/events.md)
  return h;
}

void progressBar(std::size_t done, std::size_t total, double elapsed) {
  char detail[48];
  std::snprintf(detail, sizeof detail, "%zu/%zu runs", done, total);
  drawProgress(total ? double(done) / total : 1.0, done ? elapsed * (total - done) / done : -1.0, detail);
}

struct RowResult {
  std::string row;
  double wall_s = 0, rtf = 0;
  bool ran = false;     // the run finished (completed or diverged): its row is whole
  bool failed = false;
  std::string error;
};

}  // namespace

SweepOutcome runSweep(const SweepSpec& sp, const std::vector<SweepRun>& all, const SweepOptions& opt) {
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw InputError("--shard", 0, "bad shard (got " + std::to_string(opt.shard) + "/" + std::to_string(opt.shards) + ", expected I/N with 0 <= I < N)");
  std::vector<const SweepRun*> mine;
  for (const SweepRun& r : all)
    if (static_cast<int>(r.index % opt.shards) == opt.shard) mine.push_back(&r);
  makeDirs(opt.out_dir);
  const DirLock lock(opt.out_dir);  // one writer per shard folder (exit 2 for a second one)
  // The sweep makes runs/ and the folders in it: one planted there as a symlink would send the
  // runs' files through it, so it is refused (a link the user gave as -o itself is theirs).
  if (isSymlink(opt.out_dir + "/runs"))
    throw InputError(opt.out_dir + "/runs", 0, "a symbolic link (got a link, expected a folder the sweep makes: remove it)");
  makeDirs(opt.out_dir + "/runs");
  // shard.json is written last and marks the shard complete. An earlier write's mark goes first,
  // so a task killed from here on leaves a shard that merge reports missing, not the earlier
  // results. The earlier writes of the same shard of the same inputs are kept: a requeued task
  // (or a repeated run) shows in the history, and merge reports it.
  const std::string metaPath = opt.out_dir + "/shard.json";
  const char* env = std::getenv("GRADER_SIM_MODELS");
  const std::string modelsDir = !opt.models_dir.empty() ? opt.models_dir : env && *env ? env : GRADER_SIM_MODELS_DIR;
  std::string settings;  // sweep --set: shards of other settings do not merge
  for (const std::string& x : sp.settings) settings += '\0' + x;
  const std::string inputs = settings.empty() ? inputsFingerprint(sp, modelsDir) : fnv1a64(inputsFingerprint(sp, modelsDir) + settings);
  nlohmann::json writes = nlohmann::json::array();
  if (std::ifstream pf{metaPath}) {
    const nlohmann::json prev = nlohmann::json::parse(pf, nullptr, false);
    if (field(prev, "inputs_fnv1a64") == inputs && prev.contains("shard") && prev["shard"] == opt.shard &&
        prev.contains("shards") && prev["shards"] == opt.shards && prev.contains("writes") && prev["writes"].is_array())
      writes = prev["writes"];
  }
  // In progress: the completion mark and an older write's results go before any run starts.
  for (const char* f : {"shard.json", "sweep.csv", "timing.csv", "timing.json"}) removeFile(opt.out_dir + "/" + f);
  syncDir(opt.out_dir);

  checkpointSteps(sp.base, opt.checkpoint_every_s);  // a bad interval is bad input before any run
  for (const auto& [name, sc] : sp.scenarios) checkpointSteps(sc, opt.checkpoint_every_s);
  std::vector<RowResult> res(mine.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex errMu;
  // The first output that could not be written stops the sweep (no further run starts): a row
  // whose files were lost is neither a result nor a divergence. SIGINT/SIGTERM stop it too.
  std::atomic<bool> abortRuns{false};
  std::unique_ptr<OutputError> outputError;
  auto stopping = [&] { return abortRuns.load() || stopRequested() != 0; };
  auto worker = [&] {
    for (;;) {
      if (stopping()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= mine.size()) return;
      const SweepRun& run = *mine[i];
      RowResult& rr = res[i];
      std::string row = std::to_string(run.index) + "," + run.name;
      for (const std::string& v : run.values) row += "," + v;
      const auto t0 = std::chrono::steady_clock::now();
      nlohmann::json j;
      // One simulation: the run's scenario, with the bisected field at `x` when there is one.
      auto simulate = [&](const std::string& outDir, const std::string* x) {
        if (isSymlink(outDir) || isSymlink(dirOf(outDir)))
          throw OutputError(outDir, "a symbolic link is in the way (a sweep writes only into folders it makes)", ELOOP);
        RunOptions ro;
        ro.out_dir = outDir;
        ro.write_csv = sp.timeseries;
        ro.metrics = true;
        Scenario sc = sweepScenario(sp, run);
        if (x) applySubstitution(sc, sp.bisect.name, *x, sp.file, sp.bisect.line);
        if (opt.checkpoint_every_s <= 0) return runScenario(sc, modelsDir, ro);
        // The shard's inputs and this run's place in the grid: a folder of the same name from an
        // edited sweep file is not this run's.
        const std::string fp = checkpointFingerprint(sc, modelsDir, inputs + '\0' + run.name + '\0' + (x ? *x : std::string()));
        nlohmann::json done;
        if (readRunResult(outDir, fp, done)) return done;
        ro.checkpoint_every_s = opt.checkpoint_every_s;
        ro.checkpoint.fingerprint = fp;
        ro.checkpoint.scenario_file = sc.file;
        ro.checkpoint.scenario_path = sc.file;
        ro.checkpoint.settings = sp.settings;
        Checkpoint ck;
        if (haveCheckpoint(outDir)) {
          try {
            ck = readCheckpoint(outDir);
            if (ck.header.fingerprint == fp) ro.resume = &ck;
          } catch (const InputError&) {
            // Damaged or of another format: the run starts over (it removes the file).
          }
        }
        nlohmann::json j;
        try {
          j = runScenario(sc, modelsDir, ro);
        } catch (const InputError&) {
          if (!ro.resume) throw;
          ro.resume = nullptr;  // timeseries.csv cut short after the checkpoint: start over
          j = runScenario(sc, modelsDir, ro);
        }
        writeFileAtomic(outDir + "/" + kRunResultFile, nlohmann::json{{"fingerprint", fp}, {"result", j}}.dump(1) + "\n");
        return j;
      };
      try {
        if (!sp.bisect.active()) {
          j = simulate(opt.out_dir + "/runs/" + run.name, nullptr);
        } else {
          const SweepBisect& b = sp.bisect;
          int nRuns = 0, nFailed = 0;
          std::map<double, nlohmann::json> tried;
          auto ok = [&](double x) {
            const std::string v = fmtNum(x);
            nlohmann::json r;
            try {
              r = simulate(opt.out_dir + "/runs/" + run.name + "/" + b.name + "=" + v, &v);
            } catch (const SimulationError&) {
              r = {{"complete", false}};  // a run that diverges does not pass (counted)
              ++nFailed;
            }
            ++nRuns;
            tried[x] = r;
            return passes(b, r);
          };
          double lo = b.from, hi = b.to;
          std::string result = "ok";
          if (!ok(lo)) { result = "none"; hi = lo; }
          else if (ok(hi)) { result = "lower_bound"; lo = hi; }
          else {
            while (hi - lo > b.resolution * (1 + 1e-9)) {
              const double mid = 0.5 * (lo + hi);
              (ok(mid) ? lo : hi) = mid;
            }
          }
          j = tried[lo];
          row += "," + (result == "none" ? std::string() : fmtNum(lo)) + "," +
                 (result == "lower_bound" ? std::string() : fmtNum(hi)) + "," + result + "," + std::to_string(nRuns) + "," + std::to_string(nFailed);
        }
      } catch (const Terminated&) {
        done.fetch_add(1);  // stopped at the end of a step: no row (its folder says "terminated")
        continue;
      } catch (const OutputError& e) {
        {
          std::lock_guard<std::mutex> lk(errMu);
          if (!outputError) outputError = std::make_unique<OutputError>(e);
        }
        abortRuns = true;
        done.fetch_add(1);
        continue;
      } catch (const std::exception& e) {
        if (sp.bisect.active() && std::count(row.begin(), row.end(), ',') == 1 + long(run.values.size())) row += ",,,error,0,0";
        rr.failed = true;
        rr.error = e.what();
        std::lock_guard<std::mutex> lk(errMu);
        std::fprintf(stderr, "%s%s: %s\n", opt.progress && isatty(STDERR_FILENO) ? "\n" : "", run.name.c_str(), e.what());
      }
      rr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rr.rtf = rr.wall_s > 0 ? run.duration_s / rr.wall_s : 0;
      row += rr.failed ? ",0" : ",1";
      for (const std::string& c : sp.outputs) row += "," + (rr.failed ? std::string() : cell(j, c));
      row += rr.failed ? std::string(eventColumns().size(), ',') : eventCells(j);
      rr.row = row;
      rr.ran = true;
#ifdef __GLIBC__
      // Each run compiles and frees a whole model; glibc keeps the freed pages (tools/soak.cpp
      // measured the RSS creeping ~2 MiB per run with a flat heap). Give them back.
      malloc_trim(0);
#endif
      done.fetch_add(1);
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int nThreads = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<std::size_t>(1, mine.size()))));
  std::vector<std::thread> threads;
  for (int k = 0; k < nThreads; ++k) threads.emplace_back(worker);
  const bool tty = opt.progress && !opt.quiet && isatty(STDERR_FILENO);
  if (tty) {
    while (done.load() < mine.size() && !stopping()) {
      progressBar(done.load(), mine.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    progressBar(mine.size(), mine.size(), 0);
    std::fprintf(stderr, "\n");
  } else if (opt.poll) {
    while (done.load() < mine.size() && !stopping()) {
      opt.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  for (std::thread& t : threads) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string header = headerLine(sp);
  std::string csv = header + "\n", timing = "run,name,wall_time_s,real_time_factor\n";
  SweepOutcome out;
  out.runs_total = all.size();
  out.runs_done = 0;
  out.wall_s = wall;
  const int sig = stopRequested();
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (!res[i].ran) continue;  // stopped before or during it: left out, the shard is not complete
    csv += res[i].row + "\n";
    char b[128];
    std::snprintf(b, sizeof b, "%zu,%s,%.4f,%.3f\n", mine[i]->index, mine[i]->name.c_str(), res[i].wall_s, res[i].rtf);
    timing += b;
    ++out.runs_done;
    out.runs_failed += res[i].failed;
    out.run_wall_sum_s += res[i].wall_s;
  }
  if (outputError || sig) {
    // Whole rows of the runs that finished, and no shard.json: merge reports the shard missing.
    nlohmann::json tj = {{"complete", false}, {"runs", mine.size()}, {"runs_finished", out.runs_done}};
    if (sig) tj["terminated"] = signalName(sig);
    if (outputError) tj["output_failure"] = {{"file", outputError->path}, {"reason", std::strerror(outputError->err)}};
    try {
      writeFileAtomic(opt.out_dir + "/sweep.csv", csv);
      writeFileAtomic(opt.out_dir + "/timing.csv", timing);
      writeFileAtomic(opt.out_dir + "/timing.json", tj.dump(2) + "\n");
    } catch (const OutputError&) {
      if (!outputError) throw;  // the first failure is the one reported
    }
    if (outputError) throw *outputError;
    throw Terminated(sig, std::string("terminated by ") + signalName(sig) + ": " + std::to_string(out.runs_done) + " of " +
                              std::to_string(mine.size()) + " runs finished, their rows in " + opt.out_dir +
                              "/sweep.csv; no shard.json (the shard is not complete)");
  }
  writeFileAtomic(opt.out_dir + "/sweep.csv", csv);
  writeFileAtomic(opt.out_dir + "/timing.csv", timing);
  const std::string csvHash = fnv1a64(csv);
  writes.push_back(shardWriter(csvHash));
  nlohmann::json meta = {{"sweep", sp.name}, {"file", sp.file}, {"runs", all.size()},
                         {"shard", opt.shard}, {"shards", opt.shards}, {"header", header},
                         {"inputs_fnv1a64", inputs}, {"program", programVersion()},
                         {"sweep_csv_fnv1a64", csvHash}, {"writes", writes}};
  nlohmann::json tj = {{"jobs", nThreads}, {"runs", mine.size()}, {"wall_s", wall},
                       {"runs_per_min", wall > 0 ? 60.0 * mine.size() / wall : 0.0},
                       {"failed", out.runs_failed}};
  writeFileAtomic(opt.out_dir + "/timing.json", tj.dump(2) + "\n");
  writeFileAtomic(metaPath, meta.dump(2) + "\n");
  return out;
}

}  // namespace gs
