#include "codegen/main_c.h"

#include "codegen/c_writer.h"

namespace at {

namespace {

// The per-layer line (emit.h) and the outputs, in the API's printf.
void emit_on_layer(CWriter& w, const NetCtx& c) {
  const std::string& n = c.names.net;
  const Api& api = c.api();
  const bool i8 = c.int8();
  w.open_scope(
      strf("static void on_layer(int layer, const %s* out, uint32_t elems, const "
           "%s_layer_stats_t* st,\n                     void* user)",
           i8 ? "void" : "int16_t", n.c_str()));
  w.line("uint32_t sum = 0, hash = 2166136261u;");
  w.line("uint32_t i;");
  w.line("(void)user;");
  w.open_scope("for (i = 0; i < elems; i++)");
  if (i8) {
    w.comment("Each 8-bit value counted as the 16-bit word of its value (as fixed16 outputs).");
    w.line(
        strf("const uint16_t v = (uint16_t)(%s_layer_signed[layer] ? (int)((const int8_t*)out)[i]",
             n.c_str()));
    w.line("                                                : (int)((const uint8_t*)out)[i]);");
  } else {
    w.line("const uint16_t v = (uint16_t)out[i];");
  }
  w.line("sum += v;");
  w.line("hash = (hash ^ (v & 0xffu)) * 16777619u;");
  w.line("hash = (hash ^ (uint32_t)(v >> 8)) * 16777619u;");
  w.close_scope();
  if (!api.pmsis())
    w.line(
        strf("rt_printf(\"layer %%d %%s cycles %%u l3 %%u dma_stall %%u compute %%u checksum %%u "
             "hash %%08x\\n\", layer,\n          %s_layer_names[layer], st->cycles, st->l3, "
             "st->dma_stall, st->compute, sum, hash);",
             n.c_str()));
  else
    w.line(
        strf("printf(\"layer %%d %%s cycles %%u l3 %%u dma_stall %%u compute %%u checksum %%u "
             "hash %%08x\\n\", layer,\n       %s_layer_names[layer], (unsigned)st->cycles, "
             "(unsigned)st->l3, (unsigned)st->dma_stall,\n       (unsigned)st->compute, "
             "(unsigned)sum, (unsigned)hash);",
             n.c_str()));
  w.close_scope();
  w.blank();
}

void emit_outputs(CWriter& w, const NetCtx& c) {
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  const char* pf = c.api().printf_fn();
  const char* u = c.api().pmsis() ? "(unsigned)" : "";
  w.open_scope(strf("for (o = 0; o < %s_NB_OUTPUTS; o++)", N.c_str()));
  if (c.int8()) {
    w.line(strf("const uint8_t* v = l2 + %s_output_offsets[o];", n.c_str()));
    w.line(strf("%s(\"output %%s %%u:\", %s_output_names[o], %s%s_output_elems[o]);", pf, n.c_str(),
                u, n.c_str()));
    w.line(strf("for (i = 0; i < %s_output_elems[o]; i++)", n.c_str()));
    w.line(strf("  %s(\" %%d\", %s_output_signed[o] ? (int)(int8_t)v[i] : (int)v[i]);", pf,
                n.c_str()));
  } else {
    w.line(strf("const int16_t* v = (const int16_t*)(l2 + %s_output_offsets[o]);", n.c_str()));
    w.line(strf("%s(\"output %%s %%u:\", %s_output_names[o], %s%s_output_elems[o]);", pf, n.c_str(),
                u, n.c_str()));
    w.line(strf("for (i = 0; i < %s_output_elems[o]; i++) %s(\" %%d\", v[i]);", n.c_str(), pf));
  }
  w.line(strf("%s(\"\\n\");", pf));
  w.close_scope();
  w.line(strf("%s(\"done\\n\");", pf));
}

}  // namespace

// PMSIS: the L3 image from the flash's file system into HyperRAM (as a board boots it).
void emit_pmsis_boot_fns(CWriter& w, const std::string& N) {
  w.comment(
      "Copies the L3 image from the flash's read-only file system (the file `make flash` put\n"
      "there) into HyperRAM at l3, through buf in L2.");
  w.open_scope("static int load_l3(struct pi_device* ram, uint32_t l3, uint8_t* buf)");
  w.line("struct pi_device flash, fs;");
  w.line("struct pi_hyperflash_conf flash_conf;");
  w.line("struct pi_fs_conf fs_conf;");
  w.line("pi_fs_file_t* file;");
  w.line("uint32_t done = 0;");
  w.line("pi_hyperflash_conf_init(&flash_conf);");
  w.line("pi_open_from_conf(&flash, &flash_conf);");
  w.line("if (pi_flash_open(&flash)) return -1;");
  w.line("pi_fs_conf_init(&fs_conf);");
  w.line("fs_conf.flash = &flash;");
  w.line("pi_open_from_conf(&fs, &fs_conf);");
  w.line("if (pi_fs_mount(&fs)) return -1;");
  w.line("file = pi_fs_open(&fs, L3_FILE, 0);");
  w.line(strf("if (!file || file->size < %s_L3_BYTES) return -1;", N.c_str()));
  w.open_scope(strf("while (done < %s_L3_BYTES)", N.c_str()));
  w.line(strf("const uint32_t left = %s_L3_BYTES - done;", N.c_str()));
  w.line("const uint32_t n = left < L3_CHUNK ? left : L3_CHUNK;");
  w.line("if (pi_fs_read(file, buf, n) != (int32_t)n) return -1;");
  w.line("pi_ram_write(ram, l3 + done, buf, n);");
  w.line("done += n;");
  w.close_scope();
  w.line("pi_fs_close(file);");
  w.line("pi_fs_unmount(&fs);");
  w.line("pi_flash_close(&flash);");
  w.line("return 0;");
  w.close_scope();
  w.blank();
  w.comment("Fails the run with a message.");
  w.open_scope("static void fail(const char* what)");
  w.line("printf(\"error: %s\\n\", what);");
  w.line("pmsis_exit(1);");
  w.close_scope();
  w.blank();
}

void emit_pmsis_preamble(CWriter& w, const std::string& n, const std::string& N, bool camera) {
  w.line("#include <stdio.h>");
  w.blank();
  if (camera) {
    w.line("#include \"bsp/camera.h\"");
    w.line("#include \"bsp/camera/himax.h\"");
  }
  w.line("#include \"bsp/flash/hyperflash.h\"");
  w.line("#include \"bsp/fs.h\"");
  w.line("#include \"bsp/ram/hyperram.h\"");
  w.line(strf("#include \"%s.h\"", n.c_str()));
  w.line("#include \"pmsis.h\"");
  w.blank();
  w.line(strf("#define L3_FILE \"%s_l3.bin\" /* the L3 image on the flash (READFS_FILES) */",
              n.c_str()));
  w.line(strf("#define L3_CHUNK (%s_L2_BYTES < 4096 ? %s_L2_BYTES : 4096) /* bytes per copy */",
              N.c_str(), N.c_str()));
}

void emit_pmsis_open(CWriter& w, const std::string& N) {
  w.line("pi_hyperram_conf_init(&ram_conf);");
  w.line("pi_open_from_conf(&ram, &ram_conf);");
  w.line("if (pi_ram_open(&ram)) fail(\"cannot open the HyperRAM\");");
  w.line(
      strf("if (pi_ram_alloc(&ram, &l3, %s_L3_BYTES)) fail(\"the L3 image does not fit in "
           "HyperRAM\");",
           N.c_str()));
  w.line("if (load_l3(&ram, l3, l2)) fail(\"cannot read \" L3_FILE \" from the flash\");");
  w.line("pi_cluster_conf_init(&cluster_conf);");
  w.line("pi_open_from_conf(&cluster, &cluster_conf);");
  w.line("if (pi_cluster_open(&cluster)) fail(\"cannot open the cluster\");");
  w.line("pi_perf_conf(1 << PI_PERF_CYCLES);");
  w.line("pi_perf_reset();");
  w.line("pi_perf_start();");
}

namespace {

void emit_pmsis_main(CWriter& w, const NetCtx& c) {
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  emit_pmsis_boot_fns(w, N);
  w.open_scope("static void app_main(void)");
  w.line("struct pi_device cluster, ram;");
  w.line("struct pi_cluster_conf cluster_conf;");
  w.line("struct pi_hyperram_conf ram_conf;");
  w.line(strf("uint8_t* l2 = (uint8_t*)pi_l2_malloc(%s_L2_BYTES);", N.c_str()));
  w.line("uint32_t l3 = 0;");
  w.line("int o;");
  w.line("uint32_t i;");
  w.line("if (!l2) fail(\"the L2 plan does not fit in L2\");");
  emit_pmsis_open(w, N);
  w.line(strf("pi_ram_read(&ram, l3 + %s_L3_INPUT, l2 + %s_L2_INPUT, %s_INPUT_BYTES);", N.c_str(),
              N.c_str(), N.c_str()));
  w.line(strf("%s_run(&cluster, &ram, l3, l2, on_layer, 0);", n.c_str()));
  emit_outputs(w, c);
  w.line("pi_cluster_close(&cluster);");
  w.line("pi_ram_close(&ram);");
  w.line("pmsis_exit(0);");
  w.close_scope();
  w.blank();
  w.open_scope("int main(void)");
  w.line("return pmsis_kickoff((void*)app_main);");
  w.close_scope();
}

}  // namespace

std::string l3_file_name(const NetCtx& c) {
  return c.names.net + "_l3.bin";
}

std::string emit_main_c(const NetCtx& c) {
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  const Api& api = c.api();
  CWriter w = start_file(
      c.opt, api.pmsis()
                 ? "\nThe program: copies the L3 image from the flash into HyperRAM, reads the "
                   "input from it,\nruns the network, prints per layer its checksum (sum of the "
                   "output's uint16 values),\nan FNV-1a hash of its bytes and its cycles, then "
                   "the outputs."
                 : "\nThe program: reads the input from L3, runs the network, prints per layer its "
                   "checksum\n(sum of the output's uint16 values), an FNV-1a hash of its bytes and "
                   "its cycles, then\nthe outputs.");
  if (api.pmsis()) {
    emit_pmsis_preamble(w, n, N, false);
    w.blank();
    emit_on_layer(w, c);
    emit_pmsis_main(w, c);
    return w.str();
  }
  w.line(strf("#include \"%s.h\"", n.c_str()));
  w.line("#include \"rt/rt.h\"");
  w.blank();
  emit_on_layer(w, c);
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
  emit_outputs(w, c);
  w.line("rt_exit(0);");
  w.line("return 0;");
  w.close_scope();
  return w.str();
}

}  // namespace at
