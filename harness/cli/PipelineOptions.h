#pragma once
// Options shared by `validate` and `run`: backend, candidate count, tracking parameters, GEC.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "reco/Gec.h"
#include "reco/Pipeline.h"

namespace velobench::cli {

struct PipelineOptions {
  std::string backend;  // empty: the machine's best (or VELOBENCH_BACKEND)
  int candidates = 3;
  TrackingParameters params;
  std::string gec;      // "", "off" or a fraction
  std::uint64_t gecMaxSps = 0;
  std::string hits = "raw";

  void add(CLI::App* cmd, const char* defaultGec);
  BackendChoice chooseBackend() const;  // prints nothing; the caller reports the choice
  GecConfig gecConfig() const;
  PipelineConfig pipelineConfig(Backend b, int n) const;
  nlohmann::json parametersJson() const;
};

}  // namespace velobench::cli
