#include "harness/cli/PipelineOptions.h"

#include "events/Error.h"

namespace velobench::cli {

void PipelineOptions::add(CLI::App* cmd, const char* defaultGec) {
  gec = defaultGec;
  cmd->add_option("--backend", backend, "scalar, sse, avx2, avx512, avx256, avx128 (default: best this CPU runs)")
      ->check(CLI::IsMember({"scalar", "sse", "avx2", "avx512", "avx256", "avx128"}));
  cmd->add_option("--candidates,-N", candidates, "Nearest-in-phi pair candidates N (1,2,3,4,6,8,10,12,16)")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 2, 3, 4, 6, 8, 10, 12, 16}));
  cmd->add_option("--max-scatter-seeding", params.maxScatterSeeding, "mm^2")->capture_default_str();
  cmd->add_option("--max-scatter-extending", params.maxScatterExtending, "mm^2")->capture_default_str();
  cmd->add_option("--max-scatter-3hits", params.maxScatter3Hits, "mm^2")->capture_default_str();
  cmd->add_option("--max-scatter-overlap", params.maxScatterOverlap, "mm^2, second hit of a plane (module overlap)")->capture_default_str();
  cmd->add_option("--overlap-hits", params.overlapHits, "Attach the hit of the other module of a plane (true/false)")->capture_default_str();
  cmd->add_option("--merge-segments", params.mergeSegments, "Join split tracks after the tracking (true/false)")->capture_default_str();
  cmd->add_option("--merge-max-plane-gap", params.mergeMaxPlaneGap, "Planes without hits between joined segments")->capture_default_str();
  cmd->add_option("--merge-max-distance", params.mergeMaxDistance, "mm, between the segments' lines in the gap")->capture_default_str();
  cmd->add_option("--merge-max-slope-difference", params.mergeMaxSlopeDifference, "Between the segments' slopes")->capture_default_str();
  cmd->add_option("--extend-ends", params.extendEnds, "Extend both ends of the tracks after the tracking (true/false)")->capture_default_str();
  cmd->add_option("--overlap-seeds", params.overlapSeeds, "Seed 3-hit tracks from hit pairs in a module overlap (true/false)")->capture_default_str();
  cmd->add_option("--overlap-seed-window", params.overlapSeedWindow, "mm, |dx| and |dy| between the two hits of an overlap pair")->capture_default_str();
  cmd->add_option("--max-scatter-overlap-seed", params.maxScatterOverlapSeed, "mm^2, third hit of an overlap seed")->capture_default_str();
  cmd->add_option("--shared-hit-seeds", params.sharedHitSeeds, "Seed 3-hit tracks from a free hit pair and a track's first hit (true/false)")->capture_default_str();
  cmd->add_option("--shared-hit-seed-max-slope", params.sharedHitSeedMaxSlope, "|dx/dz| and |dy/dz| of the free pair of a shared-hit seed")->capture_default_str();
  cmd->add_option("--max-scatter-shared-hit-seed", params.maxScatterSharedHitSeed, "mm^2, the shared first hit of a shared-hit seed")->capture_default_str();
  cmd->add_option("--seeding-rounds", params.seedingRounds, "Best-first seeding rounds per plane triple, another while one takes seeds (1: no retry)")->capture_default_str();
  cmd->add_option("--max-skipped-planes", params.maxSkippedPlanes, "Planes without hit a candidate survives")->capture_default_str();
  cmd->add_option("--gec", gec, "Global event cut: a fraction of the largest events to drop, or 'off'")->capture_default_str();
  cmd->add_option("--gec-max-sps", gecMaxSps, "Global event cut: drop events with more SPs than this");
  cmd->add_option("--hits", hits, "raw: cluster the raw banks; mc: track the MC clusters directly")
      ->capture_default_str()
      ->check(CLI::IsMember({"raw", "mc"}));
}

BackendChoice PipelineOptions::chooseBackend() const {
  if (backend.empty()) return defaultBackend();
  return resolveBackend(*parseBackend(backend));
}

GecConfig PipelineOptions::gecConfig() const {
  if (gecMaxSps > 0) {
    GecConfig c;
    c.mode = GecConfig::Mode::MaxSps;
    c.maxSps = gecMaxSps;
    return c;
  }
  if (gec.empty()) {
    GecConfig c;
    c.mode = GecConfig::Mode::Off;
    return c;
  }
  try {
    return parseGec(gec);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

PipelineConfig PipelineOptions::pipelineConfig(Backend b, int n) const {
  PipelineConfig c;
  c.backend = b;
  c.candidates = n;
  c.params = params;
  c.hits = hits == "mc" ? HitSource::Mc : HitSource::Raw;
  return c;
}

nlohmann::json PipelineOptions::parametersJson() const {
  return {{"max_scatter_seeding", params.maxScatterSeeding},
          {"max_scatter_extending", params.maxScatterExtending},
          {"max_scatter_3hits", params.maxScatter3Hits},
          {"max_skipped_planes", params.maxSkippedPlanes},
          {"seeding_rounds", params.seedingRounds},
          {"overlap_hits", params.overlapHits},
          {"max_scatter_overlap", params.maxScatterOverlap},
          {"merge_segments", params.mergeSegments},
          {"extend_ends", params.extendEnds},
          {"overlap_seeds", params.overlapSeeds},
          {"overlap_seed_window", params.overlapSeedWindow},
          {"max_scatter_overlap_seed", params.maxScatterOverlapSeed},
          {"shared_hit_seeds", params.sharedHitSeeds},
          {"shared_hit_seed_max_slope", params.sharedHitSeedMaxSlope},
          {"max_scatter_shared_hit_seed", params.maxScatterSharedHitSeed},
          {"merge_max_plane_gap", params.mergeMaxPlaneGap},
          {"merge_max_distance", params.mergeMaxDistance},
          {"merge_max_slope_difference", params.mergeMaxSlopeDifference},
          {"hits", hits}};
}

}  // namespace velobench::cli
