// The dispatch (kernels/simd/Dispatch.cpp): the table of simd/Targets.h, the fallback chain, the
// VELOBENCH_BACKEND override and its refusal, and that the code handed out for a backend is the
// code compiled for it (as simdjson's checkimplementation and Highway's targets_test do).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "events/Error.h"
#include "kernels/KernelSet.h"
#include "kernels/simd/Backend.h"
#include "reco/Pipeline.h"
#include "reco/TrackingBackend.h"
#include "tests/TestData.h"

using namespace velobench;

TEST(Dispatch, TheTablesHandOutTheCodeCompiledForEachBackend) {
  for (Backend b : kAllBackends) {
    const auto& info = backendInfo(b);
    EXPECT_EQ(info.backend, b);
    EXPECT_EQ(parseBackend(info.name), b);
    EXPECT_EQ(kernelSet(b).backend, b) << info.name;
    EXPECT_EQ(std::string(kernelSet(b).compiledFor), info.name);
    EXPECT_EQ(kernelSet(b).lanes, info.lanes) << info.name;
    EXPECT_EQ(trackingBackend(b).backend, b) << info.name;
    EXPECT_EQ(std::string(trackingBackend(b).compiledFor), info.name);
  }
  EXPECT_EQ(backendInfo(Backend::Avx256).lanes, 8);
  EXPECT_EQ(backendInfo(Backend::Avx128).lanes, 4);
  EXPECT_EQ(std::string(backendInfo(Backend::Avx128).isa), backendInfo(Backend::Avx512).isa);  // AVX-512VL encodings
}

TEST(Dispatch, FallbackChainsAreThePapers) {
  auto chain = [](Backend b) {
    std::string out = backendName(b);
    for (auto next = backendInfo(b).next; next; next = backendInfo(*next).next) out += std::string(" ") + backendName(*next);
    return out;
  };
  EXPECT_EQ(chain(Backend::Avx512), "avx512 avx256 avx2 sse scalar");
  EXPECT_EQ(chain(Backend::Avx128), "avx128 sse scalar");
  for (Backend b : kAllBackends) {
    const auto c = resolveBackend(b);
    EXPECT_TRUE(cpuSupports(c.selected)) << backendName(b);
    EXPECT_EQ(c.fellBack(), !cpuSupports(b));
    EXPECT_EQ(c.note.empty(), cpuSupports(b));
    // The selected backend is the first supported one along the chain.
    for (auto at = std::optional<Backend>(b); at && *at != c.selected; at = backendInfo(*at).next) EXPECT_FALSE(cpuSupports(*at));
  }
  EXPECT_TRUE(cpuSupports(Backend::Scalar));
}

// A skipped matrix cell names what the CPU lacks, not the backend's whole feature list: checked
// against GCC's own cpuid reading for the features that tell the backends apart.
TEST(Dispatch, MissingFeaturesAreTheIsasFeaturesThisCpuLacks) {
  EXPECT_EQ(missingCpuFeatures(Backend::Scalar), "");
  auto listed = [](const std::string& list, const std::string& feature) { return ("," + list + ",").find("," + feature + ",") != std::string::npos; };
  for (Backend b : kAllBackends) {
    const std::string isa = backendInfo(b).isa, missing = missingCpuFeatures(b);
    EXPECT_EQ(missing.empty(), cpuSupports(b)) << backendName(b);
    std::stringstream in(missing);
    for (std::string f; std::getline(in, f, ',');) EXPECT_TRUE(listed(isa, f)) << backendName(b) << " " << f;
    if (listed(isa, "avx512f")) {
      EXPECT_EQ(listed(missing, "avx512f"), !__builtin_cpu_supports("avx512f")) << backendName(b);
    }
    if (listed(isa, "avx2")) {
      EXPECT_EQ(listed(missing, "avx2"), !__builtin_cpu_supports("avx2")) << backendName(b);
    }
    if (listed(isa, "fma")) {
      EXPECT_EQ(listed(missing, "fma"), !__builtin_cpu_supports("fma")) << backendName(b);
    }
  }
}

TEST(Dispatch, TheAutomaticChoiceIsTheBestSupportedInPriorityOrder) {
  const auto c = chooseBackend(nullptr);
  EXPECT_FALSE(c.fellBack());
  EXPECT_TRUE(cpuSupports(c.selected));
  for (Backend better : {Backend::Avx512, Backend::Avx256, Backend::Avx2, Backend::Avx128, Backend::Sse}) {
    if (better == c.selected) break;
    EXPECT_FALSE(cpuSupports(better)) << backendName(better) << " runs here but " << backendName(c.selected) << " was chosen";
  }
  EXPECT_EQ(chooseBackend("").selected, c.selected);
}

TEST(Dispatch, TheOverrideIsResolvedAndAnUnknownNameRefused) {
  const auto sse = chooseBackend("sse");
  EXPECT_EQ(sse.requested, Backend::Sse);
  EXPECT_EQ(sse.selected, cpuSupports(Backend::Sse) ? Backend::Sse : Backend::Scalar);
  EXPECT_NE(sse.note.find("VELOBENCH_BACKEND=sse"), std::string::npos);
  try {
    chooseBackend("avx1024");
    FAIL() << "an unknown backend name was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("avx1024"), std::string::npos) << what;
    EXPECT_NE(what.find(backendNameList()), std::string::npos) << what;
  }
}

TEST(Dispatch, TheReconstructionRunsTheBackendItWasGiven) {
  const auto geometry = VeloGeometry::load(test::dataPath("velo_geometry.bin"));
  for (Backend b : kAllBackends) {
    PipelineConfig config;
    config.backend = b;
    EXPECT_EQ(Reconstruction(geometry, config).backendRun(), b) << backendName(b);
  }
  PipelineConfig bad;
  bad.candidates = 5;
  EXPECT_THROW(Reconstruction(geometry, bad), std::invalid_argument);
}
