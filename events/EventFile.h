#pragma once
// The native event file (.vpev). Layout and rules: events/EventFile.md.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "events/Event.h"

namespace velobench {

inline constexpr char kEventFileMagic[8] = {'V', 'P', 'E', 'V', 'E', 'N', 'T', '\0'};
inline constexpr std::uint32_t kEventFileVersion = 1;

struct EventIndexEntry {
  std::uint64_t offset;  // of the event record header, from the start of the file
  std::uint64_t size;    // payload bytes
  std::uint32_t crc32;   // of the payload
  std::uint32_t flags;   // bit 0: truth present
};

// Serialises one event's payload (banks, then truth when present).
std::vector<std::uint8_t> encodeEventPayload(const Event& ev);
Event decodeEventPayload(std::span<const std::uint8_t> payload, const std::string& nameForErrors);

// Collects events and writes the file atomically (temporary name, then rename) on finish().
class EventFileWriter {
public:
  explicit EventFileWriter(std::string path) : m_path(std::move(path)) {}
  void add(const Event& ev);
  void finish();
  std::size_t eventCount() const { return m_index.size(); }

private:
  std::string m_path;
  std::vector<std::uint8_t> m_bytes;
  std::vector<EventIndexEntry> m_index;
};

// Reads the header and index up front; events are read and checked one at a time.
class EventFileReader {
public:
  explicit EventFileReader(std::string path);
  std::size_t eventCount() const { return m_index.size(); }
  bool eventHasTruth(std::size_t i) const { return m_index.at(i).flags & 1u; }
  Event read(std::size_t i);  // verifies the checksum; InputError when it does not match
  std::vector<Event> readAll();
  const std::string& path() const { return m_path; }

private:
  std::string m_path;
  std::ifstream m_in;
  std::uint64_t m_fileSize = 0;
  std::vector<EventIndexEntry> m_index;
};

// Reads events from a .vpev file, an MDF file or velopix JSON (a file or a folder of them;
// JSON events are digitised with `geometryPath`), chosen by extension.
std::vector<Event> loadEvents(const std::string& path, const std::string& geometryPath, std::size_t maxEvents = 0);

}  // namespace velobench
