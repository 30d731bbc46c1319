#include "reco/TrackingParameters.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace velobench {

std::string TrackingParameterInfo::option() const {
  std::string o = std::string("--") + key;
  std::replace(o.begin(), o.end(), '_', '-');
  return o;
}

std::string TrackingParameterInfo::valueText(const TrackingParameters& p) const {
  std::ostringstream out;
  std::visit(
      [&](auto m) {
        if constexpr (std::is_same_v<decltype(m), bool TrackingParameters::*>) out << (p.*m ? "true" : "false");
        else out << p.*m;
      },
      member);
  return out.str();
}

const std::vector<TrackingParameterInfo>& trackingParameterList() {
#define VELOBENCH_ROW_(type, member, key, value, unit, meaning) {#key, unit, meaning, &TrackingParameters::member},
  static const std::vector<TrackingParameterInfo> list = {VELOBENCH_TRACKING_PARAMETERS(VELOBENCH_ROW_)};
#undef VELOBENCH_ROW_
  return list;
}

const std::vector<std::string>& trackingPresetNames() {
  static const std::vector<std::string> names = {"default", "paper"};
  return names;
}

TrackingParameters trackingPreset(const std::string& name) {
  TrackingParameters p;
  if (name == "default") return p;
  if (name == "paper") {
    p.maxScatterSeeding = 0.1f;
    p.maxScatterExtending = 0.1f;
    p.maxScatter3Hits = 0.02f;
    p.seedingRounds = 1;
    p.overlapHits = false;
    p.mergeSegments = false;
    p.extendEnds = false;
    p.overlapSeeds = false;
    p.sharedHitSeeds = false;
    p.timeWindow = 0.f;  // the paper tracks in three dimensions
    p.search = Search::All;  // and tests every hit of a plane
    return p;
  }
  throw std::invalid_argument("unknown preset '" + name + "' (default, paper)");
}

}  // namespace velobench

namespace velobench {

const char* searchName(Search s) { return s == Search::Window ? "window" : "all"; }

Search parseSearch(const std::string& name) {
  if (name == "all") return Search::All;
  if (name == "window") return Search::Window;
  throw std::invalid_argument("unknown search '" + name + "' (all, window)");
}

const char* trackerName(Tracker t) {
  switch (t) {
    case Tracker::Simd: return "simd";
    case Tracker::SbpFast: return "sbp-fast";
    case Tracker::SbpBest: return "sbp-best";
  }
  return "?";
}

Tracker parseTracker(const std::string& name) {
  for (Tracker t : {Tracker::Simd, Tracker::SbpFast, Tracker::SbpBest})
    if (name == trackerName(t)) return t;
  throw std::invalid_argument("unknown tracker '" + name + "' (simd, sbp-fast, sbp-best)");
}

void applyTrackerConfiguration(Tracker t, TrackingParameters& p) {
  if (t == Tracker::SbpFast) {
    p.sbpPhiWindow = 3.0f;
    p.sbpMaxR2Beam = 25.0f;
  }
}

}  // namespace velobench
