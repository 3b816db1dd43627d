// autotiler generate GRAPH -o DIR: tiles, plans and writes the C of a graph.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/memory_flags.h"
#include "cli/tiling_flags.h"
#include "flow/compile.h"

namespace at::cli {

int cmd_generate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("generate", "tile, plan and write the C code of a graph");
  std::string graph, dir, mode, source_name;
  int64_t budget = kDefaultL1Budget, cores = 8;
  a.positional("GRAPH", "graph file", &graph);
  a.option("-o", "DIR", "output folder (created if missing)", &dir);
  a.option("--mode", "MODE", "override the arithmetic: per_input_channel or int32", &mode);
  add_l1_and_cores_flags(a, &budget, &cores);
  MemoryFlags mf;
  add_memory_flags(a, &mf);
  a.option("--source-name", "NAME", "graph name shown in the banner (default: GRAPH as given)",
           &source_name);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (dir.empty()) {
    err << "autotiler generate: error: -o DIR is required\n" << a.usage();
    return 2;
  }
  Graph g;
  if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
  const CompileOptions opt = compile_options(
      budget, cores, mf, source_name.empty() ? source_name_for(graph) : source_name);
  Compiled c;
  std::string e;
  if (!compile_graph(g, opt, &c, &e) || !write_files(dir, c.files, &e)) {
    err << e << "\n";
    return 1;
  }
  for (const GeneratedFile& f : c.files) out << dir << "/" << f.name << "\n";
  return 0;
}

}  // namespace at::cli
