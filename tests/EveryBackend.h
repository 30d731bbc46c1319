#pragma once
// The parameterised fixture of the tests that run on every backend; the backends this CPU
// lacks are reported as skipped. Instantiated once, in KernelTests.cpp.
#include <gtest/gtest.h>

#include "kernels/BackendImpl.h"
#include "kernels/simd/Backend.h"

class EveryBackend : public ::testing::TestWithParam<velobench::Backend> {
protected:
  void SetUp() override {
    if (!velobench::cpuSupports(GetParam())) GTEST_SKIP() << velobench::backendName(GetParam()) << " is not supported by this CPU";
  }
  const velobench::BackendImpl& impl() const { return velobench::backendImpl(GetParam()); }
};
