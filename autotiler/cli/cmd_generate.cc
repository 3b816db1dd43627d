// autotiler generate GRAPH -o DIR: tiles, plans and writes the C of a graph, with what a
// deployment needs: the L3 image and its layout, and for --api pmsis a GAP SDK project.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/memory_flags.h"
#include "cli/tiling_flags.h"
#include "codegen/deploy.h"
#include "flow/compile.h"
#include "flow/runner.h"
#include "memory/l3_image.h"
#include "ref/input.h"
#include "ref/weights.h"
#include "tiling/fuse8.h"

namespace at::cli {

namespace {

// The L3 image of the weights and the input; false with the reason when the weights
// cannot be read.
bool l3_image(const Graph& g, const Compiled& c, const std::string& weights,
              const std::string& input, uint32_t seed, std::vector<uint8_t>* out,
              std::string* err) {
  ref::WeightSet w;
  if (!ref::load_weights(g, weights, &w, err)) return false;
  std::vector<int16_t> in = ref::synthetic_input(g, seed);
  if (!input.empty() && !ref::load_input(g, input, &in, err)) return false;
  return program_l3_image(g, c, w, in, out, err);
}

}  // namespace

int cmd_generate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("generate", "tile, plan and write the C code of a graph");
  std::string graph, dir, mode, source_name, api = "rt", weights, input;
  int64_t budget = kDefaultL1Budget, cores = 8, seed = 1;
  a.positional("GRAPH", "graph file", &graph);
  a.option("-o", "DIR", "output folder (created if missing)", &dir);
  a.option("--mode", "MODE", "override the arithmetic: per_input_channel or int32", &mode);
  add_l1_and_cores_flags(a, &budget, &cores);
  MemoryFlags mf;
  add_memory_flags(a, &mf);
  a.option_choice("--api", "API",
                  "runtime API of the code: rt (the project's, default) or pmsis (GAP SDK)",
                  api_names(), &api);
  a.option("--weights", "DIR", "folder of the weight files (for the L3 image)", &weights);
  a.option("--input", "FRAME", "input in the L3 image: PGM frame or raw int16; default synthetic",
           &input);
  a.option_int("--seed", "N", "seed of the synthetic input", 0, 0xffffffffll, &seed);
  a.option("--source-name", "NAME", "graph name shown in the banner (default: GRAPH as given)",
           &source_name);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (dir.empty()) {
    err << "autotiler generate: error: -o DIR is required\n" << a.usage();
    return 2;
  }
  Graph g;
  if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
  std::vector<int> origin;  // int8: epilogues fused (tiling/fuse8.h)
  g = fuse_int8_epilogues(g, &origin);
  CompileOptions opt = compile_options(budget, cores, mf,
                                       source_name.empty() ? source_name_for(graph) : source_name);
  opt.api = find_api(api);
  Compiled c;
  std::string e;
  if (!compile_graph(g, opt, &c, &e)) {
    err << e << "\n";
    return 1;
  }
  std::vector<GeneratedFile> files = c.files;
  std::vector<uint8_t> image;
  std::string why;
  if (!l3_image(g, c, weights, input, uint32_t(seed), &image, &why)) {
    if (!weights.empty() || !input.empty()) {
      err << why << "\n";
      return 1;
    }
    err << "autotiler generate: note: no L3 image written (" << why
        << "); --weights DIR gives it\n";
    image.clear();
  }
  for (GeneratedFile& f :
       deployment_files(DeployInput{g, c.memory, *opt.api, opt.source_name, image}))
    files.push_back(std::move(f));
  if (!write_files(dir, files, &e)) {
    err << e << "\n";
    return 1;
  }
  for (const GeneratedFile& f : files) out << dir << "/" << f.name << "\n";
  return 0;
}

}  // namespace at::cli
