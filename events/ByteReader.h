#pragma once
// Bounds-checked little-endian reader over a byte buffer. Parsers read through it so
// that a truncated or corrupted file raises an InputError naming the byte offset,
// never a read past the end.
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "events/Error.h"

namespace velobench {

class ByteReader {
public:
  ByteReader(std::span<const std::uint8_t> bytes, std::string file, std::size_t baseOffset = 0)
      : m_bytes(bytes), m_file(std::move(file)), m_base(baseOffset) {}

  std::size_t offset() const { return m_pos; }
  std::size_t fileOffset() const { return m_base + m_pos; }
  std::size_t remaining() const { return m_bytes.size() - m_pos; }
  bool atEnd() const { return m_pos == m_bytes.size(); }

  template <typename T>
  T read(const char* what) {
    require(sizeof(T), what);
    T value;
    std::memcpy(&value, m_bytes.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
    return value;
  }

  template <typename T>
  void readArray(std::vector<T>& out, std::size_t count, const char* what) {
    if (count > remaining() / sizeof(T)) fail(std::string("truncated ") + what);
    out.resize(count);
    if (count) std::memcpy(out.data(), m_bytes.data() + m_pos, count * sizeof(T));
    m_pos += count * sizeof(T);
  }

  void skip(std::size_t n, const char* what) {
    require(n, what);
    m_pos += n;
  }

  void require(std::size_t n, const char* what) const {
    if (n > remaining()) fail(std::string("truncated ") + what);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throwInputError(m_file, what + " at byte offset " + std::to_string(fileOffset()));
  }

private:
  std::span<const std::uint8_t> m_bytes;
  std::string m_file;
  std::size_t m_base;
  std::size_t m_pos = 0;
};

std::vector<std::uint8_t> readWholeFile(const std::string& path);

// Writes `bytes` to `path`. A regular file (or a new one) is written through a temporary file in
// the same folder and a rename, so that a reader never sees it half-written; a symlink is
// followed and its target replaced that way (the link stays); "-" is standard output (see
// reserveStdoutForData) and anything else that exists and is not a regular file (a device, a
// FIFO) is written directly.
void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes);

// Several outputs, all or nothing: every regular file is staged under its temporary name
// first, and only when all are written are they renamed (and "-" and devices written).
struct PendingOutput {
  std::string path;
  std::vector<std::uint8_t> bytes;
};
void writeFilesAtomically(const std::vector<PendingOutput>& outputs);

// Before the work that fills them (a benchmark may run for an hour): each output, named by its
// option, must be writable as the functions above will write it (a regular file's folder exists
// and may be written, a device opens), and no two may be the same file. InputError otherwise,
// naming the file; empty paths are skipped.
struct PlannedOutput {
  std::string option;  // "--json"
  std::string path;
};
void checkOutputsWritable(const std::vector<PlannedOutput>& outputs);

// When an output is "-", the data must own standard output: this sends what the command prints
// for people (stdout) to stderr from now on, and keeps the original standard output for data.
void reserveStdoutForData();

}  // namespace velobench
