#pragma once
// The parts of adam that need heavy libraries are shared libraries beside the executable,
// opened the first time a command needs them (docs/architecture.md, "Loading"):
// libadam_media.so (app/media_plugin.h) and libadam_mpi.so (farm/mpi_plugin.h). Each is
// opened at most once per process and stays open.

#include <string>

#include "app/media_plugin.h"
#include "core/result.h"
#include "farm/mpi_plugin.h"

namespace adam::app {

/// The folder of the running executable (where its plugins lie); empty if unknown.
std::string executable_directory();

/// The media pipeline and the report; on failure an error naming the file and why.
core::Result<const MediaPlugin*> media_plugin();

/// MPI; on failure an error naming the file and why.
core::Result<const farm::MpiPlugin*> mpi_plugin();

}  // namespace adam::app
