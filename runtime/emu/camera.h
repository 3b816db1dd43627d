// The HiMax camera behind the GAP8 CPI interface (uDMA peripheral 9): 324x244 8-bit grey
// frames from a folder of PGM files, one per capture, written into L2 through the CPI's RX
// channel. Register semantics and timing are in docs/app.md ("Emulated devices") and
// camera.cc.
#ifndef GAP8EMU_CAMERA_H
#define GAP8EMU_CAMERA_H

#include <cstdint>
#include <string>
#include <vector>

#include "device.h"

namespace gap8emu {

constexpr uint32_t kCamWidth = 324, kCamHeight = 244;

// The frame files of a folder in camera order: names ending in .pgm, sorted by the number
// before the extension (frame_2 before frame_10), then by name. Empty folder: an error.
bool list_camera_frames(const std::string& dir, std::vector<std::string>* paths, std::string* err);

class Camera : public Device {
 public:
  using Device::Device;
  // --camera-fps, then the --frames folder.
  bool configure(std::string* err) override;
  bool open(std::string* err) override;
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;
  void complete(uint32_t serial) override;

 private:
  Acc queue_capture(Access& a);
  size_t live() const;

  bool present_ = false;  // --frames given
  std::vector<std::string> frames_;
  uint64_t period_ticks_ = 0;  // one frame period
  uint32_t regs_[0x20] = {};   // the peripheral's words, +0x00 .. +0x7C
  uint64_t free_tick_ = 0;     // when the sensor has finished the last queued capture
  uint32_t next_frame_ = 0;    // index of the frame the next queued capture gets
  struct Capture {
    uint32_t frame, l2, size;
    uint32_t x0, y0, w, h;  // the window of the frame that is written
    uint64_t queued, start, done;
    uint32_t serial;
    bool cancelled;
  };
  std::vector<Capture> captures_;  // queued or in flight, oldest first (at most 2)
  uint32_t serial_ = 0;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CAMERA_H
