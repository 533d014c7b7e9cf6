#include "render/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace gs::render {

namespace {

std::string lastLine(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

bool haveGnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string d; std::getline(ss, d, ':');)
    if (!d.empty() && ::access((d + "/gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

std::string runGnuplot(const std::string& script, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int lf = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (lf >= 0) dup2(lf, STDERR_FILENO);
    const int nul = ::open("/dev/null", O_RDWR);
    if (nul >= 0) {
      dup2(nul, STDIN_FILENO);
      dup2(nul, STDOUT_FILENO);
    }
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    std::fprintf(stderr, "cannot run gnuplot (%s); install it with scripts/setup.sh\n", std::strerror(errno));
    _exit(127);
  }
  if (pid < 0) return std::string("cannot start gnuplot (") + std::strerror(errno) + ")";
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0) return "";
  const std::string why = lastLine(log);
  return why.empty() ? "gnuplot failed" : why;
}

}  // namespace gs::render
