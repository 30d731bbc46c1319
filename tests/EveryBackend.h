#pragma once
// The parameterised fixture of the tests that run on every backend; the backends this CPU
// lacks are reported as skipped. Instantiated once, in tests/EveryBackend.cpp.
#include <gtest/gtest.h>

#include "kernels/KernelSet.h"
#include "kernels/simd/Backend.h"
#include "reco/TrackingBackend.h"

class EveryBackend : public ::testing::TestWithParam<velobench::Backend> {
protected:
  void SetUp() override {
    if (!velobench::cpuSupports(GetParam())) GTEST_SKIP() << velobench::backendName(GetParam()) << " is not supported by this CPU";
  }
  const velobench::KernelSet& kernels() const { return velobench::kernelSet(GetParam()); }
  const velobench::TrackingBackend& tracker() const { return velobench::trackingBackend(GetParam()); }
};
