#pragma once
// Checkpoint files (run --checkpoint-every S, run --resume DIR; issue 26): the whole state of a
// run at the end of a step, so a killed run goes on to the same bytes as one never stopped.
//
// DIR/checkpoint.gsck, replaced atomically (written as .tmp, fsynced, renamed; only the last one
// is kept), format version kCheckpointFormat:
//   magic "GSCKPT\r\n" (8 bytes), u32 format version,
//   header (core/archive.h): the inputs' fingerprint, the scenario path as given and absolute,
//     the run's settings (--set, --duration), the checkpoint interval, the step and time,
//   payload: the Simulation's state (MuJoCo's mjData: its scalar header and whole buffer, which
//     holds the front drive's and ECU's state in userdata; the vehicle, hill start, schedule
//     position, override, signals, the run monitor) then the run log's (timeseries.csv's length,
//     the summary's accumulators),
//   u64 FNV-1a of everything before it (a damaged file is refused, not loaded).
// The fingerprint covers the scenario file, every parameter file it reads, the models' files, the
// program's version and its state layout, and the caller's context (settings, a sweep's run): a
// checkpoint of other inputs or another build is refused (InputError, exit 2).
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace gs {

constexpr const char* kCheckpointFile = "checkpoint.gsck";
constexpr std::uint32_t kCheckpointFormat = 1;

struct CheckpointHeader {
  std::string fingerprint;
  std::string scenario_file;           // as the run was given it (summary.json "file")
  std::string scenario_path;           // absolute: a resume from another working directory finds it
  std::vector<std::string> settings;   // run --set NAME=VALUE and duration=S, in order
  double every_s = 0;                  // the checkpoint interval, kept on resume
  long steps = 0;                      // steps after t = 0 when it was written
  double t_s = 0;
  template <class Ar>
  void visit(Ar& ar) {
    ar(fingerprint, scenario_file, scenario_path, settings, every_s, steps, t_s);
  }
};

struct Checkpoint {
  CheckpointHeader header;
  std::string payload;  // read with ArchiveReader, in the order it was written
};

// The fingerprint of what a run of `sc` reads (the files behind it, by content) with `context`.
std::string checkpointFingerprint(const Scenario& sc, const std::string& modelsDir, const std::string& context);
// Writes DIR/checkpoint.gsck atomically (OutputError when it cannot).
void writeCheckpoint(const std::string& dir, const CheckpointHeader& h, const std::string& payload);
// Reads DIR/checkpoint.gsck: InputError naming the file when it is missing, not a checkpoint, of
// another format version, or damaged. Its fingerprint is the caller's to compare.
Checkpoint readCheckpoint(const std::string& dir);
// Refuses (InputError naming the checkpoint) one whose fingerprint is not `fingerprint`.
void checkFingerprint(const std::string& dir, const Checkpoint& c, const std::string& fingerprint);
bool haveCheckpoint(const std::string& dir);

// MuJoCo's data, as stepping reads it: everything mj_copyData copies (its scalar header: time,
// solver and warning statistics, constraint counts; and the buffer all its arrays live in: qpos,
// qvel, act, warmstart, ctrl, applied forces, contacts, userdata). `d` was made for `m`.
template <class Ar>
void visitData(Ar& ar, const mjModel* m, mjData* d);

}  // namespace gs
