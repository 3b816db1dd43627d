// Reading a file a user named (graph, weights, input tensor or frame, labels): only regular
// files, and never more bytes than the caller expects, so a directory, a FIFO, /dev/zero or a
// link to /dev/urandom is an error at once instead of a hang or an allocation failure.
#pragma once

#include <cstdint>
#include <string>

namespace at {

// Reads path whole when it is a regular file of at most max_bytes. On failure *why says
// which: "no such file", "not a regular file (a directory)", "N bytes, more than the M
// expected", "cannot read it". *file_size (when given) is the file's size once it is known to
// be a regular file, -1 before, so a caller can word its own size message.
bool read_input_file(const std::string& path, int64_t max_bytes, std::string* bytes,
                     std::string* why, int64_t* file_size = nullptr);

}  // namespace at
