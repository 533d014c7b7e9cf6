#include "sim/checkpoint.h"

#include <cstring>

#include "core/archive.h"
#include "core/files.h"
#include "core/input_error.h"
#include "sim/event_monitor.h"
#include "sim/signals.h"
#include "sim/vehicle.h"
#include "sweep/sweep_common.h"

namespace gs {

namespace {

constexpr char kMagic[8] = {'G', 'S', 'C', 'K', 'P', 'T', '\r', '\n'};
constexpr std::size_t kChecksumBytes = sizeof(std::uint64_t);

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  return h;
}

std::string pathOf(const std::string& dir) { return dir + "/" + kCheckpointFile; }

// The sizes of what the payload holds as bytes: a build whose state differs in layout (the same
// version string, edited code) writes another fingerprint, so it never loads this one's bytes.
std::string layout() {
  return std::to_string(sizeof(mjData)) + "," + std::to_string(sizeof(Signals)) + "," +
         std::to_string(sizeof(FrontDriveSignals)) + "," + std::to_string(sizeof(Vehicle)) + "," +
         std::to_string(sizeof(EventMonitor)) + "," + std::to_string(sizeof(Event)) + "," +
         std::to_string(kCheckpointFormat);
}

}  // namespace

std::string checkpointFingerprint(const Scenario& sc, const std::string& modelsDir, const std::string& context) {
  std::set<std::string> files = {sc.file};
  sweep_detail::addInputFiles(files, sc.params, modelsDir);
  std::string all = sweep_detail::programVersion() + '\0' + layout() + '\0' + context;
  for (const std::string& h : sweep_detail::fileHashes(files)) all += '\0' + h;
  return sweep_detail::fnv1a64(all);
}

bool haveCheckpoint(const std::string& dir) { return isRegularFile(pathOf(dir)); }

void writeCheckpoint(const std::string& dir, const CheckpointHeader& h, const std::string& payload) {
  ArchiveWriter w;
  w.bytes(kMagic, sizeof kMagic);
  std::uint32_t version = kCheckpointFormat;
  CheckpointHeader hh = h;
  w(version, hh);
  std::string bytes = w.data() + payload;
  const std::uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  writeFileAtomic(pathOf(dir), bytes);
}

Checkpoint readCheckpoint(const std::string& dir) {
  const std::string path = pathOf(dir);
  if (!isRegularFile(path))
    throw InputError(path, 0, "no checkpoint to resume from (expected one written by run --checkpoint-every S)");
  const std::string bytes = sweep_detail::readBytes(path);
  if (bytes.size() < sizeof kMagic + kChecksumBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(path, 0, "not a grader-sim checkpoint (got another file, expected one written by run --checkpoint-every S)");
  const std::size_t body = bytes.size() - kChecksumBytes;
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + body, sizeof sum);
  Checkpoint c;
  try {
    ArchiveReader r(bytes.data() + sizeof kMagic, body - sizeof kMagic);
    std::uint32_t version = 0;
    r(version);
    if (version != kCheckpointFormat)
      throw InputError(path, 0, "checkpoint of another format version (got " + std::to_string(version) +
                                    ", expected " + std::to_string(kCheckpointFormat) + "; rerun it from the start)");
    if (fnv1a(bytes.data(), body) != sum)
      throw InputError(path, 0, "damaged checkpoint (its checksum does not match its bytes; rerun it from the start)");
    r(c.header);
    c.payload = bytes.substr(body - r.left(), r.left());
  } catch (const ArchiveError& e) {
    throw InputError(path, 0, std::string("damaged checkpoint: it ") + e.what());
  }
  return c;
}

void checkFingerprint(const std::string& dir, const Checkpoint& c, const std::string& fingerprint) {
  if (c.header.fingerprint != fingerprint)
    throw InputError(pathOf(dir), 0, "checkpoint of other inputs (got fingerprint " + c.header.fingerprint + ", expected " +
                                         fingerprint + ": the scenario, a parameter or model file, the settings or the "
                                         "program changed since it was written; rerun it from the start)");
}

template <class Ar>
void visitData(Ar& ar, const mjModel* m, mjData* d) {
  int nbuffer = d->nbuffer, nstack = d->nstack;
  ar(nbuffer, nstack);
  if (nbuffer != d->nbuffer || nstack != d->nstack)
    throw ArchiveError("holds MuJoCo data of another model (buffer " + std::to_string(nbuffer) + " bytes, expected " +
                       std::to_string(d->nbuffer) + ")");
  (void)m;
  ar(d->pstack, d->maxuse_stack, d->maxuse_con, d->maxuse_efc);
  for (mjWarningStat& w : d->warning) ar(w.lastinfo, w.number);
  for (mjTimerStat& t : d->timer) ar(t.duration, t.number);
  for (mjSolverStat& s : d->solver) ar(s.improvement, s.gradient, s.lineslope, s.nactive, s.nchange, s.neval, s.nupdate);
  ar(d->solver_iter, d->solver_nnz, d->solver_fwdinv, d->ne, d->nf, d->nefc, d->ncon, d->time, d->energy);
  // The arrays, as bytes: every one of them is in the buffer, at offsets the model fixes.
  ar.bytes(d->buffer, static_cast<std::size_t>(d->nbuffer));
}

template void visitData(ArchiveWriter&, const mjModel*, mjData*);
template void visitData(ArchiveReader&, const mjModel*, mjData*);

}  // namespace gs
