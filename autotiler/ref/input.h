// The network input: a camera frame (PGM) cropped as the graph says, or a raw int16 tensor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

// A PGM (P5, 8-bit; cropped as the graph's input says) or a raw little-endian int16 tensor
// file of exactly the input tensor's size.
bool load_input(const Graph& g, const std::string& path, std::vector<int16_t>* input,
                std::string* err);

// Deterministic synthetic input (for tests and for runs without --input): pixels 0..255
// when the graph reads a camera frame, otherwise values in [-2^frac, 2^frac - 1] (clamped
// to int16), from the same generator as synthetic parameters.
std::vector<int16_t> synthetic_input(const Graph& g, uint32_t seed);

// Reads a file a user named (input, weights, labels) through the emulator's bounded reader of
// regular files: "PATH: error: cannot open the WHAT (a FIFO, not a regular file)" and the like
// on failure.
bool read_user_file(const std::string& path, const std::string& what, size_t max_bytes,
                    std::vector<uint8_t>* bytes, std::string* err);

}  // namespace at::ref
