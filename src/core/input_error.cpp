#include "core/input_error.h"

#include <sys/stat.h>
#include <unistd.h>

namespace gs {

void requireRegularFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    // A relative path is relative to the working folder, or to the file that names it (which then
    // has joined its folder in front): say which folder that is.
    std::string where;
    if (!path.empty() && path[0] != '/') {
      char cwd[4096];
      if (::getcwd(cwd, sizeof cwd)) where = std::string(", looked for in ") + cwd;
    }
    throw InputError(path, 0, "cannot read file (no such file or no permission" + where + ")");
  }
  if (!S_ISREG(st.st_mode)) throw InputError(path, 0, "not a regular file (a directory, FIFO or device)");
}

}  // namespace gs
