// exit() as robosim sees it: a controller plug-in that calls exit(0) inside compute() used to end the
// process with status 0 and no new outputs, so that a grader saw success. librobosim_app defines exit()
// itself, ahead of the C library's (a shared library loaded before libc comes first in the lookup of
// every other object's calls): while a guard is set, exit() calls it first — before any atexit handler
// or static destructor has run, so everything of the run is still there to write — and the guard ends
// the process itself when the call is one it handles. Otherwise exit() is the C library's.
// _exit(), quick_exit(), abort() and crashes are not caught (they need a process of their own).
#pragma once

namespace robosim::app {

// `guard` (a plain function: it runs on the thread that called exit(), with nothing torn down) or
// nullptr for none.
void setExitGuard(void (*guard)());

}  // namespace robosim::app
