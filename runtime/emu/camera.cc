// The HiMax camera on the CPI uDMA channel. Registers (offsets in the peripheral, uDMA
// +0x480), after GAP8's CPI v1 layout:
//   +0x00 RX L2 address, +0x04 RX size (bytes), +0x08 RX config: write bit 4 queues a
//         capture, bit 5 drops what is queued; read bit 4 = a capture is queued or running,
//         bit 5 = a second one is queued
//   +0x20 GLOB: bit 31 enable (the sensor streams), bit 7 frame slice enable; the format,
//         shift and frame-drop fields are kept but only 8-bit grey (bypass) is modelled
//   +0x24 LL (x | y << 16) and +0x28 UR (x | y << 16): the slice window, corners included
//   +0x2C SIZE, +0x30 FILTER: kept, no effect (the row length is the sensor's 324)
// Timing: a capture takes one frame period from when it is queued with the sensor idle,
// or from the end of the capture before it; captures never overlap, no frame is dropped
// (each capture gets the next file). The pixels land in L2 when the capture completes.
#include "camera.h"

#include <dirent.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "host_file.h"
#include "pgm.h"
#include "region.h"

namespace gap8emu {
namespace {

constexpr uint32_t kRxAddr = 0x00, kRxSize = 0x04, kRxCfg = 0x08;
constexpr uint32_t kGlob = 0x20, kLl = 0x24, kUr = 0x28;
constexpr uint32_t kCfgEn = 1u << 4, kCfgClear = 1u << 5;
constexpr uint32_t kGlobEnable = 1u << 31, kGlobSlice = 1u << 7;
// Far above a 324x244 frame and its header: a bound on what a capture reads.
constexpr size_t kMaxFrameBytes = 1u << 24;

// The number before ".pgm" (-1 if none) for the camera order.
long frame_number(const std::string& name) {
  size_t end = name.size() - 4, b = end;
  while (b > 0 && std::isdigit(static_cast<unsigned char>(name[b - 1]))) --b;
  return b == end ? -1 : std::strtol(name.substr(b, end - b).c_str(), nullptr, 10);
}

}  // namespace

bool list_camera_frames(const std::string& dir, std::vector<std::string>* paths, std::string* err) {
  DIR* d = opendir(dir.c_str());
  if (!d) {
    *err = dir + ": cannot open the frames folder (--frames)";
    return false;
  }
  std::vector<std::string> names;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".pgm") == 0) names.push_back(n);
  }
  closedir(d);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    long na = frame_number(a), nb = frame_number(b);
    return na != nb ? na < nb : a < b;
  });
  if (names.empty()) {
    *err = dir + ": no .pgm frames in the folder (--frames)";
    return false;
  }
  paths->clear();
  for (const std::string& n : names) {
    paths->push_back(dir + "/" + n);
    if (!check_input_file(paths->back(), kMaxFrameBytes, err)) {
      *err += " (--frames)";
      return false;
    }
  }
  return true;
}

bool Camera::configure(std::string* err) {
  const EmuConfig& cfg = *env_.cfg;
  if (!(cfg.camera_fps > 0 && cfg.camera_fps <= 60.0)) {
    *err = "--camera-fps must be in (0, 60] (the HiMax sensor's range)";
    return false;
  }
  period_ticks_ =
      static_cast<uint64_t>(std::llround(double(env_.clocks.ticks_per_sec) / cfg.camera_fps));
  return true;
}

bool Camera::open(std::string* err) {
  const EmuConfig& cfg = *env_.cfg;
  if (!cfg.camera_frames_dir.empty()) {
    if (!list_camera_frames(cfg.camera_frames_dir, &frames_, err)) return false;
    present_ = true;
  }
  return true;
}

size_t Camera::live() const {
  size_t n = 0;
  for (const auto& k : captures_) n += !k.cancelled;
  return n;
}

Acc Camera::read(Access&, uint32_t, uint32_t off, uint32_t* val) {
  *val = regs_[(off & 0x7f) / 4];
  if (off == kRxCfg) {
    const size_t n = live();
    *val = (*val & ~(kCfgEn | kCfgClear)) | (n >= 1 ? kCfgEn : 0) | (n >= 2 ? kCfgClear : 0);
  }
  return Acc::kOk;
}

Acc Camera::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  regs_[(off & 0x7f) / 4] = val;
  if (off != kRxCfg) return Acc::kOk;
  if (val & kCfgClear) {
    for (auto& k : captures_) k.cancelled = true;
  }
  if (!(val & kCfgEn)) return Acc::kOk;
  return queue_capture(a);
}

Acc Camera::queue_capture(Access& a) {
  Core& c = a.core;
  Capture k{};
  k.l2 = regs_[kRxAddr / 4];
  k.size = regs_[kRxSize / 4];
  char what[160];
  std::snprintf(what, sizeof what, "camera capture (%u bytes to 0x%08x)", k.size, k.l2);
  if (!present_) {
    host_.fault(c, StopReason::kDeviceError,
                std::string(what) + ": no camera frames (run gap8-emu with --frames DIR)");
    return Acc::kFault;
  }
  const uint32_t glob = regs_[kGlob / 4];
  if (!(glob & kGlobEnable)) {
    host_.fault(c, StopReason::kDeviceError,
                std::string(what) + ": the camera interface is not enabled (GLOB bit 31)");
    return Acc::kFault;
  }
  k.x0 = 0, k.y0 = 0, k.w = kCamWidth, k.h = kCamHeight;
  if (glob & kGlobSlice) {
    const uint32_t ll = regs_[kLl / 4], ur = regs_[kUr / 4];
    const uint32_t x0 = ll & 0xffff, y0 = ll >> 16, x1 = ur & 0xffff, y1 = ur >> 16;
    if (x1 < x0 || y1 < y0 || x1 >= kCamWidth || y1 >= kCamHeight) {
      host_.fault(c, StopReason::kDeviceError,
                  std::string(what) + ": slice window outside the 324x244 frame or empty");
      return Acc::kFault;
    }
    k.x0 = x0, k.y0 = y0, k.w = x1 - x0 + 1, k.h = y1 - y0 + 1;
  }
  if (k.size != k.w * k.h) {
    host_.fault(c, StopReason::kDeviceError,
                std::string(what) + ": size must be the window's " + std::to_string(k.w * k.h) +
                    " bytes (" + std::to_string(k.w) + "x" + std::to_string(k.h) + ")");
    return Acc::kFault;
  }
  uint32_t o;
  Region* reg = host_.ext_memory(k.l2, &o);
  if (!reg || k.size > reg->size - o) {
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": outside L2/FC memory");
    return Acc::kFault;
  }
  if (live() >= 2) {
    host_.fault(c, StopReason::kDeviceError,
                std::string(what) +
                    ": the channel already holds two captures (poll bit 5 of the "
                    "config)");
    return Acc::kFault;
  }
  if (next_frame_ >= frames_.size()) {
    host_.fault(c, StopReason::kDeviceError,
                std::string(what) + ": no frame left (" + std::to_string(frames_.size()) +
                    " in the --frames folder)");
    return Acc::kFault;
  }
  const uint64_t now = a.start_tick();
  k.frame = next_frame_++;
  k.queued = now;
  k.start = std::max(now, free_tick_);
  k.done = k.start + period_ticks_;
  free_tick_ = k.done;
  k.serial = serial_++;
  captures_.push_back(k);
  host_.post(k.done, this, k.serial);
  return Acc::kOk;
}

void Camera::complete(uint32_t serial) {
  auto it = std::find_if(captures_.begin(), captures_.end(),
                         [&](const Capture& k) { return k.serial == serial; });
  if (it == captures_.end()) return;
  const Capture k = *it;
  captures_.erase(it);
  if (k.cancelled) return;
  const std::string& path = frames_[k.frame];
  std::vector<uint8_t> bytes;
  std::string err;
  PgmHeader ph;
  if (!read_input_file(path, kMaxFrameBytes, &bytes, &err) || !parse_pgm_header(bytes, &ph) ||
      ph.maxval < 1 || ph.maxval > 255 || ph.width != kCamWidth || ph.height != kCamHeight ||
      !(err = pgm_raster_problem(bytes, ph)).empty()) {
    host_.fault(host_.core(kFc), StopReason::kDeviceError,
                "camera: " + path + ": not a 324x244 8-bit binary PGM" +
                    (err.empty() ? "" : " (" + err + ")"));
    return;
  }
  uint32_t o;
  Region* reg = host_.ext_memory(k.l2, &o);
  if (!reg) return;
  for (uint32_t y = 0; y < k.h; ++y)
    std::memcpy(reg->mem.data() + o + size_t(y) * k.w,
                bytes.data() + ph.raster + size_t(k.y0 + y) * kCamWidth + k.x0, k.w);
  reg->invalidate(o, k.size);
  host_.raise_fc(kFcEvCamera, k.done);
  if (FILE* log = host_.device_log()) {
    const char* slash = std::strrchr(path.c_str(), '/');
    std::fprintf(log, "camera %u %s queued %llu start %llu done %llu\n", k.frame,
                 slash ? slash + 1 : path.c_str(),
                 static_cast<unsigned long long>(k.queued / env_.clocks.fc_period),
                 static_cast<unsigned long long>(k.start / env_.clocks.fc_period),
                 static_cast<unsigned long long>(k.done / env_.clocks.fc_period));
  }
  if (host_.tracing()) {
    char nm[64];
    std::snprintf(nm, sizeof nm, "camera frame %u", k.frame);
    host_.trace(22, nm, k.start, k.done, "");
  }
}

std::unique_ptr<Device> make_camera(const DeviceEnv& env) {
  return std::make_unique<Camera>(env);
}

}  // namespace gap8emu
