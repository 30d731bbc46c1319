// The digitiser (events/Digitiser.h) and the importer's sensor offsets on the bundled events.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "events/DigitisationRoundTrip.h"
#include "events/SuperPixel.h"
#include "events/Digitiser.h"
#include "events/EventFile.h"
#include "validation/DigitisationCheck.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(SensorOffsets, FittedOnTwoBundledSamplesAgree) {
  // Minimum bias and Bs->phi phi are two samples of one simulation: the frames fitted at their
  // import, each on its own 100 events, must agree far better than the offsets' own size, or the
  // fit follows the events rather than the geometry they were made with.
  const auto a = EventFileReader(dataPath("bsphiphi.vpev")).sensorOffsets();
  const auto b = EventFileReader(dataPath("minbias.vpev")).sensorOffsets();
  std::vector<double> size, difference;
  for (int s = 0; s < kNumSensors; ++s)
    for (float u : {0.f, 14.f, 28.f, 42.f})
      for (float v : {0.f, 7.f, 14.f}) {
        const auto oa = a.offsetUm(s, u, v), ob = b.offsetUm(s, u, v);
        size.push_back(std::hypot(oa[0], oa[1], oa[2]));
        difference.push_back(std::hypot(oa[0] - ob[0], oa[1] - ob[1], oa[2] - ob[2]));
      }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_GT(median(size), 0.5);
  EXPECT_LT(median(difference), 0.15);
  EXPECT_LT(*std::max_element(difference.begin(), difference.end()), 1.0);
}

TEST(Digitiser, RoundTripMeetsTargetsOnBundledEvents) {
  // The foundation issue's targets: 99.5% of MC clusters back as one cluster, their positions
  // within 2 um, in the frame the input was made in (the file's sensor offsets).
  SensorOffsetMap offsets;
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 20, &offsets);
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  DigitisationCheck check;
  for (const auto& ev : events) check.addEvent(ev, g);
  EXPECT_GE(check.recoveredFraction(), 0.995);
  EXPECT_LT(summarise(check.residualsUm).p99, 2.0);
  EXPECT_GT(check.largestOffsetUm(offsets), 0.5);  // the bundled Upgrade 1 events have them
  EXPECT_GT(check.pixelsPerCluster(), 1.0);
}

// A cluster placed at a chosen centroid (in pixel units of sensor 8, module 2) comes back with
// the pixel count real clusters make most likely among those that reproduce the centroid.
// `shiftUm` moves the position along global x, as an input made with another alignment would;
// `offset` moves the geometry the digitiser works on.
std::size_t digitisedPixels(float meanColumn, float meanRow, float shiftUm = 0.f, const SensorOffsetMap* offset = nullptr) {
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  const int sensor = 8;
  Point3 p = g.localToGlobal(sensor, g.localXOfColumn(meanColumn), VeloGeometry::localYOfRow(meanRow));
  p.x += 0.001f * shiftUm;
  Event ev;
  ev.hasTruth = true;
  auto& c = ev.truth.clusters;
  c.x = {p.x};
  c.y = {p.y};
  c.z = {p.z};
  for (int m = sensor / kSensorsPerModule + 1; m <= kNumModules; ++m) c.modulePrefix[m] = 1;
  const VeloGeometry moved = offset ? g.withSensorOffsets(*offset) : g;
  Digitiser(moved).digitise(ev);
  DigitisationCheck check;
  check.addEvent(ev, g);
  EXPECT_EQ(check.recovered, 1u);
  EXPECT_LT(summarise(check.residualsUm).max, 1.0 + shiftUm);
  return ev.truth.pixelLinks.size();
}

TEST(Digitiser, ChoosesTheLikelyPixelCountAmongThoseThatGiveThePosition) {
  EXPECT_EQ(digitisedPixels(100.f, 100.f), 1u);  // a pixel centre: one pixel (not a line of 3)
  EXPECT_EQ(digitisedPixels(100.5f, 100.f), 2u);
  EXPECT_EQ(digitisedPixels(100.f, 100.5f), 2u);
  // A pixel corner: a 2x2 square, as real charge sharing makes, not a pair touching diagonally.
  EXPECT_EQ(digitisedPixels(100.5f, 100.5f), 4u);
  EXPECT_EQ(digitisedPixels(100.f + 1.f / 3.f, 100.f + 1.f / 3.f), 3u);  // an L of three
}

TEST(Digitiser, ChoosesPixelsOnTheGridOfTheInputsOwnAlignment) {
  // A pixel corner moved 1.5 um off this geometry's grid: beyond the tolerance, so the 2x2 square
  // is not found; told of the offset, the digitiser finds it again.
  EXPECT_NE(digitisedPixels(100.5f, 100.5f, 1.5f), 4u);
  SensorOffsetMap offset;
  offset.terms[8][0] = {1.5, 0.0, 0.0};
  EXPECT_EQ(digitisedPixels(100.5f, 100.5f, 1.5f, &offset), 4u);
}

TEST(Digitiser, IsolationFlagMatchesNeighbours) {
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 2);
  for (const auto& ev : events)
    for (int s = 0; s < kNumSensors; ++s) {
      const auto b = ev.banks.bank(s);
      std::set<std::pair<int, int>> cells;
      for (std::size_t k = 1; k < b.size(); ++k) cells.insert({spColumn(b[k]), spRow(b[k])});
      for (std::size_t k = 1; k < b.size(); ++k) {
        bool neighbour = false;
        for (int dc = -1; dc <= 1; ++dc)
          for (int dr = -1; dr <= 1; ++dr)
            if ((dc || dr) && cells.count({spColumn(b[k]) + dc, spRow(b[k]) + dr})) neighbour = true;
        ASSERT_EQ(spIsolated(b[k]), !neighbour);
      }
    }
}
