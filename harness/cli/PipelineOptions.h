#pragma once
// Options shared by `validate` and `run`: backend, candidate count, tracking parameters (one
// option per row of reco/TrackingParameters.h, over a preset), GEC, hit source.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "events/TimeResolution.h"
#include "reco/Gec.h"
#include "reco/Pipeline.h"

namespace velobench::cli {

struct PipelineOptions {
  std::string backend;  // empty: the machine's best (or VELOBENCH_BACKEND)
  int candidates = 3;
  std::string preset = "default";
  std::string gec;      // "", "off" or a fraction
  std::uint64_t gecMaxSps = 0;
  std::string hits = "raw";
  std::string tracker = "simd";  // simd, sbp-fast, sbp-best (and truth for validate)
  std::string search;            // the SIMD tracker's searches: all, window; empty: the preset's
  int pileupMix = 1;             // events overlaid per event (events/PileupMix.h)
  TimeResolution timeResolution;  // on the SP times (events/TimeResolution.h)

  // `withTruthTracker`: also offer --tracker truth (validate).
  void add(CLI::App* cmd, const char* defaultGec, bool withTruthTracker = false);
  Tracker trackerKind() const;  // truth counts as simd (it runs no reconstruction)
  BackendChoice chooseBackend() const;  // prints nothing; the caller reports the choice
  GecConfig gecConfig() const;
  // The preset's values, with every option given on the command line over them.
  TrackingParameters parameters() const;
  PipelineConfig pipelineConfig(Backend b, int n) const;
  // InputError where --time-resolution cannot apply: MC hits, or events without times.
  void checkTimeResolution(const std::string& input, bool eventsHaveTimes) const;
  nlohmann::json parametersJson() const;  // every parameter, the hits, the preset and the tracker

private:
  bool givenOption(float TrackingParameters::*member) const;  // on the command line
  TrackingParameters m_given;               // what the options parse into
  std::vector<CLI::Option*> m_options;      // one per trackingParameterList() row
};

}  // namespace velobench::cli
