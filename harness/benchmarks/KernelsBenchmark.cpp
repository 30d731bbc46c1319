// velobench-kernels: every kernel on every backend this CPU runs, with its peers, on inputs
// drawn from the bundled real events (data/minbias.vpev, data/minbias_2018_10events.mdf).
// Google Benchmark's own flags, repetitions, aggregates and JSON output all apply.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "events/EventFile.h"
#include "events/MdfReader.h"
#include "events/ReferenceClustering.h"
#include "events/SuperPixel.h"
#include "harness/Counters.h"
#include "harness/DataPath.h"
#include "harness/FrequencyProbe.h"
#include "topology/Binding.h"
#include "harness/benchmarks/HwyCompress.h"
#include "kernels/CandidateCounts.h"
#include "kernels/KernelSet.h"
#include "kernels/SortedBounds.h"
#include "reco/Clustering.h"
#include "reco/Pipeline.h"
#include "reco/SharedHitSeeding.h"
#include "reco/TrackingBackend.h"

using namespace velobench;

namespace {

struct Inputs {
  VeloGeometry geometry;
  std::vector<Event> events;
  std::vector<Event> mdf;
  EventHits hits;  // one busy event, with phi
  std::vector<std::int32_t> used;  // hits of the busy event taken by a track (the compress drops them)
  int plane = 0;                   // the busiest plane: its hits are the P1 hits
};

Inputs& inputs() {
  static Inputs in = [] {
    SensorOffsetMap offsets;  // the frame the events were made in, as `velobench run` clusters them
    std::vector<Event> events = loadEvents(defaultDataPath("minbias.vpev"), defaultDataPath("velo_geometry.bin"), 20, &offsets);
    Inputs d{VeloGeometry::load(defaultDataPath("velo_geometry.bin")).withSensorOffsets(offsets), std::move(events), {}, {}, {}, 0};
    MdfReader mdf(defaultDataPath("minbias_2018_10events.mdf"));
    for (std::size_t i = 0; i < mdf.eventCount(); ++i) d.mdf.push_back(mdf.vpEvent(i));
    // The median-sized event of the sample.
    std::vector<std::size_t> order(d.events.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return d.events[a].banks.words.size() < d.events[b].banks.words.size(); });
    const Event& ev = d.events[order[order.size() / 2]];
    // The pipeline's own clustering and phi, then one tracking pass to know which hits tracks take.
    ClusteringWorkspace cws;
    clusterEvent(kernelSet(Backend::Scalar), ev.banks, d.geometry, cws, d.hits);
    const auto& scalar = trackingBackend(Backend::Scalar);
    scalar.computePhi(d.hits);
    TrackingWorkspace tws;
    TrackList tracks;
    scalar.findTracks(3, d.hits, TrackingParameters{}, tws, tracks);
    d.used.assign(d.hits.size() + kSlack, 0);
    for (auto h : tracks.hits) d.used[h] = 1;
    // The busiest plane with a plane after it (P0) and two before it (P2, extension).
    int best = 2;
    for (int p = 2; p + 1 < kNumPlanes; ++p)
      if (d.hits.planePrefix[p + 1] - d.hits.planePrefix[p] > d.hits.planePrefix[best + 1] - d.hits.planePrefix[best]) best = p;
    d.plane = best;
    std::printf("inputs: %zu minimum-bias events; kernel inputs from an event of %zu clusters, plane %d with %u hits\n",
                d.events.size(), d.hits.size(), best, d.hits.planePrefix[best + 1] - d.hits.planePrefix[best]);
    return d;
  }();
  return in;
}

void perItem(benchmark::State& state, std::int64_t items) {
  state.SetItemsProcessed(state.iterations() * items);
  state.counters["s_per_item"] = benchmark::Counter(double(items), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// --- compress-store -------------------------------------------------------------------------
// The whole busy event as one PlaneHits: the columns and the used flags the tracking's
// removeUsedHits compacts, through the same KernelSet::compressHits.
PlaneHits eventAsPlane(const Inputs& in) {
  PlaneHits p;
  const int n = int(in.hits.size());
  p.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    p.x[i] = in.hits.x[i];
    p.y[i] = in.hits.y[i];
    p.z[i] = in.hits.z[i];
    p.phi[i] = in.hits.phi[i];
    p.hit[i] = i;
    p.module[i] = in.hits.module[i];
  }
  p.n = n;
  return p;
}

void compressBench(benchmark::State& state, Backend b, CompressMethod m) {
  auto& in = inputs();
  const PlaneHits src = eventAsPlane(in);
  PlaneHits dst = src;
  const auto& kernels = kernelSet(b);
  for (auto _ : state) {
    benchmark::DoNotOptimize(kernels.compressHits(m, src.columns(), in.used.data(), src.n, dst.columns()));
    benchmark::ClobberMemory();
  }
  perItem(state, src.n);
}

void compressCopyIf(benchmark::State& state) {
  auto& in = inputs();
  const PlaneHits src = eventAsPlane(in);
  PlaneHits dst = src;
  const int n = src.n;
  for (auto _ : state) {
    auto copy = [&](const auto& from, auto& to) {
      const auto* base = from.get();
      return std::copy_if(base, base + n, to.get(), [&](const auto& v) { return in.used[&v - base] == 0; });
    };
    copy(src.x, dst.x);
    copy(src.y, dst.y);
    copy(src.z, dst.z);
    copy(src.phi, dst.phi);
    copy(src.module, dst.module);
    benchmark::DoNotOptimize(copy(src.hit, dst.hit));
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

void compressHighway(benchmark::State& state) {
  auto& in = inputs();
  const PlaneHits src = eventAsPlane(in);
  PlaneHits dst = src;
  const int n = src.n;
  std::vector<std::int32_t> keep(in.used.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = in.used[i] == 0;
  auto asFloats = [](const PaddedArray<std::int32_t>& a) { return reinterpret_cast<const float*>(a.get()); };
  auto asFloatsOut = [](PaddedArray<std::int32_t>& a) { return reinterpret_cast<float*>(a.get()); };
  for (auto _ : state) {
    peers::hwyCompressFloats(src.x.get(), keep.data(), n, dst.x.get());
    peers::hwyCompressFloats(src.y.get(), keep.data(), n, dst.y.get());
    peers::hwyCompressFloats(src.z.get(), keep.data(), n, dst.z.get());
    peers::hwyCompressFloats(src.phi.get(), keep.data(), n, dst.phi.get());
    peers::hwyCompressFloats(asFloats(src.module), keep.data(), n, asFloatsOut(dst.module));
    benchmark::DoNotOptimize(peers::hwyCompressFloats(asFloats(src.hit), keep.data(), n, asFloatsOut(dst.hit)));
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

// --- nearest in phi -------------------------------------------------------------------------
struct PhiPair {
  std::vector<float> p1, p0;
};
PhiPair phiPair() {
  auto& in = inputs();
  const auto& h = in.hits;
  PhiPair p;
  p.p1.assign(h.phi.begin() + h.planePrefix[in.plane], h.phi.begin() + h.planePrefix[in.plane + 1]);
  p.p0.assign(h.phi.begin() + h.planePrefix[in.plane + 1], h.phi.begin() + h.planePrefix[in.plane + 2]);
  p.p1.resize(p.p1.size() + kSlack);
  return p;
}

void nearestPhiBench(benchmark::State& state, Backend b, int N) {
  const auto p = phiPair();
  const int n1 = int(p.p1.size()) - kSlack, n0 = int(p.p0.size());
  std::vector<std::int32_t> out(std::size_t(n1) * N);
  const auto& kernels = kernelSet(b);
  for (auto _ : state) {
    kernels.nearestPhi(N, p.p1.data(), n1, p.p0.data(), n0, out.data());
    benchmark::ClobberMemory();
  }
  perItem(state, n1);
}

float phiDist(float a, float b) {
  const float d = std::fabs(a - b);
  return std::min(d, 6.28318531f - d);
}

void nearestPhiPartialSort(benchmark::State& state, int N, bool nth) {
  const auto p = phiPair();
  const int n1 = int(p.p1.size()) - kSlack, n0 = int(p.p0.size());
  std::vector<int> idx(n0);
  std::vector<std::int32_t> out(std::size_t(n1) * N);
  for (auto _ : state) {
    for (int i = 0; i < n1; ++i) {
      std::iota(idx.begin(), idx.end(), 0);
      auto less = [&](int a, int b) { return phiDist(p.p1[i], p.p0[a]) < phiDist(p.p1[i], p.p0[b]); };
      const int k = std::min(N, n0);
      if (nth) std::nth_element(idx.begin(), idx.begin() + (k - 1), idx.end(), less);
      else std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), less);
      std::copy(idx.begin(), idx.begin() + k, out.begin() + std::size_t(i) * N);
    }
    benchmark::ClobberMemory();
  }
  perItem(state, n1);
}

// P0 sorted by phi once per plane (its cost included), then a window grown from a binary search.
void nearestPhiSortedWindow(benchmark::State& state, int N) {
  const auto p = phiPair();
  const int n1 = int(p.p1.size()) - kSlack, n0 = int(p.p0.size());
  std::vector<float> sorted(n0);
  std::vector<std::int32_t> out(std::size_t(n1) * N);
  for (auto _ : state) {
    std::copy(p.p0.begin(), p.p0.end(), sorted.begin());
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < n1; ++i) {
      const int at = int(std::lower_bound(sorted.begin(), sorted.end(), p.p1[i]) - sorted.begin());
      int lo = at - 1, hi = at;
      for (int k = 0; k < N && k < n0; ++k) {
        const int l = (lo % n0 + n0) % n0, h = hi % n0;
        const bool takeLow = phiDist(p.p1[i], sorted[l]) < phiDist(p.p1[i], sorted[h]);
        out[std::size_t(i) * N + k] = takeLow ? l : h;
        if (takeLow) --lo;
        else ++hi;
      }
    }
    benchmark::ClobberMemory();
  }
  perItem(state, n1);
}

// --- bounds of a window ---------------------------------------------------------------------
// The window searches' bounds (reco/PhiRanges.h) over the busiest plane's phis, sorted, for every
// phi of the plane after it, lower and upper: blockedBound from the plane's block index, as the
// tracking counts them, and the branch-free binary searches it replaced (the peer). Items are
// the searches.
struct SortedPhis {
  std::vector<float> sorted, last, values;
  int blocks = 0;
};
SortedPhis sortedPhis() {
  const auto p = phiPair();
  SortedPhis s;
  s.sorted.assign(p.p1.begin(), p.p1.end() - kSlack);
  std::sort(s.sorted.begin(), s.sorted.end());
  s.last.resize(s.sorted.size() / kSortedBlock + kSlack);
  s.blocks = indexSortedBlocks(s.sorted.data(), int(s.sorted.size()), s.last.data());
  s.sorted.resize(s.sorted.size() + kSlack);
  s.values = p.p0;
  return s;
}
void sortedBoundsBench(benchmark::State& state, Backend b) {
  const auto s = sortedPhis();
  const int n = int(s.sorted.size()) - kSlack;
  const auto& kernels = kernelSet(b);
  for (auto _ : state)
    for (float v : s.values) {
      benchmark::DoNotOptimize(kernels.blockedBound(false, s.sorted.data(), n, s.last.data(), s.blocks, v));
      benchmark::DoNotOptimize(kernels.blockedBound(true, s.sorted.data(), n, s.last.data(), s.blocks, v));
    }
  perItem(state, 2 * std::int64_t(s.values.size()));
}
void sortedBoundsBinarySearch(benchmark::State& state) {
  const auto s = sortedPhis();
  const std::ptrdiff_t n = std::ptrdiff_t(s.sorted.size()) - kSlack;
  for (auto _ : state)
    for (float v : s.values) {
      benchmark::DoNotOptimize(firstNotBelow(s.sorted.data(), n, v));
      benchmark::DoNotOptimize(firstAbove(s.sorted.data(), n, v));
    }
  perItem(state, 2 * std::int64_t(s.values.size()));
}

// --- fast atan2 -----------------------------------------------------------------------------
void atan2Bench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  std::vector<float> out(n + kSlack);
  const auto& kernels = kernelSet(b);
  for (auto _ : state) {
    kernels.atan2(in.hits.y.data(), in.hits.x.data(), out.data(), n);
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

void atan2Std(benchmark::State& state) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  std::vector<float> out(n);
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) out[i] = std::atan2(in.hits.y[i], in.hits.x[i]);
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

// --- scattering minimisation ----------------------------------------------------------------
void seedBench(benchmark::State& state, Backend b, int N) {
  auto& in = inputs();
  const auto& tracker = trackingBackend(b);
  TrackingWorkspace ws;
  PlaneHits p0, p1, p2;
  Candidates out;
  TrackingParameters params;
  params.search = Search::All;  // the paper's scan of the planes as loaded
  const int n1 = int(in.hits.planePrefix[in.plane + 1] - in.hits.planePrefix[in.plane]);
  for (auto _ : state) {
    state.PauseTiming();
    loadPlane(in.hits, in.plane + 1, p0);
    loadPlane(in.hits, in.plane, p1);
    loadPlane(in.hits, in.plane - 1, p2);
    out.n = 0;
    ws.pool.rows = 0;
    state.ResumeTiming();
    tracker.seedCore(N, p0, p1, p2, params, ws, out);
    benchmark::DoNotOptimize(out.n);
  }
  perItem(state, n1);
}

void extendBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& tracker = trackingBackend(b);
  TrackingWorkspace ws;
  PlaneHits p0, p1, p2, p3;
  Candidates seeds, cand, next;
  TrackingParameters params;
  params.search = Search::All;
  loadPlane(in.hits, in.plane + 1, p0);
  loadPlane(in.hits, in.plane, p1);
  loadPlane(in.hits, in.plane - 1, p2);
  tracker.seedCore(3, p0, p1, p2, params, ws, seeds);
  const int rows = ws.pool.rows;
  for (auto _ : state) {
    state.PauseTiming();
    cand = seeds;
    loadPlane(in.hits, in.plane - 2, p3);
    ws.pool.rows = rows;
    ws.finished.n = 0;
    state.ResumeTiming();
    tracker.extendCore(cand, p3, params, ws, next);
    benchmark::DoNotOptimize(next.n);
  }
  perItem(state, seeds.n);
}

// --- closest hit ------------------------------------------------------------------------------
// The search of the track-end extension and the overlap seeds: the free hits of the busy plane
// against lines through the hits of the next plane.
void closestHitBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& h = in.hits;
  const int begin = int(h.planePrefix[in.plane]), n = int(h.planePrefix[in.plane + 1]) - begin;
  const int fromBegin = int(h.planePrefix[in.plane + 1]), fromEnd = int(h.planePrefix[in.plane + 2]);
  std::vector<std::int32_t> available(std::size_t(n), 1);
  const auto& kernels = kernelSet(b);
  for (auto _ : state)
    for (int f = fromBegin; f < fromEnd; ++f) {
      const float tx = h.x[f] / h.z[f], ty = h.y[f] / h.z[f];  // a line from the origin
      benchmark::DoNotOptimize(kernels.closestHit(h.x.data() + begin, h.y.data() + begin, h.z.data() + begin, available.data(), n,
                                                  h.x[f], h.y[f], h.z[f], tx, ty, 0.08f, nullptr));
    }
  perItem(state, std::int64_t(fromEnd - fromBegin) * n);
}

// The same lines and hits tested together, lanes as lines (the end extension's test of which
// heads may grow): against closest_hit, a search per line against one call for all.
void hitsNearLinesBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& h = in.hits;
  const int begin = int(h.planePrefix[in.plane]), n = int(h.planePrefix[in.plane + 1]) - begin;
  const int fromBegin = int(h.planePrefix[in.plane + 1]), fromEnd = int(h.planePrefix[in.plane + 2]);
  const int lines = fromEnd - fromBegin;
  std::vector<float> tx(static_cast<std::size_t>(lines)), ty(static_cast<std::size_t>(lines));
  for (int f = fromBegin; f < fromEnd; ++f) tx[f - fromBegin] = h.x[f] / h.z[f], ty[f - fromBegin] = h.y[f] / h.z[f];
  std::vector<std::int32_t> near(static_cast<std::size_t>(lines));
  const auto& kernels = kernelSet(b);
  for (auto _ : state) {
    kernels.hitsNearLines(h.x.data() + begin, h.y.data() + begin, h.z.data() + begin, n, h.x.data() + fromBegin, h.y.data() + fromBegin,
                          h.z.data() + fromBegin, tx.data(), ty.data(), lines, 0.08f, near.data());
    benchmark::DoNotOptimize(near.data());
    benchmark::ClobberMemory();
  }
  perItem(state, std::int64_t(lines) * n);
}

// --- flagged indices ------------------------------------------------------------------------
// The selection of the free hits of the busy event (those no track took), plane by plane as
// SelectedHits::select calls it; items are the hits tested.
void flaggedIndicesBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& h = in.hits;
  std::vector<std::int32_t> free(h.size()), out(h.size() + kSlack);
  for (std::size_t i = 0; i < h.size(); ++i) free[i] = !in.used[i];
  const auto& kernels = kernelSet(b);
  for (auto _ : state) {
    int n = 0;
    for (int p = 0; p < kNumPlanes; ++p) n += kernels.flaggedIndices(free.data(), int(h.planePrefix[p]), int(h.planePrefix[p + 1]), out.data() + n);
    benchmark::DoNotOptimize(n);
    benchmark::ClobberMemory();
  }
  perItem(state, std::int64_t(h.size()));
}

// --- SP words parted by the isolated flag -------------------------------------------------------
// Every bank of the 10 MDF events parted as the clustering does it; items are the SP words.
void spWordsPartedBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& kernels = kernelSet(b);
  std::size_t most = 0;
  std::int64_t words = 0;
  for (const auto& ev : in.mdf)
    for (int s = 0; s < kNumSensors; ++s) {
      most = std::max(most, ev.banks.bank(s).size());
      words += std::int64_t(ev.banks.bank(s).size()) - (ev.banks.bank(s).empty() ? 0 : 1);
    }
  std::vector<std::int32_t> isolatedAt(most + kSlack), linkedAt(most + kSlack);
  for (auto _ : state) {
    int n = 0;
    bool increasing = true;
    for (const auto& ev : in.mdf)
      for (int s = 0; s < kNumSensors; ++s) {
        const auto bank = ev.banks.bank(s);
        if (bank.empty()) continue;
        n += kernels.partIsolatedSpWords(bank.data(), 1, int(bank.size()), isolatedAt.data(), linkedAt.data(), &increasing);
      }
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(increasing);
    benchmark::ClobberMemory();
  }
  perItem(state, words);
}

// --- overlap pairs --------------------------------------------------------------------------
// The overlap seeds' pair search with every hit of the busiest plane as the first hit, over the
// whole plane (the pipeline searches the free hits of an x range); items are the hits tested.
void overlapPairsBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& h = in.hits;
  const int begin = int(h.planePrefix[in.plane]), n = int(h.planePrefix[in.plane + 1]) - begin;
  const TrackingParameters params;
  std::vector<std::int32_t> out(std::size_t(n) + kSlack);
  const auto& kernels = kernelSet(b);
  for (auto _ : state)
    for (int a = begin; a < begin + n; ++a)
      benchmark::DoNotOptimize(
          kernels.hitsInBox(h.x.data() + begin, h.y.data() + begin, n, h.x[a], h.y[a], params.overlapSeedWindow, out.data()));
  perItem(state, std::int64_t(n) * n);
}

// --- shared-hit pairs ------------------------------------------------------------------------
// The shared-hit seeds' two searches with every hit of the plane before the busiest as the shared
// first hit c, the busiest plane's hits as b and the next plane's as a (the pipeline runs them on
// the free hits only); items are the hits tested.
void sharedHitPairsBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& h = in.hits;
  const int bBegin = int(h.planePrefix[in.plane]), nb = int(h.planePrefix[in.plane + 1]) - bBegin;
  const int aBegin = int(h.planePrefix[in.plane + 1]), na = int(h.planePrefix[in.plane + 2]) - aBegin;
  const int cBegin = int(h.planePrefix[in.plane - 1]), cEnd = int(h.planePrefix[in.plane]);
  const TrackingParameters params;
  const auto lanesOf = [nb](std::int32_t v) { return std::vector<std::int32_t>(std::size_t(nb), v); };
  std::vector<std::int32_t> passingB(std::size_t(nb) + kSlack), pairB = lanesOf(0), aBegins = lanesOf(aBegin), aEnds = lanesOf(aBegin + na);
  std::vector<std::int32_t> outB(std::size_t(nb) * std::size_t(na) + kSlack), outA(outB.size());
  std::vector<float> scatter(outB.size());
  const auto& kernels = kernelSet(b);
  const float reach = sharedHitPairReach(params);  // the symmetric cone of the slope cut alone
  std::int64_t tested = 0;
  for (auto _ : state) {
    tested = 0;
    for (int c = cBegin; c < cEnd; ++c) {
      const int passing = kernels.hitsInCone(h.x.data() + bBegin, h.y.data() + bBegin, h.z.data() + bBegin, nb, h.x[c], h.y[c], h.z[c],
                                             0.f, 0.f, reach, reach, passingB.data());
      tested += nb + std::int64_t(passing) * na;
      for (int q = 0; q < passing; ++q) pairB[std::size_t(q)] = bBegin + passingB[std::size_t(q)];
      benchmark::DoNotOptimize(kernels.linesPassingNearEach(h.x.data(), h.y.data(), h.z.data(), pairB.data(), aBegins.data(), aEnds.data(),
                                                            passing, h.x[c], h.y[c], h.z[c], params.sharedHitSeedMaxSlope,
                                                            params.maxScatterSharedHitSeed, outB.data(), outA.data(), scatter.data()));
    }
  }
  perItem(state, tested);
}

// --- super-pixel clustering -----------------------------------------------------------------
// The clustering's backend kernel (partIsolatedSpWords) runs on the best backend this CPU has,
// named in the context as sp_clustering_backend; sp_words_parted/<b> measures it per backend.
const KernelSet& clusteringKernels() { return kernelSet(chooseBackend(nullptr).selected); }

void clusteringTables(benchmark::State& state) {
  auto& in = inputs();
  const KernelSet& kernels = clusteringKernels();
  ClusteringWorkspace ws;
  EventHits hits;
  std::int64_t sps = 0;
  for (const auto& ev : in.mdf) sps += ev.banks.superPixelCount();
  for (auto _ : state)
    for (const auto& ev : in.mdf) benchmark::DoNotOptimize(clusterEvent(kernels, ev.banks, in.geometry, ws, hits).clusters);
  perItem(state, sps);
}

// The same events with the front end's isolated flags cleared: every SP goes through the grid and
// the union-find, and the clusters are the same. Against sp_clustering/tables, what the flag buys.
void clusteringWithoutIsolatedFlags(benchmark::State& state) {
  auto& in = inputs();
  std::vector<RawBanks> unflagged;
  std::int64_t sps = 0;
  for (const auto& ev : in.mdf) {
    RawBanks banks = ev.banks;
    for (int sensor = 0; sensor < kNumSensors; ++sensor)
      for (auto k = banks.offset[sensor] + 1; k < banks.offset[sensor + 1]; ++k) banks.words[k] &= ~kSpIsolatedBit;
    sps += banks.superPixelCount();
    unflagged.push_back(std::move(banks));
  }
  const KernelSet& kernels = clusteringKernels();
  ClusteringWorkspace ws;
  EventHits hits;
  for (auto _ : state)
    for (const auto& banks : unflagged) benchmark::DoNotOptimize(clusterEvent(kernels, banks, in.geometry, ws, hits).clusters);
  perItem(state, sps);
}

void clusteringReference(benchmark::State& state) {
  auto& in = inputs();
  std::int64_t sps = 0;
  for (const auto& ev : in.mdf) sps += ev.banks.superPixelCount();
  for (auto _ : state)
    for (const auto& ev : in.mdf) benchmark::DoNotOptimize(referenceClusters(ev.banks, in.geometry).size());
  perItem(state, sps);
}

}  // namespace

// Under the harness (`velobench kernels`): --velobench_cpus=LIST pins the benchmark thread by
// the harness's plan; --velobench_harness adds to every benchmark the harness's counters (per
// iteration, counted over the benchmark's whole run, setup included) and the core clock probed
// before and after it (scalar; after it also the backend's width), as user counters of Google
// Benchmark's output.
class HarnessCounters {
public:
  HarnessCounters() : m_plan(defaultCounterNames()), m_counters(m_plan), m_scalarGhz(measureFrequency(FrequencyClass::Scalar, 0.002) / 1e9) {
    m_counters.start();
  }
  // Measures once per benchmark, whichever reporter asks first.
  const std::map<std::string, double>& measure(const std::string& name, double iterations) {
    if (name == m_last) return m_values;
    m_last = name;
    m_values.clear();
    m_counters.stop();
    const auto& list = m_plan.counters();
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].source != CounterSource::Unavailable)
        m_values[list[i].name + "_per_iter"] = iterations > 0 ? double(m_counters.values()[i] - m_previous[i]) / iterations : 0;
    m_previous = m_counters.values();
    m_values["freq_scalar_before_ghz"] = m_scalarGhz;  // probed after the previous benchmark (or at the start)
    m_scalarGhz = measureFrequency(FrequencyClass::Scalar, 0.002) / 1e9;
    m_values["freq_scalar_ghz"] = m_scalarGhz;
    std::vector<std::string> parts;  // "compress/avx2/default" -> compress, avx2, default
    std::stringstream path(name);
    for (std::string p; std::getline(path, p, '/');) parts.push_back(p);
    for (Backend b : kAllBackends) {
      const int bits = backendInfo(b).lanes * 32;
      if (bits == 32 || std::find(parts.begin(), parts.end(), backendName(b)) == parts.end()) continue;
      for (FrequencyClass c : classesOfWidth(bits))
        if (std::string(frequencyClassName(c)).find("light") != std::string::npos)
          m_values["freq_" + std::to_string(bits) + "_ghz"] = measureFrequency(c, 0.002) / 1e9;
    }
    m_counters.start();
    return m_values;
  }

private:
  CounterPlan m_plan;
  ThreadCounters m_counters;
  std::vector<std::uint64_t> m_previous = std::vector<std::uint64_t>(m_plan.counters().size(), 0);
  double m_scalarGhz;
  std::string m_last;
  std::map<std::string, double> m_values;
};

class HarnessReporter : public benchmark::BenchmarkReporter {
public:
  HarnessReporter(benchmark::BenchmarkReporter* inner, HarnessCounters* counters) : m_inner(inner), m_counters(counters) {}
  // Google Benchmark sets the streams of the reporter it is given (not virtually): hand them on.
  bool ReportContext(const Context& context) override {
    m_inner->SetOutputStream(&GetOutputStream());
    m_inner->SetErrorStream(&GetErrorStream());
    return m_inner->ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> copy = runs;
    double iterations = 0;
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration) iterations += double(r.iterations);
    if (!runs.empty()) {
      const auto& values = m_counters->measure(runs.front().run_name.str(), iterations);
      for (auto& r : copy)
        if (r.run_type == Run::RT_Iteration)
          for (const auto& [k, v] : values) r.counters[k] = benchmark::Counter(v);
    }
    m_inner->ReportRuns(copy);
  }
  void Finalize() override { m_inner->Finalize(); }

private:
  benchmark::BenchmarkReporter* m_inner;
  HarnessCounters* m_counters;
};

int main(int argc, char** argv) {
  bool harness = false;
  std::string cpus;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--velobench_harness")
      harness = true;
    else if (a.rfind("--velobench_cpus=", 0) == 0)
      cpus = a.substr(17);
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (!cpus.empty()) {
    std::vector<int> list;
    std::stringstream s(cpus);
    for (std::string c; std::getline(s, c, ',');) list.push_back(std::stoi(c));
    bindThisThread(list);
    benchmark::AddCustomContext("velobench_bound_cpus", cpus);
  }

  // Every backend is measured side by side; use --benchmark_filter=/avx2/ to pick one.
  if (const char* env = std::getenv("VELOBENCH_BACKEND"); env && *env)
    std::fprintf(stderr, "velobench-kernels: VELOBENCH_BACKEND=%s is not used: every backend is measured (--benchmark_filter picks)\n", env);
  for (Backend b : kAllBackends) {
    if (!cpuSupports(b)) {
      std::printf("skipping backend %s: this CPU lacks %s\n", backendName(b), missingCpuFeatures(b).c_str());
      continue;
    }
    const std::string name = backendName(b);
    for (CompressMethod m : kAllCompressMethods)
      if (kernelSet(b).hasCompressMethod(m))
        benchmark::RegisterBenchmark(("compress/" + name + "/" + compressMethodName(m)).c_str(), compressBench, b, m);
    for (int n : kCandidateCounts)
      benchmark::RegisterBenchmark(("nearest_phi/" + name + "/N:" + std::to_string(n)).c_str(), nearestPhiBench, b, n);
    benchmark::RegisterBenchmark(("atan2/" + name).c_str(), atan2Bench, b);
    for (int n : {1, 3, 6, 10})
      benchmark::RegisterBenchmark(("seeding/" + name + "/N:" + std::to_string(n)).c_str(), seedBench, b, n);
    benchmark::RegisterBenchmark(("extending/" + name).c_str(), extendBench, b);
    benchmark::RegisterBenchmark(("closest_hit/" + name).c_str(), closestHitBench, b);
    benchmark::RegisterBenchmark(("hits_near_lines/" + name).c_str(), hitsNearLinesBench, b);
    benchmark::RegisterBenchmark(("sorted_bounds/" + name).c_str(), sortedBoundsBench, b);
    benchmark::RegisterBenchmark(("flagged_indices/" + name).c_str(), flaggedIndicesBench, b);
    benchmark::RegisterBenchmark(("sp_words_parted/" + name).c_str(), spWordsPartedBench, b);
    benchmark::RegisterBenchmark(("overlap_pairs/" + name).c_str(), overlapPairsBench, b);
    benchmark::RegisterBenchmark(("shared_hit_pairs/" + name).c_str(), sharedHitPairsBench, b);
  }
  benchmark::RegisterBenchmark("compress/peer/std_copy_if", compressCopyIf);
  benchmark::RegisterBenchmark((std::string("compress/peer/highway_") + peers::hwyTargetName()).c_str(), compressHighway);
  for (int n : kCandidateCounts) {
    benchmark::RegisterBenchmark(("nearest_phi/peer_partial_sort/N:" + std::to_string(n)).c_str(), nearestPhiPartialSort, n, false);
    benchmark::RegisterBenchmark(("nearest_phi/peer_nth_element/N:" + std::to_string(n)).c_str(), nearestPhiPartialSort, n, true);
    benchmark::RegisterBenchmark(("nearest_phi/peer_sorted_window/N:" + std::to_string(n)).c_str(), nearestPhiSortedWindow, n);
  }
  benchmark::RegisterBenchmark("atan2/peer/std_atan2", atan2Std);
  benchmark::RegisterBenchmark("sorted_bounds/peer/binary_search", sortedBoundsBinarySearch);
  benchmark::RegisterBenchmark("sp_clustering/tables", clusteringTables);
  benchmark::RegisterBenchmark("sp_clustering/tables/no_isolated_flags", clusteringWithoutIsolatedFlags);
  benchmark::RegisterBenchmark("sp_clustering/peer/reference_pixels", clusteringReference);
  benchmark::AddCustomContext("sp_clustering_backend", backendName(clusteringKernels().backend));
  benchmark::AddCustomContext("scalar_autovectorised", scalarAutoVectorised() ? "yes" : "no");
  for (Backend b : kAllBackends) benchmark::AddCustomContext(std::string("flags_") + backendName(b), backendCompileFlags(b));
  benchmark::AddCustomContext("highway_target", peers::hwyTargetName());
  if (harness) {
    HarnessCounters counters;
    benchmark::ConsoleReporter console;
    benchmark::JSONReporter json;
    HarnessReporter display(&console, &counters), file(&json, &counters);
    benchmark::RunSpecifiedBenchmarks(&display, &file);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
