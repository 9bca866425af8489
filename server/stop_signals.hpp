// The process-wide signal setup of `rollres serve` and `rollres worker`.
#pragma once

#include <signal.h>

namespace rollres::server {

// Blocks SIGTERM and SIGINT in the calling thread, and so in every thread it creates after
// this: one thread takes them with sigwait(2) or sigtimedwait(2) on the set returned. Also
// ignores SIGPIPE (a write to a closed peer is an error return, never a kill). Call it first
// in main's thread, before any thread starts.
sigset_t block_stop_signals();

}  // namespace rollres::server
