#include "codegen/main_c.h"

#include "codegen/c_writer.h"

namespace at {

std::string emit_main_c(const NetCtx& c) {
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  CWriter w =
      start_file(c.opt,
                 "\nThe program: reads the input from L3, runs the network, prints per layer its "
                 "checksum\n(sum of the output's uint16 values), an FNV-1a hash of its bytes and "
                 "its cycles, then\nthe outputs.");
  w.line(strf("#include \"%s.h\"", n.c_str()));
  w.line("#include \"rt/rt.h\"");
  w.blank();
  w.open_scope(
      strf("static void on_layer(int layer, const int16_t* out, uint32_t elems, const "
           "%s_layer_stats_t* st,\n                     void* user)",
           n.c_str()));
  w.line("uint32_t sum = 0, hash = 2166136261u;");
  w.line("uint32_t i;");
  w.line("(void)user;");
  w.open_scope("for (i = 0; i < elems; i++)");
  w.line("const uint16_t v = (uint16_t)out[i];");
  w.line("sum += v;");
  w.line("hash = (hash ^ (v & 0xffu)) * 16777619u;");
  w.line("hash = (hash ^ (uint32_t)(v >> 8)) * 16777619u;");
  w.close_scope();
  w.line(
      strf("rt_printf(\"layer %%d %%s cycles %%u l3 %%u dma_stall %%u compute %%u checksum %%u "
           "hash %%08x\\n\", layer,\n          %s_layer_names[layer], st->cycles, st->l3, "
           "st->dma_stall, st->compute, sum, hash);",
           n.c_str()));
  w.close_scope();
  w.blank();
  w.open_scope("int main(void)");
  w.line(strf("uint8_t* l2 = (uint8_t*)rt_l2_alloc(%s_L2_BYTES);", N.c_str()));
  w.line("int o;");
  w.line("uint32_t i;");
  w.open_scope("if (!l2)");
  w.line(strf("rt_printf(\"error: the L2 plan needs %%u bytes\\n\", (uint32_t)%s_L2_BYTES);",
              N.c_str()));
  w.line("rt_exit(1);");
  w.close_scope();
  w.line(strf("rt_l3_read(l2 + %s_L2_INPUT, %s_L3_INPUT, %s_INPUT_BYTES);", N.c_str(), N.c_str(),
              N.c_str()));
  w.line(strf("%s_run(l2, on_layer, 0);", n.c_str()));
  w.open_scope(strf("for (o = 0; o < %s_NB_OUTPUTS; o++)", N.c_str()));
  w.line(strf("const int16_t* v = (const int16_t*)(l2 + %s_output_offsets[o]);", n.c_str()));
  w.line(strf("rt_printf(\"output %%s %%u:\", %s_output_names[o], %s_output_elems[o]);", n.c_str(),
              n.c_str()));
  w.line(strf("for (i = 0; i < %s_output_elems[o]; i++) rt_printf(\" %%d\", v[i]);", n.c_str()));
  w.line("rt_printf(\"\\n\");");
  w.close_scope();
  w.line("rt_printf(\"done\\n\");");
  w.line("rt_exit(0);");
  w.line("return 0;");
  w.close_scope();
  return w.str();
}

}  // namespace at
