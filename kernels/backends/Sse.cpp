// Sse backend: the shared kernel sources compiled with this backend's flags (kernels/CMakeLists.txt).
#include "kernels/simd/Sse.h"
#define VB_BACKEND_NS kernels_sse
#define VB_SIMD_NS sse
#define VB_BACKEND Backend::Sse
#define VB_IMPL_NAME kSseImpl
#define VB_MASK_REGISTERS 0
#define VB_COMPRESS_TABLE 1
#define VB_SCALAR 0
#include "kernels/backends/BackendImpl-inl.h"
