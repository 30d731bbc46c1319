// The whole reconstruction on the bundled events against the truth: every backend meets the
// paper's SIMD row (table 2) on the 100 bundled Bs->phi phi events, and tracking the digitised
// banks gives what tracking the MC clusters gives.
#include <gtest/gtest.h>

#include "events/EventFile.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"
#include "validation/Validation.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
ValidationResult validateBundled(Backend b, HitSource hits, const TrackingParameters& params = {}) {
  SensorOffsetMap offsets;
  const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 0, &offsets);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  PipelineConfig config;
  config.backend = b;
  config.hits = hits;
  config.params = params;
  Reconstruction reco(geometry, config);
  Validator v;
  for (const auto& ev : events) {
    reco.run(ev);
    v.addEvent(ev.truth, reco.trackMcClusters(ev.truth));
  }
  return v.result();
}
double percent(const ValidationResult& r, Category c) { return 100 * r.cut[int(c)].efficiency(); }
}  // namespace

// The paper's SIMD row (table 2: 98.20 / 99.12 / 98.99 / 96.82, fakes 1.04%) on the bundled
// events; the 500 shared events give 98.30 / 99.43 / 99.89 / 98.27 and 0.99% (README). A change
// that costs a few tenths of a point fails here.
TEST_P(EveryBackend, PhysicsMeetsThePapersSimdRowOnTheBundledEvents) {
  const auto r = validateBundled(GetParam(), HitSource::Raw);
  EXPECT_GE(percent(r, Category::Velo), 98.20);
  EXPECT_GE(percent(r, Category::FromB), 99.12);
  EXPECT_GE(percent(r, Category::FromD), 98.99);
  EXPECT_GE(percent(r, Category::Strange), 96.82);
  EXPECT_LE(100 * r.fakeRate(), 1.04);
}

// The paper preset is the paper's algorithm alone: fewer additions, more fakes and fewer From B
// particles than the default on the same events (measured: fakes 1.08% against 0.96%).
TEST(Pipeline, ThePaperPresetIsThePlainAlgorithm) {
  const Backend b = defaultBackend().selected;
  const auto paper = validateBundled(b, HitSource::Raw, trackingPreset("paper"));
  const auto ours = validateBundled(b, HitSource::Raw);
  EXPECT_GT(paper.fakeRate(), ours.fakeRate());
  EXPECT_LT(percent(paper, Category::FromB), percent(ours, Category::FromB));
}

TEST(Pipeline, RawAndMcHitsAgree) {
  const Backend b = defaultBackend().selected;
  const auto mc = validateBundled(b, HitSource::Mc);
  const auto raw = validateBundled(b, HitSource::Raw);
  for (int c = 0; c < kNumCategories; ++c)
    EXPECT_NEAR(100 * raw.cut[c].efficiency(), 100 * mc.cut[c].efficiency(), 0.5) << kCategoryKeys[c];
  EXPECT_NEAR(100 * raw.fakeRate(), 100 * mc.fakeRate(), 0.2);
}
