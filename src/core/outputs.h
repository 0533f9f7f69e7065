#pragma once
// What a command will write, checked before it does any work: no output may be one of the
// command's own inputs, its folder must exist, and its extension must say what it holds.
// An existing file of another name is replaced (atomically, as every file Adam writes).

#include <string>
#include <vector>

#include "core/result.h"

namespace adam::core {

struct Output {
  std::string option;                   ///< "--video", for messages
  std::string path;
  std::vector<std::string> extensions;  ///< e.g. {".mp4", ".webm"}; empty: any
  bool folder = false;                  ///< a folder made if missing (--frames)
};

/// The first problem with `outputs`, given the command's `inputs` (files and folders it reads).
core::Result<bool> check_outputs(const std::vector<std::string>& inputs, const std::vector<Output>& outputs);

}  // namespace adam::core
