#pragma once
// What the sweep's spec, runner and merge share: number formatting, whole-file reads,
// the fingerprints of shard.json.
#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "core/params.h"

namespace gs::sweep_detail {

// %.10g: how a sweep writes a number it made (range values, bisection points, cells).
std::string fmtNum(double x);
std::vector<std::string> splitWords(const std::string& s);
// The bytes of a file; InputError when it cannot be read.
std::string readBytes(const std::string& path);
// FNV-1a, 64 bit, as 16 hex digits: a stable fingerprint of a file's bytes (not a security hash).
std::string fnv1a64(const std::string& bytes);
// "grader-sim <git describe>" of the build (the commit it was configured at; "unknown" outside a
// git checkout): part of a shard's fingerprint, so shards of two program versions never merge.
std::string programVersion();
// The files a run with these parameters reads besides its scenario, added to `files`: every
// parameter file a parameter was set from (with those it names), the models' params/*.xml and the
// machine model (grader.xml).
void addInputFiles(std::set<std::string>& files, const ParamSet& params, const std::string& modelsDir);
// FNV-1a of each regular file's bytes, as a sorted set: the same files at other paths (another
// checkout, a cluster's copy) give the same set.
std::set<std::string> fileHashes(const std::set<std::string>& files);
// A string field of shard.json, or "" when it is absent or not a string (an older or edited file).
std::string field(const nlohmann::json& j, const char* key);

}  // namespace gs::sweep_detail
