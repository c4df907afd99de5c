// What a benchmark report says about the machine: CPU model, load, and pinning this process to one core.
#pragma once

#include <string>

namespace vsgrasp::bench {

/// "model name" of the first processor in /proc/cpuinfo ("unknown" if absent).
std::string cpu_model();
/// Number of processors online.
int cpu_count();
/// The first three fields of /proc/loadavg (1, 5, 15 min), e.g. "1.42 1.41 2.02".
std::string load_average();
/// The CPUs the calling thread may run on, as a list for `taskset -c` ("0,1"). Throws std::runtime_error
/// naming the errno text when sched_getaffinity fails.
std::string allowed_cpus();
/// Pins the calling thread and threads it creates later (llvmpipe's) to CPU `cpu`. Throws
/// std::runtime_error naming the errno text when sched_setaffinity fails.
void pin_to_cpu(int cpu);

}  // namespace vsgrasp::bench
