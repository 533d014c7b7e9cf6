#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/files.h"
#include "render/flag_error.h"

namespace gs::render {

namespace {

std::string baseOf(const std::string& p) {
  const auto s = p.rfind('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps, Quality quality)
    : path_(path), frameBytes_(size_t(width) * height * 3) {
  if (path.size() < 5 || path.compare(path.size() - 4, 4, ".mp4") != 0 || baseOf(path) == ".mp4")
    throw FlagError("--video", "not an MP4 file name (got " + path + ", expected FILE.mp4)");
  // Same directory as the target, so the final rename is atomic; hidden, so a crash leaves no
  // file that looks like a finished video.
  tmp_ = dirOf(path) + "/." + baseOf(path) + "." + std::to_string(getpid()) + ".part";
  // A folder that does not exist yet is made, as -o makes its own (a path that cannot be is refused below).
  try {
    makeDirs(dirOf(path));
  } catch (const std::exception&) {
  }
  const int probe = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (probe < 0)
    throw FlagError("--video", std::string("cannot write the video (got ") + path + ": " +
                                   std::strerror(errno) + ", expected a path in a writable directory)");
  ::close(probe);
  log_ = tmp_ + ".log";

  const QualityPreset q = presetFor(quality);
  const std::vector<std::string> args = {
      "ffmpeg", "-hide_banner", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", std::to_string(width) + "x" + std::to_string(height),
      "-r", fmt(fps), "-i", "-", "-an",
      "-c:v", "libx264", "-preset", q.x264_preset, "-crf", std::to_string(q.crf),
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp_};
  // A socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as an error instead of
  // killing us with SIGPIPE, without touching the process's signal handlers.
  int sv[2], status[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0 || pipe2(status, O_CLOEXEC) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(std::string("video: cannot start ffmpeg (") + std::strerror(errno) + ")");
  }
  pid_ = fork();
  if (pid_ == 0) {
    dup2(sv[1], STDIN_FILENO);
    const int lf = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (lf >= 0) dup2(lf, STDERR_FILENO);
    const int nul = ::open("/dev/null", O_WRONLY);
    if (nul >= 0) dup2(nul, STDOUT_FILENO);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp("ffmpeg", argv.data());
    const int e = errno;  // exec failed: tell the parent through the close-on-exec pipe
    (void)!::write(status[1], &e, sizeof e);
    _exit(127);
  }
  ::close(sv[1]);
  ::close(status[1]);
  int execErr = 0;
  const ssize_t n = (pid_ > 0) ? ::read(status[0], &execErr, sizeof execErr) : -1;
  ::close(status[0]);
  fd_ = sv[0];
  if (pid_ < 0 || n > 0) {
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
    pid_ = -1;
    abort();
    throw std::runtime_error(std::string("video: cannot run ffmpeg (") + std::strerror(n > 0 ? execErr : errno) +
                             "); install it with scripts/setup.sh");
  }
}

VideoEncoder::~VideoEncoder() {
  if (!done_) abort();
}

void VideoEncoder::write(const unsigned char* rgb) {
  size_t off = 0;
  while (off < frameBytes_) {
    const ssize_t n = send(fd_, rgb + off, frameBytes_ - off, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("video: ffmpeg stopped taking frames (" + lastLogLine() + ")");
    off += size_t(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  ::close(fd_);  // end of input: ffmpeg writes the index (moov atom) and exits
  fd_ = -1;
  int st = 0;
  while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    const std::string why = lastLogLine();
    abort();
    throw std::runtime_error("video: ffmpeg failed (" + why + ")");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    abort();
    throw std::runtime_error("video: cannot move the video into place (" + why + ")");
  }
  std::remove(log_.c_str());
  done_ = true;
}

void VideoEncoder::abort() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  std::remove(tmp_.c_str());
  if (!log_.empty()) std::remove(log_.c_str());
  done_ = true;
}

std::string VideoEncoder::lastLogLine() const {
  std::ifstream f(log_);
  std::string line, last = "no message";
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace gs::render
