// The API generated code is written against: the project's runtime (rt/rt.h, the default)
// or PMSIS (pmsis.h, the vendor's API of GAP SDK programs). One table, kApis in api.cc, of
// one strategy per API; every emitter asks it for the text of each runtime call, so both
// programs come from the same emitters with the same tiling, plan and results.
//
// Both have the same shape: FC -> cluster core 0 -> team fork; cluster DMA transfers
// named by a handle that is waited for once; L3 -> L2 reads on the FC. They differ in how
// a handle is held: an id the runtime returns (rt) or a command or task structure the
// caller keeps alive and passes by address (PMSIS).
#pragma once

#include <string>
#include <vector>

#include "codegen/c_writer.h"

namespace at {

// One cluster DMA transfer between L2 and L1 (2D on the L2 side when stride is set).
// Expressions are C text; an expression that starts with "\n" begins a new line in the rt
// call (its continuation indentation follows the "\n").
struct Dma {
  Dma(bool to_l1_, std::string l1_, std::string l2_, std::string size_, std::string stride_ = "",
      std::string line_ = "")
      : to_l1(to_l1_), l1(l1_), l2(l2_), size(size_), stride(stride_), line(line_) {}
  bool to_l1;  // L2 -> L1, else L1 -> L2
  std::string l1, l2, size;
  std::string stride, line;
};

class Api {
 public:
  virtual ~Api() = default;
  virtual const char* name() const = 0;  // "rt", "pmsis"
  virtual bool pmsis() const = 0;

  // ---- the program's headers
  virtual const char* header() const = 0;  // "rt/rt.h", "pmsis.h"

  // ---- cluster side: node functions (node_emit.h and the op files)
  // The handle type of a transfer ("rt_dma_id_t", "pi_cl_dma_cmd_t").
  virtual const char* dma_type() const = 0;
  // Declarations of the handles `names` and of the two output transfers out_dma[2].
  virtual void dma_vars(CWriter& w, const std::vector<std::string>& names) const = 0;
  // The argument net_wait takes for handle h.
  virtual std::string dma_ref(const std::string& h) const = 0;
  // Starts d into handle h: "<prefix>h = rt_dma_...(...);" or "<prefix>pi_cl_dma_cmd(..., &h);".
  virtual void dma(CWriter& w, const Dma& d, const std::string& h,
                   const std::string& prefix = "") const = 0;
  // Starts d and waits for it; h is a handle free until then (PMSIS needs one).
  virtual void dma_now(CWriter& w, const Dma& d, const std::string& h) const = 0;
  // A fetch function: its head (the handle returned, or a command filled), its last line,
  // and a call of it into handle h, or a call waited for at once.
  virtual std::string fetch_head(const std::string& fn, const std::string& params) const = 0;
  virtual void fetch_return(CWriter& w, const Dma& d) const = 0;
  virtual void fetch_call(CWriter& w, const std::string& fn, const std::string& args,
                          const std::string& h, const std::string& prefix = "") const = 0;
  virtual void fetch_now(CWriter& w, const std::string& fn, const std::string& args,
                         const std::string& h) const = 0;
  // The node's L1 block (bytes: a macro) and its release.
  virtual std::string l1_alloc(const std::string& bytes) const = 0;
  virtual std::string l1_free(const std::string& bytes) const = 0;
  // First lines of a cluster task (PMSIS: start core 0's cycle counter).
  virtual void cluster_task_start(CWriter& w) const = 0;
  // The cycle counter of the calling core's domain.
  virtual const char* cycles() const = 0;

  // ---- FC side: the network file's helpers and the network function (network_fn.h)
  // net_wait, net_fork (and PMSIS's net_task) after the NET_CORES define.
  virtual void net_helpers(CWriter& w) const = 0;
  // The network function's parameters before l2 ("" for rt), and their description.
  virtual std::string run_params() const = 0;
  virtual std::string run_params_doc() const = 0;
  // The arguments main passes for them.
  virtual std::string run_args() const = 0;
  // Lines that mark the L3 parameters used when no layer reads weights (PMSIS: ram, l3).
  virtual void l3_params_unused(CWriter&) const {}
  // A layer's region markers (rt: the emulator's regions; PMSIS has none).
  virtual void region_begin(CWriter& w, size_t layer, const std::string& name) const = 0;
  virtual void region_end(CWriter& w, size_t layer) const = 0;
  // L3 -> L2: a blocking read, an asynchronous read into id (an lvalue), its wait.
  // src: an offset in the L3 image.
  virtual const char* l3_id_type() const = 0;
  virtual std::string l3_read(const std::string& l2, const std::string& src,
                              const std::string& bytes) const = 0;
  virtual std::string l3_read_async(const std::string& id, const std::string& l2,
                                    const std::string& src, const std::string& bytes) const = 0;
  virtual std::string l3_wait(const std::string& id) const = 0;
  // Weight streaming's chunk in flight, `ck`: its declaration, taking read k of ids,
  // waiting for it, and the read of the next chunk into it.
  virtual std::string chunk_var() const = 0;
  virtual std::string chunk_take(const std::string& ids, size_t k) const = 0;
  virtual std::string chunk_wait() const = 0;
  virtual std::string chunk_refill(const std::string& l2, const std::string& src,
                                   const std::string& bytes) const = 0;
  // The node function fn on cluster core 0: a blocking call, a start and its wait (the
  // network function declares what they need: cluster_vars).
  virtual void cluster_vars(CWriter& w, bool async) const = 0;
  // Before the layer's first cycle reading: what the call of fn needs (PMSIS: its task).
  virtual void cluster_prepare(CWriter& w, const std::string& fn) const = 0;
  virtual std::string cluster_call(const std::string& fn) const = 0;
  virtual std::string cluster_call_async(const std::string& fn) const = 0;
  virtual std::string cluster_wait() const = 0;

  // ---- the program (main_c.h)
  virtual const char* printf_fn() const = 0;  // "rt_printf", "printf"
  virtual std::string l2_alloc(const std::string& bytes) const = 0;
  virtual std::string exit(const std::string& status) const = 0;
};

// The APIs by name; nullptr for a name that is none of them.
const Api* find_api(const std::string& name);
const Api& default_api();  // rt
// Their names, in table order: rt, pmsis.
std::vector<std::string> api_names();

}  // namespace at
