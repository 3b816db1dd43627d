// A graph whose node and tensor names each break naive emission in one way (quotes, comment
// marks, a backslash, a trigraph, a space and non-ASCII letters), for the tests that
// generate, build and run it on either API.
#pragma once

#include <string>

namespace at {

inline std::string hostile_graph_text(const std::string& graph_name) {
  return "name: '" + graph_name + R"('
input: {name: 'in "put"', shape: [2, 6, 5], frac: 8}
nodes:
  - name: 'a"b'
    inputs: ['in "put"']
    output: {name: 'c*/ #error x', frac: 8}
    body: [conv: {k: 3, stride: 1, pad: 1, out: 3}]
    weights: {synthetic: {seed: 3}, frac: 9}
  - name: 'conv\'
    inputs: ['c*/ #error x']
    output: 'x/*y ??/'
    body: [relu]
  - name: 'sp ace ünï'
    inputs: ['x/*y ??/', 'c*/ #error x']
    output: 'out put'
    body: [add]
outputs: ['out put', 'x/*y ??/']
)";
}

}  // namespace at
