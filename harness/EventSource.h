#pragma once
// The events a throughput run reconstructs: the input loaded once (the frame its positions were
// made in folded into the geometry), the global event cut applied, and the events served by
// index, cycling over those kept.
#include <string>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"
#include "events/TimeResolution.h"
#include "reco/Gec.h"

namespace velobench {

class EventSource {
public:
  // InputError when the file holds no events, or the cut keeps none. `pileupMix` K > 1 overlays
  // each event with the next K-1 (events/PileupMix.h) before the cut; then the SP times get the
  // time resolution's errors (events/TimeResolution.h).
  EventSource(const std::string& input, const std::string& geometryPath, const GecConfig& gec, int pileupMix = 1, const TimeResolution& resolution = {});
  bool allHaveTimes() const;
  const VeloGeometry& geometry() const { return m_geometry; }
  std::size_t inputEvents() const { return m_all.size(); }
  std::size_t size() const { return m_kept.size(); }  // after the cut
  const Event& operator[](std::size_t i) const { return *m_kept[i % m_kept.size()]; }
  bool allHaveTruth() const;
  int pileupMix() const { return m_pileupMix; }

private:
  std::vector<Event> m_all;
  VeloGeometry m_geometry;
  std::vector<const Event*> m_kept;
  int m_pileupMix = 1;
};

}  // namespace velobench
