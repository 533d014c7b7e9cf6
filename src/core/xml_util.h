#pragma once
// Strict XML helpers: every unknown element or attribute is an InputError with file and line.
#include <tinyxml2.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace gs::xml {

// Loads `path`, checks that the root element is `rootName`; throws InputError otherwise.
const tinyxml2::XMLElement* loadRoot(tinyxml2::XMLDocument& doc, const std::string& path,
                                     const char* rootName);
// The same for XML text in memory; `label` stands for the file name in messages.
const tinyxml2::XMLElement* parseRoot(tinyxml2::XMLDocument& doc, const std::string& text,
                                      const std::string& label, const char* rootName);
void expectName(const tinyxml2::XMLElement* e, const char* name, const std::string& file);
void allowOnly(const tinyxml2::XMLElement* e, std::initializer_list<const char*> names,
               const std::string& file);
void allowOnly(const tinyxml2::XMLElement* e, const std::vector<std::string>& names, const std::string& file);
std::string required(const tinyxml2::XMLElement* e, const char* attr, const std::string& file);
// Numeric attribute in [lo, hi]; `def` when absent.
double number(const tinyxml2::XMLElement* e, const char* attr, const std::string& file, double lo,
              double hi, double def);
bool hasAttr(const tinyxml2::XMLElement* e, const char* attr);

}  // namespace gs::xml
