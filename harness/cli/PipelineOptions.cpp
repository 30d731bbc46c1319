#include "harness/cli/PipelineOptions.h"

#include <cmath>
#include <cstdlib>

#include "events/Error.h"
#include "harness/cli/FiniteRange.h"
#include "kernels/CandidateCounts.h"

namespace velobench::cli {

void PipelineOptions::add(CLI::App* cmd, const char* defaultGec, bool withTruthTracker) {
  gec = defaultGec;
  std::vector<std::string> trackers = {"simd", "sbp-fast", "sbp-best"};
  if (withTruthTracker) trackers.push_back("truth");
  cmd->add_option("--tracker", tracker,
                  std::string("simd: the SIMD tracking; sbp-fast, sbp-best: the 2018 Search by Pair baseline") +
                      (withTruthTracker ? "; truth: perfect tracks from the truth" : ""))
      ->capture_default_str()
      ->check(CLI::IsMember(trackers));
  cmd->add_option("--search", search,
                  "The SIMD tracker's searches: all (every hit of a plane, the paper) or window (a plane sorted by phi, the hits of a window "
                  "around each vector of candidates; default: the preset's, window for default, all for paper)")
      ->check(CLI::IsMember({"all", "window"}));
  std::vector<std::string> names;
  for (Backend b : kAllBackends) names.push_back(backendName(b));
  cmd->add_option("--backend", backend, backendNameList() + " (default: the best this CPU runs, or VELOBENCH_BACKEND)")
      ->check(CLI::IsMember(names));
  cmd->add_option("--candidates,-N", candidates, "Nearest-in-phi pair candidates N (" + candidateCountList() + ")")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<int>(kCandidateCounts.begin(), kCandidateCounts.end())));
  cmd->add_option("--preset", preset, "Tracking parameters to start from: default (VeloBench) or paper (the paper's algorithm alone); options given override it")
      ->capture_default_str()
      ->check(CLI::IsMember(trackingPresetNames()));
  const TrackingParameters defaults;
  for (const auto& info : trackingParameterList()) {
    const std::string help = std::string(info.meaning) + (*info.unit ? std::string(" (") + info.unit + ")" : "");
    std::visit([&](auto m) { m_options.push_back(cmd->add_option(info.option(), m_given.*m, help)->default_str(info.valueText(defaults))); },
               info.member);
  }
  cmd->add_option("--gec", gec, "Global event cut: a fraction of the largest events to drop, or 'off'")->capture_default_str();
  cmd->add_option("--gec-max-sps", gecMaxSps, "Global event cut: drop events with more SPs than this")->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--pileup-mix", pileupMix, "Overlay each event with the next K-1 of the input (banks and truth merged): occupancy x K")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--time-resolution", timeResolution.sigma,
                  "A timing front end's resolution (ns, Gaussian) on each super pixel's time (the sample's times are MC truth; 0 keeps them); "
                  "without --time-window the window widens to hypot(window, 3 sqrt(2) sigma)")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--time-resolution-seed", timeResolution.seed, "Seed of the time errors (each event's errors depend on it and the event alone)")
      ->capture_default_str();
  cmd->add_option("--hits", hits, "raw: cluster the raw banks; mc: track the MC clusters directly")
      ->capture_default_str()
      ->check(CLI::IsMember({"raw", "mc"}));
}

BackendChoice PipelineOptions::chooseBackend() const {
  if (backend.empty()) return defaultBackend();
  BackendChoice c = resolveBackend(*parseBackend(backend));  // checked against the names by the option
  // The option wins over the environment, which is still checked and said to be overridden.
  if (const char* env = std::getenv("VELOBENCH_BACKEND"); env && *env) {
    const BackendChoice fromEnv = velobench::chooseBackend(env);  // InputError for a name that is no backend
    if (fromEnv.requested != c.requested)
      c.note = "VELOBENCH_BACKEND=" + std::string(env) + " overridden by --backend " + backend + (c.note.empty() ? "" : "; " + c.note);
  }
  return c;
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

Tracker PipelineOptions::trackerKind() const { return tracker == "truth" ? Tracker::Simd : parseTracker(tracker); }

TrackingParameters PipelineOptions::parameters() const {
  TrackingParameters p = trackingPreset(preset);
  applyTrackerConfiguration(trackerKind(), p);
  const auto& list = trackingParameterList();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (m_options[i]->count() > 0) std::visit([&](auto m) { p.*m = m_given.*m; }, list[i].member);
  // Every cut is a distance, a count or an angle: finite and not negative (seeding rounds >= 1).
  for (const auto& info : list)
    std::visit(
        [&](auto m) {
          const double v = static_cast<double>(p.*m);
          if (!std::isfinite(v) || v < 0) throwInputError(info.option(), "must be a finite number >= 0, not " + info.valueText(p));
        },
        info.member);
  if (p.seedingRounds < 1) throwInputError("--seeding-rounds", "must be at least 1");
  // Measured times: unless --time-window is given, the window widens by the resolution, added in
  // quadrature to the exact times' window: 3 sigma of the difference of two hits' errors.
  if (timeResolution.on() && p.timeWindow > 0 && !givenOption(&TrackingParameters::timeWindow))
    p.timeWindow = static_cast<float>(std::hypot(double(p.timeWindow), 3.0 * std::sqrt(2.0) * timeResolution.sigma));
  if (!search.empty()) p.search = parseSearch(search);
  return p;
}

PipelineConfig PipelineOptions::pipelineConfig(Backend b, int n) const {
  PipelineConfig c;
  c.tracker = trackerKind();
  c.backend = b;
  c.candidates = n;
  c.params = parameters();
  c.hits = hits == "mc" ? HitSource::Mc : HitSource::Raw;
  return c;
}

bool PipelineOptions::givenOption(float TrackingParameters::*member) const {
  const auto& list = trackingParameterList();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (const auto* m = std::get_if<float TrackingParameters::*>(&list[i].member); m && *m == member) return m_options[i]->count() > 0;
  return false;
}

void PipelineOptions::checkTimeResolution(const std::string& input, bool eventsHaveTimes) const {
  if (!timeResolution.on()) return;
  if (hits == "mc") throwInputError("--time-resolution", "smears the super pixels' times, which --hits mc does not use: give --hits raw");
  if (!eventsHaveTimes) throwInputError(input, "--time-resolution: its events have no hit times (the Upgrade 2 sample has them)");
}

nlohmann::json PipelineOptions::parametersJson() const {
  const TrackingParameters p = parameters();
  nlohmann::json j;
  for (const auto& info : trackingParameterList()) std::visit([&](auto m) { j[info.key] = p.*m; }, info.member);
  j["hits"] = hits;
  j["pileup_mix"] = pileupMix;
  j["preset"] = preset;
  j["tracker"] = tracker;
  j["search"] = searchName(p.search);
  j["time_resolution"] = timeResolution.sigma;
  j["time_resolution_seed"] = timeResolution.seed;
  return j;
}

}  // namespace velobench::cli
