#pragma once
// Files and directories, the way every command reads and writes them: outputs appear whole or
// not at all (written under PATH.tmp, then renamed), and a failure is an InputError naming the path.
#include <string>

namespace gs {

// The directory part of a path ("." when it has none, "/" for a file in the root).
std::string dirOf(const std::string& path);
// Whether `path` is a regular file (false when it does not exist, cannot be read, or is a
// directory, FIFO or device).
bool isRegularFile(const std::string& path);
// mkdir -p; throws InputError naming the directory when it cannot, or when it is not writable.
void makeDirs(const std::string& dir);
// Writes `bytes` to PATH.tmp and renames it over PATH; on any failure (open, write, rename) the
// temporary is removed and InputError(path, "cannot write the output file") is thrown.
void writeFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace gs
