// velobench-kernels: every kernel on every backend this CPU runs, with its peers, on inputs
// drawn from the bundled real events (data/minbias.vpev, data/minbias_2018_10events.mdf).
// Google Benchmark's own flags, repetitions, aggregates and JSON output all apply.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "events/EventFile.h"
#include "events/MdfReader.h"
#include "events/ReferenceClustering.h"
#include "harness/Commands.h"
#include "harness/HwyCompress.h"
#include "kernels/BackendImpl.h"
#include "kernels/pipeline/Clustering.h"
#include "kernels/pipeline/Pipeline.h"

using namespace velobench;

namespace {

struct Inputs {
  VeloGeometry geometry;
  std::vector<Event> events;
  std::vector<Event> mdf;
  EventHits hits;  // one busy event, with phi
  std::vector<std::int32_t> keep;  // hits of the busy event not taken by a track
  int plane = 0;                   // the busiest plane: its hits are the P1 hits
};

Inputs& inputs() {
  static Inputs in = [] {
    SensorOffsetMap offsets;  // the frame the events were made in, as `velobench run` clusters them
    std::vector<Event> events = loadEvents(cli::defaultDataPath("minbias.vpev"), cli::defaultDataPath("velo_geometry.bin"), 20, &offsets);
    Inputs d{VeloGeometry::load(cli::defaultDataPath("velo_geometry.bin")).withSensorOffsets(offsets), std::move(events), {}, {}, {}, 0};
    MdfReader mdf(cli::defaultDataPath("minbias_2018_10events.mdf"));
    for (std::size_t i = 0; i < mdf.eventCount(); ++i) d.mdf.push_back(mdf.vpEvent(i));
    // The median-sized event of the sample.
    std::vector<std::size_t> order(d.events.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return d.events[a].banks.words.size() < d.events[b].banks.words.size(); });
    const Event& ev = d.events[order[order.size() / 2]];
    // The pipeline's own clustering and phi, then one tracking pass to know which hits tracks take.
    ClusteringWorkspace cws;
    clusterEvent(ev.banks, d.geometry, cws, d.hits);
    const auto& scalar = backendImpl(Backend::Scalar);
    scalar.computePhi(d.hits);
    TrackingWorkspace tws;
    TrackList tracks;
    scalar.findTracks(3, d.hits, TrackingParameters{}, tws, tracks);
    d.keep.assign(d.hits.size() + kSlack, 1);
    for (auto h : tracks.hits) d.keep[h] = 0;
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
struct SoABuffers {
  std::vector<float> x, y, z, phi;
  std::vector<std::int32_t> id;
  explicit SoABuffers(std::size_t n) : x(n + kSlack), y(n + kSlack), z(n + kSlack), phi(n + kSlack), id(n + kSlack) {}
};

void compressBench(benchmark::State& state, Backend b, CompressMethod m) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  SoABuffers out(in.hits.size());
  std::vector<std::int32_t> ids(in.hits.id.begin(), in.hits.id.end());
  ids.resize(n + kSlack);
  std::vector<float> x = in.hits.x, y = in.hits.y, z = in.hits.z, phi = in.hits.phi;
  for (auto* v : {&x, &y, &z, &phi}) v->resize(n + kSlack);
  const ConstHitFieldsView src{x.data(), y.data(), z.data(), phi.data(), ids.data()};
  const HitFieldsView dst{out.x.data(), out.y.data(), out.z.data(), out.phi.data(), out.id.data()};
  const auto& impl = backendImpl(b);
  for (auto _ : state) {
    benchmark::DoNotOptimize(impl.compressSoA(m, src, in.keep.data(), n, dst));
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

void compressCopyIf(benchmark::State& state) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  SoABuffers out(in.hits.size());
  for (auto _ : state) {
    auto copy = [&](const auto& src, auto& dst) {
      const auto* base = src.data();
      return std::copy_if(src.begin(), src.begin() + n, dst.begin(), [&](const auto& v) { return in.keep[&v - base] != 0; });
    };
    copy(in.hits.x, out.x);
    copy(in.hits.y, out.y);
    copy(in.hits.z, out.z);
    copy(in.hits.phi, out.phi);
    benchmark::DoNotOptimize(copy(in.hits.id, out.id));
    benchmark::ClobberMemory();
  }
  perItem(state, n);
}

void compressHighway(benchmark::State& state) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  SoABuffers out(in.hits.size());
  std::vector<float> idf(in.hits.id.begin(), in.hits.id.end());
  for (auto _ : state) {
    peers::hwyCompressFloats(in.hits.x.data(), in.keep.data(), n, out.x.data());
    peers::hwyCompressFloats(in.hits.y.data(), in.keep.data(), n, out.y.data());
    peers::hwyCompressFloats(in.hits.z.data(), in.keep.data(), n, out.z.data());
    peers::hwyCompressFloats(in.hits.phi.data(), in.keep.data(), n, out.phi.data());
    benchmark::DoNotOptimize(peers::hwyCompressFloats(idf.data(), in.keep.data(), n, reinterpret_cast<float*>(out.id.data())));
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
  const auto& impl = backendImpl(b);
  for (auto _ : state) {
    impl.nearestPhi(N, p.p1.data(), n1, p.p0.data(), n0, out.data());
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

// --- fast atan2 -----------------------------------------------------------------------------
void atan2Bench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const int n = int(in.hits.size());
  std::vector<float> out(n + kSlack);
  const auto& impl = backendImpl(b);
  for (auto _ : state) {
    impl.atan2(in.hits.y.data(), in.hits.x.data(), out.data(), n);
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
  const auto& impl = backendImpl(b);
  TrackingWorkspace ws;
  PlaneHits p0, p1, p2;
  Candidates out;
  const TrackingParameters params;
  const int n1 = int(in.hits.planePrefix[in.plane + 1] - in.hits.planePrefix[in.plane]);
  for (auto _ : state) {
    state.PauseTiming();
    loadPlane(in.hits, in.plane + 1, p0);
    loadPlane(in.hits, in.plane, p1);
    loadPlane(in.hits, in.plane - 1, p2);
    out.n = 0;
    ws.pool.rows = 0;
    state.ResumeTiming();
    impl.seedCore(N, p0, p1, p2, params, ws, out);
    benchmark::DoNotOptimize(out.n);
  }
  perItem(state, n1);
}

void extendBench(benchmark::State& state, Backend b) {
  auto& in = inputs();
  const auto& impl = backendImpl(b);
  TrackingWorkspace ws;
  PlaneHits p0, p1, p2, p3;
  Candidates seeds, cand, next;
  const TrackingParameters params;
  loadPlane(in.hits, in.plane + 1, p0);
  loadPlane(in.hits, in.plane, p1);
  loadPlane(in.hits, in.plane - 1, p2);
  impl.seedCore(3, p0, p1, p2, params, ws, seeds);
  const int rows = ws.pool.rows;
  for (auto _ : state) {
    state.PauseTiming();
    cand = seeds;
    loadPlane(in.hits, in.plane - 2, p3);
    ws.pool.rows = rows;
    ws.finished.n = 0;
    state.ResumeTiming();
    impl.extendCore(cand, p3, params, ws, next);
    benchmark::DoNotOptimize(next.n);
  }
  perItem(state, seeds.n);
}

// --- super-pixel clustering -----------------------------------------------------------------
void clusteringTables(benchmark::State& state) {
  auto& in = inputs();
  ClusteringWorkspace ws;
  EventHits hits;
  std::int64_t sps = 0;
  for (const auto& ev : in.mdf) sps += ev.banks.superPixelCount();
  for (auto _ : state)
    for (const auto& ev : in.mdf) benchmark::DoNotOptimize(clusterEvent(ev.banks, in.geometry, ws, hits).clusters);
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

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const CompressMethod methods[] = {CompressMethod::Memory,    CompressMethod::RegZeroed, CompressMethod::RegMerged,
                                    CompressMethod::RegMasked, CompressMethod::Table,     CompressMethod::Branchy,
                                    CompressMethod::Branchless};
  for (Backend b : kAllBackends) {
    if (!cpuSupports(b)) {
      std::printf("skipping backend %s: not supported by this CPU\n", backendName(b));
      continue;
    }
    const std::string name = backendName(b);
    for (CompressMethod m : methods)
      if (backendImpl(b).hasCompressMethod(m))
        benchmark::RegisterBenchmark(("compress/" + name + "/" + compressMethodName(m)).c_str(), compressBench, b, m);
    for (int n : kCandidateCounts)
      benchmark::RegisterBenchmark(("nearest_phi/" + name + "/N:" + std::to_string(n)).c_str(), nearestPhiBench, b, n);
    benchmark::RegisterBenchmark(("atan2/" + name).c_str(), atan2Bench, b);
    for (int n : {1, 3, 6, 10})
      benchmark::RegisterBenchmark(("seeding/" + name + "/N:" + std::to_string(n)).c_str(), seedBench, b, n);
    benchmark::RegisterBenchmark(("extending/" + name).c_str(), extendBench, b);
  }
  benchmark::RegisterBenchmark("compress/peer/std_copy_if", compressCopyIf);
  if (cpuSupports(Backend::Avx512)) benchmark::RegisterBenchmark("compress/peer/highway_avx512", compressHighway);
  for (int n : kCandidateCounts) {
    benchmark::RegisterBenchmark(("nearest_phi/peer_partial_sort/N:" + std::to_string(n)).c_str(), nearestPhiPartialSort, n, false);
    benchmark::RegisterBenchmark(("nearest_phi/peer_nth_element/N:" + std::to_string(n)).c_str(), nearestPhiPartialSort, n, true);
    benchmark::RegisterBenchmark(("nearest_phi/peer_sorted_window/N:" + std::to_string(n)).c_str(), nearestPhiSortedWindow, n);
  }
  benchmark::RegisterBenchmark("atan2/peer/std_atan2", atan2Std);
  benchmark::RegisterBenchmark("sp_clustering/tables", clusteringTables);
  benchmark::RegisterBenchmark("sp_clustering/peer/reference_pixels", clusteringReference);
  benchmark::AddCustomContext("scalar_autovectorised", scalarAutoVectorised() ? "yes" : "no");
  for (Backend b : kAllBackends) benchmark::AddCustomContext(std::string("flags_") + backendName(b), backendCompileFlags(b));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
