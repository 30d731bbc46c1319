// Avx2 backend: the shared kernel sources compiled with this backend's flags (kernels/CMakeLists.txt).
#include "kernels/simd/Avx2.h"
#define VB_BACKEND_NS kernels_avx2
#define VB_SIMD_NS avx2
#define VB_BACKEND Backend::Avx2
#define VB_IMPL_NAME kAvx2Impl
#define VB_MASK_REGISTERS 0
#define VB_COMPRESS_TABLE 1
#define VB_SCALAR 0
#include "kernels/backends/BackendImpl-inl.h"
