#pragma once
// Options shared by `validate` and `run`: backend, candidate count, tracking parameters (one
// option per row of reco/TrackingParameters.h, over a preset), GEC, hit source.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

  void add(CLI::App* cmd, const char* defaultGec);
  BackendChoice chooseBackend() const;  // prints nothing; the caller reports the choice
  GecConfig gecConfig() const;
  // The preset's values, with every option given on the command line over them.
  TrackingParameters parameters() const;
  PipelineConfig pipelineConfig(Backend b, int n) const;
  nlohmann::json parametersJson() const;  // every parameter, the hits and the preset

private:
  TrackingParameters m_given;               // what the options parse into
  std::vector<CLI::Option*> m_options;      // one per trackingParameterList() row
};

}  // namespace velobench::cli
