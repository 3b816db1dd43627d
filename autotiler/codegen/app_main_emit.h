// The application main loop of a graph with a camera input (a main.c of its own, chosen
// instead of emit_network's before the program's files are put together): double-buffered
// acquisition overlapped with inference, results to the drone's MCU over SPI, one message per
// frame. Two 8-bit frame buffers when L2 has room for them (decided at run time by rt_l2_alloc);
// else one, and the network's int16 input tensor is the second buffer: DroNet's plan (378 KB)
// leaves room for one 40 KB frame, not two.
//
//   rt_camera_open(crop of the graph's input)          the CPI slices the frame in hardware
//   print "frame buffers <1|2>"; capture frame 0 into buffer 0
//   for k in 0 .. nb_frames-1:
//     wait for frame k (buffer k % nbuf)
//     2 buffers: queue the capture of frame k+1 into the other buffer   <- overlaps the rest
//     pixels -> the network's int16 input
//     1 buffer:  queue the capture of frame k+1 into buffer 0          <- overlaps the rest
//     <net>_run
//     wait for message k-1 to have left; send message k over SPI (12 bytes, below)
//   wait for the last message; print "done"
//
// With the PMSIS API the same loop opens its devices first (HyperRAM with the L3 image
// copied from the flash, the cluster, the HiMax camera with its crop window, SPI) and waits
// on pi_task_t events; the message's cycles are pi_perf_read's.
//
// The message is app/spi_message.h's: 'D' 'N', uint16 frame number, int16 steering,
// int16 collision, uint32 FC timer ticks of the inference, little-endian. Deterministic output,
// like emit_network.
#pragma once

#include <string>
#include <vector>

#include "codegen/api.h"
#include "codegen/emit.h"
#include "ir/graph.h"

namespace at {

struct AppMainOptions {
  std::string source_name;   // the graph file as named in the banner
  int nb_frames = 1;         // frames the loop processes (>= 1)
  const Api* api = nullptr;  // the API of the network's code (codegen/api.h); nullptr: rt
  // The one-element outputs sent as steering and collision.
  std::string steering = "steering", collision = "collision";
};

// The graph needs a camera input (`input.frame` of 324x244, one channel) and one-element
// outputs named 'steering' and 'collision'; otherwise false with a located message.
bool emit_app_main(const Graph& g, const AppMainOptions& opt, GeneratedFile* out, std::string* err);

// Which main.c a program is built with, decided before its files are put together: the
// network's own (emit_network's: the input from L3, every layer's checksum and statistics
// printed) or the camera application's.
struct ProgramMain {
  bool camera = false;
  AppMainOptions app;  // the camera application's
};

// The files of a program: emit_network's output (network) with the chosen main.c in place
// of its own (appended when it has none), in emit_network's order. False when the camera
// application cannot be emitted for g.
bool program_files(const Graph& g, const std::vector<GeneratedFile>& network,
                   const ProgramMain& main, std::vector<GeneratedFile>* files, std::string* err);

}  // namespace at
