#include "events/ByteReader.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace velobench {

std::vector<std::uint8_t> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInputError(path, "cannot open file");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throwInputError(path, "cannot determine file size");
  in.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throwInputError(path, "read failed");
  return bytes;
}

namespace {

int g_dataFd = 1;  // where "-" goes

void writeFd(int fd, const std::string& name, std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throwInputError(name, std::string("write failed: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

// What a path is written as: "-", a file written directly, or a regular file (the symlink's
// target when it is one) to replace through a temporary name.
struct OutputTarget {
  enum class Kind { Stdout, Direct, Replace } kind;
  std::string path;  // the file to write or replace
};

OutputTarget outputTarget(const std::string& path) {
  namespace fs = std::filesystem;
  if (path == "-") return {OutputTarget::Kind::Stdout, path};
  std::error_code ec;
  std::string target = path;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    target = fs::weakly_canonical(path, ec).string();
    if (ec) throwInputError(path, "cannot resolve the symbolic link: " + ec.message());
  }
  const auto st = fs::status(target, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
    if (fs::is_directory(st)) throwInputError(path, "is a folder, not a file to write");
    return {OutputTarget::Kind::Direct, target};
  }
  return {OutputTarget::Kind::Replace, target};
}

std::string stage(const OutputTarget& t, const std::string& name, std::span<const std::uint8_t> bytes) {
  const std::string tmp = t.path + ".tmp." + std::to_string(::getpid());
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throwInputError(name, "cannot create temporary file " + tmp);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) {
    out.close();
    std::remove(tmp.c_str());
    throwInputError(name, "write failed");
  }
  return tmp;
}

void writeDirect(const OutputTarget& t, const std::string& name, std::span<const std::uint8_t> bytes) {
  if (t.kind == OutputTarget::Kind::Stdout) {
    std::fflush(stdout);
    writeFd(g_dataFd, "standard output", bytes);
    return;
  }
  const int fd = ::open(t.path.c_str(), O_WRONLY);
  if (fd < 0) throwInputError(name, std::string("cannot open for writing: ") + std::strerror(errno));
  try {
    writeFd(fd, name, bytes);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

}  // namespace

void reserveStdoutForData() {
  if (g_dataFd != 1) return;
  std::fflush(stdout);
  g_dataFd = ::dup(1);
  ::dup2(2, 1);
}

void writeFilesAtomically(const std::vector<PendingOutput>& outputs) {
  std::vector<OutputTarget> targets;
  for (const auto& o : outputs) targets.push_back(outputTarget(o.path));
  std::vector<std::string> staged(outputs.size());
  try {
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (targets[i].kind == OutputTarget::Kind::Replace) staged[i] = stage(targets[i], outputs[i].path, outputs[i].bytes);
  } catch (...) {
    for (const auto& tmp : staged)
      if (!tmp.empty()) std::remove(tmp.c_str());
    throw;
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (targets[i].kind != OutputTarget::Kind::Replace) {
      writeDirect(targets[i], outputs[i].path, outputs[i].bytes);
      continue;
    }
    std::error_code ec;
    std::filesystem::rename(staged[i], targets[i].path, ec);
    if (ec) {
      for (std::size_t k = i; k < outputs.size(); ++k)
        if (!staged[k].empty()) std::remove(staged[k].c_str());
      throwInputError(outputs[i].path, "cannot rename temporary file: " + ec.message());
    }
  }
}

void checkOutputsWritable(const std::vector<PlannedOutput>& outputs) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> seen;  // (target, option)
  for (const auto& o : outputs) {
    if (o.path.empty()) continue;
    const OutputTarget t = outputTarget(o.path);
    if (t.kind == OutputTarget::Kind::Stdout) continue;
    std::error_code ec;
    const std::string canonical = fs::weakly_canonical(t.path, ec).string();
    const std::string& file = ec ? t.path : canonical;
    for (const auto& [target, option] : seen)
      if (target == file) throwInputError(o.path, o.option + " names the file " + option + " writes");
    seen.emplace_back(file, o.option);
    if (t.kind == OutputTarget::Kind::Direct) {
      if (::access(t.path.c_str(), W_OK) != 0) throwInputError(o.path, std::string("cannot be written: ") + std::strerror(errno));
      continue;
    }
    const fs::path parent = fs::path(t.path).parent_path().empty() ? fs::path(".") : fs::path(t.path).parent_path();
    if (!fs::is_directory(parent, ec)) throwInputError(o.path, "its folder " + parent.string() + " does not exist");
    if (::access(parent.c_str(), W_OK | X_OK) != 0) throwInputError(o.path, "its folder " + parent.string() + " cannot be written: " + std::strerror(errno));
  }
}

void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  writeFilesAtomically({{path, std::vector<std::uint8_t>(bytes.begin(), bytes.end())}});
}

}  // namespace velobench
