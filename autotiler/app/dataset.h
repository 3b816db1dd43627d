// Frame folders: the HiMax dataset layout (sub-folders, each with frame_N.pgm and a
// labels.txt of one 0/1 collision label per frame in frame order) and plain frame folders
// for streaming. Frames are ordered by N numerically (frame_2 before frame_10), sequences
// by name in natural order (test_2 before test_10), so runs are deterministic.
#pragma once

#include <string>
#include <vector>

namespace at::app {

struct Frame {
  std::string path;      // the file to read
  std::string name;      // as printed: "<sequence>/frame_N.pgm" or "frame_N.pgm"
  std::string sequence;  // the sub-folder's name; empty for a plain frame folder
  long index = 0;        // N of frame_N.pgm
  int label = -1;        // 0 or 1; -1: unlabelled
};

// Natural order: digit runs compare as numbers ("test_2" < "test_10").
bool natural_less(const std::string& a, const std::string& b);

// The frame_N.pgm files of dir (other files are ignored), in numeric order. An error when
// there is none.
bool list_frames(const std::string& dir, std::vector<Frame>* frames, std::string* err);

// A labelled dataset: dir itself when it holds labels.txt, else every sub-folder of dir
// that does (natural order). Each labels.txt must have exactly one 0 or 1 per frame.
bool load_dataset(const std::string& dir, std::vector<Frame>* frames, std::string* err);

}  // namespace at::app
