#pragma once
// Applying a placement on this machine: binding the calling thread to PUs through hwloc and
// reading back where it is bound and where it runs, so that pinning is verified, not assumed.
#include <vector>

namespace velobench {

// Binds the calling thread to these OS PUs (an empty list leaves it unbound). Throws
// InputError when the kernel refuses (a PU outside the process's cgroup, say).
void bindThisThread(const std::vector<int>& cpus);
std::vector<int> thisThreadBinding();  // the PUs the calling thread may run on, sorted
int currentCpu();                      // sched_getcpu(): the PU it runs on now

}  // namespace velobench
