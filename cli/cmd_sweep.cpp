// grader-sim sweep SWEEP.xml [-j N] [--shard I/N] [-o DIR]: a parameter sweep (src/sweep/sweep.h);
// grader-sim merge DIR... -o DIR: joins the shards of a sweep into one sweep.csv.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "core/input_error.h"
#include "core/params.h"
#include "core/stop_signal.h"
#include "sim/runner.h"
#include "sweep/sweep.h"

namespace gs::cli {

namespace {

bool isFile(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// I/N with 0 <= I < N.
void parseShard(const std::string& s, int& i, int& n, const std::string& where) {
  const auto slash = s.find('/');
  char* e1 = nullptr;
  char* e2 = nullptr;
  const std::string a = slash == std::string::npos ? "" : s.substr(0, slash);
  const std::string b = slash == std::string::npos ? "" : s.substr(slash + 1);
  const long li = std::strtol(a.c_str(), &e1, 10), ln = std::strtol(b.c_str(), &e2, 10);
  if (a.empty() || b.empty() || *e1 || *e2 || ln < 1 || li < 0 || li >= ln || ln > 1000000)
    throw InputError(where, 0, "bad shard (got \"" + s + "\", expected I/N with 0 <= I < N)");
  i = static_cast<int>(li);
  n = static_cast<int>(ln);
}

std::string shardDirName(int i, int n) { return "shard-" + std::to_string(i) + "-of-" + std::to_string(n); }

}  // namespace

Command addSweepCommand(CLI::App& app) {
  struct Args {
    std::string file, out, shard;
    int jobs = 0;
    bool quiet = false, dry = false;
    std::vector<std::string> sets;  // --set NAME=VALUE on every run
    std::string checkpoint_every;   // --checkpoint-every S
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "run the cartesian product of a sweep file's values in parallel; writes DIR/sweep.csv (one row per run), timing.csv, shard.json");
  sub->add_option("sweep", a->file, "sweep XML file")->required();
  sub->add_option("-j,--jobs", a->jobs, "threads (default: the number of cores)");
  sub->add_option("--shard", a->shard,
                  "run only slice I of N (0 <= I < N; runs with index % N == I) into DIR/shard-I-of-N; default from "
                  "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN / SLURM_ARRAY_TASK_COUNT when set");
  sub->add_option("-o,--out", a->out, "output directory (default out/sweep_<name>)");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar or summary line");
  sub->add_flag("--dry-run", a->dry, "validate every run and list them (index, name, values); run nothing");
  sub->add_option("--set", a->sets, "NAME=VALUE on every run, before its <vary> values (as run --set); repeatable")
      ->take_first();
  sub->add_option("--checkpoint-every", a->checkpoint_every,
                  "every run keeps a checkpoint every S simulated seconds (as run --checkpoint-every; 0: none); started "
                  "again into the same folder (a requeued task) the sweep takes the runs that finished and resumes the others");
  return {sub, [a] {
            SweepSpec spec = loadSweep(a->file, modelsDir());
            applySweepSettings(spec, a->sets);
            const std::vector<SweepRun> runs = expandSweep(spec);
            double every = 0;
            if (!a->checkpoint_every.empty()) {
              every = parseNumber(a->checkpoint_every, "--checkpoint-every", 0, "checkpoint interval [s]");
              if (every < 0) throw InputError("--checkpoint-every", 0, "a negative interval (got " + a->checkpoint_every + " s, expected S >= 0)");
              checkpointSteps(spec.base, every);
              for (const auto& kv : spec.scenarios) checkpointSteps(kv.second, every);
            }
            if (a->dry) {
              for (const SweepRun& r : runs) {
                std::printf("%zu %s", r.index, r.name.c_str());
                for (std::size_t k = 0; k < r.values.size(); ++k)
                  std::printf(" %s=%s", spec.vary[k].name.c_str(), r.values[k].c_str());
                std::printf("\n");
              }
              std::printf("%zu runs, all valid\n", runs.size());
              return 0;
            }
            SweepOptions o;
            o.models_dir = modelsDir();
            o.checkpoint_every_s = every;
            o.jobs = a->jobs > 0 ? a->jobs : std::max(1u, std::thread::hardware_concurrency());
            if (!a->shard.empty()) {
              parseShard(a->shard, o.shard, o.shards, "--shard");
            } else if (const char* cnt = std::getenv("SLURM_ARRAY_TASK_COUNT")) {
              const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
              const char* mn = std::getenv("SLURM_ARRAY_TASK_MIN");
              if (!id) throw InputError("SLURM_ARRAY_TASK_ID", 0, "SLURM_ARRAY_TASK_COUNT is set but SLURM_ARRAY_TASK_ID is not");
              const long i = std::strtol(id, nullptr, 10) - (mn ? std::strtol(mn, nullptr, 10) : 0);
              parseShard(std::to_string(i) + "/" + cnt, o.shard, o.shards, "SLURM_ARRAY_TASK_ID");
            }
            std::string out = a->out.empty() ? "out/sweep_" + spec.name : a->out;
            if (o.shards > 1) out += "/" + shardDirName(o.shard, o.shards);
            o.out_dir = out;
            o.progress = !a->quiet;
            o.quiet = a->quiet;
            installStopHandlers();  // SIGINT/SIGTERM: finished rows kept, no shard.json, exit 128 + signal
            const SweepOutcome r = runSweep(spec, runs, o);
            if (!a->quiet)
              std::printf("sweep %s: %zu of %zu runs (%zu failed) in %.1f s with -j %d: %.1f runs/min -> %s/sweep.csv\n",
                          spec.name.c_str(), r.runs_done, r.runs_total, r.runs_failed, r.wall_s, o.jobs,
                          r.wall_s > 0 ? 60.0 * r.runs_done / r.wall_s : 0.0, out.c_str());
            return r.runs_failed ? 3 : 0;
          }};
}

Command addMergeCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("merge", "join sweep shards (DIRs with shard.json, or a DIR holding shard-I-of-N/) into one sweep.csv");
  sub->add_option("dirs", a->dirs, "shard output directories")->required();
  sub->add_option("-o,--out", a->out, "merged output directory")->required();
  return {sub, [a] {
            std::vector<std::string> dirs;
            for (const std::string& d : a->dirs) {
              if (isFile(d + "/shard.json")) {
                dirs.push_back(d);
                continue;
              }
              std::vector<std::string> found;
              if (DIR* dp = opendir(d.c_str())) {
                while (dirent* e = readdir(dp)) {
                  const std::string n = e->d_name;
                  if (n.rfind("shard-", 0) == 0 && isFile(d + "/" + n + "/shard.json")) found.push_back(d + "/" + n);
                }
                closedir(dp);
              }
              if (found.empty()) throw InputError(d, 0, "not a sweep output (expected shard.json or shard-I-of-N/ inside)");
              std::sort(found.begin(), found.end());
              dirs.insert(dirs.end(), found.begin(), found.end());
            }
            for (const std::string& w : mergeSweeps(dirs, a->out)) std::fprintf(stderr, "merge: warning: %s\n", w.c_str());
            std::printf("merged %zu shard(s) -> %s/sweep.csv\n", dirs.size(), a->out.c_str());
            return 0;
          }};
}

}  // namespace gs::cli
