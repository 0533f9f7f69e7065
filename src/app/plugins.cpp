#include "app/plugins.h"

#include <dlfcn.h>

#include "core/interrupt.h"
#include "core/plugin.h"

namespace adam::app {

core::Result<const report::MediaPlugin*> media_plugin() {
  static const auto opened = [] {
    auto table = core::open_plugin<report::MediaPlugin>(report::kMediaPluginFile, report::kMediaPluginEntry, RTLD_LOCAL,
                                                "to draw, film and write reports");
    // one interrupt flag and one temp-file registry for adam and the library (core/interrupt.h)
    if (table) (*table)->use_interrupt_state(core::interrupt_state());
    return table;
  }();
  return opened;
}

}  // namespace adam::app
