// The HiMax camera behind the GAP8 CPI interface (uDMA peripheral 9): 324x244 8-bit grey
// frames from a folder of PGM files, one per capture, written into L2 through the CPI's RX
// channel. Register semantics and timing are in docs/app.md ("Emulated devices"); the
// Machine methods that drive it are in camera.cc.
#ifndef GAP8EMU_CAMERA_H
#define GAP8EMU_CAMERA_H

#include <cstdint>
#include <string>
#include <vector>

#include "device.h"

namespace gap8emu {

// Offsets inside the uDMA (0x1A102000): peripheral id * 0x80 (GAP8's ids, as HyperBus = 3).
constexpr uint32_t kCamBase = 9 * 0x80;  // CPI: RX +0x00, custom registers +0x20
constexpr uint32_t kCamWidth = 324, kCamHeight = 244;

// The frame files of a folder in camera order: names ending in .pgm, sorted by the number
// before the extension (frame_2 before frame_10), then by name. Empty folder: an error.
bool list_camera_frames(const std::string& dir, std::vector<std::string>* paths, std::string* err);

struct CameraState {
  bool present = false;  // --frames given
  std::vector<std::string> frames;
  uint64_t period_ticks = 0;  // one frame period
  uint32_t regs[0x20] = {};   // the peripheral's words, +0x00 .. +0x7C
  uint64_t free_tick = 0;     // when the sensor has finished the last queued capture
  uint32_t next_frame = 0;    // index of the frame the next queued capture gets
  struct Capture {
    uint32_t frame, l2, size;
    uint32_t x0, y0, w, h;  // the window of the frame that is written
    uint64_t queued, start, done;
    uint32_t serial;
    bool cancelled;
  };
  std::vector<Capture> captures;  // queued or in flight, oldest first (at most 2)
  uint32_t serial = 0;
  uint64_t completed = 0;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CAMERA_H
