// The peak resident memory of this process: the one measure that training (summary.json's
// peak_rss_bytes) and sweeps (status/<name>.json's peak_memory_bytes) report. A number for
// people and logs only: no result depends on it.
#pragma once

namespace crawlerlab {

// The most resident memory this process has held since it started or since the last
// reset_peak_memory(), in bytes; 0 where the system does not say.
long long peak_memory_bytes();

// Starts the peak over from what the process holds now, where the kernel allows it (Linux >=
// 4.0), so that a process which trains several runs in turn reports each run's own peak.
void reset_peak_memory();

}  // namespace crawlerlab
