#pragma once
// Every tracking parameter, declared once: type, member, key (JSON `parameters`, and the option
// --key with '_' as '-'), default, unit and meaning. The struct, the command-line options, the
// JSON and the README table (`velobench parameters --markdown`, checked by tests/harness) all
// come from this list. Defaults are VeloBench's, tuned on the shared events with the additions
// to the paper's algorithm (docs/tuning.md); the paper's LHCb implementation
// (VeloClusterTrackingSIMD) defaults to 0.1, 0.1 and 0.02 mm^2 for the three scatter cuts, which
// the `paper` preset restores.
#include <string>
#include <variant>
#include <vector>

namespace velobench {

// clang-format off
#define VELOBENCH_TRACKING_PARAMETERS(X) \
  X(float, maxScatterSeeding,       max_scatter_seeding,         0.08f,  "mm^2", "seeding: squared distance of the third hit to the line of the first two") \
  X(float, maxScatterExtending,     max_scatter_extending,       0.08f,  "mm^2", "extension: squared distance of the next hit to the candidate's line") \
  X(float, maxScatter3Hits,         max_scatter_3hits,           0.018f, "mm^2", "three-hit tracks are kept only with a scatter below this") \
  X(int,   maxSkippedPlanes,        max_skipped_planes,          1,      "planes", "planes without a hit a candidate survives") \
  X(int,   seedingRounds,           seeding_rounds,              2,      "", "best-first seeding rounds per plane triple, another while one takes seeds (1: no retry)") \
  X(bool,  overlapHits,             overlap_hits,                true,   "", "also attach the hit of the other module of a plane (module overlap)") \
  X(float, maxScatterOverlap,       max_scatter_overlap,         0.05f,  "mm^2", "that second hit's squared distance to the line") \
  X(bool,  mergeSegments,           merge_segments,              true,   "", "join split tracks after the tracking (TrackMerging.h)") \
  X(int,   mergeMaxPlaneGap,        merge_max_plane_gap,         0,      "planes", "planes without hits between two joined segments") \
  X(float, mergeMaxDistance,        merge_max_distance,          1.0f,   "mm", "distance of the two segments' lines at the middle of the gap") \
  X(float, mergeMaxSlopeDifference, merge_max_slope_difference,  0.004f, "", "difference of the two segments' slopes dx/dz and dy/dz") \
  X(bool,  extendEnds,              extend_ends,                 true,   "", "extend the tracks' high-z ends after the tracking, and with extend_low_z_ends their low-z ones (TrackMerging.h)") \
  X(bool,  extendLowZEnds,          extend_low_z_ends,           false,  "", "with extend_ends, also the low-z ends, which the tracking's own extension searched: 0.01% of them gained a hit, for 4% of the time (docs/tuning.md)") \
  X(bool,  overlapSeeds,            overlap_seeds,               true,   "", "3-hit tracks from a hit pair in a module overlap (OverlapSeeding.h)") \
  X(float, overlapSeedWindow,       overlap_seed_window,         5.0f,   "mm", "largest dx and dy (absolute) between the two hits of an overlap pair") \
  X(float, maxScatterOverlapSeed,   max_scatter_overlap_seed,    0.03f,  "mm^2", "the third hit of an overlap seed") \
  X(bool,  sharedHitSeeds,          shared_hit_seeds,            true,   "", "3-hit tracks from a free pair and a track's first hit (SharedHitSeeding.h)") \
  X(float, sharedHitSeedMaxSlope,   shared_hit_seed_max_slope,   0.2f,   "", "largest slopes dx/dz and dy/dz (absolute) of the free pair of a shared-hit seed") \
  X(float, maxScatterSharedHitSeed, max_scatter_shared_hit_seed, 0.005f, "mm^2", "the shared first hit's squared distance to the pair's line") \
  X(float, sharedHitSeedMaxOpening, shared_hit_seed_max_opening, 0.15f,  "", "largest difference of the slopes dx/dz and dy/dz from a shared-hit seed's first hit to its second from those of the track's first two hits, 0 for none") \
  X(float, timeWindow,              time_window,                 0.1f,   "ns", "4D tracking: largest difference of a hit's beam time (its time less the flight from the beam line) from its track's, 0 for none; used only where the hits have times (Upgrade 2)") \
  X(int,   windowMinHits,           window_min_hits,             192,    "hits", "--search window: the seeding searches a plane of fewer hits whole (below, its sort by phi and the windows cost more than they save); for 16 lanes, scaled down to 8 (a plane is sorted where it or a neighbour also holds 24 hits per lane, at most the lower threshold; measured, docs/tuning.md)") \
  X(int,   windowMinHitsTimed,      window_min_hits_timed,       96,     "hits", "--search window with hit times (--time-window): the seeding searches with windows from this many hits where --window-min-hits is higher (a compare with its time test takes 13 vector operations against 7, so the windows pay from about half the hits); for 16 lanes, scaled like --window-min-hits (measured, docs/tuning.md)") \
  X(int,   extensionWindowMinHits,  extension_window_min_hits,   256,    "hits", "--search window: the extension searches a plane of fewer hits whole (its windows pay from more hits than the seeding's); for 16 lanes, scaled down to 8 like --window-min-hits (measured, docs/tuning.md)") \
  X(float, sbpPhiWindow,            sbp_phi_window,              20.0f,  "deg", "Search by Pair: phi window of a seed pair and of the extension search (sbp-fast: 3)") \
  X(float, sbpMaxSlope,             sbp_max_slope,               0.4f,   "", "Search by Pair: largest slopes dx/dz and dy/dz (absolute) of a seed (acceptance)") \
  X(float, sbpMaxR2Beam,            sbp_max_r2_beam,             0.0f,   "mm^2", "Search by Pair speed flag: largest squared distance of a seed's line to the beam axis, 0 for none (sbp-fast: 25)") \
  X(float, sbpExtrapolationTolerance, sbp_extrapolation_tolerance, 0.15f, "mm", "Search by Pair: search window around the extrapolated position") \
  X(float, sbpMaxScatter,           sbp_max_scatter,             0.002f, "rad", "Search by Pair: scattering angle the search window grows by, per mm of z") \
  X(int,   sbpMaxMissed,            sbp_max_missed,              3,      "planes", "Search by Pair: consecutive planes without a hit that end the search") \
  X(float, sbpMaxChi2PerHit,        sbp_max_chi2_per_hit,        60.0f, "", "Search by Pair: largest chi2 per degree of freedom (pixel resolution only) of a track of 4 or more hits") \
  X(float, sbpMaxChi2Short,         sbp_max_chi2_short,          6.0f,   "", "Search by Pair: largest chi2 per degree of freedom of a 3-hit track") \
  X(float, sbpMaxR2BeamShort,       sbp_max_r2_beam_short,       1.0f,   "mm^2", "Search by Pair: largest squared distance of a 3-hit track's line to the beam axis")
// clang-format on

// How the SIMD tracker's searches meet a plane's hits: every hit (the paper), or the hits of a
// window around each vector of candidates in a plane sorted by phi (reco/Tracking-inl.h).
enum class Search { All, Window };
const char* searchName(Search s);           // "all", "window"
Search parseSearch(const std::string& name);  // std::invalid_argument for an unknown one

struct TrackingParameters {
#define VELOBENCH_MEMBER_(type, member, key, value, unit, meaning) type member = value;
  VELOBENCH_TRACKING_PARAMETERS(VELOBENCH_MEMBER_)
#undef VELOBENCH_MEMBER_
  // --search, beside the list: a choice of algorithm, not a number. The windows give the paper's
  // tracks (README, "The window search") and apply only to planes of --window-min-hits hits or more,
  // so below that occupancy the two are one algorithm.
  Search search = Search::Window;
};

// One row of the list, with a pointer to its member.
struct TrackingParameterInfo {
  const char* key;
  const char* unit;
  const char* meaning;
  std::variant<float TrackingParameters::*, int TrackingParameters::*, bool TrackingParameters::*> member;
  std::string option() const;                            // "--max-scatter-seeding"
  std::string valueText(const TrackingParameters& p) const;  // "0.08", "true"
};
const std::vector<TrackingParameterInfo>& trackingParameterList();

// Named sets of values: "default" (VeloBench's) and "paper" (the paper's algorithm alone, with
// the scatter cuts of its LHCb implementation; seeds and extension hits are still given out best
// first, which every backend needs to take the same tracks).
const std::vector<std::string>& trackingPresetNames();
// std::invalid_argument for an unknown name.
TrackingParameters trackingPreset(const std::string& name);

// The tracker a reconstruction runs: the SIMD tracking of the paper, or the Search by Pair
// baseline in its two configurations (reco/SearchByPair.h).
enum class Tracker { Simd, SbpFast, SbpBest };
const char* trackerName(Tracker t);          // "simd", "sbp-fast", "sbp-best"
Tracker parseTracker(const std::string& name);  // std::invalid_argument for an unknown one
// The configuration's values over `p`: sbp-fast narrows the phi window to 3 degrees and turns on
// the beam-distance speed flag (25 mm^2); the others change nothing.
void applyTrackerConfiguration(Tracker t, TrackingParameters& p);

}  // namespace velobench
