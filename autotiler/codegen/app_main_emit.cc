#include "codegen/app_main_emit.h"

#include "codegen/c_writer.h"
#include "codegen/main_c.h"
#include "codegen/node_emit.h"

namespace at {
namespace {

int output_index(const Graph& g, const char* name) {
  for (size_t i = 0; i < g.outputs.size(); ++i) {
    const Tensor* t = g.tensor(g.outputs[i]);
    if (t && t->name == name && t->shape.elems() == 1) return int(i);
  }
  return -1;
}

// The input's and the heads' C types: int16 (fixed16) or 8-bit (int8 graphs: the pixels go
// in as uint8 bytes, each head is read as its int8_t or uint8_t value).
struct AppTypes {
  bool q8 = false;
  bool steering_signed = true, collision_signed = true;
};

std::string input_line(const AppTypes& a, const std::string& N) {
  return a.q8 ? strf("uint8_t* input = l2 + %s_L2_INPUT;", N.c_str())
              : strf("int16_t* input = (int16_t*)(l2 + %s_L2_INPUT);", N.c_str());
}
std::string copy_line(const AppTypes& a) {
  return a.q8 ? "for (i = 0; i < APP_FRAME_BYTES; i++) input[i] = px[i];"
              : "for (i = 0; i < APP_FRAME_BYTES; i++) input[i] = (int16_t)px[i];";
}
std::string head_line(const AppTypes& a, const std::string& n, const char* var, const char* out,
                      bool is_signed) {
  if (!a.q8)
    return strf("%s = *(const int16_t*)(l2 + %s_output_offsets[%s]);", var, n.c_str(), out);
  return strf("%s = (int16_t)*(const %s*)(l2 + %s_output_offsets[%s]);", var,
              is_signed ? "int8_t" : "uint8_t", n.c_str(), out);
}

// The loop on PMSIS: the devices opened, then the rt loop's steps with tasks.
void emit_pmsis_loop(CWriter& w, const std::string& n, const std::string& N, const AppTypes& a) {
  emit_pmsis_boot_fns(w, N);
  w.open_scope("static void app_main(void)");
  w.line("struct pi_device cluster, ram, camera, spi;");
  w.line("struct pi_cluster_conf cluster_conf;");
  w.line("struct pi_hyperram_conf ram_conf;");
  w.line("struct pi_himax_conf camera_conf;");
  w.line("struct pi_spi_conf spi_conf;");
  w.line(strf("uint8_t* l2 = (uint8_t*)pi_l2_malloc(%s_L2_BYTES);", N.c_str()));
  w.line("uint8_t* frame[2];");
  w.line("int nbuf;");
  w.line("pi_task_t captured, sent;");
  w.line("int sending = 0;");
  w.line("uint32_t l3 = 0;");
  w.line("int k;");
  w.comment(
      "Two frame buffers when L2 has room for them (the capture of k+1 then overlaps the\n"
      "copy of k too); else one, and the network's input is the second buffer.");
  w.line("frame[0] = (uint8_t*)pi_l2_malloc(APP_FRAME_BYTES);");
  w.line("frame[1] = (uint8_t*)pi_l2_malloc(APP_FRAME_BYTES);");
  w.line("nbuf = frame[1] ? 2 : 1;");
  w.line("if (!l2 || !frame[0]) fail(\"the L2 plan and a frame buffer do not fit in L2\");");
  emit_pmsis_open(w, N);
  w.line("pi_himax_conf_init(&camera_conf);");
  w.line("pi_open_from_conf(&camera, &camera_conf);");
  w.line("if (pi_camera_open(&camera)) fail(\"cannot open the camera\");");
  w.line("pi_camera_set_crop(&camera, APP_CROP_X, APP_CROP_Y, APP_CROP_W, APP_CROP_H);");
  w.line("pi_spi_conf_init(&spi_conf);");
  w.line("pi_open_from_conf(&spi, &spi_conf);");
  w.line("if (pi_spi_open(&spi)) fail(\"cannot open the SPI master\");");
  w.line("printf(\"frame buffers %d\\n\", nbuf);");
  w.line("pi_camera_control(&camera, PI_CAMERA_CMD_START, 0);");
  w.line("pi_camera_capture_async(&camera, frame[0], APP_FRAME_BYTES, pi_task_block(&captured));");
  w.open_scope("for (k = 0; k < APP_NB_FRAMES; k++)");
  w.line("const uint8_t* px = frame[k % nbuf];");
  w.line(input_line(a, N));
  w.line("uint8_t* m = msg[k & 1];");
  w.line("uint32_t i, t0;");
  w.line("int16_t steering, collision;");
  w.line("pi_task_wait_on(&captured);");
  w.line("t0 = pi_perf_read(PI_PERF_CYCLES);");
  w.comment("The next frame arrives while this one is inferred.");
  w.open_scope("if (nbuf == 2 && k + 1 < APP_NB_FRAMES)");
  w.line("pi_camera_capture_async(&camera, frame[(k + 1) & 1], APP_FRAME_BYTES,");
  w.line("                        pi_task_block(&captured));");
  w.close_scope();
  w.line(copy_line(a));
  w.open_scope("if (nbuf == 1 && k + 1 < APP_NB_FRAMES)");
  w.line("pi_camera_capture_async(&camera, frame[0], APP_FRAME_BYTES, pi_task_block(&captured));");
  w.close_scope();
  w.line(strf("%s_run(&cluster, &ram, l3, l2, 0, 0);", n.c_str()));
  w.line(head_line(a, n, "steering", "APP_OUT_STEERING", a.steering_signed));
  w.line(head_line(a, n, "collision", "APP_OUT_COLLISION", a.collision_signed));
  w.line("t0 = pi_perf_read(PI_PERF_CYCLES) - t0;");
  w.line("if (sending) pi_task_wait_on(&sent);");
  w.line("m[0] = 'D';");
  w.line("m[1] = 'N';");
  w.line("put16(m + 2, (uint32_t)k);");
  w.line("put16(m + 4, (uint32_t)(uint16_t)steering);");
  w.line("put16(m + 6, (uint32_t)(uint16_t)collision);");
  w.line("put16(m + 8, t0);");
  w.line("put16(m + 10, t0 >> 16);");
  w.comment("PMSIS counts SPI lengths in bits.");
  w.line("pi_spi_send_async(&spi, m, 8 * APP_MSG_BYTES, PI_SPI_CS_AUTO, pi_task_block(&sent));");
  w.line("sending = 1;");
  w.close_scope();
  w.line("if (sending) pi_task_wait_on(&sent);");
  w.line("pi_camera_control(&camera, PI_CAMERA_CMD_STOP, 0);");
  w.line("pi_camera_close(&camera);");
  w.line("pi_spi_close(&spi);");
  w.line("pi_cluster_close(&cluster);");
  w.line("printf(\"done\\n\");");
  w.line("pmsis_exit(0);");
  w.close_scope();
  w.blank();
  w.open_scope("int main(void)");
  w.line("return pmsis_kickoff((void*)app_main);");
  w.close_scope();
}

}  // namespace

bool emit_app_main(const Graph& g, const AppMainOptions& opt, GeneratedFile* out,
                   std::string* err) {
  const Tensor* in = g.tensor(g.input.tensor);
  if (!in || g.input.frame_w != 324 || g.input.frame_h != 244 || in->shape.c != 1) {
    *err = g.file +
           ": error: the camera application needs an input cropped from the 324x244 HiMax "
           "frame (input.frame: {width: 324, height: 244}, one channel)\n";
    return false;
  }
  const int si = output_index(g, opt.steering.c_str()), ci = output_index(g, opt.collision.c_str());
  if (si < 0 || ci < 0) {
    *err = g.file + ": error: the camera application sends two one-element outputs named '" +
           opt.steering + "' and '" + opt.collision + "'\n";
    return false;
  }
  if (opt.api && opt.api->pmsis() && (g.input.crop_x > 255 || g.input.crop_y > 255)) {
    *err = g.file + ": error: the PMSIS camera application takes a crop offset below 256 " +
           "(pi_camera_set_crop)\n";
    return false;
  }
  if (opt.nb_frames < 1 || opt.nb_frames > 65535) {
    *err = "autotiler: error: the camera application runs 1 to 65535 frames\n";
    return false;
  }
  const std::string n = net_ident(g), N = upper(n);
  AppTypes a;
  a.q8 = in->dtype == DType::kUint8 || in->dtype == DType::kInt8;
  a.steering_signed = g.tensor(g.outputs[size_t(si)])->dtype != DType::kUint8;
  a.collision_signed = g.tensor(g.outputs[size_t(ci)])->dtype != DType::kUint8;
  CWriter w;
  w.comment("generated by autotiler from " + comment_text(opt.source_name) +
            " \xe2\x80\x94 do not edit\n"
            "\n"
            "The camera application: captures frame k+1 (uDMA, CPI slice of the graph's crop)\n"
            "while frame k is inferred, and sends each frame's steering and collision to the\n"
            "MCU over SPI: 'D' 'N', frame (uint16), steering, collision (int16), inference FC\n"
            "cycles (uint32), little-endian. Nothing is printed per frame: the loop's timing is\n"
            "the application's.");
  const bool pmsis = opt.api && opt.api->pmsis();
  if (pmsis) {
    emit_pmsis_preamble(w, n, N, true);
  } else {
    w.line(strf("#include \"%s.h\"", n.c_str()));
    w.line("#include \"rt/rt.h\"");
  }
  w.blank();
  w.line(strf("#define APP_NB_FRAMES %d", opt.nb_frames));
  w.line(strf("#define APP_CROP_X %d", g.input.crop_x));
  w.line(strf("#define APP_CROP_Y %d", g.input.crop_y));
  w.line(strf("#define APP_CROP_W %d", in->shape.w));
  w.line(strf("#define APP_CROP_H %d", in->shape.h));
  w.line("#define APP_FRAME_BYTES (APP_CROP_W * APP_CROP_H)");
  w.line("#define APP_MSG_BYTES 12");
  w.line(strf("#define APP_OUT_STEERING %d", si));
  w.line(strf("#define APP_OUT_COLLISION %d", ci));
  w.blank();
  w.line("static uint8_t msg[2][APP_MSG_BYTES]; /* message k is msg[k % 2] until it has left */");
  w.blank();
  w.open_scope("static void put16(uint8_t* p, uint32_t v)");
  w.line("p[0] = (uint8_t)(v & 0xffu);");
  w.line("p[1] = (uint8_t)((v >> 8) & 0xffu);");
  w.close_scope();
  w.blank();
  if (pmsis) {
    emit_pmsis_loop(w, n, N, a);
    out->name = "main.c";
    out->text = w.str();
    return true;
  }
  w.open_scope("int main(void)");
  w.line(strf("uint8_t* l2 = (uint8_t*)rt_l2_alloc(%s_L2_BYTES);", N.c_str()));
  w.line("uint8_t* frame[2];");
  w.line("int nbuf;");
  w.line("rt_camera_id_t cap;");
  w.line("rt_spi_id_t spi = -1;");
  w.line("int k;");
  w.comment(
      "Two frame buffers when L2 has room for them (the capture of k+1 then overlaps the\n"
      "copy of k too); else one, and the network's input is the second buffer.");
  w.line("frame[0] = (uint8_t*)rt_l2_alloc(APP_FRAME_BYTES);");
  w.line("frame[1] = (uint8_t*)rt_l2_alloc(APP_FRAME_BYTES);");
  w.line("nbuf = frame[1] ? 2 : 1;");
  w.open_scope("if (!l2 || !frame[0])");
  w.line(
      strf("rt_printf(\"error: the L2 plan and a frame buffer need %%u bytes\\n\",\n"
           "          (uint32_t)(%s_L2_BYTES + APP_FRAME_BYTES));",
           N.c_str()));
  w.line("rt_exit(1);");
  w.close_scope();
  w.line("rt_printf(\"frame buffers %d\\n\", nbuf);");
  w.line("rt_camera_open(APP_CROP_X, APP_CROP_Y, APP_CROP_W, APP_CROP_H);");
  w.line("cap = rt_camera_capture_async(frame[0]);");
  w.open_scope("for (k = 0; k < APP_NB_FRAMES; k++)");
  w.line("const uint8_t* px = frame[k % nbuf];");
  w.line(input_line(a, N));
  w.line("uint8_t* m = msg[k & 1];");
  w.line("uint32_t i, t0;");
  w.line("int16_t steering, collision;");
  w.line("rt_camera_wait(cap);");
  w.line("t0 = rt_cycles();");
  w.comment("The next frame arrives while this one is inferred.");
  w.line(
      "if (nbuf == 2 && k + 1 < APP_NB_FRAMES) cap = rt_camera_capture_async(frame[(k + 1) & "
      "1]);");
  w.line(copy_line(a));
  w.line("if (nbuf == 1 && k + 1 < APP_NB_FRAMES) cap = rt_camera_capture_async(frame[0]);");
  w.line(strf("%s_run(l2, 0, 0);", n.c_str()));
  w.line(head_line(a, n, "steering", "APP_OUT_STEERING", a.steering_signed));
  w.line(head_line(a, n, "collision", "APP_OUT_COLLISION", a.collision_signed));
  w.line("t0 = rt_cycles() - t0;");
  w.line("rt_spi_wait(spi);");
  w.line("m[0] = 'D';");
  w.line("m[1] = 'N';");
  w.line("put16(m + 2, (uint32_t)k);");
  w.line("put16(m + 4, (uint32_t)(uint16_t)steering);");
  w.line("put16(m + 6, (uint32_t)(uint16_t)collision);");
  w.line("put16(m + 8, t0);");
  w.line("put16(m + 10, t0 >> 16);");
  w.line("spi = rt_spi_send_async(m, APP_MSG_BYTES);");
  w.close_scope();
  w.line("rt_spi_wait(spi);");
  w.line("rt_camera_close();");
  w.line("rt_printf(\"done\\n\");");
  w.line("rt_exit(0);");
  w.line("return 0;");
  w.close_scope();
  out->name = "main.c";
  out->text = w.str();
  return true;
}

bool program_files(const Graph& g, const std::vector<GeneratedFile>& network,
                   const ProgramMain& main, std::vector<GeneratedFile>* files, std::string* err) {
  GeneratedFile app;
  if (main.camera && !emit_app_main(g, main.app, &app, err)) return false;
  *files = network;
  if (!main.camera) return true;
  for (GeneratedFile& f : *files)
    if (f.name == app.name) {
      f = app;
      return true;
    }
  files->push_back(app);  // a network emitted without a main of its own
  return true;
}

}  // namespace at
