#include "core/params.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <dirent.h>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/input_error.h"
#include "core/suggest.h"
#include "core/xml_util.h"

namespace gs {

bool isDecimal(const std::string& text) {
  // [+-] digits [. digits] [e [+-] digits], at least one digit before the exponent; spaces around.
  std::size_t i = 0, n = text.size();
  while (i < n && text[i] == ' ') ++i;
  while (n > i && text[n - 1] == ' ') --n;
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t e = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++e;
    if (e == 0) return false;
  }
  return i == n;
}

double parseNumber(const std::string& text, const std::string& file, int line,
                   const std::string& what) {
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s, &end);
  while (end && *end == ' ') ++end;
  if (end == s || (end && *end != '\0') || errno == ERANGE)
    throw InputError(file, line, what + " is not a number (got \"" + text + "\")");
  if (!std::isfinite(v))
    throw InputError(file, line, what + " must be finite (got " + text + ")");
  // strtod also reads hexadecimal ("0x10" = 16) and other forms nobody means in a scenario.
  if (!isDecimal(text))
    throw InputError(file, line, what + " is not a decimal number (got \"" + text + "\", expected e.g. 16, 0.25 or 1e-3)");
  return v;
}

std::vector<double> parseNumbers(const std::string& text, const std::string& file, int line,
                                 const std::string& what) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) out.push_back(parseNumber(tok, file, line, what));
  if (out.empty()) throw InputError(file, line, what + " is empty (expected a number)");
  return out;
}

namespace {

void checkRange(const std::string& name, const Param& p, const std::string& file, int line) {
  for (double v : p.value) {
    if (v < p.min || v > p.max) {
      std::ostringstream os;
      os << "parameter " << name << " out of range (got " << v << ", expected " << p.min
         << " .. " << p.max << ")";
      throw InputError(file, line, os.str());
    }
  }
}

}  // namespace

void ParamSet::loadFile(const std::string& path) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* root = xml::loadRoot(doc, path, "params");
  xml::allowOnly(root, {}, path);
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const int line = e->GetLineNum();
    xml::expectName(e, "param", path);
    xml::allowOnly(e, {"name", "value", "min", "max", "source", "from"}, path);
    const std::string name = xml::required(e, "name", path);
    if (params_.count(name))
      throw InputError(path, line, "parameter " + name + " declared twice (first in " +
                                       params_[name].file + ":" +
                                       std::to_string(params_[name].line) + ")");
    Param p;
    p.value = parseNumbers(xml::required(e, "value", path), path, line, "value of " + name);
    if (const char* mn = e->Attribute("min")) p.min = parseNumber(mn, path, line, "min of " + name);
    if (const char* mx = e->Attribute("max")) p.max = parseNumber(mx, path, line, "max of " + name);
    p.source = xml::required(e, "source", path);
    if (const char* f = e->Attribute("from")) p.from = f;
    p.file = path;
    p.line = line;
    checkRange(name, p, path, line);
    params_[name] = std::move(p);
  }
  follow();
}

void ParamSet::follow() {
  for (auto& [name, p] : params_) {
    if (p.from.empty() || p.overridden) continue;
    const auto src = params_.find(p.from);
    if (src == params_.end()) continue;  // declared in a file not loaded yet
    const Param& q = src->second;
    if (q.value.size() != p.value.size())
      throw InputError(p.file, p.line, "parameter " + name + " follows " + p.from + " but needs " +
                                           std::to_string(p.value.size()) + " value(s) (it has " +
                                           std::to_string(q.value.size()) + ")");
    Param c = p;
    c.value = q.value;
    // Out of the follower's range: the plant value set at q's file and line is at fault.
    checkRange(name, c, q.file, q.line);
    p.value = c.value;
  }
}

void ParamSet::loadDir(const std::string& dir) {
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* ent = readdir(d)) {
      std::string n = ent->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".xml") == 0) files.push_back(dir + "/" + n);
    }
    closedir(d);
  } else {
    throw InputError(dir, 0, "cannot open parameter directory");
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) loadFile(f);
  for (const auto& [name, p] : params_)
    if (!p.from.empty() && !params_.count(p.from))
      throw InputError(p.file, p.line, "parameter " + name + " follows " + p.from + ", which is not declared");
}

void ParamSet::set(const std::string& name, const std::string& text, const std::string& file,
                   int line) {
  auto it = params_.find(name);
  if (it == params_.end()) {
    std::vector<std::string> names;
    for (const auto& kv : params_) names.push_back(kv.first);
    throw InputError(file, line, "unknown parameter (got \"" + name +
                                     "\", expected a name listed by `grader-sim params`" + didYouMean(name, names) + ")");
  }
  Param p = it->second;
  p.value = parseNumbers(text, file, line, "value of " + name);
  if (p.value.size() != it->second.value.size())
    throw InputError(file, line, "parameter " + name + " needs " +
                                     std::to_string(it->second.value.size()) + " value(s) (got " +
                                     std::to_string(p.value.size()) + ")");
  p.file = file;
  p.line = line;
  p.overridden = true;
  checkRange(name, p, file, line);
  it->second = std::move(p);
  follow();
}

void crossParamError(const ParamSet& ps, const std::vector<std::string>& names, const std::string& what) {
  const std::string* pick = &names.front();
  for (const std::string& n : names)
    if (ps.all().count(n) && ps.all().at(n).overridden) {
      pick = &n;
      break;
    }
  const auto it = ps.all().find(*pick);
  if (it == ps.all().end()) throw std::logic_error("parameter " + *pick + " is not declared");
  throw InputError(it->second.file, it->second.line, what);
}

void ParamSet::overrideFromFile(const std::string& path) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* root = xml::loadRoot(doc, path, "params");
  xml::allowOnly(root, {}, path);
  std::map<std::string, int> seen;  // one file setting a name twice is a mistake, not a layer
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    xml::expectName(e, "param", path);
    xml::allowOnly(e, {"name", "value", "source"}, path);
    const std::string name = xml::required(e, "name", path);
    if (!seen.emplace(name, e->GetLineNum()).second)
      throw InputError(path, e->GetLineNum(), "parameter " + name + " set twice (first at line " + std::to_string(seen[name]) + ")");
    set(name, xml::required(e, "value", path), path, e->GetLineNum());
  }
}

double ParamSet::get(const std::string& name) const {
  const auto& v = vec(name);
  if (v.size() != 1) throw std::logic_error("parameter " + name + " is not a scalar");
  return v[0];
}

const std::vector<double>& ParamSet::vec(const std::string& name) const {
  auto it = params_.find(name);
  if (it == params_.end()) throw std::logic_error("parameter " + name + " is not declared");
  return it->second.value;
}

}  // namespace gs
