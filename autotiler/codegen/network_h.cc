#include "codegen/network_h.h"

#include "codegen/c_writer.h"
#include "codegen/network_fn.h"

namespace at {

std::string emit_network_h(const NetCtx& c) {
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  CWriter w = start_file(c.opt,
                         "\nThe network's interface: sizes of its L2 block and L3 image, per-layer "
                         "statistics,\nand the network function.");
  w.line(strf("#ifndef %s_H", N.c_str()));
  w.line(strf("#define %s_H", N.c_str()));
  w.blank();
  w.line("#include <stdint.h>");
  w.blank();
  define(w, N, "NB_LAYERS", int64_t(c.g.nodes.size()), "node kernels, in execution order");
  define(w, N, "L2_BYTES", c.mp.plan.peak,
         c.api().pmsis() ? "the L2 block the network runs in (pi_l2_malloc)"
                         : "the L2 block the network runs in (rt_l2_alloc)");
  define(w, N, "L3_BYTES", c.mp.l3_size, "the L3 image: weights and biases, then the input");
  define(w, N, "L3_INPUT", c.mp.l3_input_offset, "offset of the input tensor in L3");
  const int in_t = tensor_index(c.g, c.g.input.tensor);
  define(w, N, "INPUT_BYTES", c.g.tensors[size_t(in_t)].bytes(), "the input tensor's bytes");
  define(w, N, "L2_INPUT", c.mp.plan.place[size_t(c.mp.tensor_buffer[size_t(in_t)])].offset,
         "offset of the input tensor in the L2 block");
  w.line(
      strf("#define %s_NB_OUTPUTS %d /* network outputs */", N.c_str(), int(c.g.outputs.size())));
  w.blank();
  w.comment("Cycles of one layer, measured on the FC (cycles, l3) and on cluster core 0.");
  w.open_scope("typedef struct");
  w.line("uint32_t cycles;    /* the whole layer, L3 transfer included */");
  w.line("uint32_t l3;        /* uDMA L3 -> L2 of its weights */");
  w.line("uint32_t dma_stall; /* cluster core 0 waiting for L2 <-> L1 DMA */");
  w.line("uint32_t compute;   /* in forks of basic kernels */");
  w.close_scope(strf(" %s_layer_stats_t;", n.c_str()));
  w.blank();
  w.comment("Called after each layer with its output tensor (still in L2) and statistics.");
  w.line(strf("typedef void (*%s_layer_fn)(int layer, const %s* out, uint32_t elems,", n.c_str(),
              c.int8() ? "void" : "int16_t"));
  w.line(
      strf("                            const %s_layer_stats_t* stats, void* user);", n.c_str()));
  w.blank();
  w.line(strf("extern const char* const %s_layer_names[%s_NB_LAYERS];", n.c_str(), N.c_str()));
  w.line(strf("extern const char* const %s_output_names[%s_NB_OUTPUTS];", n.c_str(), N.c_str()));
  w.line(strf("extern const uint32_t %s_output_offsets[%s_NB_OUTPUTS]; /* in the L2 block */",
              n.c_str(), N.c_str()));
  w.line(strf("extern const uint32_t %s_output_elems[%s_NB_OUTPUTS];", n.c_str(), N.c_str()));
  if (c.int8()) {
    w.comment("int8 network: 1 where a layer's output (an output) is int8_t, 0 where uint8_t.");
    w.line(strf("extern const uint8_t %s_layer_signed[%s_NB_LAYERS];", n.c_str(), N.c_str()));
    w.line(strf("extern const uint8_t %s_output_signed[%s_NB_OUTPUTS];", n.c_str(), N.c_str()));
  }
  w.blank();
  const Api& api = c.api();
  if (api.pmsis()) {
    w.line("struct pi_device;");
    w.blank();
  }
  w.comment(
      strf("Runs the network on the FC. %sl2: the %s_L2_BYTES block, the input already at\n"
           "%s_L2_INPUT; weights are read from L3 layer by layer. on_layer may be NULL.",
           api.run_params_doc().c_str(), N.c_str(), N.c_str()));
  w.line(run_signature(n, api) + ";");
  w.blank();
  w.line(strf("#endif /* %s_H */", N.c_str()));
  return w.str();
}

}  // namespace at
