#include "core/xml_util.h"

#include <cstdio>
#include <sstream>

#include "core/input_error.h"
#include "core/params.h"
#include "core/suggest.h"

namespace gs::xml {

namespace {

const tinyxml2::XMLElement* checkedRoot(tinyxml2::XMLDocument& doc, tinyxml2::XMLError err,
                                        const std::string& path, const char* rootName) {
  if (err != tinyxml2::XML_SUCCESS) {
    const char* msg = doc.ErrorStr();
    throw InputError(path, doc.ErrorLineNum() > 0 ? doc.ErrorLineNum() : 1,
                     std::string("malformed XML (") + (msg ? msg : "parse error") + ")");
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) throw InputError(path, 1, "empty document (expected <" + std::string(rootName) + ">)");
  expectName(root, rootName, path);
  return root;
}

}  // namespace

const tinyxml2::XMLElement* loadRoot(tinyxml2::XMLDocument& doc, const std::string& path,
                                     const char* rootName) {
  requireRegularFile(path);
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, 0, "cannot read file");
  const tinyxml2::XMLError err = doc.LoadFile(f);
  std::fclose(f);
  return checkedRoot(doc, err, path, rootName);
}

const tinyxml2::XMLElement* parseRoot(tinyxml2::XMLDocument& doc, const std::string& text,
                                      const std::string& label, const char* rootName) {
  return checkedRoot(doc, doc.Parse(text.data(), text.size()), label, rootName);
}

void expectName(const tinyxml2::XMLElement* e, const char* name, const std::string& file) {
  const std::string got = e->Name();
  if (got == name) return;
  // A file of another kind given to the wrong command: name the command that reads it.
  const char* command = got == "sweep" ? "grader-sim sweep" : got == "sizing" ? "grader-sim size"
                        : got == "scenario" ? "grader-sim run" : got == "mujoco" ? "mujoco-simulate (an MJCF model)" : nullptr;
  throw InputError(file, e->GetLineNum(),
                   "unknown element (got <" + got + ">, expected <" + name + ">" +
                       (command ? std::string("; a <") + got + "> file is for " + command : std::string()) + ")");
}

void allowOnly(const tinyxml2::XMLElement* e, std::initializer_list<const char*> names,
               const std::string& file) {
  allowOnly(e, std::vector<std::string>(names.begin(), names.end()), file);
}

void allowOnly(const tinyxml2::XMLElement* e, const std::vector<std::string>& all, const std::string& file) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    bool ok = false;
    for (const std::string& n : all) ok = ok || a->Name() == n;
    if (!ok) {
      std::string list;
      for (const std::string& n : all) list += (list.empty() ? "" : ", ") + n;
      throw InputError(file, e->GetLineNum(),
                       "unknown attribute of <" + std::string(e->Name()) + "> (got \"" +
                           a->Name() + "\", expected " + (all.empty() ? "none" : "one of " + list) +
                           didYouMean(a->Name(), all) + ")");
    }
  }
}

std::string required(const tinyxml2::XMLElement* e, const char* attr, const std::string& file) {
  const char* v = e->Attribute(attr);
  if (!v)
    throw InputError(file, e->GetLineNum(),
                     "missing attribute " + std::string(attr) + " of <" + e->Name() + ">");
  return v;
}

double number(const tinyxml2::XMLElement* e, const char* attr, const std::string& file, double lo,
              double hi, double def) {
  const char* v = e->Attribute(attr);
  if (!v) return def;
  const double x = parseNumber(v, file, e->GetLineNum(), std::string(attr));
  if (x < lo || x > hi) {
    std::ostringstream os;
    os << attr << " out of range (got " << v << ", expected " << lo << " .. " << hi << ")";
    throw InputError(file, e->GetLineNum(), os.str());
  }
  return x;
}

bool hasAttr(const tinyxml2::XMLElement* e, const char* attr) { return e->Attribute(attr) != nullptr; }

}  // namespace gs::xml
