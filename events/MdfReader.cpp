#include "events/MdfReader.h"

#include <array>
#include <cstdio>

#include "events/ByteReader.h"

namespace velobench {

namespace {
constexpr std::uint16_t kBankMagic = 0xCBCB;
constexpr std::size_t kGenericHeaderSize = 20;
constexpr std::size_t kBankHeaderSize = 8;
}  // namespace

std::uint32_t mdfHash32(std::span<const std::uint8_t> bytes) {
  std::uint32_t h = 0;
  for (std::uint8_t b : bytes) {
    h += static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int8_t>(b)));  // LHCb hashes signed chars
    h += h << 10;
    h ^= h >> 6;
  }
  h += h << 3;
  h ^= h >> 11;
  h += h << 15;
  return h;
}

MdfReader::MdfReader(std::string path) : m_path(std::move(path)), m_bytes(readWholeFile(m_path)) { indexEvents(); }

MdfReader::MdfReader(std::string name, std::vector<std::uint8_t> bytes) : m_path(std::move(name)), m_bytes(std::move(bytes)) {
  indexEvents();
}

void MdfReader::indexEvents() {
  std::size_t pos = 0;
  const std::size_t n = m_bytes.size();
  while (pos < n) {
    const std::string where = "event " + std::to_string(m_events.size());
    const std::span<const std::uint8_t> all(m_bytes);
    ByteReader hdr(all.subspan(pos), m_path + ": " + where, pos);
    hdr.require(kGenericHeaderSize, "MDF event header");
    const auto size0 = hdr.read<std::uint32_t>("size");
    const auto size1 = hdr.read<std::uint32_t>("size");
    const auto size2 = hdr.read<std::uint32_t>("size");
    const auto checksum = hdr.read<std::uint32_t>("checksum");
    const auto compression = hdr.read<std::uint8_t>("compression");
    const auto headerByte = hdr.read<std::uint8_t>("header type");
    hdr.read<std::uint16_t>("spare");
    if (size0 != size1 || size0 != size2) hdr.fail("inconsistent MDF event sizes (not an MDF file?)");
    if (compression != 0) hdr.fail("compressed MDF events are not supported (compression byte " + std::to_string(compression) + ")");
    const std::size_t subHeader = std::size_t(headerByte & 0x0F) * 4;
    if (size0 < kGenericHeaderSize + subHeader) hdr.fail("MDF event size " + std::to_string(size0) + " smaller than its header");
    if (size0 > n - pos) hdr.fail("MDF event of " + std::to_string(size0) + " bytes runs past the end of the file");
    // LHCb writes a Hash32 of the event after its first four header words; 0 means none.
    if (checksum == 0) {
      ++m_withoutChecksum;
    } else if (const std::uint32_t found = mdfHash32(all.subspan(pos + 16, size0 - 16)); found != checksum) {
      char text[96];
      std::snprintf(text, sizeof text, "checksum mismatch (header 0x%08x, the event's bytes give 0x%08x)", checksum, found);
      throwInputError(m_path, where + " at byte offset " + std::to_string(pos) + ": " + text);
    }

    MdfEventSummary ev;
    ev.fileOffset = pos;
    ev.size = size0;
    ByteReader body(all.subspan(pos, size0), m_path + ": " + where, pos);
    body.skip(kGenericHeaderSize + subHeader, "MDF sub-header");
    while (!body.atEnd()) {
      if (body.remaining() < kBankHeaderSize) body.fail("raw bank header runs past the event");
      const std::size_t bankStart = body.fileOffset();
      const auto magic = body.read<std::uint16_t>("bank magic");
      if (magic != kBankMagic) {
        char text[64];
        std::snprintf(text, sizeof text, "bad raw bank magic word 0x%04x (0xcbcb expected)", magic);
        throwInputError(m_path, where + ": " + text + " at byte offset " + std::to_string(bankStart));
      }
      MdfBankHeader b;
      b.size = body.read<std::uint16_t>("bank size");
      b.type = body.read<std::uint8_t>("bank type");
      b.version = body.read<std::uint8_t>("bank version");
      b.sourceId = body.read<std::int16_t>("bank source id");
      b.payloadOffset = bankStart + kBankHeaderSize;
      if (b.size < kBankHeaderSize) body.fail("raw bank size " + std::to_string(b.size) + " smaller than its header");
      const std::size_t padded = (std::size_t(b.size) + 3) / 4 * 4;
      if (padded - kBankHeaderSize > body.remaining()) body.fail("raw bank of " + std::to_string(b.size) + " bytes runs past its event");
      body.skip(padded - kBankHeaderSize, "bank payload");
      ev.banks.push_back(b);
    }
    m_events.push_back(std::move(ev));
    pos += size0;
  }
}

Event MdfReader::vpEvent(std::size_t i) const {
  const auto& ev = m_events.at(i);
  const std::string where = m_path + ": event " + std::to_string(i);
  std::array<const MdfBankHeader*, kNumSensors> bySensor{};
  for (const auto& b : ev.banks) {
    if (b.type != kVpBankType) continue;
    if (b.sourceId < 0 || b.sourceId >= kNumSensors)
      throwInputError(where, "VP bank source id " + std::to_string(b.sourceId) + " out of range at byte offset " + std::to_string(b.payloadOffset - 8));
    if (bySensor[b.sourceId])
      throwInputError(where, "duplicate VP bank for sensor " + std::to_string(b.sourceId) + " at byte offset " + std::to_string(b.payloadOffset - 8));
    bySensor[b.sourceId] = &b;
  }
  Event out;
  out.number = i;
  auto& banks = out.banks;
  banks.clear();
  for (int s = 0; s < kNumSensors; ++s) {
    banks.offset[s] = static_cast<std::uint32_t>(banks.words.size());
    const MdfBankHeader* b = bySensor[s];
    if (!b) continue;
    banks.version[s] = b->version;
    const std::size_t payloadWords = (b->size - kBankHeaderSize) / 4;
    // Copied as is: a count that runs past the bank is the decoder's to detect and count.
    for (std::size_t k = 0; k < payloadWords; ++k) {
      std::uint32_t w;
      std::memcpy(&w, m_bytes.data() + b->payloadOffset + 4 * k, 4);
      banks.words.push_back(w);
    }
  }
  banks.offset[kNumSensors] = static_cast<std::uint32_t>(banks.words.size());
  return out;
}

}  // namespace velobench
