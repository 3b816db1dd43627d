// The files of a calibration folder: every PGM, JPEG, PNG or .npy file in it (by extension,
// case-insensitive), sorted by name so that runs are deterministic. Other files (a README, a
// labels file) are left out; a folder without any calibration file is an error.
#pragma once

#include <string>
#include <vector>

namespace at::quant {

bool list_calibration_files(const std::string& dir, std::vector<std::string>* files,
                            std::string* err);

// ".npy" (a tensor in the model's own units), else an image.
bool is_npy_path(const std::string& path);

}  // namespace at::quant
