#include "core/input_error.h"

#include <sys/stat.h>

namespace gs {

void requireRegularFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, "cannot read file (no such file or no permission)");
  if (!S_ISREG(st.st_mode)) throw InputError(path, 0, "not a regular file (a directory, FIFO or device)");
}

}  // namespace gs
