#include "events/VelopixJson.h"

#include <type_traits>

#include <limits>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "events/Error.h"

namespace velobench {

namespace {
using nlohmann::json;

const json& need(const json& j, const char* key, const std::string& file) {
  auto it = j.find(key);
  if (it == j.end()) throwInputError(file, std::string("missing key '") + key + "'");
  return *it;
}

// A JSON number as T, refused where it enters when it is not finite or does not fit T (so no
// float-to-integer conversion is ever out of range, and no NaN reaches the validator's bins).
template <typename T>
T checkedNumber(const json& v, const std::string& file, const std::string& what) {
  if (!v.is_number()) throwInputError(file, what + " is not a number");
  if constexpr (std::is_integral_v<T>) {
    if (v.is_number_integer()) {
      if (v.is_number_unsigned() ? v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<T>::max())
                                 : (v.get<std::int64_t>() < std::int64_t(std::numeric_limits<T>::min()) + (std::is_signed_v<T> ? 1 : 0) ||
                                    v.get<std::int64_t>() > std::int64_t(std::numeric_limits<T>::max())))
        throwInputError(file, what + " " + v.dump() + " is out of range");
      return static_cast<T>(v.get<std::int64_t>());
    }
    // 2^digits is the first value past T's max and exact in a double, unlike double(max), which
    // rounds 2^63 - 1 up to 2^63 and let 9223372036854775896.0 through (found by
    // fuzz/VelopixJsonFuzz.cpp under float-cast-overflow). For a signed T its min is refused too.
    const double d = v.get<double>();
    const double limit = std::ldexp(1.0, std::numeric_limits<T>::digits);
    const double low = std::is_signed_v<T> ? -limit : -1.0;
    if (!std::isfinite(d) || d != std::floor(d) || d <= low || d >= limit)
      throwInputError(file, what + " " + v.dump() + " is not an integer in range");
    return static_cast<T>(d);
  } else {
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::abs(d) > double(std::numeric_limits<float>::max()))
      throwInputError(file, what + " " + v.dump() + " is not a finite number");
    return static_cast<T>(d);
  }
}

template <typename T>
std::vector<T> numberArray(const json& j, const char* key, const std::string& file) {
  const json& a = need(j, key, file);
  if (!a.is_array()) throwInputError(file, std::string("'") + key + "' is not an array");
  std::vector<T> out;
  out.reserve(a.size());
  for (const auto& v : a) out.push_back(checkedNumber<T>(v, file, std::string("'") + key + "'[" + std::to_string(out.size()) + "]"));
  return out;
}

// Upgrade 2 particles carry only their clusters: direction from the first and last cluster.
void kinematicsFromClusters(McParticle& p, const ClusterList& c) {
  if (p.clusters.size() < 2) return;
  std::uint32_t a = p.clusters.front(), b = p.clusters.front();
  for (auto i : p.clusters) {
    if (c.z[i] < c.z[a]) a = i;
    if (c.z[i] > c.z[b]) b = i;
  }
  const float dx = c.x[b] - c.x[a], dy = c.y[b] - c.y[a], dz = c.z[b] - c.z[a];
  const float r = std::hypot(dx, dy);
  // Particles move away from the interaction region: backward ones have clusters at negative z.
  const float sign = (c.z[a] + c.z[b] < 0.f) ? -1.f : 1.f;
  const float theta = std::atan2(r, sign * dz);
  p.eta = -std::log(std::tan(0.5f * theta));
  p.phi = std::atan2(sign * dy, sign * dx);
}
// nlohmann's message without its "[json.exception.parse_error.101] " tag.
std::string reasonOf(const json::exception& e) {
  const std::string what = e.what();
  const auto tagEnd = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && tagEnd != std::string::npos ? what.substr(tagEnd + 2) : what;
}
}  // namespace

Event parseVelopixJson(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throwInputError(file, "malformed JSON: " + reasonOf(e));
  } catch (const json::exception& e) {  // a number beyond double range, say
    throwInputError(file, "unreadable JSON: " + reasonOf(e));
  }
  if (!j.is_object()) throwInputError(file, "top level is not a JSON object");
  Event ev;
  ev.hasTruth = true;
  auto& c = ev.truth.clusters;
  const auto prefix = numberArray<std::int64_t>(j, "module_prefix_sum", file);
  c.x = numberArray<float>(j, "x", file);
  c.y = numberArray<float>(j, "y", file);
  c.z = numberArray<float>(j, "z", file);
  if (j.contains("t")) c.t = numberArray<float>(j, "t", file);
  const std::size_t n = c.x.size();
  if (c.y.size() != n || c.z.size() != n || (!c.t.empty() && c.t.size() != n))
    throwInputError(file, "x, y, z (and t) have different lengths");
  if (prefix.size() != kNumModules + 1) throwInputError(file, "module_prefix_sum has " + std::to_string(prefix.size()) + " entries, expected 53");
  for (int m = 0; m <= kNumModules; ++m) {
    if (prefix[m] < 0 || (m > 0 && prefix[m] < prefix[m - 1]) || std::size_t(prefix[m]) > n)
      throwInputError(file, "module_prefix_sum is not a non-decreasing prefix sum within the cluster count");
    c.modulePrefix[m] = static_cast<std::uint32_t>(prefix[m]);
  }
  if (prefix[0] != 0 || std::size_t(prefix[kNumModules]) != n) throwInputError(file, "module_prefix_sum does not cover all clusters");

  const json& mc = need(j, "montecarlo", file);
  const json& particles = need(mc, "particles", file);
  if (!particles.is_array()) throwInputError(file, "montecarlo.particles is not an array");
  // Upgrade 1 describes 16 columns per particle; Upgrade 2 one column, the cluster list. The
  // names are checked, not only counted: a table with its columns in another order would
  // otherwise give every particle another's momentum or flags.
  static const json kUpgrade1Columns = {"key",     "pid",      "p",     "pt",       "eta",          "phi",
                                        "isLong",  "isDown",   "hasVelo", "hasUT",  "hasScifi",     "fromBeautyDecay",
                                        "fromCharmDecay", "fromStrangeDecay", "charge", "hits"};
  const auto description = mc.find("description");
  if (description == mc.end())
    throwInputError(file, "montecarlo.description is missing (it names the particle columns: the 16 of Upgrade 1, or [\"hits\"] for Upgrade 2)");
  const bool withTable = *description == kUpgrade1Columns;
  if (!withTable && *description != json::array({"hits"})) {
    std::string shown = description->dump();
    if (shown.size() > 120) shown = shown.substr(0, 117) + "...";
    throwInputError(file, "montecarlo.description " + shown + " is neither the 16 Upgrade 1 columns nor [\"hits\"] (Upgrade 2)");
  }
  auto checkHits = [&](const json& hits, McParticle& p) {
    if (!hits.is_array()) throwInputError(file, "particle hits are not an array");
    for (const auto& h : hits) {
      if (!h.is_number_integer() || h.get<std::int64_t>() < 0 || std::size_t(h.get<std::int64_t>()) >= n)
        throwInputError(file, "particle hit index out of range");
      p.clusters.push_back(h.get<std::uint32_t>());
    }
  };
  for (const auto& row : particles) {
    McParticle p;
    if (withTable) {
      if (!row.is_array() || row.size() != 16) throwInputError(file, "montecarlo particle row does not have the 16 documented columns");
      for (int k = 0; k < 15; ++k)
        if (!row[k].is_number()) throwInputError(file, "montecarlo particle column " + std::to_string(k) + " is not a number");
      const std::string where = "montecarlo particle " + std::to_string(ev.truth.particles.size());
      p.key = checkedNumber<std::int64_t>(row[0], file, where + " key");
      p.pid = checkedNumber<std::int32_t>(row[1], file, where + " pid");
      p.p = checkedNumber<float>(row[2], file, where + " p");
      p.pt = checkedNumber<float>(row[3], file, where + " pt");
      p.eta = checkedNumber<float>(row[4], file, where + " eta");
      p.phi = checkedNumber<float>(row[5], file, where + " phi");
      const ParticleFlag flagCols[] = {kIsLong, kIsDown, kHasVelo, kHasUT, kHasScifi, kFromBeauty, kFromCharm, kFromStrange};
      for (int k = 0; k < 8; ++k)
        if (row[6 + k].get<double>() != 0.0) p.flags |= flagCols[k];
      p.flags |= kKinematicsKnown;
      p.charge = checkedNumber<float>(row[14], file, where + " charge");
      checkHits(row[15], p);
    } else {
      // Upgrade 2: each particle is its list of cluster indices.
      p.key = static_cast<std::int64_t>(ev.truth.particles.size());
      p.flags = kHasVelo;
      if (!row.is_array() || row.size() != 1) throwInputError(file, "montecarlo particle row is not [[cluster indices]]");
      checkHits(row[0], p);
      kinematicsFromClusters(p, c);
    }
    ev.truth.particles.push_back(std::move(p));
  }
  return ev;
}

Event importVelopixJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throwInputError(path, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseVelopixJson(ss.str(), path);
}

}  // namespace velobench
