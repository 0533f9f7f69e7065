#pragma once
// libadam_media.so (report/media_library.h), opened the first time a command draws, films or
// writes a report (docs/architecture.md, "Loading"); libadam_mpi.so is farm's
// (farm/mpi_launcher.h).

#include "report/media_library.h"
#include "core/result.h"

namespace adam::app {

/// The media pipeline and the report; on failure an error naming the file and why.
core::Result<const report::MediaPlugin*> media_plugin();

}  // namespace adam::app
