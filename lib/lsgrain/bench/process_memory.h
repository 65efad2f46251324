// The process's resident memory (Linux), for the benchmarks' memory columns.
#pragma once

namespace lsgrain {

/// Peak resident set size so far, MB (getrusage).
double peakRssMb();
/// Resident set size now, MB (/proc/self/status VmRSS; 0 where unreadable).
double currentRssMb();

}  // namespace lsgrain
