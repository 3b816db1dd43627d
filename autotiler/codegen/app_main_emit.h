// The application main loop of a graph with a camera input (replaces emit_network's
// main.c): double-buffered acquisition overlapped with inference, results to the drone's
// MCU over SPI, one message per frame. The two buffers are the 8-bit frame buffer the
// camera writes and the network's int16 input tensor (in the L2 plan): DroNet's plan
// (378 KB) leaves L2 room for one more 40 KB frame, not two.
//
//   rt_camera_open(crop of the graph's input)          the CPI slices the frame in hardware
//   capture frame 0 into the frame buffer
//   for k in 0 .. nb_frames-1:
//     wait for frame k; pixels -> the network's int16 input
//     queue the capture of frame k+1 into the frame buffer     <- overlaps what follows
//     <net>_run
//     wait for message k-1 to have left; send message k over SPI (12 bytes, below)
//   wait for the last message; print "done"
//
// The message is app/spi_message.h's: 'D' 'N', uint16 frame number, int16 steering,
// int16 collision, uint32 FC timer ticks of the inference, little-endian. Deterministic output,
// like emit_network.
#pragma once

#include <string>

#include "codegen/emit.h"
#include "ir/graph.h"

namespace at {

struct AppMainOptions {
  std::string source_name;  // the graph file as named in the banner
  int nb_frames = 1;        // frames the loop processes (>= 1)
};

// The graph needs a camera input (`input.frame` of 324x244, one channel) and one-element
// outputs named 'steering' and 'collision'; otherwise false with a located message.
bool emit_app_main(const Graph& g, const AppMainOptions& opt, GeneratedFile* out, std::string* err);

}  // namespace at
