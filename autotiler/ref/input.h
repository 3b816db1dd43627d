// The network input: a camera frame (PGM) cropped as the graph says, or a raw int16 tensor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

// A PGM (P5, 8-bit; cropped as the graph's input says), a .npy of exactly the input's
// count (int16: the values as they are; float32: real values, rounded to the input's frac,
// halves away from zero, saturated) or a raw little-endian int16 tensor file of exactly the
// input tensor's size. For fixed16 graphs.
bool load_input(const Graph& g, const std::string& path, std::vector<int16_t>* input,
                std::string* err);

// The input's real values, for a float32 graph: a .npy of float32 of exactly the input's
// count (any shape: [1, C, H, W] as ONNX has it, or [C, H, W]), or a PGM through the
// preprocessing (crop, then pixel * pixel_scale).
bool load_input_real(const Graph& g, const std::string& path, std::vector<float>* input,
                     std::string* err);
// Deterministic real input: a camera graph's synthetic pixels times pixel_scale, otherwise
// the generator's integers in [-256, 255] / 256.
std::vector<float> synthetic_input_real(const Graph& g, uint32_t seed);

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
