// The memory-planning options shared by `autotiler plan`, `generate`, `run` and `tile` (one
// declaration, so the commands take the same flags): --planner, --l2-capacity,
// --reorder, --inplace, --prefetch, --chunk-bytes, --stream. Defined in cmd_plan.cc.
#pragma once

#include <cstdint>
#include <string>

#include "cli/args.h"
#include "flow/compile.h"
#include "memory/memory_plan.h"

namespace at::cli {

struct MemoryFlags {
  std::string planner = "two-stack";
  int64_t l2_capacity = 0;  // 0: the command's default
  int64_t chunk_bytes = 0;
  bool reorder = false, inplace = false, prefetch = false, stream = false;
};

// Weight chunk limit --stream uses unless --chunk-bytes is given.
constexpr int64_t kStreamChunkBytes = 16 * 1024;

void add_memory_flags(Args& a, MemoryFlags* f);
// Copies the flags into po (l2_capacity only when given).
void apply_memory_flags(const MemoryFlags& f, mem::PlanOptions* po);
// The compile options of `plan` and `generate`: L1 budget, cores, memory flags, banner name.
CompileOptions compile_options(int64_t l1_budget, int64_t cores, const MemoryFlags& f,
                               const std::string& source_name);

}  // namespace at::cli
