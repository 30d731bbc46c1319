#pragma once
// The native event file (.vpev). Layout and rules: events/EventFile.md.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "events/Event.h"
#include "events/SensorOffsetMap.h"

namespace velobench {

inline constexpr char kEventFileMagic[8] = {'V', 'P', 'E', 'V', 'E', 'N', 'T', '\0'};
inline constexpr std::uint32_t kEventFileVersion = 4;  // 1 to 3 are read too (EventFile.md)

struct EventIndexEntry {
  std::uint64_t offset;  // of the event record header, from the start of the file
  std::uint64_t size;    // payload bytes
  std::uint32_t crc32;   // of the payload
  std::uint32_t flags;   // bit 0: truth present
};

// Serialises one event's payload (banks, then truth when present); EventFileReader::read decodes it.
std::vector<std::uint8_t> encodeEventPayload(const Event& ev);

// Collects events and writes the file atomically (temporary name, then rename) on finish().
class EventFileWriter {
public:
  explicit EventFileWriter(std::string path) : m_path(std::move(path)) {}
  void add(const Event& ev);
  // The frame the events' positions were made in (velobench import of velopix JSON).
  void setSensorOffsets(const SensorOffsetMap& offsets) { m_sensorOffsets = offsets; }
  void finish();
  std::size_t eventCount() const { return m_index.size(); }

private:
  std::string m_path;
  std::optional<SensorOffsetMap> m_sensorOffsets;
  std::vector<std::uint8_t> m_bytes;
  std::vector<EventIndexEntry> m_index;
};

// Reads the header and index up front; events are read and checked one at a time.
class EventFileReader {
public:
  explicit EventFileReader(std::string path);
  std::size_t eventCount() const { return m_index.size(); }
  Event read(std::size_t i);  // verifies the checksum; InputError when it does not match
  std::vector<Event> readAll();
  const std::string& path() const { return m_path; }
  // Zero for a file without them (MDF imports, version 1).
  const SensorOffsetMap& sensorOffsets() const { return m_sensorOffsets; }

private:
  std::string m_path;
  SensorOffsetMap m_sensorOffsets;
  std::ifstream m_in;
  std::uint64_t m_fileSize = 0;
  std::uint64_t m_headerSize = 0;  // 40 bytes from version 3, 32 before
  std::uint32_t m_version = 0;
  std::vector<EventIndexEntry> m_index;
};

// Imports velopix JSON events (files or folders of them, in order) and digitises them with the
// geometry of `geometryPath` twice: the second time on that geometry moved by the input's
// per-sensor offsets, fitted on the first pass's round trip and returned in `offsets`.
// MC clusters that lie outside every sensor of their module get no pixels (they cannot be found
// with --hits raw); when there are any, `note` (if given) receives one line saying how many and
// where the first is, for the command to print.
std::vector<Event> importVelopixEvents(const std::vector<std::string>& inputs, const std::string& geometryPath,
                                       std::size_t maxEvents, SensorOffsetMap& offsets, std::string* note = nullptr);

// Reads events from a .vpev file, an MDF file or velopix JSON (a file or a folder of them,
// imported as above), chosen by extension. `offsets`, when given, receives the sensor offsets of
// the frame the events' positions were made in: the file's (a .vpev), the fitted ones (JSON), or
// zero (MDF). Reconstruct them on VeloGeometry::withSensorOffsets of those.
std::vector<Event> loadEvents(const std::string& path, const std::string& geometryPath, std::size_t maxEvents = 0,
                              SensorOffsetMap* offsets = nullptr, std::string* note = nullptr);

}  // namespace velobench
