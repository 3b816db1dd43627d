// autotiler quantize MODEL.onnx|GRAPH --calibration DIR --scheme int8|fixed16 -o OUT: post-
// training quantisation (docs/quantization.md). Options only; the work is autotiler/quant/.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "quant/calibration.h"
#include "quant/quantize.h"
#include "quant/write.h"
#include "ref/float_ref.h"
#include "ref/weights.h"

namespace at::cli {

int cmd_quantize(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("quantize",
         "Quantises a float graph (an ONNX model or a float32 graph file) from calibration\n"
         "inputs: runs it in float over every file of the calibration folder, estimates each\n"
         "tensor's range, writes the quantised graph OUT/<name>.yaml with its parameters in\n"
         "OUT/weights/, and prints a per-tensor table (float range, estimated range, scale or\n"
         "Q format, SQNR of the quantised graph against float over the calibration set).");
  std::string graph, weights, calib, scheme = "int8", out_dir, estimator, percentile_s;
  std::string frame, crop, pixel_scale;
  a.positional("MODEL", "ONNX model (MODEL.onnx) or float32 graph file", &graph);
  a.option("--calibration", "DIR",
           "calibration inputs: PGM, JPEG or PNG images (through the graph's preprocessing) or "
           ".npy float32 tensors",
           &calib);
  a.option_choice("--scheme", "S", "int8 (default) or fixed16", {"int8", "fixed16"}, &scheme);
  a.option("-o", "OUT", "output folder (OUT/<name>.yaml and OUT/weights/)", &out_dir);
  a.option_choice("--estimator", "E",
                  "range estimator: minmax, percentile or mse (default: percentile for int8, "
                  "minmax for fixed16)",
                  {"minmax", "percentile", "mse"}, &estimator);
  a.option("--percentile", "P", "the percentile estimator's P (default 99.99)", &percentile_s);
  a.option("--weights", "DIR", "graph file: directory its weight files are read from", &weights);
  a.option("--frame", "WxH", "ONNX model: the camera frame the input is cropped from", &frame);
  a.option("--crop", "X,Y", "ONNX model: where the input's crop starts in the frame", &crop);
  a.option("--pixel-scale", "S", "ONNX model: the input is pixel * S (1/255 or a decimal)",
           &pixel_scale);
  a.epilog(
      "example:\n"
      "  autotiler quantize ../shared/pulp-dronet-v2/models/model_original_himax.onnx \\\n"
      "      --frame 324x244 --crop 62,44 --pixel-scale 1/255 \\\n"
      "      --calibration ../shared/pulp-dronet-v2/calibration --scheme int8 -o v2-int8\n");
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (calib.empty() || out_dir.empty()) {
    err << "autotiler quantize: --calibration DIR and -o OUT are required\n" << a.usage();
    return 2;
  }
  quant::QuantizeOptions o;
  o.scheme = scheme == "fixed16" ? quant::Scheme::kFixed16 : quant::Scheme::kInt8;
  if (!estimator.empty()) o.estimator = quant::estimator_from_string(estimator);
  if (!percentile_s.empty() && !parse_real(percentile_s, 50, 100, &o.percentile)) {
    err << "autotiler quantize: --percentile: expected a number in [50, 100], not '" << percentile_s
        << "'\n";
    return 2;
  }

  Graph g;
  quant::FloatParams fp;
  std::string e;
  ref::WeightSet w;
  onnx_in::FloatParams op;
  quant::FloatRunner run;
  if (onnx_in::is_onnx_path(graph)) {
    onnx_in::ImportOptions io;
    if (!onnx_in::parse_import_options(frame, crop, pixel_scale, &io, &e)) {
      err << "autotiler quantize: " << e << "\n";
      return 2;
    }
    if (!onnx_in::import_onnx_file(graph, io, &g, &op, &e)) {
      err << e;
      return 1;
    }
    fp = {op.weights, op.bias};
    run = [&](const std::vector<float>& x, std::vector<std::vector<float>>* outs,
              std::string* why) { return onnx_in::run_float_graph(g, op, x, outs, why); };
  } else {
    if (!frame.empty() || !crop.empty() || !pixel_scale.empty()) {
      err << "autotiler quantize: --frame, --crop and --pixel-scale are for ONNX models; a "
             "graph file gives its own preprocessing\n";
      return 2;
    }
    if (int rc = load_graph(graph, "", &g, err); rc >= 0) return rc;
    if (g.tensor(g.input.tensor)->dtype != DType::kFloat32) {
      err << graph << ": error: quantize takes a float32 graph; this one is "
          << to_string(g.tensor(g.input.tensor)->dtype) << "\n";
      return 1;
    }
    if (!ref::load_weights(g, weights, &w, &e)) {
      err << e;
      return 1;
    }
    for (const ref::NodeParams& p : w.nodes) {
      fp.weights.push_back(p.weights_f);
      fp.bias.push_back(p.bias_f);
    }
    run = [&](const std::vector<float>& x, std::vector<std::vector<float>>* outs,
              std::string* why) { return ref::run_float_real(g, w, x, outs, why); };
  }
  std::vector<quant::CalibInput> inputs;
  if (!quant::load_calibration_dir(g, calib, &inputs, &e)) {
    err << e;
    return 1;
  }
  quant::Quantized q;
  std::string path;
  if (!quant::quantize(g, fp, run, inputs, o, &q, &e) ||
      !quant::write_quantized(&q, out_dir, &path, &e)) {
    err << e;
    return 1;
  }
  out << "quantized " << g.name << " (" << quant::to_string(o.scheme) << ", estimator "
      << quant::to_string(o.estimator.value_or(quant::default_estimator(o.scheme))) << ", "
      << inputs.size() << " calibration inputs) -> " << path << "\n\n"
      << quant::format_table(q.rows, o.scheme);
  return 0;
}

}  // namespace at::cli
