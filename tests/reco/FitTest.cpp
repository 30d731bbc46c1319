// The track fit (reco/Fit.h, run on each backend: reco/Fit-inl.h) on straight lines, whose states
// it must give exactly, and on the tracks of real events against the scalar backend's fit.
#include <gtest/gtest.h>

#include <cmath>

#include "events/EventFile.h"
#include "reco/Fit.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

namespace {
struct Line {
  double x0, y0, tx, ty;  // x = x0 + tx z, mm
  double x(double z) const { return x0 + tx * z; }
  double y(double z) const { return y0 + ty * z; }
  // z of the closest approach to the z axis
  double zBeam() const { return -(x0 * tx + y0 * ty) / (tx * tx + ty * ty); }
};

// One track per line, its hits in traversal order (decreasing z) at the given z.
void addLine(EventHits& hits, TrackList& tracks, const Line& line, const std::vector<double>& zs) {
  for (double z : zs) {
    tracks.hits.push_back(static_cast<std::int32_t>(hits.size()));
    hits.push(float(line.x(z)), float(line.y(z)), float(z), 0, 0);
  }
  tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
  tracks.scatter.push_back(0.f);
}
}  // namespace

TEST_P(EveryBackend, FitOfStraightLinesGivesTheirStatesAndNoChi2) {
  // 41 lines, more than a vector of lanes on every backend: forward ones (from near the beam to
  // larger z) with 2 to 21 hits 30 mm apart, backward ones (hits below z = -20 mm) with 2 to 21,
  // and a track of one hit, which is not fitted.
  EventHits hits;
  TrackList tracks;
  std::vector<Line> lines;
  std::vector<bool> backward;
  for (int n = 2; n <= 21; ++n) {
    for (bool back : {false, true}) {
      const Line line{0.05 * (n % 5) - 0.1, 0.03 * (n % 3), (back ? -1 : 1) * (0.01 + 0.004 * n), 0.02 - 0.003 * n};
      std::vector<double> zs;
      for (int k = 0; k < n; ++k) zs.push_back(back ? -20.0 - 25.0 * k : 20.0 + 30.0 * (n - 1 - k));
      addLine(hits, tracks, line, zs);
      lines.push_back(line);
      backward.push_back(back);
    }
  }
  addLine(hits, tracks, {1, 1, 0.1, 0.1}, {100.0});
  FitWorkspace ws;
  std::vector<FittedTrack> out;
  tracker().fitTracks(hits, tracks, ws, out);
  ASSERT_EQ(out.size(), tracks.size());
  for (std::size_t t = 0; t < lines.size(); ++t) {
    const Line& line = lines[t];
    const FittedTrack& f = out[t];
    EXPECT_EQ(f.backward, backward[t]) << "track " << t;
    EXPECT_NEAR(f.beam.z, line.zBeam(), 1e-2) << "track " << t;
    EXPECT_NEAR(f.beam.x, line.x(f.beam.z), 1e-4) << "track " << t;
    EXPECT_NEAR(f.beam.y, line.y(f.beam.z), 1e-4) << "track " << t;
    EXPECT_NEAR(f.beam.tx, line.tx, 1e-5) << "track " << t;
    EXPECT_NEAR(f.beam.ty, line.ty, 1e-5) << "track " << t;
    EXPECT_EQ(f.end.z, backward[t] ? kUpstreamEndVeloZ : kEndVeloZ) << "track " << t;
    EXPECT_NEAR(f.end.x, line.x(f.end.z), 1e-3) << "track " << t;
    EXPECT_NEAR(f.end.y, line.y(f.end.z), 1e-3) << "track " << t;
    EXPECT_LT(f.chi2, 1e-6) << "track " << t;
    // The measurements bound the position's variance; more hits, less variance.
    EXPECT_GT(f.beam.covX, 0.f);
    EXPECT_LE(f.beam.covX, kFitMeasurementVariance) << "track " << t;
    EXPECT_EQ(f.beam.covX, f.beam.covY);
    // One hit fewer in the same direction: no less variance (equal once the scattering between
    // hits makes the farthest ones count for nothing).
    if (t >= 2) {
      EXPECT_LE(f.beam.covTx, out[t - 2].beam.covTx * (1 + 1e-5f)) << "track " << t;  // to the rounding
      if (t < 10) {
        EXPECT_LT(f.beam.covTx, out[t - 2].beam.covTx) << "track " << t;
      }
    }
  }
  EXPECT_EQ(out.back().chi2, 0.f);
  EXPECT_EQ(out.back().beam.covX, 0.f);
}

TEST_P(EveryBackend, FitOfTwoHitsHasTheFilterCovarianceWorkedByHand) {
  // Start at the first hit (variance v, slope variance 0.01), step dz = 40 mm, one update:
  // p_xx = v + dz^2 0.01, after the update p_xx v / (p_xx + v); the slope's variance
  // 0.01 + 2e-8 |dz| - p_xt^2 / (p_xx + v) with p_xt = 0.01 dz.
  EventHits hits;
  TrackList tracks;
  addLine(hits, tracks, {0.5, -0.3, 0.02, 0.01}, {240.0, 200.0});
  FitWorkspace ws;
  std::vector<FittedTrack> out;
  tracker().fitTracks(hits, tracks, ws, out);
  const double v = kFitMeasurementVariance, dz = 40.0, pxx = v + dz * dz * 0.01, pxt = 0.01 * dz;
  EXPECT_NEAR(out[0].beam.covX, pxx * v / (pxx + v), 1e-6 * v);
  EXPECT_NEAR(out[0].beam.covTx, 0.01 + 2e-8 * dz - pxt * pxt / (pxx + v), 1e-2 * v / (dz * dz));
}

TEST_P(EveryBackend, FitOfRealTracksAgreesWithTheScalarBackend) {
  // The scalar backend's tracks of the bundled events, fitted by each backend: the same states
  // up to the rounding of fused multiply-adds (the covariance update subtracts nearly equal terms,
  // so it gets the widest margin).
  SensorOffsetMap offsets;
  const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 30, &offsets);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  PipelineConfig config;
  config.backend = Backend::Scalar;
  Reconstruction reco(geometry, config);
  FitWorkspace ws;
  std::vector<FittedTrack> mine;
  std::size_t fitted = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    tracker().fitTracks(reco.hits(), reco.tracks(), ws, mine);
    const auto& scalar = reco.fitted();
    ASSERT_EQ(mine.size(), scalar.size());
    for (std::size_t t = 0; t < mine.size(); ++t) {
      const FittedTrack &a = mine[t], &b = scalar[t];
      ASSERT_EQ(a.backward, b.backward);
      for (auto [p, q] : {std::pair{&a.beam, &b.beam}, std::pair{&a.end, &b.end}}) {
        EXPECT_NEAR(p->x, q->x, 1e-3);
        EXPECT_NEAR(p->y, q->y, 1e-3);
        // The beam's z is where the line passes closest to the axis: ill-defined along a line of
        // small slope, so its error counts by the transverse distance it makes.
        EXPECT_LT(std::abs(p->z - q->z) * std::hypot(q->tx, q->ty), 1e-3);
        EXPECT_NEAR(p->tx, q->tx, 1e-5);
        EXPECT_NEAR(p->ty, q->ty, 1e-5);
        EXPECT_NEAR(p->covX, q->covX, 1e-2 * q->covX);
        EXPECT_NEAR(p->covTx, q->covTx, 1e-2 * q->covTx);
      }
      EXPECT_NEAR(a.chi2, b.chi2, 1e-3 * b.chi2 + 1e-6);
      ++fitted;
    }
  }
  EXPECT_GT(fitted, 1000u);
}

TEST_P(EveryBackend, EachTrackOfABatchFitsAsItWouldAlone) {
  // The lanes of a block are independent tracks, so a track's states cannot depend on which
  // tracks share its block (the fit groups them by length): the batch equals each track fitted
  // alone, to the bit.
  SensorOffsetMap offsets;
  const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 3, &offsets);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  Reconstruction reco(geometry, PipelineConfig{});
  FitWorkspace ws;
  std::vector<FittedTrack> batch, alone;
  std::size_t compared = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    const TrackList& tracks = reco.tracks();
    tracker().fitTracks(reco.hits(), tracks, ws, batch);
    ASSERT_EQ(batch.size(), tracks.size());
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      TrackList one;
      one.hits.assign(tracks.hits.begin() + tracks.offset[t], tracks.hits.begin() + tracks.offset[t + 1]);
      one.offset.push_back(static_cast<std::uint32_t>(one.hits.size()));
      tracker().fitTracks(reco.hits(), one, ws, alone);
      ASSERT_EQ(alone.size(), 1u);
      const FittedTrack &a = batch[t], &b = alone[0];
      ASSERT_EQ(a.backward, b.backward) << "track " << t;
      ASSERT_EQ(a.chi2, b.chi2) << "track " << t;
      for (auto [p, q] : {std::pair{&a.beam, &b.beam}, std::pair{&a.end, &b.end}}) {
        ASSERT_EQ(p->x, q->x) << "track " << t;
        ASSERT_EQ(p->y, q->y) << "track " << t;
        ASSERT_EQ(p->z, q->z) << "track " << t;
        ASSERT_EQ(p->tx, q->tx) << "track " << t;
        ASSERT_EQ(p->ty, q->ty) << "track " << t;
        ASSERT_EQ(p->covX, q->covX) << "track " << t;
        ASSERT_EQ(p->covTx, q->covTx) << "track " << t;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100u);
}
