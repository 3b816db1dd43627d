// A result file written whole or not at all: the bytes go to a hidden sibling
// (.NAME.XXXXXX in the same folder, removed on a signal, flow/interrupt.h) that replaces
// NAME on commit(). Opening first checks that the file can be written, before any work.
//
//   at::OutputFile f;
//   if (!f.open("table.inc", &err)) return 1;   // "table.inc: error: cannot write ..."
//   f.stream() << ...;
//   if (!f.commit(&err)) return 1;
//   // not committed: the sibling is removed and NAME is left as it was
#pragma once

#include <fstream>
#include <string>

#include "flow/interrupt.h"

namespace at {

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();
  bool open(const std::string& path, std::string* err);
  bool is_open() const { return !tmp_.empty(); }
  std::ofstream& stream() { return out_; }
  bool commit(std::string* err);

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  CleanupPath on_signal_;
};

}  // namespace at
