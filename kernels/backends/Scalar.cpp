// Scalar backend: the shared kernel sources compiled with this backend's flags (kernels/CMakeLists.txt).
#include "kernels/simd/Scalar.h"
#define VB_BACKEND_NS kernels_scalar
#define VB_SIMD_NS scalar
#define VB_BACKEND Backend::Scalar
#define VB_IMPL_NAME kScalarImpl
#define VB_MASK_REGISTERS 0
#define VB_COMPRESS_TABLE 0
#define VB_SCALAR 1
#include "kernels/backends/BackendImpl-inl.h"
