#pragma once
// The version of adam, as CMake's project() states it.

namespace adam::core {

const char* version();  ///< "0.1.0"

}  // namespace adam::core
