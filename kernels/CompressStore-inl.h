// Compress-store of SoA hit fields under a mask, in every form the backend has (included by
// kernels/backends/*.cpp inside the backend's namespace; VB_MASK_REGISTERS is 1 for the
// AVX-512 family, VB_COMPRESS_TABLE for SSE and AVX2, VB_SCALAR for the scalar backend).

inline bool hasCompressMethod(CompressMethod m) {
  switch (m) {
    case CompressMethod::Default: return true;
    case CompressMethod::Memory:
    case CompressMethod::RegZeroed:
    case CompressMethod::RegMerged:
    case CompressMethod::RegMasked: return VB_MASK_REGISTERS;
    case CompressMethod::Table: return VB_COMPRESS_TABLE;
    case CompressMethod::Branchy:
    case CompressMethod::Branchless: return VB_SCALAR;
  }
  return false;
}

template <CompressMethod M, typename V, typename T>
inline int compressOne(T* dst, s::Mask m, V v) {
#if VB_MASK_REGISTERS
  if constexpr (M == CompressMethod::Memory) return s::compressStoreMemory(dst, m, v);
  if constexpr (M == CompressMethod::RegZeroed) return s::compressStoreZeroed(dst, m, v);
  if constexpr (M == CompressMethod::RegMasked) return s::compressStoreMasked(dst, m, v);
  if constexpr (M == CompressMethod::RegMerged) return s::compressStoreMerged(dst, m, v);
#endif
  return s::compressStore(dst, m, v);
}

template <CompressMethod M>
int compressSoAWith(ConstHitFieldsView src, const std::int32_t* keep, int n, HitFieldsView dst) {
#if VB_SCALAR
  if constexpr (M == CompressMethod::Branchy) {
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (keep[i]) {
        dst.x[k] = src.x[i];
        dst.y[k] = src.y[i];
        dst.z[k] = src.z[i];
        dst.phi[k] = src.phi[i];
        dst.id[k] = src.id[i];
        ++k;
      }
    return k;
  }
  if constexpr (M == CompressMethod::Branchless) {
    int k = 0;
    for (int i = 0; i < n; ++i) {
      dst.x[k] = src.x[i];
      dst.y[k] = src.y[i];
      dst.z[k] = src.z[i];
      dst.phi[k] = src.phi[i];
      dst.id[k] = src.id[i];
      k += keep[i] != 0;
    }
    return k;
  }
#endif
  int k = 0;
  for (int i = 0; i < n; i += s::kLanes) {
    const s::Mask tail = s::firstN(n - i);
    const s::Mask m = tail & (s::loadI(keep + i, tail, s::setI(0)) > s::setI(0));
    compressOne<M>(dst.x + k, m, s::loadF(src.x + i, tail, s::setF(0.f)));
    compressOne<M>(dst.y + k, m, s::loadF(src.y + i, tail, s::setF(0.f)));
    compressOne<M>(dst.z + k, m, s::loadF(src.z + i, tail, s::setF(0.f)));
    compressOne<M>(dst.phi + k, m, s::loadF(src.phi + i, tail, s::setF(0.f)));
    k += compressOne<M>(dst.id + k, m, s::loadI(src.id + i, tail, s::setI(0)));
  }
  return k;
}

inline int compressSoA(CompressMethod method, ConstHitFieldsView src, const std::int32_t* keep, int n, HitFieldsView dst) {
  switch (method) {
    case CompressMethod::Default: return compressSoAWith<CompressMethod::Default>(src, keep, n, dst);
    case CompressMethod::Memory: return compressSoAWith<CompressMethod::Memory>(src, keep, n, dst);
    case CompressMethod::RegZeroed: return compressSoAWith<CompressMethod::RegZeroed>(src, keep, n, dst);
    case CompressMethod::RegMerged: return compressSoAWith<CompressMethod::RegMerged>(src, keep, n, dst);
    case CompressMethod::RegMasked: return compressSoAWith<CompressMethod::RegMasked>(src, keep, n, dst);
    case CompressMethod::Table: return compressSoAWith<CompressMethod::Table>(src, keep, n, dst);
    case CompressMethod::Branchy: return compressSoAWith<CompressMethod::Branchy>(src, keep, n, dst);
    case CompressMethod::Branchless: return compressSoAWith<CompressMethod::Branchless>(src, keep, n, dst);
  }
  return 0;
}
