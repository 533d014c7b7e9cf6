// The pump / motor catalogues: reading them, and choosing a unit for a requirement.
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/input_error.h"
#include "core/xml_util.h"
#include "sizing/sizing.h"
#include "sizing/xml_read.h"

namespace gs::sizing {

namespace {

using tinyxml2::XMLElement;

const auto fmt = shortNumber;

// A unit the catalogue does not have: the theoretical size, rated for what the design asks.
CatalogueUnit theoretical(double size_cc, double speed_rpm, double dp_bar) {
  CatalogueUnit u;
  u.series = "theoretical";
  u.source = "no catalogue unit fits: theoretical size (eq. 2.3/2.4), rated for the design's speed and pressure";
  u.size_cc = size_cc;
  u.max_speed_rpm = u.max_speed_reduced_rpm = speed_rpm;
  u.nominal_pressure_bar = u.max_pressure_bar = dp_bar;
  return u;
}

}  // namespace

std::vector<CatalogueUnit> loadCatalogue(const std::string& path, const std::string& kind) {
  tinyxml2::XMLDocument doc;
  const XMLElement* root = xml::loadRoot(doc, path, kind.c_str());
  xml::allowOnly(root, {}, path);
  const bool motors = kind == "motors";
  std::vector<CatalogueUnit> out;
  for (const XMLElement* s = root->FirstChildElement(); s; s = s->NextSiblingElement()) {
    xml::expectName(s, "series", path);
    xml::allowOnly(s, {"name", "source"}, path);
    const std::string series = xml::required(s, "name", path);
    xml::required(s, "source", path);
    std::map<double, int> sizes;  // size -> line, within this series
    for (const XMLElement* e = s->FirstChildElement(); e; e = e->NextSiblingElement()) {
      xml::expectName(e, "unit", path);
      if (motors)
        xml::allowOnly(e, {"size_cc", "max_speed_rpm", "max_speed_reduced_rpm",
                           "min_displacement_fraction", "nominal_pressure_bar", "max_pressure_bar",
                           "source"}, path);
      else
        xml::allowOnly(e, {"size_cc", "max_speed_rpm", "nominal_pressure_bar", "max_pressure_bar",
                           "source"}, path);
      CatalogueUnit u;
      u.series = series;
      u.file = path;
      u.line = e->GetLineNum();
      u.source = xml::required(e, "source", path);
      u.size_cc = requiredNumber(e, "size_cc", path, 1, 10000);
      if (!sizes.emplace(u.size_cc, u.line).second)
        throw InputError(path, u.line, "duplicate unit size " + std::string(e->Attribute("size_cc")) + " cc in series " +
                                           series + " (first at line " + std::to_string(sizes[u.size_cc]) + ")");
      u.max_speed_rpm = requiredNumber(e, "max_speed_rpm", path, 100, 30000);
      u.max_speed_reduced_rpm =
          motors ? requiredNumber(e, "max_speed_reduced_rpm", path, u.max_speed_rpm, 30000)
                 : u.max_speed_rpm;
      u.min_displacement_fraction =
          motors ? requiredNumber(e, "min_displacement_fraction", path, 0, 1) : 0;
      u.nominal_pressure_bar = requiredNumber(e, "nominal_pressure_bar", path, 10, 1000);
      u.max_pressure_bar = requiredNumber(e, "max_pressure_bar", path, u.nominal_pressure_bar, 1000);
      out.push_back(u);
    }
  }
  if (out.empty()) throw InputError(path, root->GetLineNum(), "catalogue is empty (expected <series> with <unit> entries)");
  std::stable_sort(out.begin(), out.end(),
                   [](const CatalogueUnit& a, const CatalogueUnit& b) { return a.size_cc < b.size_cc; });
  return out;
}

// Catalogue choice: the smallest size not below the requirement that meets speed and pressure
// (`reduced`: a variable motor's speed limit at reduced displacement). None: the theoretical unit,
// and the shortfall named in r.shortfalls (a warning, not an error).
CatalogueUnit chooseUnit(const Spec& s, Result& r, const std::vector<CatalogueUnit>& units, double need_cc,
                         double speed_rpm, bool reduced, const std::string& what, bool& found) {
  const CatalogueUnit* bySize = nullptr;
  for (const CatalogueUnit& u : units) {
    if (u.size_cc < need_cc * (1 - 1e-9)) continue;
    if (!bySize) bySize = &u;
    if (u.max_pressure_bar < s.max_dp_bar) continue;
    if ((reduced ? u.max_speed_reduced_rpm : u.max_speed_rpm) < speed_rpm) continue;
    found = true;
    return u;
  }
  found = false;
  const std::string& cat = what == "pump" ? s.pumps_file : s.motors_file;
  std::string why;
  if (!bySize)
    why = "no " + what + " in " + cat + " is large enough (needs " + fmt(std::round(need_cc * 10) / 10) +
          " cc, the largest is " + fmt(units.back().size_cc) + " cc)";
  else if (bySize->max_pressure_bar < s.max_dp_bar)
    why = "max_dp_bar " + fmt(s.max_dp_bar) + " bar is above the peak pressure of every " + what +
          " large enough (" + fmt(bySize->max_pressure_bar) + " bar for " + bySize->series + ")";
  else
    why = what + " speed " + fmt(std::round(speed_rpm)) + " rpm is above the limit of every " + what +
          " large enough (" + fmt(reduced ? bySize->max_speed_reduced_rpm : bySize->max_speed_rpm) +
          " rpm for " + bySize->series + " " + fmt(bySize->size_cc) + " cc" +
          (what == "motor" ? "; lower hub_ratio or max_speed_kmh)" : "; lower pump_speed_rpm or pto_ratio)");
  r.shortfalls.push_back(why + ": using the theoretical " + fmt(std::round(need_cc * 10) / 10) + " cc");
  return theoretical(need_cc, speed_rpm, s.max_dp_bar);
}

}  // namespace gs::sizing
