// The dispatch table of the kernels: one object per backend, each defined in its generated
// translation unit (kernels/backends/<name>.cpp).
#include "kernels/KernelSet.h"

namespace velobench {

#define VELOBENCH_DECLARE_(Id, name, lanes, next, isa, tune, what) extern const KernelSet kKernels_##name;
VELOBENCH_BACKENDS(VELOBENCH_DECLARE_)
#undef VELOBENCH_DECLARE_

const KernelSet& kernelSet(Backend b) {
#define VELOBENCH_TABLE_(Id, name, lanes, next, isa, tune, what) &kKernels_##name,
  static const KernelSet* const table[] = {VELOBENCH_BACKENDS(VELOBENCH_TABLE_)};
#undef VELOBENCH_TABLE_
  return *table[static_cast<int>(b)];
}

}  // namespace velobench
