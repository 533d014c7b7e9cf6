#include "sweep/sweep_common.h"

#include <dirent.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/files.h"
#include "core/input_error.h"

namespace gs::sweep_detail {

std::string fmtNum(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot read file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string programVersion() {
#ifndef GRADER_SIM_VERSION
#define GRADER_SIM_VERSION "unknown"
#endif
  return std::string("grader-sim ") + GRADER_SIM_VERSION;
}

void addInputFiles(std::set<std::string>& files, const ParamSet& params, const std::string& modelsDir) {
  files.insert(modelsDir + "/grader.xml");
  for (const auto& kv : params.all())
    if (!kv.second.file.empty() && isRegularFile(kv.second.file)) files.insert(kv.second.file);
  if (DIR* d = opendir((modelsDir + "/params").c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".xml") == 0) files.insert(modelsDir + "/params/" + n);
    }
    closedir(d);
  }
}

std::set<std::string> fileHashes(const std::set<std::string>& files) {
  std::set<std::string> hashes;
  for (const std::string& f : files)
    if (isRegularFile(f)) hashes.insert(fnv1a64(readBytes(f)));
  return hashes;
}

std::string field(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

}  // namespace gs::sweep_detail
