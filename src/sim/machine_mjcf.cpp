#include "sim/machine_mjcf.h"

#include <tinyxml2.h>

#include <fstream>
#include <set>
#include <sstream>

#include "core/input_error.h"
#include "core/xml_util.h"

namespace gs {

namespace {

using tinyxml2::XMLElement;

constexpr const char* kVisualClass = "visual";

// A drawn-only geom (or class default) must not collide or weigh: the physics model leaves it out.
void checkDrawnOnly(const XMLElement* geom, const std::string& file) {
  for (const char* attr : {"contype", "conaffinity", "density", "mass"}) {
    const char* v = geom->Attribute(attr);
    if (v && std::string(v) != "0")
      throw InputError(file, geom->GetLineNum(),
                       std::string("a geom of a drawn-only class (\"visual\" and the classes inside it) must not "
                                   "collide or weigh (got ") + attr + "=\"" + v + "\", expected 0)");
  }
}

// "visual" and every default class defined inside it.
void collectVisualClasses(const XMLElement* parent, bool inside, std::set<std::string>& out,
                          const std::string& file) {
  for (const XMLElement* d = parent->FirstChildElement("default"); d; d = d->NextSiblingElement("default")) {
    const char* cls = d->Attribute("class");
    const bool visual = inside || (cls && std::string(cls) == kVisualClass);
    if (visual) {
      if (cls) out.insert(cls);
      for (const XMLElement* g = d->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom"))
        checkDrawnOnly(g, file);
    }
    collectVisualClasses(d, visual, out, file);
  }
}

// Removes the geoms whose class (their own, else the nearest childclass above them) is drawn-only,
// and the cameras and lights (the renderer draws the visual model, which keeps them).
void dropVisualGeoms(XMLElement* parent, const std::string& inherited, const std::set<std::string>& visual,
                     const std::string& file) {
  for (XMLElement* e = parent->FirstChildElement(); e;) {
    XMLElement* next = e->NextSiblingElement();
    const std::string name = e->Name();
    if (name == "geom") {
      const char* cls = e->Attribute("class");
      if (visual.count(cls ? cls : inherited)) {
        checkDrawnOnly(e, file);
        parent->DeleteChild(e);
      }
    } else if (name == "camera" || name == "light") {
      parent->DeleteChild(e);  // drawn-only too: MuJoCo poses every camera and light each step
    } else if (name == "body") {
      const char* cc = e->Attribute("childclass");
      dropVisualGeoms(e, cc ? cc : inherited, visual, file);
    }
    e = next;
  }
}

}  // namespace

std::string machineXml(const std::string& path, MachineModel which) {
  requireRegularFile(path);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot read file");
  std::ostringstream text;
  text << f.rdbuf();
  tinyxml2::XMLDocument doc;
  xml::parseRoot(doc, text.str(), path, "mujoco");
  if (which == MachineModel::Visual) return text.str();  // as written: MuJoCo's messages keep its lines
  XMLElement* root = doc.RootElement();
  std::set<std::string> visual;
  collectVisualClasses(root, false, visual, path);
  for (XMLElement* w = root->FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody"))
    dropVisualGeoms(w, "main", visual, path);
  tinyxml2::XMLPrinter out;
  doc.Print(&out);
  return out.CStr();
}

}  // namespace gs
