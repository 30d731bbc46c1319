// Avx512 backend: the shared kernel sources compiled with this backend's flags (kernels/CMakeLists.txt).
#include "kernels/simd/Avx512.h"
#define VB_BACKEND_NS kernels_avx512
#define VB_SIMD_NS avx512
#define VB_BACKEND Backend::Avx512
#define VB_IMPL_NAME kAvx512Impl
#define VB_MASK_REGISTERS 1
#define VB_COMPRESS_TABLE 0
#define VB_SCALAR 0
#include "kernels/backends/BackendImpl-inl.h"
