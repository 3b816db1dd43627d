// The address table (address_map.def) as data: the rows of the bus, the device ids and the
// base and size of every row as constants (kL2Base, kL2Size, ...), for the cores' fast paths.
#ifndef GAP8EMU_ADDRESS_MAP_H
#define GAP8EMU_ADDRESS_MAP_H

#include <cstddef>
#include <cstdint>

namespace gap8emu {

// Platforms a row exists on (Platform::mask).
constexpr uint8_t kPlatGap8 = 1, kPlatPulpOpen = 2, kPlatAll = 3;

enum class DeviceId : uint8_t {
#define GAP8_DEVICE(id, factory) id,
#include "address_map.def"
#undef GAP8_DEVICE
  kCount
};

enum class RowKind : uint8_t { kDevice, kWindow, kAlias };

// Latency classes of the interconnect windows (a WINDOW row's view).
enum WindowLatency : uint32_t {
  kClusterPeriphLatency = 0,
  kSocPeriphLatency = 1,
  kFcPeriphLatency = 2
};

struct Row {
  const char* name;
  uint32_t base, size;
  RowKind kind;
  DeviceId device;  // kDevice rows
  uint32_t view;    // device view, window latency class or aliased address
  uint8_t platforms;
  bool cluster_only;
};

namespace map_detail {
constexpr uint8_t GAP8 = kPlatGap8, PULP_OPEN = kPlatPulpOpen, ALL = kPlatAll;
constexpr bool ANY = false, CLUSTER = true;
#define GAP8_DEVICE(id, factory) constexpr DeviceId id = DeviceId::id;
#include "address_map.def"
#undef GAP8_DEVICE
constexpr RowKind kind_of(DeviceId) {
  return RowKind::kDevice;
}
struct WindowTag {};
struct AliasTag {};
constexpr RowKind kind_of(WindowTag) {
  return RowKind::kWindow;
}
constexpr RowKind kind_of(AliasTag) {
  return RowKind::kAlias;
}
constexpr DeviceId dev_of(DeviceId d) {
  return d;
}
constexpr DeviceId dev_of(WindowTag) {
  return DeviceId::kCount;
}
constexpr DeviceId dev_of(AliasTag) {
  return DeviceId::kCount;
}
constexpr WindowTag WINDOW{};
constexpr AliasTag ALIAS{};
}  // namespace map_detail

// Row constants: k<Name>Base and k<Name>Size in CamelCase would need a name transform the
// preprocessor cannot do, so they are kRowBase_<NAME> / kRowSize_<NAME>.
#define GAP8_ROW(name, base, size, device, view, platforms, masters) \
  constexpr uint32_t kRowBase_##name = base, kRowSize_##name = size;
#include "address_map.def"
#undef GAP8_ROW

#define GAP8_REG(row, name, offset) constexpr uint32_t kReg_##row##_##name = offset;
#include "address_map.def"
#undef GAP8_REG

// The memories the cores reach on their fast paths.
constexpr uint32_t kL2Base = kRowBase_L2, kL2Size = kRowSize_L2;
constexpr uint32_t kL1Base = kRowBase_L1, kL1Size = kRowSize_L1;
constexpr uint32_t kL1TasBase = kRowBase_L1_TAS;
constexpr uint32_t kFcMemBase = kRowBase_FC_TCDM, kFcMemSize = kRowSize_FC_TCDM;

// Every row, in the order of the table.
const Row* map_rows(size_t* count);

}  // namespace gap8emu

#endif  // GAP8EMU_ADDRESS_MAP_H
