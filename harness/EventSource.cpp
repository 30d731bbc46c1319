#include "harness/EventSource.h"

#include <cstdio>

#include "events/Error.h"
#include "events/EventFile.h"
#include "events/PileupMix.h"

namespace velobench {

EventSource::EventSource(const std::string& input, const std::string& geometryPath, const GecConfig& gec, int pileupMix, const TimeResolution& resolution)
    : m_pileupMix(pileupMix) {
  SensorOffsetMap offsets;  // the frame the events were made in (EventFile.h)
  std::string note;
  m_all = loadEvents(input, geometryPath, 0, &offsets, &note);
  printInputNote(note);
  m_geometry = VeloGeometry::load(geometryPath).withSensorOffsets(offsets);
  if (m_all.empty()) throwInputError(input, "no events");
  m_all = mixPileupChecked(std::move(m_all), pileupMix, input);
  smearSuperPixelTimes(m_all, resolution);
  std::vector<std::uint64_t> sps;
  for (const auto& ev : m_all) sps.push_back(ev.banks.superPixelCount());
  for (auto i : applyGec(sps, gec).kept) m_kept.push_back(&m_all[i]);
  if (m_kept.empty()) throwInputError(input, "the global event cut leaves no events");
}

bool EventSource::allHaveTimes() const {
  for (const auto& ev : m_all)
    if (!ev.banks.hasTimes()) return false;
  return true;
}

bool EventSource::allHaveTruth() const {
  for (const auto* ev : m_kept)
    if (!ev->hasTruth) return false;
  return true;
}

}  // namespace velobench
