#pragma once
// SIGINT and SIGTERM (Ctrl-C; Slurm at a time limit) stop a run, sweep or drive at the end of the
// current step: the loop polls stopRequested(), writes whole rows and a summary that says
// "complete": false, "terminated": "SIGTERM", and the command exits 128 + signal. The handler
// is installed with SA_RESETHAND: a second signal ends the process at once, as usual.
namespace gs {

// Installs the handlers (the CLI's commands that simulate call it; a library caller need not).
void installStopHandlers();
// 0, or the number of the first stop signal received.
int stopRequested();
// As if `sig` had arrived (the Python module, when its own Ctrl-C check fires during run()/sweep());
// clearStop() forgets it, before the next run of a process that goes on (a Python session).
void requestStop(int sig);
void clearStop();
// "SIGINT", "SIGTERM", else "signal N".
const char* signalName(int sig);

}  // namespace gs
