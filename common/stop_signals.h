#pragma once

namespace microdex {

/// Blocks SIGTERM and SIGINT in the calling thread, and so in every thread it starts
/// afterwards (they inherit the mask), so that only WaitForStopSignal() sees them.
/// Call it first in main(), before any thread starts.
void BlockStopSignals();

/// Waits until SIGTERM or SIGINT arrives (blocked by BlockStopSignals); the number of
/// the signal.
int WaitForStopSignal();

}  // namespace microdex
