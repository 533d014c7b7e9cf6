#pragma once
// Files and directories, the way every command reads and writes them: outputs appear whole or
// not at all (written under PATH.tmp, then renamed), every write, flush, close and rename is
// checked (OutputError, exit 5, naming the file and the system's reason), and no write follows a
// symbolic link the program did not create (an entry in the way is replaced, its target never
// touched: O_EXCL | O_NOFOLLOW).
#include <cstddef>
#include <string>

namespace gs {

// The directory part of a path ("." when it has none, "/" for a file in the root).
std::string dirOf(const std::string& path);
// Whether `path` is a regular file (false when it does not exist, cannot be read, or is a
// directory, FIFO or device).
bool isRegularFile(const std::string& path);
// mkdir -p; throws InputError naming the directory when it cannot, or when it is not writable
// (a bad -o is bad input: checked before anything is simulated).
void makeDirs(const std::string& dir);
// Writes `bytes` to a new PATH.tmp (a stale one, or a symlink planted there, is removed first),
// fsyncs it, renames it over PATH and fsyncs the directory; on any failure the temporary is
// removed and OutputError(path, ...) is thrown. PATH itself is never opened: a symlink there is
// replaced, not followed.
void writeFileAtomic(const std::string& path, const std::string& bytes);
// Removes PATH (a file or a symlink; never what a symlink points to). Absent is fine;
// OutputError when it cannot.
void removeFile(const std::string& path);
// fsync of a directory, so a rename in it survives a crash; OutputError when it fails.
void syncDir(const std::string& dir);

// A file written in pieces (timeseries.csv): created new (any entry at the path is removed
// first, a symlink is never followed), written through a buffer of whole records, each write
// checked. When a write fails the file is cut back to the last whole record before it and
// OutputError is thrown; close() flushes, fsyncs and closes, checked too.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // OutputError when it cannot be created
  // Resumes a file this program wrote (run --resume): opens the regular file at `path` (a
  // symlink there is refused, never followed), cuts it to its first `keep` bytes and appends from
  // there. OutputError when it cannot.
  OutputFile(const std::string& path, long long keep);
  ~OutputFile();                                 // closes quietly (after an error: as it is)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  // Appends one whole record (a row); flushed when the buffer is full.
  void write(const char* p, std::size_t n);
  void close();
  // Flushes and fsyncs (a checkpoint then records bytes() as the file's length on disk).
  void sync();
  long long bytes() const { return whole_ + static_cast<long long>(buf_.size()); }
  const std::string& path() const { return path_; }

 private:
  void flush();
  int fd_ = -1;
  std::string path_, buf_;
  long long whole_ = 0;  // bytes of whole records on disk
};

}  // namespace gs
