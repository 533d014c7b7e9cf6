#pragma once
// gnuplot, run the one way everything here runs it: the script's path as an argument of
// fork/exec (no shell, so no quoting), stdin and stdout on /dev/null, stderr into a log file.
#include <string>

namespace gs::render {

// Whether a `gnuplot` executable is on PATH (checked before a run that asks for plots).
bool haveGnuplot();
// Runs gnuplot on a script file, its stderr into `log`; returns "" or what went wrong (the log's
// last line, else why gnuplot did not run).
std::string runGnuplot(const std::string& script, const std::string& log);

}  // namespace gs::render
