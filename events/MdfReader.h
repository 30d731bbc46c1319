#pragma once
// Reader for uncompressed LHCb MDF files. Each event: a 20-byte generic header (size three
// times, checksum, compression, header byte, spare), a sub-header, then raw banks
// (magic 0xCBCB, size, type, version, source id, payload padded to 4 bytes).
// Every structural fault raises an InputError naming file, event and byte offset; an event whose
// checksum does not match its bytes is refused (one without a checksum is read and counted).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "events/Event.h"

namespace velobench {

struct MdfBankHeader {
  std::uint16_t size;  // bytes, 8-byte header included, padding excluded
  std::uint8_t type;
  std::uint8_t version;
  std::int16_t sourceId;
  std::size_t payloadOffset;  // from the start of the file
};

struct MdfEventSummary {
  std::size_t fileOffset = 0;
  std::uint32_t size = 0;
  std::vector<MdfBankHeader> banks;
};

class MdfReader {
public:
  explicit MdfReader(std::string path);  // reads the whole file and indexes its events
  MdfReader(std::string nameForErrors, std::vector<std::uint8_t> bytes);  // the same, from memory

  std::size_t eventCount() const { return m_events.size(); }
  // Events whose header carries no checksum (0): read, but not verified.
  std::size_t eventsWithoutChecksum() const { return m_withoutChecksum; }
  const MdfEventSummary& summary(std::size_t i) const { return m_events[i]; }
  // The VP super-pixel banks (type 63) of event i, one per sensor by source id.
  Event vpEvent(std::size_t i) const;

private:
  void indexEvents();

  std::string m_path;
  std::vector<std::uint8_t> m_bytes;
  std::vector<MdfEventSummary> m_events;
  std::size_t m_withoutChecksum = 0;
};

// LHCb's Hash32 checksum of MDF events (Jenkins one-at-a-time over signed chars), as the
// header's checksum word holds it for the bytes after the first four header words.
std::uint32_t mdfHash32(std::span<const std::uint8_t> bytes);

}  // namespace velobench
