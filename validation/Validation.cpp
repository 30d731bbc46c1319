#include "validation/Validation.h"

#include "validation/TruthMatching.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "events/FlightTime.h"
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>


namespace velobench {

void BinnedEfficiency::fill(double v, bool found) {
  if (!(v >= edges.front() && v < edges.back())) return;  // NaN is outside every bin too
  const auto bin = std::upper_bound(edges.begin(), edges.end(), v) - edges.begin() - 1;
  ++reconstructible[bin];
  reconstructed[bin] += found;
}

namespace {
struct Line {
  double x0 = 0, y0 = 0, tx = 0, ty = 0;
  bool valid = false;
};
// Least squares x = x0 + tx z, y = y0 + ty z through the particle's clusters.
Line fitLine(const McParticle& p, const ClusterList& c) {
  double s = 0, sz = 0, szz = 0, sx = 0, sxz = 0, sy = 0, syz = 0;
  for (auto i : p.clusters) {
    const double z = c.z[i];
    s += 1;
    sz += z;
    szz += z * z;
    sx += c.x[i];
    sxz += c.x[i] * z;
    sy += c.y[i];
    syz += c.y[i] * z;
  }
  const double det = s * szz - sz * sz;
  if (s < 2 || std::abs(det) < 1e-9) return {};
  Line l;
  l.tx = (s * sxz - sz * sx) / det;
  l.x0 = (sx - l.tx * sz) / s;
  l.ty = (s * syz - sz * sy) / det;
  l.y0 = (sy - l.ty * sz) / s;
  l.valid = true;
  return l;
}
}  // namespace

double docaz(const McParticle& p, const ClusterList& c) {
  const Line l = fitLine(p, c);
  if (!l.valid) return 0.0;
  const double t2 = l.tx * l.tx + l.ty * l.ty;
  if (t2 < 1e-18) return std::hypot(l.x0, l.y0);
  return std::abs(l.x0 * l.ty - l.y0 * l.tx) / std::sqrt(t2);
}

double particleTime(const McParticle& p, const ClusterList& c) {
  if (c.t.empty() || p.clusters.empty()) return std::nan("");
  const Line l = fitLine(p, c);
  double zMean = 0;
  for (auto i : p.clusters) zMean += c.z[i];
  zMean /= double(p.clusters.size());
  // The direction judged at the clusters' mean z, the side most of them lie on; one cluster: the
  // flight from the origin.
  TrackTime frame = originFrame(float(zMean));
  if (l.valid) frame = lineFrame(float(l.x0 + l.tx * zMean), float(l.y0 + l.ty * zMean), float(zMean), float(l.tx), float(l.ty));
  std::vector<double> times;
  for (auto i : p.clusters) times.push_back(frame.beamTime(c.z[i], c.t[i]));
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

bool isReconstructible(const McParticle& p) { return p.clusters.size() >= 3; }

bool inCategory(const McParticle& p, Category c, bool withCuts) {
  if (!isReconstructible(p)) return false;
  if (withCuts && (std::abs(p.pid) == 11 || !(p.eta > 2.f && p.eta < 5.f))) return false;
  switch (c) {
    case Category::Velo: return true;
    case Category::Long: return p.has(kIsLong);
    case Category::FromB: return p.has(kIsLong) && p.has(kFromBeauty);
    case Category::FromD: return p.has(kIsLong) && p.has(kFromCharm);
    case Category::Strange: return p.has(kIsLong) && p.has(kFromStrange);
  }
  return false;
}

void Validator::addEvent(const Truth& truth, std::span<const std::vector<std::int32_t>> tracks, const Truth* wholeTruth) {
  ++m_result.events;
  const ClusterToParticles links(truth);
  std::optional<ClusterToParticles> wholeLinks;
  if (wholeTruth) {
    wholeLinks.emplace(*wholeTruth);
    m_result.wholeTruthCompared = true;
    m_result.particlesLeftOut += wholeTruth->particles.size() - std::min(wholeTruth->particles.size(), truth.particles.size());
  }
  const std::size_t nParticles = truth.particles.size();
  std::vector<std::uint32_t> matchedTracks(nParticles, 0);
  std::vector<std::int32_t> bestTrack(nParticles, -1);
  std::vector<std::uint32_t> bestCorrect(nParticles, 0);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    ++m_result.tracks;
    matchTrack(tracks[t], links, m_scratch, m_matches);
    if (m_matches.empty()) {
      ++m_result.fakes;
      const bool unlisted = std::all_of(tracks[t].begin(), tracks[t].end(), [&](std::int32_t cl) { return links.of(cl).empty(); });
      m_result.unlistedFakes += unlisted;
      if (wholeTruth) {
        matchTrack(tracks[t], *wholeLinks, m_scratch, m_wholeMatches);
        m_result.wholeTruthFakes += m_wholeMatches.empty();
        m_result.unlistedFakesReal += unlisted && !m_wholeMatches.empty();
      }
    }
    for (const auto& m : m_matches) {
      ++matchedTracks[m.particle];
      if (m.correctHits > bestCorrect[m.particle]) {
        bestCorrect[m.particle] = m.correctHits;
        bestTrack[m.particle] = static_cast<std::int32_t>(t);
      }
    }
  }
  const auto& c = truth.clusters;
  m_result.hasTimes = m_result.hasTimes || !c.t.empty();
  for (std::size_t k = 0; k < nParticles; ++k) {
    const McParticle& p = truth.particles[k];
    if (!isReconstructible(p)) continue;
    const bool found = matchedTracks[k] > 0;
    double hitEff = 0, first3 = 0, last = 0;
    if (found) {
      const auto& tr = tracks[bestTrack[k]];
      auto onTrack = [&](std::uint32_t cluster) { return std::find(tr.begin(), tr.end(), std::int32_t(cluster)) != tr.end(); };
      // Order of flight: away from the interaction region, |z| increasing on each side.
      std::vector<std::uint32_t> ordered = p.clusters;
      const bool backward = p.eta < 0.f;
      std::sort(ordered.begin(), ordered.end(), [&](auto a, auto b) { return backward ? c.z[a] > c.z[b] : c.z[a] < c.z[b]; });
      std::uint32_t on = 0, on3 = 0;
      for (std::size_t i = 0; i < ordered.size(); ++i) {
        const bool hit = onTrack(ordered[i]);
        on += hit;
        if (i < 3) on3 += hit;
      }
      hitEff = double(on) / double(ordered.size());
      first3 = double(on3) / 3.0;
      last = onTrack(ordered.back()) ? 1.0 : 0.0;
    }
    for (int cat = 0; cat < kNumCategories; ++cat) {
      for (int withCuts = 0; withCuts < 2; ++withCuts) {
        if (!inCategory(p, Category(cat), withCuts)) continue;
        auto& tally = withCuts ? m_result.cut[cat] : m_result.all[cat];
        ++tally.reconstructible;
        if (found) {
          ++tally.reconstructed;
          tally.clones += matchedTracks[k] - 1;
          tally.hitEffSum += hitEff;
          tally.first3Sum += first3;
          tally.lastSum += last;
        }
      }
    }
    if (std::abs(p.pid) != 11) m_result.etaBins.fill(p.eta, found);
    if (inCategory(p, Category::Velo, true)) {
      m_result.docazBins.fill(docaz(p, c), found);
      if (!c.t.empty()) m_result.timeBins.fill(particleTime(p, c), found);
    }
  }
}

namespace {
nlohmann::json tallyJson(const CategoryTally& t) {
  return {{"reconstructible", t.reconstructible},
          {"reconstructed", t.reconstructed},
          {"efficiency", t.efficiency()},
          {"clones", t.clones},
          {"clone_rate", t.cloneRate()},
          {"hit_efficiency", t.hitEfficiency()},
          {"first3_hit_efficiency", t.first3HitEfficiency()},
          {"last_hit_efficiency", t.lastHitEfficiency()}};
}
nlohmann::json binsJson(const BinnedEfficiency& b) {
  nlohmann::json eff = nlohmann::json::array();
  for (std::size_t i = 0; i < b.reconstructible.size(); ++i)
    eff.push_back(b.reconstructible[i] ? double(b.reconstructed[i]) / double(b.reconstructible[i]) : 0.0);
  return {{"edges", b.edges}, {"reconstructible", b.reconstructible}, {"reconstructed", b.reconstructed}, {"efficiency", eff}};
}
}  // namespace

nlohmann::json toJson(const ValidationResult& r) {
  nlohmann::json j;
  j["events"] = r.events;
  j["tracks"] = r.tracks;
  j["fakes"] = r.fakes;
  j["fake_rate"] = r.fakeRate();
  j["fakes_of_unlisted_clusters"] = r.unlistedFakes;
  j["fake_rate_listed"] = r.listedFakeRate();
  if (r.wholeTruthCompared) {
    j["particles_left_out"] = r.particlesLeftOut;
    j["fakes_of_unlisted_clusters_matching_a_particle"] = r.unlistedFakesReal;
    j["fakes_whole_truth"] = r.wholeTruthFakes;
    j["fake_rate_whole_truth"] = r.wholeTruthFakeRate();
  }
  for (int c = 0; c < kNumCategories; ++c) {
    j["categories"][kCategoryKeys[c]] = tallyJson(r.cut[c]);
    j["categories_all"][kCategoryKeys[c]] = tallyJson(r.all[c]);
  }
  j["efficiency_vs_eta"] = binsJson(r.etaBins);
  j["efficiency_vs_docaz"] = binsJson(r.docazBins);
  if (r.hasTimes) j["efficiency_vs_time"] = binsJson(r.timeBins);
  return j;
}

std::string percentCell(const CategoryTally& t, double rate, int width) {
  char cell[64];
  if (t.reconstructible == 0) std::snprintf(cell, sizeof cell, "%*s", width, "-");
  else std::snprintf(cell, sizeof cell, "%*.2f", width, 100.0 * rate);
  return cell;
}

std::string toText(const ValidationResult& r) {
  std::string out;
  char line[256];
  auto table = [&](const char* title, const std::array<CategoryTally, kNumCategories>& t) {
    std::snprintf(line, sizeof line, "%s\n", title);
    out += line;
    std::snprintf(line, sizeof line, "  %-27s", "");
    out += line;
    for (int c = 0; c < kNumCategories; ++c) {
      std::snprintf(line, sizeof line, "%10s", kCategoryTitles[c]);
      out += line;
    }
    out += "\n";
    auto row = [&](const char* name, auto value) {
      std::snprintf(line, sizeof line, "  %-27s", name);
      out += line;
      for (int c = 0; c < kNumCategories; ++c) out += percentCell(t[c], value(t[c]), 10);
      out += "\n";
    };
    std::snprintf(line, sizeof line, "  %-27s", "reconstructible");
    out += line;
    for (int c = 0; c < kNumCategories; ++c) {
      std::snprintf(line, sizeof line, "%10llu", (unsigned long long)t[c].reconstructible);
      out += line;
    }
    out += "\n";
    row("efficiency (%)", [](const CategoryTally& x) { return x.efficiency(); });
    row("clone rate (%)", [](const CategoryTally& x) { return x.cloneRate(); });
    row("hit efficiency, all (%)", [](const CategoryTally& x) { return x.hitEfficiency(); });
    row("hit efficiency, first 3 (%)", [](const CategoryTally& x) { return x.first3HitEfficiency(); });
    row("hit efficiency, last (%)", [](const CategoryTally& x) { return x.lastHitEfficiency(); });
  };
  std::snprintf(line, sizeof line, "events %llu, tracks %llu, fakes %llu, fake rate %.2f%%\n", (unsigned long long)r.events,
                (unsigned long long)r.tracks, (unsigned long long)r.fakes, 100.0 * r.fakeRate());
  out += line;
  if (r.unlistedFakes > 0) {
    std::snprintf(line, sizeof line, "  of them %llu made only of clusters of no listed particle; without those, fake rate %.2f%%\n",
                  (unsigned long long)r.unlistedFakes, 100.0 * r.listedFakeRate());
    out += line;
  }
  if (r.wholeTruthCompared) {
    std::snprintf(line, sizeof line,
                  "  against the whole truth, %llu particles more than listed: %llu of the %llu fakes of unlisted clusters match one, %llu "
                  "none; fakes %llu, fake rate %.2f%%\n",
                  (unsigned long long)r.particlesLeftOut, (unsigned long long)r.unlistedFakesReal, (unsigned long long)r.unlistedFakes,
                  (unsigned long long)(r.unlistedFakes - r.unlistedFakesReal), (unsigned long long)r.wholeTruthFakes,
                  100.0 * r.wholeTruthFakeRate());
    out += line;
  }
  out += "\n";
  table("2 < eta < 5, not electrons (paper tables 2-4)", r.cut);
  out += "\n";
  table("all reconstructible particles, no cuts", r.all);
  if (r.hasTimes) {
    out += "\nVelo efficiency (2 < eta < 5, not electrons) against the particle's time at the beam line (ns)\n ";
    const auto& b = r.timeBins;
    for (std::size_t i = 0; i < b.reconstructible.size(); ++i) {
      std::snprintf(line, sizeof line, " [%+.1f,%+.1f) %5.1f%% of %llu;", b.edges[i], b.edges[i + 1],
                    b.reconstructible[i] ? 100.0 * double(b.reconstructed[i]) / double(b.reconstructible[i]) : 0.0,
                    (unsigned long long)b.reconstructible[i]);
      out += line;
      if (i % 4 == 3) out += "\n ";
    }
    out += "\n";
  }
  return out;
}

}  // namespace velobench
