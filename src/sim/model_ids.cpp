#include "sim/model_ids.h"

#include "core/input_error.h"

namespace gs {

int need(const mjModel* m, mjtObj type, const std::string& name, const std::string& file, const char* who) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(file, 0, "the machine model lacks " + name + " (a name " + who + " binds to)");
  return id;
}

}  // namespace gs
