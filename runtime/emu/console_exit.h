// The console and the SoC control block. View 0, the console: one character per write,
// one line buffer per stream (stream = offset >> 3: cluster << 4 | core), lines collected
// into the run's console text and echoed if asked. View 1, SoC control: the info register
// (+0x0: cores << 16 | clusters) and the exit register (+0xA0: bit 31 set ends the run with
// the low bits as the status); other words are kept.
#ifndef GAP8EMU_CONSOLE_EXIT_H
#define GAP8EMU_CONSOLE_EXIT_H

#include <map>
#include <string>

#include "stub_regs.h"

namespace gap8emu {

constexpr uint32_t kConsoleViewSocCtrl = 1;

class ConsoleExit : public Device {
 public:
  using Device::Device;
  void put(uint32_t stream, char ch);
  // Ends the lines left open (end of the run).
  void flush();
  const std::string& text() const { return text_; }
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  std::map<uint32_t, std::string> lines_;
  std::string text_;
  StubWords soc_ctrl_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CONSOLE_EXIT_H
