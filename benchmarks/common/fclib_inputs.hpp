// SPDX-License-Identifier: MIT
// The FCLIB files a benchmark reads: its arguments (files or folders of .hdf5), or by default
// the shared folder's fclib/ (MOREAU_SHARED_DIR, set by benchmarks/CMakeLists.txt). Sorted.
#pragma once

#include <algorithm>
#include <filesystem>
#include <vector>

namespace moreau::bench {

inline std::vector<std::filesystem::path> fclib_inputs(int argc, char** argv) {
  std::vector<std::filesystem::path> args;
  for (int k = 1; k < argc; ++k) args.emplace_back(argv[k]);
#if defined(MOREAU_SHARED_DIR)
  if (args.empty()) args.emplace_back(std::filesystem::path(MOREAU_SHARED_DIR) / "fclib");
#endif
  std::vector<std::filesystem::path> files;
  for (const auto& a : args) {
    if (std::filesystem::is_directory(a)) {
      for (const auto& entry : std::filesystem::directory_iterator(a))
        if (entry.path().extension() == ".hdf5") files.push_back(entry.path());
    } else {
      files.push_back(a);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace moreau::bench
