#pragma once
// Data preparation (paper section 2.1): sparse connected-component labelling over the SP list.
// Isolated SPs are resolved with the lookup tables alone; the others are split into their
// components, connected to their neighbours with the adjacency table and a union-find, and
// their pixels summed with the moments table. Centroids go through the sensor transform.
// Bad banks are skipped and counted, never trusted.
#include <cstdint>
#include <span>
#include <vector>

#include "events/Geometry.h"
#include "events/RawBanks.h"
#include "kernels/KernelSet.h"
#include "reco/EventHits.h"

namespace velobench {

struct BankErrors {
  std::uint64_t emptySpWords = 0;      // SP words with no pixel
  std::uint64_t outOfRange = 0;        // reserved bits set or SP column past 383
  std::uint64_t countPastEnd = 0;      // banks whose count runs past the bank
  std::uint64_t duplicatedSps = 0;
  std::uint64_t unknownVersion = 0;    // banks skipped for their version
  std::uint64_t total() const { return emptySpWords + outOfRange + countPastEnd + duplicatedSps + unknownVersion; }
  BankErrors& operator+=(const BankErrors& o) {
    emptySpWords += o.emptySpWords;
    outOfRange += o.outOfRange;
    countPastEnd += o.countPastEnd;
    duplicatedSps += o.duplicatedSps;
    unknownVersion += o.unknownVersion;
    return *this;
  }
};

// Clusters as they are made, written by index into arrays that only grow: a sensor's clusters
// cost no push_back each, and the event's are copied to the hits once.
struct ClusterStage {
  std::vector<float> x, y, z, t;
  std::vector<std::int32_t> id;
  std::vector<std::uint8_t> module;
  std::size_t n = 0;
  void ensure(std::size_t capacity);  // room for `capacity` clusters in all
  void appendTo(EventHits& hits, bool timed) const;
};

// A non-isolated SP's connected component ("sub-SP") and, once linked, its cluster's sums: the
// sums are the root's, the root being the smallest index of its cluster.
struct SubSp {
  std::uint32_t cell;  // column * 64 + row
  std::uint8_t mask;
};
struct ClusterSums {
  std::uint32_t sumCol, sumRow, pixels, minChannel;
  float minTime;
};

// Reused buffers: nothing is allocated per event once they have grown.
struct ClusteringWorkspace {
  ClusterStage stage;
  // One sensor's SPs as a bit per row in a word per column (64 rows), so that the duplicate check
  // and the neighbour search read a few words that stay in L1: every SP (`occupied`, needed only
  // where a bank's addresses do not increase) and the non-isolated ones (`linked`), one column
  // past the last always empty.
  std::vector<std::uint64_t> occupied, linked;
  std::vector<std::int32_t> grid;  // 384 x 64 cells: a linked SP's first sub-SP (valid where linked)
  std::vector<std::uint32_t> usedColumns;  // of the SPs taken, to clear their words after
  std::vector<std::int32_t> isolatedAt, linkedAt;  // bank indices of the words, parted by the isolated flag
  std::vector<SubSp> subs;
  std::vector<float> subTime;  // used when the banks carry SP times
  std::vector<std::int32_t> parent;
  std::vector<ClusterSums> sums;
  std::vector<std::int32_t> roots;  // the sub-SPs that are their cluster's root, in order
};

struct ClusteringSummary {
  std::size_t clusters = 0;
  BankErrors errors;
};

// Appends the clusters of sensor s to `hits` (id = smallest channel id of the cluster). With SP
// times (`times`, one per bank word, or empty) each cluster's time is its earliest SP's.
void clusterSensor(const KernelSet& kernels, int sensor, std::span<const std::uint32_t> bank, std::uint8_t version, const VeloGeometry& geometry,
                   ClusteringWorkspace& ws, EventHits& hits, BankErrors& errors, std::span<const float> times = {});

// Clusters every sensor; fills hits.planePrefix (phi is left to the tracking backend), and
// hits.t when the banks carry SP times. The backend's kernels part each bank's words by their
// isolated flag (KernelSet::partIsolatedSpWords); the hits are the same on every backend.
ClusteringSummary clusterEvent(const KernelSet& kernels, const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws, EventHits& hits);
// Same, counting only (for `velobench info`).
ClusteringSummary clusterEvent(const KernelSet& kernels, const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws);

}  // namespace velobench
