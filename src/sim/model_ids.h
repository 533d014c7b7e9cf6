#pragma once
// Binding to the machine model by name (mj_name2id), one way for the host, its plugins and the
// renderer.
#include <mujoco/mujoco.h>

#include <string>

namespace gs {

// The id of the named element of `m`; InputError(file, "the machine model lacks NAME (a name WHO
// binds to)") when it has none.
int need(const mjModel* m, mjtObj type, const std::string& name, const std::string& file, const char* who);

}  // namespace gs
