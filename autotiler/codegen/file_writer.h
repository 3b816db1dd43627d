// The one place generated files reach the disk.
#pragma once

#include <string>
#include <vector>

namespace at {

struct GeneratedFile {
  std::string name;  // relative to the output folder
  std::string text;
};

// Writes files into dir (created if missing), in order. A file whose bytes are already
// there is left alone (its time stamp too, so builds do not redo work); any other is written
// to a temporary name in dir and renamed over the old one, so a reader never sees half a
// file. A text file with the generated banner replaces only a file with the banner: a
// user's own file (or a folder, a link) in its place fails the whole call before anything
// is written.
bool write_files(const std::string& dir, const std::vector<GeneratedFile>& files, std::string* err);

}  // namespace at
