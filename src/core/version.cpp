#include "core/version.h"

namespace adam::core {

const char* version() { return ADAM_VERSION; }

}  // namespace adam::core
