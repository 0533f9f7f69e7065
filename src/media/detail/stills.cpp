#include "media/detail/stills.h"

#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "media/detail/frames.h"
#include "video/png.h"

namespace adam::media::detail {

namespace fs = std::filesystem;

StillWriter::~StillWriter() {
  if (m_kept) return;
  std::error_code ignored;
  for (const auto& s : m_stills) fs::remove(s.path, ignored);
  if (m_made_folder) fs::remove(m_options.frames_dir, ignored);  // only if still empty
}

core::Result<bool> StillWriter::open() {
  if (m_options.frames_dir.empty() || m_options.still_times.empty()) return true;
  std::error_code ec;
  m_made_folder = !fs::exists(m_options.frames_dir, ec);
  fs::create_directories(m_options.frames_dir, ec);
  if (ec || !fs::is_directory(m_options.frames_dir))
    return fail(m_options.frames_dir, "cannot create the stills directory: " +
                                          (ec ? ec.message() : std::string("a file of that name exists")));
  return true;
}

core::Result<bool> StillWriter::offer(const core::Image& image, double since_start, double t) {
  if (m_options.frames_dir.empty()) return true;
  while (m_next < m_options.still_times.size() && since_start + 1e-9 >= m_options.still_times[m_next]) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", static_cast<int>(m_stills.size()));
    const std::string path = (fs::path(m_options.frames_dir) / name).string();
    auto png = video::encode_png(image);
    if (!png) return png.diagnostics();
    if (auto w = core::write_file_atomic(path, *png); !w) return w;
    m_stills.push_back({path, t});
    ++m_next;
  }
  return true;
}

std::vector<Still> StillWriter::keep() {
  m_kept = true;
  return m_stills;
}

}  // namespace adam::media::detail
