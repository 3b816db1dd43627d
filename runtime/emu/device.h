// What a device on the bus is and what it may ask of the machine. A device answers reads
// and writes of its register blocks (offsets inside the row of the address table that
// mapped the access), and meets the cores and the rest of the machine only through Host:
// fault or stop a core, put it to sleep or wake it, post a completion in simulated time,
// raise events in the event unit, reach memory for its transfers, write the trace.
#ifndef GAP8EMU_DEVICE_H
#define GAP8EMU_DEVICE_H

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "core.h"
#include "emulator.h"
#include "host_file.h"

namespace gap8emu {

struct Platform;
struct Region;

// Result of an access. kNoReg: nothing answers at this offset (the bus reports the access
// as outside any memory or device).
enum class Acc : uint8_t { kOk, kFault, kSleep, kNoReg };

// One access of a core, *cyc cycles into its current instruction (the interconnect's
// latency already counted).
struct Access {
  Core& core;
  uint64_t* cyc;
  uint32_t latency_stall = 0;  // of those cycles, the window latency of this access
  // The tick of the access's last cycle so far, and of the instruction's start.
  uint64_t tick() const { return (core.cycle + *cyc - 1) * core.period; }
  uint64_t start_tick() const { return core.cycle * core.period; }
  void stall(uint64_t n, int cause) {
    *cyc += n;
    core.stall[cause] += n;
  }
};

// Simulated time: ticks are the common unit of both clock domains.
struct Clocks {
  uint64_t ticks_per_sec = 1, fc_period = 1, cl_period = 1;
};

class Device;

// What wakes the FC from `wfi`: a completion of a SoC device or a software event (the
// cluster telling the FC that a call is done). One bit each; `wfi` wakes on any of them.
enum FcEvent : uint32_t {
  kFcEvSoftware = 1u << 0,  // SOC_EU software event (soc_eu.h)
  kFcEvUdmaRx = 1u << 1,    // HyperBus RX (L3 -> L2) done
  kFcEvUdmaTx = 1u << 2,    // HyperBus TX done
  kFcEvCamera = 1u << 3,    // camera capture done
  kFcEvSpi = 1u << 4,       // SPI send done
  kFcEvTimer = 1u << 5,     // timer compare
};

class Host {
 public:
  virtual ~Host() = default;
  virtual void fault(Core& c, StopReason r, const std::string& why) = 0;
  virtual void exit(Core& c, int status) = 0;
  virtual bool stopped() const = 0;
  virtual Core& core(int i) = 0;
  virtual void sleep(Core& c, Wait w, int cause, uint32_t arg, uint64_t cyc) = 0;
  virtual void wake(Core& c, uint64_t tick, uint32_t value) = 0;
  virtual void start_core(int i, uint32_t boot, uint64_t tick) = 0;
  // d->complete(tag) runs when simulated time reaches tick.
  virtual void post(uint64_t tick, Device* d, uint32_t tag) = 0;
  // Buffers event bits for the cluster cores of core_mask (event unit).
  virtual void raise(uint32_t core_mask, uint32_t bits, uint64_t tick) = 0;
  // Buffers FC event bits (FcEvent); an FC asleep in `wfi` wakes.
  virtual void raise_fc(uint32_t bits, uint64_t tick) = 0;
  // L1 TCDM, and the memory outside the cluster (L2, FC TCDM) at addr.
  virtual Region* tcdm() = 0;
  virtual Region* ext_memory(uint32_t addr, uint32_t* off) = 0;
  virtual bool peek(uint32_t addr, void* out, size_t size) const = 0;
  virtual std::string core_name(int i) const = 0;
  // Trace timeline (null when not tracing) and the --device-log file (null when absent).
  virtual bool tracing() const = 0;
  virtual void trace(int tid, const char* name, uint64_t t0, uint64_t t1,
                     const std::string& args) = 0;
  virtual FILE* device_log() = 0;
};

// What a device is built from.
struct DeviceEnv {
  Host* host;
  const EmuConfig* cfg;
  const Platform* plat;
  const Timing* tm;
  Clocks clocks;
};

class Device {
 public:
  explicit Device(const DeviceEnv& env) : env_(env), host_(*env.host) {}
  virtual ~Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  // Checks the options (first step: a bad value is a usage error), then reads the input
  // files and images and opens the output files (second: host_file.h).
  virtual bool configure(std::string* err) { return (void)err, true; }
  virtual bool open(std::string* err) { return (void)err, true; }
  // A 32-bit aligned access at off in the block `view` of the device.
  virtual Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) {
    return (void)a, (void)view, (void)off, (void)val, Acc::kNoReg;
  }
  virtual Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) {
    return (void)a, (void)view, (void)off, (void)val, Acc::kNoReg;
  }
  // A completion posted with Host::post.
  virtual void complete(uint32_t tag) { (void)tag; }
  // The device's figures in the run's statistics.
  virtual void add_stats(RunStats* s) const { (void)s; }

 protected:
  DeviceEnv env_;
  Host& host_;
};

using DeviceFactory = std::unique_ptr<Device> (*)(const DeviceEnv&);

// The factories the address table names.
#define GAP8_DEVICE(id, factory) std::unique_ptr<Device> factory(const DeviceEnv& env);
#include "address_map.def"
#undef GAP8_DEVICE

}  // namespace gap8emu

#endif  // GAP8EMU_DEVICE_H
