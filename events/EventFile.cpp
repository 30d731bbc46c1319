#include "events/EventFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "events/ByteReader.h"
#include "events/Crc32.h"
#include "events/DigitisationRoundTrip.h"
#include "events/Digitiser.h"
#include "events/MdfReader.h"
#include "events/VelopixJson.h"

namespace velobench {

namespace {
constexpr std::uint32_t kRecordMagic = 0x56455645;  // "EVEV"
// Version 3 adds a reserved word and a CRC-32 of the header's first 36 bytes to the 32 of
// versions 1 and 2, so that a flipped bit in the flags or the index offset is found.
constexpr std::size_t kFileHeaderSize = 40;
constexpr std::size_t kOldFileHeaderSize = 32;
constexpr std::uint32_t kRecordTruthFlag = 1u;
constexpr std::uint32_t kRecordSpTimesFlag = 2u;  // version 4: an SP time per bank word follows the words
constexpr std::size_t kRecordHeaderSize = 24;
constexpr std::size_t kIndexEntrySize = 24;
constexpr std::uint32_t kSensorOffsetsMagic = 0x46464f53;  // "SOFF"
constexpr std::size_t kSensorOffsetsTerms = std::size_t(kNumSensors) * 9;
constexpr std::size_t kSensorOffsetsSize = 8 + 8 * kSensorOffsetsTerms;
constexpr std::uint32_t kFileHasSensorOffsets = 1u;

std::vector<std::uint8_t> sensorOffsetTermBytes(const SensorOffsetMap& map) {
  std::vector<std::uint8_t> out(8 * kSensorOffsetsTerms);
  std::size_t k = 0;
  for (const auto& sensor : map.terms)
    for (const auto& term : sensor)
      for (double v : term) std::memcpy(out.data() + 8 * k++, &v, 8);
  return out;
}

class ByteWriter {
public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : m_out(out) {}
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    m_out.insert(m_out.end(), p, p + sizeof(T));
  }
  template <typename T>
  void putArray(const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
    m_out.insert(m_out.end(), p, p + v.size() * sizeof(T));
  }
  void pad4() {
    while (m_out.size() % 4) m_out.push_back(0);
  }

private:
  std::vector<std::uint8_t>& m_out;
};
}  // namespace

std::vector<std::uint8_t> encodeEventPayload(const Event& ev) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.put<std::uint64_t>(ev.number);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(ev.banks.words.size()));
  for (auto o : ev.banks.offset) w.put<std::uint32_t>(o);
  for (auto v : ev.banks.version) w.put<std::uint8_t>(v);
  w.pad4();
  w.putArray(ev.banks.words);
  if (ev.banks.hasTimes()) w.putArray(ev.banks.spTime);
  if (ev.hasTruth) {
    const auto& c = ev.truth.clusters;
    w.put<std::uint32_t>(static_cast<std::uint32_t>(c.size()));
    for (auto v : c.modulePrefix) w.put<std::uint32_t>(v);
    w.putArray(c.x);
    w.putArray(c.y);
    w.putArray(c.z);
    w.put<std::uint32_t>(c.t.empty() ? 0u : 1u);
    if (!c.t.empty()) w.putArray(c.t);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(ev.truth.particles.size()));
    for (const auto& p : ev.truth.particles) {
      w.put<std::int64_t>(p.key);
      w.put<std::int32_t>(p.pid);
      for (float f : {p.p, p.pt, p.eta, p.phi, p.charge}) w.put<float>(f);
      w.put<std::uint32_t>(p.flags);
      w.put<std::uint32_t>(static_cast<std::uint32_t>(p.clusters.size()));
      w.putArray(p.clusters);
    }
    w.put<std::uint32_t>(static_cast<std::uint32_t>(ev.truth.pixelLinks.size()));
    for (const auto& l : ev.truth.pixelLinks) {
      w.put<std::uint32_t>(l.channel);
      w.put<std::uint32_t>(l.mcCluster);
    }
  }
  return out;
}

namespace {
// The inverse of encodeEventPayload; `base` is the payload's offset in the file, for errors.
Event decodeEventPayload(std::span<const std::uint8_t> payload, const std::string& name, bool hasTruth, bool hasSpTimes, std::size_t base) {
  ByteReader in(payload, name, base);
  Event ev;
  ev.number = in.read<std::uint64_t>("event number");
  const auto nWords = in.read<std::uint32_t>("bank word count");
  for (auto& o : ev.banks.offset) o = in.read<std::uint32_t>("bank offsets");
  for (auto& v : ev.banks.version) v = in.read<std::uint8_t>("bank versions");
  in.skip((4 - (in.offset() % 4)) % 4, "padding");
  in.readArray(ev.banks.words, nWords, "bank words");
  for (int s = 0; s < kNumSensors; ++s)
    if (ev.banks.offset[s] > ev.banks.offset[s + 1]) in.fail("bank offsets are not increasing");
  if (ev.banks.offset[0] != 0 || ev.banks.offset[kNumSensors] != nWords) in.fail("bank offsets do not cover the bank words");
  if (hasSpTimes) {
    in.readArray(ev.banks.spTime, nWords, "SP times");
    // A bank's count word has no time (NaN); each SP word has a finite one.
    for (int s = 0; s < kNumSensors; ++s)
      for (auto k = ev.banks.offset[s]; k < ev.banks.offset[s + 1]; ++k)
        if ((k == ev.banks.offset[s]) != std::isnan(ev.banks.spTime[k]) || std::isinf(ev.banks.spTime[k]))
          in.fail("SP time of bank word " + std::to_string(k) + (k == ev.banks.offset[s] ? " (a count word) is not NaN" : " is not finite"));
  }
  ev.hasTruth = hasTruth;
  if (hasTruth) {
    auto& c = ev.truth.clusters;
    const auto n = in.read<std::uint32_t>("cluster count");
    for (auto& v : c.modulePrefix) v = in.read<std::uint32_t>("module prefix");
    for (int m = 0; m < kNumModules; ++m)
      if (c.modulePrefix[m] > c.modulePrefix[m + 1]) in.fail("module prefix sum is decreasing");
    if (c.modulePrefix[0] != 0 || c.modulePrefix[kNumModules] != n) in.fail("module prefix sum does not cover the clusters");
    in.readArray(c.x, n, "cluster x");
    in.readArray(c.y, n, "cluster y");
    in.readArray(c.z, n, "cluster z");
    if (in.read<std::uint32_t>("time flag")) in.readArray(c.t, n, "cluster t");
    for (const auto* column : {&c.x, &c.y, &c.z, &c.t})
      for (float v : *column)
        if (!std::isfinite(v)) in.fail("a cluster coordinate is not finite");
    const auto nParticles = in.read<std::uint32_t>("particle count");
    if (nParticles > in.remaining() / 40) in.fail("particle count " + std::to_string(nParticles) + " larger than the record");
    ev.truth.particles.resize(nParticles);
    for (auto& p : ev.truth.particles) {
      p.key = in.read<std::int64_t>("particle key");
      p.pid = in.read<std::int32_t>("particle pid");
      for (float* f : {&p.p, &p.pt, &p.eta, &p.phi, &p.charge}) {
        *f = in.read<float>("particle kinematics");
        if (!std::isfinite(*f)) in.fail("particle kinematics not finite");
      }
      if (p.pid == std::numeric_limits<std::int32_t>::min()) in.fail("particle pid -2^31 is not a PDG code");
      p.flags = in.read<std::uint32_t>("particle flags");
      const auto h = in.read<std::uint32_t>("particle cluster count");
      in.readArray(p.clusters, h, "particle clusters");
      for (auto k : p.clusters)
        if (k >= n) in.fail("particle cluster index out of range");
    }
    const auto nLinks = in.read<std::uint32_t>("pixel link count");
    if (nLinks > in.remaining() / 8) in.fail("pixel link count larger than the record");
    ev.truth.pixelLinks.resize(nLinks);
    for (std::size_t k = 0; k < nLinks; ++k) {
      auto& l = ev.truth.pixelLinks[k];
      l.channel = in.read<std::uint32_t>("pixel link");
      l.mcCluster = in.read<std::uint32_t>("pixel link");
      if (l.mcCluster >= n) in.fail("pixel link to a cluster out of range");
      // The digitiser writes one link per pixel, by channel; the truth matching relies on it.
      if (k > 0 && l.channel <= ev.truth.pixelLinks[k - 1].channel) in.fail("pixel links are not sorted by channel (link " + std::to_string(k) + ")");
    }
  }
  if (!in.atEnd()) in.fail("trailing bytes after the event payload");
  return ev;
}
}  // namespace

void EventFileWriter::add(const Event& ev) {
  if (m_bytes.empty()) m_bytes.assign(kFileHeaderSize, 0);
  const auto payload = encodeEventPayload(ev);
  EventIndexEntry e{m_bytes.size(), payload.size(), crc32(payload),
                    (ev.hasTruth ? kRecordTruthFlag : 0u) | (ev.banks.hasTimes() ? kRecordSpTimesFlag : 0u)};
  ByteWriter w(m_bytes);
  w.put<std::uint32_t>(kRecordMagic);
  w.put<std::uint32_t>(e.flags);
  w.put<std::uint64_t>(e.size);
  w.put<std::uint32_t>(e.crc32);
  w.put<std::uint32_t>(0);
  m_bytes.insert(m_bytes.end(), payload.begin(), payload.end());
  m_index.push_back(e);
}

void EventFileWriter::finish() {
  if (m_bytes.empty()) m_bytes.assign(kFileHeaderSize, 0);
  if (m_sensorOffsets) {
    const auto terms = sensorOffsetTermBytes(*m_sensorOffsets);
    ByteWriter w(m_bytes);
    w.put<std::uint32_t>(kSensorOffsetsMagic);
    w.put<std::uint32_t>(crc32(terms));
    m_bytes.insert(m_bytes.end(), terms.begin(), terms.end());
  }
  const std::uint64_t indexOffset = m_bytes.size();
  std::vector<std::uint8_t> index;
  ByteWriter iw(index);
  for (const auto& e : m_index) {
    iw.put(e.offset);
    iw.put(e.size);
    iw.put(e.crc32);
    iw.put(e.flags);
  }
  const std::uint32_t indexCrc = crc32(index);
  m_bytes.insert(m_bytes.end(), index.begin(), index.end());
  ByteWriter(m_bytes).put(indexCrc);
  std::memcpy(m_bytes.data(), kEventFileMagic, 8);
  const std::uint32_t version = kEventFileVersion, flags = m_sensorOffsets ? kFileHasSensorOffsets : 0u;
  const std::uint64_t count = m_index.size();
  std::memcpy(m_bytes.data() + 8, &version, 4);
  std::memcpy(m_bytes.data() + 12, &flags, 4);
  std::memcpy(m_bytes.data() + 16, &count, 8);
  std::memcpy(m_bytes.data() + 24, &indexOffset, 8);
  std::memset(m_bytes.data() + 32, 0, 4);  // reserved
  const std::uint32_t headerCrc = crc32(std::span(m_bytes).first(36));
  std::memcpy(m_bytes.data() + 36, &headerCrc, 4);
  writeFileAtomically(m_path, m_bytes);
}

EventFileReader::EventFileReader(std::string path) : m_path(std::move(path)), m_in(m_path, std::ios::binary) {
  if (!m_in) throwInputError(m_path, "cannot open file");
  m_in.seekg(0, std::ios::end);
  m_fileSize = static_cast<std::uint64_t>(m_in.tellg());
  std::vector<std::uint8_t> header(std::min<std::uint64_t>(kFileHeaderSize, m_fileSize));
  m_in.seekg(0);
  m_in.read(reinterpret_cast<char*>(header.data()), static_cast<std::streamsize>(header.size()));
  ByteReader h(header, m_path);
  if (m_fileSize < kOldFileHeaderSize)
    throwInputError(m_path, "truncated: " + std::to_string(m_fileSize) + " bytes is smaller than the 32-byte .vpev header");
  if (std::memcmp(header.data(), kEventFileMagic, 8) != 0) throwInputError(m_path, "bad magic: not a .vpev event file");
  h.skip(8, "magic");
  const auto version = h.read<std::uint32_t>("version");
  if (version < 1 || version > kEventFileVersion)
    throwInputError(m_path, "unsupported .vpev version " + std::to_string(version) + " (this velobench reads 1 to " +
                                std::to_string(kEventFileVersion) + ")");
  m_version = version;
  m_headerSize = version >= 3 ? kFileHeaderSize : kOldFileHeaderSize;
  if (m_fileSize < m_headerSize)
    throwInputError(m_path, "truncated: " + std::to_string(m_fileSize) + " bytes is smaller than the " + std::to_string(m_headerSize) +
                                "-byte header of .vpev version " + std::to_string(version));
  if (version >= 3) {
    std::uint32_t reserved, stored;
    std::memcpy(&reserved, header.data() + 32, 4);
    std::memcpy(&stored, header.data() + 36, 4);
    if (stored != crc32(std::span(header).first(36))) throwInputError(m_path, "header checksum mismatch (corrupted header) at byte offset 0");
    if (reserved != 0) throwInputError(m_path, "reserved header word is " + std::to_string(reserved) + ", not 0, at byte offset 32");
  }
  const auto fileFlags = h.read<std::uint32_t>("flags");
  if (version == 1 ? fileFlags != 0 : (fileFlags & ~kFileHasSensorOffsets) != 0)
    throwInputError(m_path, "unknown header flags " + std::to_string(fileFlags) + " for .vpev version " + std::to_string(version));
  const auto count = h.read<std::uint64_t>("event count");
  const auto indexOffset = h.read<std::uint64_t>("index offset");
  // Events end where the sensor offsets begin, when there are any, else at the index.
  const std::uint64_t offsetsSize = (fileFlags & kFileHasSensorOffsets) ? kSensorOffsetsSize : 0;
  if (indexOffset < m_headerSize + offsetsSize || indexOffset > m_fileSize || count > (m_fileSize - indexOffset) / kIndexEntrySize ||
      m_fileSize - indexOffset != count * kIndexEntrySize + 4)
    throwInputError(m_path, "truncated or corrupted: the index of " + std::to_string(count) + " events at byte offset " +
                                std::to_string(indexOffset) + " does not fit a file of " + std::to_string(m_fileSize) + " bytes");
  const std::uint64_t eventsEnd = indexOffset - offsetsSize;
  if (offsetsSize) {
    std::vector<std::uint8_t> block(offsetsSize);
    m_in.seekg(static_cast<std::streamoff>(eventsEnd));
    m_in.read(reinterpret_cast<char*>(block.data()), static_cast<std::streamsize>(block.size()));
    ByteReader b(block, m_path, eventsEnd);
    if (b.read<std::uint32_t>("sensor offsets magic") != kSensorOffsetsMagic) b.fail("bad sensor offsets magic");
    const auto storedCrc = b.read<std::uint32_t>("sensor offsets checksum");
    if (storedCrc != crc32(std::span(block).subspan(8)))
      throwInputError(m_path, "sensor offsets checksum mismatch at byte offset " + std::to_string(eventsEnd));
    SensorOffsetMap map;
    for (auto& sensor : map.terms)
      for (auto& term : sensor)
        for (double& v : term) {
          v = b.read<double>("sensor offsets");
          if (!std::isfinite(v) || std::abs(v) > 1e3)
            throwInputError(m_path, "sensor offset out of range (" + std::to_string(v) + " um) at byte offset " + std::to_string(eventsEnd));
        }
    m_sensorOffsets = map;
  }
  std::vector<std::uint8_t> index(m_fileSize - indexOffset);
  m_in.seekg(static_cast<std::streamoff>(indexOffset));
  m_in.read(reinterpret_cast<char*>(index.data()), static_cast<std::streamsize>(index.size()));
  ByteReader in(index, m_path, indexOffset);
  m_index.resize(count);
  std::uint64_t expectedOffset = m_headerSize;  // records follow the header and each other
  for (auto& e : m_index) {
    e.offset = in.read<std::uint64_t>("index");
    e.size = in.read<std::uint64_t>("index");
    e.crc32 = in.read<std::uint32_t>("index");
    e.flags = in.read<std::uint32_t>("index");
    if (e.offset < m_headerSize || e.offset > eventsEnd || eventsEnd - e.offset < kRecordHeaderSize ||
        e.size > eventsEnd - e.offset - kRecordHeaderSize)
      throwInputError(m_path, "corrupted index entry for event " + std::to_string(&e - m_index.data()));
    if (e.flags & ~(m_version >= 4 ? kRecordTruthFlag | kRecordSpTimesFlag : kRecordTruthFlag))
      throwInputError(m_path, "unknown record flags " + std::to_string(e.flags) + " in the index entry of event " + std::to_string(&e - m_index.data()));
    if (e.offset != expectedOffset)
      throwInputError(m_path, "index entry for event " + std::to_string(&e - m_index.data()) + " points to byte offset " + std::to_string(e.offset) +
                                  ", where the records give " + std::to_string(expectedOffset));
    expectedOffset = e.offset + kRecordHeaderSize + e.size;
  }
  if (expectedOffset != eventsEnd)
    throwInputError(m_path, "the records end at byte offset " + std::to_string(expectedOffset) + ", not where the " +
                                (offsetsSize ? "sensor offsets begin" : "index begins") + " (" + std::to_string(eventsEnd) + ")");
  const auto storedCrc = in.read<std::uint32_t>("index checksum");
  if (storedCrc != crc32(std::span(index).first(count * kIndexEntrySize)))
    throwInputError(m_path, "index checksum mismatch at byte offset " + std::to_string(indexOffset));
}

Event EventFileReader::read(std::size_t i) {
  const auto& e = m_index.at(i);
  const std::string name = m_path + ": event " + std::to_string(i);
  std::vector<std::uint8_t> record(kRecordHeaderSize + e.size);
  m_in.clear();
  m_in.seekg(static_cast<std::streamoff>(e.offset));
  if (!m_in.read(reinterpret_cast<char*>(record.data()), static_cast<std::streamsize>(record.size())))
    throwInputError(name, "truncated record at byte offset " + std::to_string(e.offset));
  ByteReader h(record, name, e.offset);
  if (h.read<std::uint32_t>("record magic") != kRecordMagic) h.fail("bad event record magic");
  const auto flags = h.read<std::uint32_t>("record flags");
  const auto size = h.read<std::uint64_t>("record size");
  const auto crc = h.read<std::uint32_t>("record checksum");
  if (flags != e.flags || size != e.size || crc != e.crc32) h.fail("event record header disagrees with the index");
  if (const auto reserved = h.read<std::uint32_t>("record reserved word"); reserved != 0)
    h.fail("reserved record word is " + std::to_string(reserved) + ", not 0");
  const auto payload = std::span(record).subspan(kRecordHeaderSize);
  if (crc32(payload) != e.crc32)
    throwInputError(name, "checksum mismatch (corrupted payload) at byte offset " + std::to_string(e.offset + kRecordHeaderSize));
  return decodeEventPayload(payload, name, (flags & kRecordTruthFlag) != 0, (flags & kRecordSpTimesFlag) != 0, e.offset + kRecordHeaderSize);
}

std::vector<Event> EventFileReader::readAll() {
  std::vector<Event> out;
  out.reserve(m_index.size());
  for (std::size_t i = 0; i < m_index.size(); ++i) out.push_back(read(i));
  return out;
}

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// velo_event_12.json sorts after velo_event_2.json by number, not by name.
std::vector<std::string> jsonFilesIn(const std::string& folder) {
  std::vector<std::pair<long, std::string>> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const auto p = entry.path().string();
    if (!endsWith(p, ".json")) continue;
    const auto stem = entry.path().stem().string();
    const auto pos = stem.find_last_not_of("0123456789");
    const long number = (pos + 1 < stem.size()) ? std::stol(stem.substr(pos + 1)) : -1;
    files.emplace_back(number, p);
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> out;
  for (auto& f : files) out.push_back(f.second);
  return out;
}
}  // namespace

std::vector<Event> importVelopixEvents(const std::vector<std::string>& inputs, const std::string& geometryPath,
                                       std::size_t maxEvents, SensorOffsetMap& offsets, std::string* note) {
  std::vector<Event> events;
  std::vector<std::string> sourceFile;
  const auto geometry = VeloGeometry::load(geometryPath);
  const Digitiser nominal(geometry);
  for (const auto& path : inputs) {
    const auto files = std::filesystem::is_directory(path) ? jsonFilesIn(path) : std::vector<std::string>{path};
    if (files.empty()) throwInputError(path, "no .json event files in this folder");
    for (const auto& f : files) {
      if (maxEvents && events.size() >= maxEvents) break;
      Event ev = importVelopixJson(f);
      ev.number = events.size();
      nominal.digitise(ev);
      events.push_back(std::move(ev));
      sourceFile.push_back(f);
    }
  }
  // Second pass on the grid the positions were made on (DigitisationRoundTrip.h).
  DigitisationRoundTrip check;
  for (const auto& ev : events) check.addEvent(ev, geometry);
  offsets = check.fitInputGridOffset();
  const VeloGeometry moved = geometry.withSensorOffsets(offsets);
  const Digitiser digitiser(moved);
  DigitiserStats stats;
  std::size_t eventsWithOutside = 0;
  std::string first;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::size_t before = stats.outsideSensors;
    digitiser.digitise(events[i], &stats);
    if (stats.outsideSensors == before) continue;
    if (eventsWithOutside++ == 0) {
      const auto& c = events[i].truth.clusters;
      const auto k = static_cast<std::size_t>(stats.firstOutside);
      char where[160];
      std::snprintf(where, sizeof where, "cluster %zu of module %d at (%.3f, %.3f, %.3f) mm", k, c.moduleOf(k), c.x[k], c.y[k], c.z[k]);
      first = sourceFile[i] + ", " + where;
    }
  }
  if (note && stats.outsideSensors > 0)
    *note = std::to_string(stats.outsideSensors) + " of " + std::to_string(stats.clusters) + " MC clusters (in " + std::to_string(eventsWithOutside) +
            " events) lie outside every sensor of their module and have no pixels, so --hits raw cannot find them; the first: " + first;
  return events;
}

std::vector<Event> loadEvents(const std::string& path, const std::string& geometryPath, std::size_t maxEvents,
                              SensorOffsetMap* offsets, std::string* note) {
  SensorOffsetMap found;
  std::vector<Event> events;
  auto full = [&] { return maxEvents && events.size() >= maxEvents; };
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throwInputError(path, "no such file or folder");
  if (fs::is_directory(status) && (endsWith(path, ".vpev") || endsWith(path, ".mdf")))
    throwInputError(path, "is a folder, not a " + fs::path(path).extension().string() + " file");
  if (!fs::is_directory(status) && !fs::is_regular_file(status)) throwInputError(path, "is not a regular file (a FIFO or a device?)");
  if (std::filesystem::is_directory(path) || endsWith(path, ".json")) {
    events = importVelopixEvents({path}, geometryPath, maxEvents, found, note);
  } else if (endsWith(path, ".mdf")) {
    MdfReader mdf(path);
    std::size_t withVp = 0;
    for (std::size_t i = 0; i < mdf.eventCount(); ++i)
      for (const auto& b : mdf.summary(i).banks)
        if (b.type == kVpBankType) {
          ++withVp;
          break;
        }
    if (mdf.eventCount() > 0 && withVp == 0) throwInputError(path, "none of its " + std::to_string(mdf.eventCount()) + " events has a VELO (type 63) raw bank");
    for (std::size_t i = 0; i < mdf.eventCount() && !full(); ++i) events.push_back(mdf.vpEvent(i));
  } else {
    EventFileReader reader(path);
    found = reader.sensorOffsets();
    for (std::size_t i = 0; i < reader.eventCount() && !full(); ++i) events.push_back(reader.read(i));
  }
  if (offsets) *offsets = found;
  return events;
}

}  // namespace velobench
