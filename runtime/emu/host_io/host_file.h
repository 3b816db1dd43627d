// The host files the emulator reads and writes. An input must be a regular file of a bounded
// size, checked before it is opened: a FIFO would block the run, a device such as /dev/zero
// never ends, a folder cannot be read. An output is opened before the run starts, so that an
// unusable path stops it at once with the option, the path and the system's reason.
#ifndef GAP8EMU_HOST_FILE_H
#define GAP8EMU_HOST_FILE_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace gap8emu {

// An open output file, closed when its owner goes.
struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<FILE, FileCloser>;

// True if path names a regular file (links followed) of at most max_bytes; the message
// names the path and what is wrong ("PATH: a FIFO, not a regular file").
bool check_input_file(const std::string& path, size_t max_bytes, std::string* err);

// Reads the regular file path whole, after check_input_file.
bool read_input_file(const std::string& path, size_t max_bytes, std::vector<uint8_t>* out,
                     std::string* err);

// Creates or truncates path for writing; option names the flag that gave it ("--trace") in
// the message, with the system's reason.
bool open_output_file(const std::string& path, const char* option, File* out, std::string* err);

}  // namespace gap8emu

#endif  // GAP8EMU_HOST_FILE_H
