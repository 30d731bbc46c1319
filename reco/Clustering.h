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

// Reused buffers: nothing is allocated per event once they have grown.
struct ClusteringWorkspace {
  std::vector<std::int32_t> grid;  // 384 x 64 SP cells of one sensor, -1 when empty
  std::vector<std::uint32_t> spWords, cellOfSub;
  std::vector<float> spTimes, subTime, minTime;  // used when the banks carry SP times
  std::vector<std::uint8_t> subMask;
  std::vector<std::int32_t> parent;
  std::vector<std::uint32_t> sumCol, sumRow, count, minChannel;
};

struct ClusteringSummary {
  std::size_t clusters = 0;
  BankErrors errors;
};

// Appends the clusters of sensor s to `hits` (id = smallest channel id of the cluster). With SP
// times (`times`, one per bank word, or empty) each cluster's time is its earliest SP's.
void clusterSensor(int sensor, std::span<const std::uint32_t> bank, std::uint8_t version, const VeloGeometry& geometry,
                   ClusteringWorkspace& ws, EventHits& hits, BankErrors& errors, std::span<const float> times = {});

// Clusters every sensor; fills hits.planePrefix (phi is left to the tracking backend), and
// hits.t when the banks carry SP times.
ClusteringSummary clusterEvent(const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws, EventHits& hits);
// Same, counting only (for `velobench info`).
ClusteringSummary clusterEvent(const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws);

}  // namespace velobench
