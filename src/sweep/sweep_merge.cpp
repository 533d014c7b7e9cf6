// Joins the shard directories of one sweep into the bytes of an unsharded run, refusing shards
// of other inputs, rewritten shards with other results and incomplete sets.
#include <fstream>
#include <map>
#include <set>
#include <sstream>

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

}  // namespace

std::vector<std::string> mergeSweeps(const std::vector<std::string>& dirs, const std::string& outDir) {
  if (dirs.empty()) throw InputError("merge", 0, "no shard directories given");
  std::vector<std::string> warnings;
  std::string name, header, inputs;
  long total = -1, shards = -1;
  std::set<long> seenShards;
  std::map<std::size_t, std::string> rows, timingRows;
  for (const std::string& d : dirs) {
    const std::string mp = d + "/shard.json";
    std::ifstream f(mp);
    if (!f) throw InputError(mp, 0, "cannot read file (the shard did not finish, or " + d + " is not a sweep output directory)");
    nlohmann::json m;
    try {
      f >> m;
    } catch (const std::exception& e) {
      throw InputError(mp, 1, std::string("malformed shard.json (") + e.what() + ")");
    }
    if (!m.contains("sweep") || !m.contains("runs") || !m.contains("shard") || !m.contains("shards") || !m.contains("header"))
      throw InputError(mp, 1, "malformed shard.json (expected sweep, runs, shard, shards, header)");
    if (total < 0) {
      name = m["sweep"];
      header = m["header"];
      total = m["runs"];
      shards = m["shards"];
    } else if (m["sweep"] != name || m["header"] != header || m["runs"] != total || m["shards"] != shards) {
      throw InputError(mp, 1, "shard of a different sweep (got " + m["sweep"].get<std::string>() + " with " +
                                  std::to_string(m["runs"].get<long>()) + " runs in " + std::to_string(m["shards"].get<long>()) +
                                  " shards, expected " + name + " with " + std::to_string(total) + " runs in " + std::to_string(shards) + ")");
    }
    const long sh = m["shard"];
    if (!seenShards.insert(sh).second) throw InputError(mp, 1, "shard given twice (got shard " + std::to_string(sh) + " again)");
    // Shards of one sweep come from the same sweep file and base scenario (older shard.json files
    // carry no fingerprint and are not compared).
    const std::string in = field(m, "inputs_fnv1a64");
    if (inputs.empty()) inputs = in;
    else if (!in.empty() && in != inputs)
      throw InputError(mp, 1, "shard of a different sweep (got inputs " + in + ", expected " + inputs +
                                  ": the sweep file or its base scenario changed between shards; re-run shard " + std::to_string(sh) + ")");
    const std::string csvBytes = readBytes(d + "/sweep.csv"), csvHash = field(m, "sweep_csv_fnv1a64");
    if (!csvHash.empty() && csvHash != fnv1a64(csvBytes))
      throw InputError(d + "/sweep.csv", 0, "does not match its shard.json (got fnv1a64 " + fnv1a64(csvBytes) + ", expected " +
                                                csvHash + ": written by two tasks at once? re-run shard " + std::to_string(sh) + ")");
    // A shard written more than once (a requeued task, a re-run): harmless when every write gave
    // the same rows (runs are deterministic), reported either way.
    if (m.contains("writes") && m["writes"].is_array() && m["writes"].size() > 1) {
      std::set<std::string> results;
      std::string who;
      for (const auto& w : m["writes"]) {
        results.insert(field(w, "sweep_csv_fnv1a64"));
        who += (who.empty() ? "" : ", then ") + describeWriter(w);
      }
      const std::string what = "shard " + std::to_string(sh) + " written " + std::to_string(m["writes"].size()) + " times (" + who + ")";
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
