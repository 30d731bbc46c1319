#pragma once
// Content checksums that identify an input or a binary in a results file (FNV-1a 64, as hex):
// enough to tell that a resumed matrix runs the same file and the same build, not a
// cryptographic guarantee.
#include <string>

namespace velobench {

// A file's bytes, or for a folder every regular file's relative path and bytes in sorted order.
std::string checksumPath(const std::string& path);

}  // namespace velobench
