#include "codegen/api.h"

#include <cctype>

namespace at {
namespace {

// ---- rt: the project's runtime. Its text is the checked-in generated/dronet's.

// An rt call: arguments joined by ", ", or by "," before one that starts a new line.
std::string rt_call(const char* fn, const std::vector<std::string>& args) {
  std::string s = std::string(fn) + "(";
  for (size_t i = 0; i < args.size(); ++i) {
    if (i) s += args[i].empty() || args[i][0] != '\n' ? ", " : ",";
    s += args[i];
  }
  return s + ")";
}

std::string rt_dma_call(const Dma& d) {
  const bool two = !d.stride.empty();
  const char* fn = d.to_l1 ? (two ? "rt_dma_l2_to_l1_2d" : "rt_dma_l2_to_l1")
                           : (two ? "rt_dma_l1_to_l2_2d" : "rt_dma_l1_to_l2");
  std::vector<std::string> a = {d.to_l1 ? d.l1 : d.l2, d.to_l1 ? d.l2 : d.l1, d.size};
  if (two) {
    a.push_back(d.stride);
    a.push_back(d.line);
  }
  return rt_call(fn, a);
}

class RtApi final : public Api {
 public:
  const char* name() const override { return "rt"; }
  bool pmsis() const override { return false; }
  const char* header() const override { return "rt/rt.h"; }

  const char* dma_type() const override { return "rt_dma_id_t"; }
  void dma_vars(CWriter& w, const std::vector<std::string>& names) const override {
    for (const std::string& d : names) w.line("rt_dma_id_t " + d + " = 0;");
    w.line("rt_dma_id_t out_dma[2] = {0, 0};");
  }
  std::string dma_ref(const std::string& h) const override { return h; }
  void dma(CWriter& w, const Dma& d, const std::string& h,
           const std::string& prefix) const override {
    w.line(prefix + h + " = " + rt_dma_call(d) + ";");
  }
  void dma_now(CWriter& w, const Dma& d, const std::string&) const override {
    w.line("net_wait(ctx, " + rt_dma_call(d) + ");");
  }
  std::string fetch_head(const std::string& fn, const std::string& params) const override {
    return "static rt_dma_id_t " + fn + "(" + params + ")";
  }
  void fetch_return(CWriter& w, const Dma& d) const override {
    w.line("return " + rt_dma_call(d) + ";");
  }
  void fetch_call(CWriter& w, const std::string& fn, const std::string& args, const std::string& h,
                  const std::string& prefix) const override {
    w.line(prefix + h + " = " + fn + "(" + args + ");");
  }
  void fetch_now(CWriter& w, const std::string& fn, const std::string& args,
                 const std::string&) const override {
    w.line("net_wait(ctx, " + fn + "(" + args + "));");
  }
  std::string l1_alloc(const std::string& bytes) const override {
    return "rt_l1_alloc(" + bytes + ")";
  }
  std::string l1_free(const std::string&) const override { return "rt_l1_free_all();"; }
  void cluster_task_start(CWriter&) const override {}
  const char* cycles() const override { return "rt_cycles()"; }

  void net_helpers(CWriter& w) const override {
    w.comment("Waits for a DMA transfer, counting the cycles core 0 stalls.");
    w.open_scope("static void net_wait(net_ctx_t* ctx, rt_dma_id_t id)");
    w.line("const uint32_t t0 = rt_cycles();");
    w.line("rt_dma_wait(id);");
    w.line("ctx->dma_stall += rt_cycles() - t0;");
    w.close_scope();
    w.blank();
    w.comment("Runs a basic kernel on the team, counting its cycles.");
    w.open_scope("static void net_fork(net_ctx_t* ctx, rt_fn_t fn, void* args)");
    w.line("const uint32_t t0 = rt_cycles();");
    w.line("rt_team_fork(NET_CORES, fn, args);");
    w.line("ctx->compute += rt_cycles() - t0;");
    w.close_scope();
    w.blank();
  }
  std::string run_params() const override { return ""; }
  std::string run_params_doc() const override { return ""; }
  std::string run_args() const override { return ""; }
  void region_begin(CWriter& w, size_t layer, const std::string& name) const override {
    w.line(strf("rt_region_begin(%zu, %s);", layer, name.c_str()));
  }
  void region_end(CWriter& w, size_t layer) const override {
    w.line(strf("rt_region_end(%zu);", layer));
  }
  const char* l3_id_type() const override { return "rt_l3_id_t"; }
  std::string l3_read(const std::string& l2, const std::string& src,
                      const std::string& bytes) const override {
    return "rt_l3_read(" + l2 + ", " + src + ", " + bytes + ");";
  }
  std::string l3_read_async(const std::string& id, const std::string& l2, const std::string& src,
                            const std::string& bytes) const override {
    return id + " = rt_l3_read_async(" + l2 + ", " + src + ", " + bytes + ");";
  }
  std::string l3_wait(const std::string& id) const override { return "rt_l3_wait(" + id + ");"; }
  std::string chunk_var() const override { return "rt_l3_id_t ck; /* the chunk in flight */"; }
  std::string chunk_take(const std::string& ids, size_t k) const override {
    return strf("ck = %s[%zu];", ids.c_str(), k);
  }
  std::string chunk_wait() const override { return "rt_l3_wait(ck);"; }
  std::string chunk_refill(const std::string& l2, const std::string& src,
                           const std::string& bytes) const override {
    return "ck = rt_l3_read_async(" + l2 + ", " + src + ",\n                        " + bytes +
           ");";
  }
  void cluster_vars(CWriter&, bool) const override {}
  void cluster_prepare(CWriter&, const std::string&) const override {}
  std::string cluster_call(const std::string& fn) const override {
    return "rt_cluster_call(" + fn + ", &ctx);";
  }
  std::string cluster_call_async(const std::string& fn) const override {
    return "rt_cluster_call_async(" + fn + ", &ctx);";
  }
  std::string cluster_wait() const override { return "rt_cluster_wait();"; }

  const char* printf_fn() const override { return "rt_printf"; }
  std::string l2_alloc(const std::string& bytes) const override {
    return "rt_l2_alloc(" + bytes + ")";
  }
  std::string exit(const std::string& status) const override { return "rt_exit(" + status + ");"; }
};

// ---- PMSIS: the vendor's API (pmsis.h, the board-support headers bsp/*.h).

constexpr size_t kColumns = 100;

// An expression is postfix-simple when it is a name followed by subscripts only: a cast
// applies to all of it without parentheses.
bool postfix_simple(const std::string& e) {
  size_t i = 0;
  while (i < e.size() && (std::isalnum(static_cast<unsigned char>(e[i])) || e[i] == '_')) ++i;
  if (i == 0) return false;
  int depth = 0;
  for (; i < e.size(); ++i) {
    if (e[i] == '[') {
      ++depth;
    } else if (e[i] == ']') {
      --depth;
    } else if (depth == 0) {
      return false;
    }
  }
  return depth == 0;
}

// rt's line breaks inside an expression are not PMSIS's: the call is wrapped again.
std::string unbroken(const std::string& e) {
  size_t i = 0;
  while (i < e.size() && (e[i] == '\n' || e[i] == ' ')) ++i;
  return e.substr(i);
}

// An address as PMSIS's uint32_t (through uintptr_t: the host program is 64-bit).
std::string addr(const std::string& expr) {
  const std::string e = unbroken(expr);
  return "(uint32_t)(uintptr_t)" + (postfix_simple(e) ? e : "(" + e + ")");
}

// head + args + tail on one line, or wrapped after commas with the arguments aligned.
void wrapped(CWriter& w, const std::string& head, const std::vector<std::string>& args,
             const std::string& tail) {
  const size_t indent = size_t(w.depth()) * 2;
  std::string one = head;
  for (size_t i = 0; i < args.size(); ++i) one += (i ? ", " : "") + args[i];
  one += tail;
  if (indent + one.size() <= kColumns) {
    w.line(one);
    return;
  }
  const std::string cont(indent + head.size(), ' ');
  std::string text = head, cur = head;
  size_t col = indent + head.size();
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string piece = args[i] + (i + 1 < args.size() ? "," : tail);
    const bool first_on_line = cur == head || cur.empty();
    if (!first_on_line && col + 1 + piece.size() > kColumns) {
      text += "\n" + cont;
      col = cont.size();
      cur.clear();
    } else if (!first_on_line) {
      text += " ";
      ++col;
    }
    text += piece;
    cur += piece;
    col += piece.size();
  }
  w.line(text);
}

void pmsis_dma(CWriter& w, const Dma& d, const std::string& cmd, const std::string& prefix) {
  const bool two = !d.stride.empty();
  std::vector<std::string> a = {addr(d.l2), addr(d.l1), unbroken(d.size)};
  if (two) {
    a.push_back(unbroken(d.stride));
    a.push_back(unbroken(d.line));
  }
  a.push_back(d.to_l1 ? "PI_CL_DMA_DIR_EXT2LOC" : "PI_CL_DMA_DIR_LOC2EXT");
  a.push_back(cmd);
  wrapped(w, prefix + (two ? "pi_cl_dma_cmd_2d(" : "pi_cl_dma_cmd("), a, ");");
}

class PmsisApi final : public Api {
 public:
  const char* name() const override { return "pmsis"; }
  bool pmsis() const override { return true; }
  const char* header() const override { return "pmsis.h"; }

  const char* dma_type() const override { return "pi_cl_dma_cmd_t"; }
  void dma_vars(CWriter& w, const std::vector<std::string>& names) const override {
    for (const std::string& d : names) w.line("pi_cl_dma_cmd_t " + d + ";");
    w.line("pi_cl_dma_cmd_t out_dma[2];");
  }
  std::string dma_ref(const std::string& h) const override { return "&" + h; }
  void dma(CWriter& w, const Dma& d, const std::string& h,
           const std::string& prefix) const override {
    pmsis_dma(w, d, "&" + h, prefix);
  }
  void dma_now(CWriter& w, const Dma& d, const std::string& h) const override {
    pmsis_dma(w, d, "&" + h, "");
    w.line("net_wait(ctx, &" + h + ");");
  }
  std::string fetch_head(const std::string& fn, const std::string& params) const override {
    return "static void " + fn + "(" + params + ", pi_cl_dma_cmd_t* dma)";
  }
  void fetch_return(CWriter& w, const Dma& d) const override { pmsis_dma(w, d, "dma", ""); }
  void fetch_call(CWriter& w, const std::string& fn, const std::string& args, const std::string& h,
                  const std::string& prefix) const override {
    w.line(prefix + fn + "(" + args + ", &" + h + ");");
  }
  void fetch_now(CWriter& w, const std::string& fn, const std::string& args,
                 const std::string& h) const override {
    w.line(fn + "(" + args + ", &" + h + ");");
    w.line("net_wait(ctx, &" + h + ");");
  }
  std::string l1_alloc(const std::string& bytes) const override {
    return "pi_cl_l1_malloc(NULL, " + bytes + ")";
  }
  std::string l1_free(const std::string& bytes) const override {
    return "pi_cl_l1_free(NULL, l1, " + bytes + ");";
  }
  void cluster_task_start(CWriter&) const override {}
  const char* cycles() const override { return "pi_perf_read(PI_PERF_CYCLES)"; }

  void net_helpers(CWriter& w) const override {
    w.comment("Waits for a DMA transfer, counting the cycles core 0 stalls.");
    w.open_scope("static void net_wait(net_ctx_t* ctx, pi_cl_dma_cmd_t* cmd)");
    w.line("const uint32_t t0 = pi_perf_read(PI_PERF_CYCLES);");
    w.line("pi_cl_dma_cmd_wait(cmd);");
    w.line("ctx->dma_stall += pi_perf_read(PI_PERF_CYCLES) - t0;");
    w.close_scope();
    w.blank();
    w.comment("Runs a basic kernel on the team, counting its cycles.");
    w.open_scope("static void net_fork(net_ctx_t* ctx, void (*fn)(void*), void* args)");
    w.line("const uint32_t t0 = pi_perf_read(PI_PERF_CYCLES);");
    w.line("pi_cl_team_fork(NET_CORES, fn, args);");
    w.line("ctx->compute += pi_perf_read(PI_PERF_CYCLES) - t0;");
    w.close_scope();
    w.blank();
    w.comment(
        "A node function as a cluster task, with the stacks the L1 budget leaves room for:\n"
        "2 KB for core 0, 1 KB for each other core.");
    w.open_scope(
        "static struct pi_cluster_task* net_task(struct pi_cluster_task* task, void (*fn)(void*),\n"
        "                                        net_ctx_t* ctx)");
    w.line("pi_cluster_task(task, fn, ctx);");
    w.line("task->stack_size = 2048;");
    w.line("task->slave_stack_size = 1024;");
    w.line("return task;");
    w.close_scope();
    w.blank();
    w.comment("Starts the cluster's cycle counter (a task of its own, before the first layer).");
    w.open_scope("static void net_perf_start(void* arg)");
    w.line("(void)arg;");
    w.line("pi_perf_conf(1 << PI_PERF_CYCLES);");
    w.line("pi_perf_reset();");
    w.line("pi_perf_start();");
    w.close_scope();
    w.blank();
  }
  std::string run_params() const override {
    return "struct pi_device* cluster, struct pi_device* ram, uint32_t l3, ";
  }
  void l3_params_unused(CWriter& w) const override {
    w.line("(void)ram;");
    w.line("(void)l3;");
  }
  std::string run_params_doc() const override {
    return "cluster: the opened cluster, ram: the opened HyperRAM holding the L3 image at\n"
           "address l3. ";
  }
  std::string run_args() const override { return "&cluster, &ram, l3, "; }
  void region_begin(CWriter&, size_t, const std::string&) const override {}
  void region_end(CWriter&, size_t) const override {}
  const char* l3_id_type() const override { return "pi_task_t"; }
  std::string l3_read(const std::string& l2, const std::string& src,
                      const std::string& bytes) const override {
    return "pi_ram_read(ram, l3 + " + src + ", " + l2 + ", " + bytes + ");";
  }
  std::string l3_read_async(const std::string& id, const std::string& l2, const std::string& src,
                            const std::string& bytes) const override {
    return "pi_ram_read_async(ram, l3 + " + src + ", " + l2 + ", " + bytes + ", pi_task_block(&" +
           id + "));";
  }
  std::string l3_wait(const std::string& id) const override {
    return "pi_task_wait_on(&" + id + ");";
  }
  std::string chunk_var() const override {
    return "pi_task_t* ck; /* the chunk in flight */\npi_task_t next_chunk;";
  }
  std::string chunk_take(const std::string& ids, size_t k) const override {
    return strf("ck = &%s[%zu];", ids.c_str(), k);
  }
  std::string chunk_wait() const override { return "pi_task_wait_on(ck);"; }
  std::string chunk_refill(const std::string& l2, const std::string& src,
                           const std::string& bytes) const override {
    return "pi_ram_read_async(ram, l3 + " + src + ", " + l2 + ",\n                  " + bytes +
           ", pi_task_block(&next_chunk));\nck = &next_chunk;";
  }
  void cluster_vars(CWriter& w, bool async) const override {
    w.line("struct pi_cluster_task task;");
    if (async) w.line("pi_task_t cluster_done;");
    w.line("pi_cluster_send_task_to_cl(cluster, net_task(&task, net_perf_start, 0));");
  }
  void cluster_prepare(CWriter& w, const std::string& fn) const override {
    w.line("net_task(&task, " + fn + ", &ctx);");
  }
  std::string cluster_call(const std::string&) const override {
    return "pi_cluster_send_task_to_cl(cluster, &task);";
  }
  std::string cluster_call_async(const std::string&) const override {
    return "pi_cluster_send_task_to_cl_async(cluster, &task, pi_task_block(&cluster_done));";
  }
  std::string cluster_wait() const override { return "pi_task_wait_on(&cluster_done);"; }

  const char* printf_fn() const override { return "printf"; }
  std::string l2_alloc(const std::string& bytes) const override {
    return "pi_l2_malloc(" + bytes + ")";
  }
  std::string exit(const std::string& status) const override {
    return "pmsis_exit(" + status + ");";
  }
};

const RtApi kRt;
const PmsisApi kPmsis;
const Api* const kApis[] = {&kRt, &kPmsis};

}  // namespace

const Api* find_api(const std::string& name) {
  for (const Api* a : kApis)
    if (name == a->name()) return a;
  return nullptr;
}

const Api& default_api() {
  return kRt;
}

std::vector<std::string> api_names() {
  std::vector<std::string> v;
  for (const Api* a : kApis) v.push_back(a->name());
  return v;
}

}  // namespace at
