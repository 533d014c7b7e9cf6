#include "core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/input_error.h"

namespace gs {

namespace {

// Writes all of [p, p + n) to fd (retrying short writes and EINTR); false with errno set otherwise.
bool writeAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (w == 0) {
      errno = EIO;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// A new file at `path`, created by us: whatever was there (a stale file, a planted symlink) is
// unlinked first, and O_EXCL | O_NOFOLLOW refuse anything that appears in between.
int createNew(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) return -1;
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
}

}  // namespace

std::string dirOf(const std::string& path) {
  const auto pos = path.rfind('/');
  return pos == std::string::npos ? "." : pos == 0 ? "/" : path.substr(0, pos);
}

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

void makeDirs(const std::string& dir) {
  std::string cur;
  size_t pos = 0;
  while (pos != std::string::npos) {
    pos = dir.find('/', pos + 1);
    cur = dir.substr(0, pos);
    if (cur.empty()) continue;
    if (mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST)
      throw InputError(dir, 0, std::string("cannot create output directory (") + std::strerror(errno) + ")");
  }
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || access(dir.c_str(), W_OK) != 0)
    throw InputError(dir, 0, "output directory is not a writable directory");
}

void syncDir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw OutputError(dir, "cannot open the directory to sync it", errno);
  // EINVAL: a filesystem that cannot sync directories (some network ones); nothing to do there.
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  const int err = errno;
  ::close(fd);
  if (!ok) throw OutputError(dir, "cannot sync the directory", err);
}

void removeFile(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) throw OutputError(path, "cannot remove the old output", errno);
}

void writeFileAtomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  const int fd = createNew(tmp);
  if (fd < 0) throw OutputError(tmp, "cannot create the output file", errno);
  int err = 0;
  if (!writeAll(fd, bytes.data(), bytes.size()) || ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (!err && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    throw OutputError(path, "cannot write the output file", err);
  }
  syncDir(dirOf(path));
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  fd_ = createNew(path);
  if (fd_ < 0) throw OutputError(path, "cannot create the output file", errno);
  buf_.reserve(1 << 16);
}

OutputFile::OutputFile(const std::string& path, long long keep) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  struct stat st {};
  int err = fd_ < 0 ? errno : 0;
  if (!err && (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))) err = S_ISREG(st.st_mode) ? errno : EINVAL;
  if (!err && (::ftruncate(fd_, keep) != 0 || ::lseek(fd_, keep, SEEK_SET) != keep)) err = errno;
  if (err) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw OutputError(path, "cannot reopen the output file to resume it", err);
  }
  whole_ = keep;
  buf_.reserve(1 << 16);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(const char* p, std::size_t n) {
  if (fd_ < 0) throw OutputError(path_, "write after close", EBADF);
  if (buf_.size() + n > (1 << 16)) flush();
  buf_.append(p, n);
}

void OutputFile::flush() {
  if (buf_.empty()) return;
  if (!writeAll(fd_, buf_.data(), buf_.size())) {
    const int err = errno;
    // Cut a partly written block back to the last whole record, so the file ends on a whole row.
    if (::ftruncate(fd_, whole_) == 0) ::lseek(fd_, whole_, SEEK_SET);
    buf_.clear();
    ::close(fd_);
    fd_ = -1;
    throw OutputError(path_, "cannot write the output file", err);
  }
  whole_ += static_cast<long long>(buf_.size());
  buf_.clear();
}

void OutputFile::sync() {
  if (fd_ < 0) throw OutputError(path_, "sync after close", EBADF);
  flush();
  if (::fsync(fd_) != 0) throw OutputError(path_, "cannot write the output file", errno);
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush();
  int err = ::fsync(fd_) != 0 ? errno : 0;
  if (::close(fd_) != 0 && !err) err = errno;
  fd_ = -1;
  if (err) throw OutputError(path_, "cannot write the output file", err);
}

}  // namespace gs
