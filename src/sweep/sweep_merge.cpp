// Joins the shard directories of one sweep into the bytes of an unsharded run, refusing shards
// of other inputs, rewritten shards with other results and incomplete sets.
#include <algorithm>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/dir_lock.h"
#include "core/files.h"
#include "core/input_error.h"
#include "sweep/sweep.h"
#include "sweep/sweep_common.h"

namespace gs {

using namespace sweep_detail;

namespace {

std::string describeWriter(const nlohmann::json& w) {
  auto get = [&](const char* k) { return field(w, k); };
  std::string s = get("slurm_array_job_id").empty() ? (get("slurm_job_id").empty() ? "" : "job " + get("slurm_job_id"))
                                                     : "job " + get("slurm_array_job_id") + "_" + get("slurm_array_task_id");
  if (!get("slurm_restart_count").empty() && get("slurm_restart_count") != "0") s += " restart " + get("slurm_restart_count");
  return (s.empty() ? "" : s + " on ") + get("host");
}

std::size_t rowIndex(const std::string& row, const std::string& file, int line) {
  const auto c = row.find(',');
  const std::string s = row.substr(0, c);
  char* end = nullptr;
  const unsigned long v = std::strtoul(s.c_str(), &end, 10);
  if (s.empty() || *end) throw InputError(file, line, "bad sweep row (got \"" + s + "\", expected a run index)");
  return v;
}

// The line of shard.json where "key" appears (1 when it does not), for one-line errors.
int lineOf(const std::string& text, const std::string& key) {
  const auto pos = text.find("\"" + key + "\"");
  return pos == std::string::npos ? 1 : 1 + int(std::count(text.begin(), text.begin() + long(pos), '\n'));
}

// shard.json read strictly: an object with these keys of these types and ranges, or a one-line
// InputError naming the file and the line (never a crash or an "internal error").
struct ShardMeta {
  std::string text;  // the file, for line numbers
  std::string sweep, header, inputs, csvHash, program;
  long runs = 0, shard = 0, shards = 0;
  nlohmann::json writes = nlohmann::json::array();
};

ShardMeta readShardMeta(const std::string& mp, const std::string& d) {
  std::ifstream f(mp, std::ios::binary);
  if (!f) throw InputError(mp, 0, "cannot read file (the shard did not finish, or " + d + " is not a sweep output directory)");
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    throw InputError(mp, 1 + int(std::count(text.begin(), text.begin() + long(at), '\n')),
                     "malformed shard.json (got invalid JSON, expected the file a sweep shard writes)");
  } catch (const nlohmann::json::exception&) {
    // A number too large for a double (1e400) is out_of_range, not a parse error; no position.
    throw InputError(mp, 1, "malformed shard.json (got a number out of range, expected the file a sweep shard writes)");
  }
  if (!m.is_object()) throw InputError(mp, 1, "malformed shard.json (got " + std::string(m.type_name()) + ", expected an object)");
  auto str = [&](const char* k, bool required) {
    if (!m.contains(k)) {
      if (required) throw InputError(mp, 1, std::string("malformed shard.json (missing \"") + k + "\", expected sweep, runs, shard, shards, header)");
      return std::string();
    }
    if (!m[k].is_string())
      throw InputError(mp, lineOf(text, k), std::string("wrong type of \"") + k + "\" (got " + m[k].type_name() + ", expected a string)");
    return m[k].get<std::string>();
  };
  auto integer = [&](const char* k, long lo, long hi) {
    if (!m.contains(k)) throw InputError(mp, 1, std::string("malformed shard.json (missing \"") + k + "\", expected sweep, runs, shard, shards, header)");
    const nlohmann::json& v = m[k];
    if (!v.is_number_integer())
      throw InputError(mp, lineOf(text, k), std::string("wrong type of \"") + k + "\" (got " + v.dump() + ", expected an integer)");
    const long long x = v.is_number_unsigned() && v.get<unsigned long long>() > (unsigned long long)LLONG_MAX ? LLONG_MAX : v.get<long long>();
    if (x < lo || x > hi)
      throw InputError(mp, lineOf(text, k), std::string("\"") + k + "\" out of range (got " + v.dump() + ", expected " +
                                                std::to_string(lo) + " .. " + std::to_string(hi) + ")");
    return long(x);
  };
  ShardMeta s;
  s.text = text;
  s.program = str("program", false);
  s.sweep = str("sweep", true);
  s.header = str("header", true);
  s.inputs = str("inputs_fnv1a64", false);
  s.csvHash = str("sweep_csv_fnv1a64", false);
  s.runs = integer("runs", 1, long(kMaxSweepRuns));
  s.shards = integer("shards", 1, 1000000);
  s.shard = integer("shard", 0, s.shards - 1);
  if (m.contains("writes")) {
    const nlohmann::json& w = m["writes"];
    if (!w.is_array()) throw InputError(mp, lineOf(text, "writes"), std::string("wrong type of \"writes\" (got ") + w.type_name() + ", expected an array)");
    for (const auto& e : w)
      if (!e.is_object()) throw InputError(mp, lineOf(text, "writes"), std::string("wrong type in \"writes\" (got ") + e.type_name() + ", expected objects)");
    s.writes = w;
  }
  return s;
}

// The absolute path with symlinks resolved, for a path that may not exist yet: its longest
// existing prefix resolved, the rest appended as written.
std::string resolvedPath(const std::string& p) {
  std::string head = p, tail;
  for (;;) {
    char buf[PATH_MAX];
    if (::realpath(head.empty() ? "." : head.c_str(), buf)) {
      const std::string r = buf;
      return (r == "/" && !tail.empty() ? std::string() : r) + tail;
    }
    const auto slash = head.find_last_of('/');
    if (slash == std::string::npos) {
      tail = "/" + head + tail;
      head = ".";
      continue;
    }
    tail = head.substr(slash) + tail;
    head = head.substr(0, slash);
    if (head.empty()) head = "/";
  }
}

}  // namespace

std::vector<std::string> mergeSweeps(const std::vector<std::string>& dirs, const std::string& outDir) {
  if (dirs.empty()) throw InputError("merge", 0, "no shard directories given");
  std::vector<std::string> warnings;
  std::string name, header, inputs;
  long total = -1, shards = -1;
  std::set<long> seenShards;
  std::map<std::size_t, std::string> rows, timingRows;
  // The output folder must not be (or lie inside) an input: writing there would replace the
  // shard being read.
  const std::string outAbs = resolvedPath(outDir);
  for (const std::string& d : dirs) {
    const std::string in = resolvedPath(d);
    if (outAbs == in || outAbs.rfind(in + "/", 0) == 0)
      throw InputError("-o", 0, "output folder inside an input (got " + outDir + ", which is in " + d +
                                    ", expected a folder outside every shard)");
  }
  for (const std::string& d : dirs) {
    const std::string mp = d + "/shard.json";
    const ShardMeta m = readShardMeta(mp, d);
    if (total < 0) {
      name = m.sweep;
      header = m.header;
      total = m.runs;
      shards = m.shards;
    } else if (m.sweep != name || m.header != header || m.runs != total || m.shards != shards) {
      throw InputError(mp, 1, "shard of a different sweep (got " + m.sweep + " with " + std::to_string(m.runs) + " runs in " +
                                  std::to_string(m.shards) + " shards, expected " + name + " with " + std::to_string(total) +
                                  " runs in " + std::to_string(shards) + ")");
    }
    const long sh = m.shard;
    if (!seenShards.insert(sh).second) throw InputError(mp, 1, "shard given twice (got shard " + std::to_string(sh) + " again)");
    // Shards of one sweep come from the same sweep file and base scenario (older shard.json files
    // carry no fingerprint and are not compared).
    const std::string& in = m.inputs;
    if (inputs.empty()) inputs = in;
    else if (!in.empty() && in != inputs)
      throw InputError(mp, lineOf(m.text, "inputs_fnv1a64"),
                       "shard of a different sweep (got inputs " + in + ", expected " + inputs +
                           ": the sweep file, its base scenario, a params file, the models or the program (" +
                           (m.program.empty() ? std::string("version not recorded") : m.program) +
                           ") changed between shards; re-run shard " + std::to_string(sh) + ")");
    const std::string csvBytes = readBytes(d + "/sweep.csv"), csvHash = m.csvHash;
    if (!csvHash.empty() && csvHash != fnv1a64(csvBytes))
      throw InputError(d + "/sweep.csv", 0, "does not match its shard.json (got fnv1a64 " + fnv1a64(csvBytes) + ", expected " +
                                                csvHash + ": written by two tasks at once? re-run shard " + std::to_string(sh) + ")");
    // A shard written more than once (a requeued task, a re-run): harmless when every write gave
    // the same rows (runs are deterministic), reported either way.
    if (m.writes.size() > 1) {
      std::set<std::string> results;
      std::string who;
      for (const auto& w : m.writes) {
        results.insert(field(w, "sweep_csv_fnv1a64"));
        who += (who.empty() ? "" : ", then ") + describeWriter(w);
      }
      const std::string what = "shard " + std::to_string(sh) + " written " + std::to_string(m.writes.size()) + " times (" + who + ")";
      if (results.size() > 1)
        throw InputError(mp, 1, what + " with different results (got " + std::to_string(results.size()) +
                                    " different sweep.csv, expected 1); re-run shard " + std::to_string(sh) + " once");
      warnings.push_back(d + ": " + what + ": a requeued or repeated task; every write gave the same rows");
    }
    std::vector<std::string> lines;
    std::istringstream ls(csvBytes);
    for (std::string l; std::getline(ls, l);) lines.push_back(l);
    if (lines.empty() || lines[0] != header) throw InputError(d + "/sweep.csv", 1, "header differs from shard.json");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::size_t k = rowIndex(lines[i], d + "/sweep.csv", int(i + 1));
      if (long(k) >= total || long(k % shards) != sh || !rows.emplace(k, lines[i]).second)
        throw InputError(d + "/sweep.csv", int(i + 1), "run index not in this shard (got " + std::to_string(k) + ")");
    }
    std::ifstream tf(d + "/timing.csv");
    if (tf) {
      std::string l;
      std::getline(tf, l);
      while (std::getline(tf, l))
        if (!l.empty()) timingRows.emplace(rowIndex(l, d + "/timing.csv", 0), l);
    }
  }
  if (long(rows.size()) != total) {
    // Comma separated, as Slurm's --array takes them: the indices to submit again.
    std::string missing;
    for (long s = 0; s < shards; ++s)
      if (!seenShards.count(s)) missing += (missing.empty() ? "" : ",") + std::to_string(s);
    throw InputError(dirs[0], 0, "incomplete merge (got " + std::to_string(rows.size()) + " runs, expected " +
                                     std::to_string(total) + (missing.empty() ? "" : "; missing shards " + missing) + ")");
  }
  makeDirs(outDir);
  const DirLock lock(outDir);
  // In progress: an older merge's completion mark and rows go first.
  for (const char* f : {"shard.json", "sweep.csv", "timing.csv"}) removeFile(outDir + "/" + f);
  std::string csv = header + "\n", timing = "run,name,wall_time_s,real_time_factor\n";
  for (const auto& kv : rows) csv += kv.second + "\n";
  for (const auto& kv : timingRows) timing += kv.second + "\n";
  writeFileAtomic(outDir + "/sweep.csv", csv);
  writeFileAtomic(outDir + "/timing.csv", timing);
  nlohmann::json meta = {{"sweep", name}, {"runs", total}, {"shard", 0}, {"shards", 1}, {"header", header},
                         {"merged_from", dirs}};
  if (!inputs.empty()) meta["inputs_fnv1a64"] = inputs;
  writeFileAtomic(outDir + "/shard.json", meta.dump(2) + "\n");
  return warnings;
}

}  // namespace gs
