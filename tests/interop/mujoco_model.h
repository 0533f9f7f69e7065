#pragma once
// MuJoCo in the interop tests: a model compiled from MJCF text in memory, with every
// warning MuJoCo raises while it lives collected instead of printed.

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace adam::testing {

/// Warnings MuJoCo reports through mju_user_warning while a MujocoModel is alive.
inline std::vector<std::string>& mujoco_warnings() {
  static std::vector<std::string> warnings;
  return warnings;
}

class MujocoModel {
 public:
  /// Compiles `xml` (the text of an MJCF file, or of a URDF); check ok() and error().
  explicit MujocoModel(const std::string& xml, const std::string& name = "robot.xml") {
    mujoco_warnings().clear();
    m_previous = mju_user_warning;
    mju_user_warning = [](const char* text) { mujoco_warnings().emplace_back(text); };
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) == 0) {
      std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], xml.data(), xml.size());
      char error[1024] = "";
      m_model = mj_loadXML(name.c_str(), vfs.get(), error, sizeof error);
      m_error = error;
      if (m_model) m_data = mj_makeData(m_model);
    } else {
      m_error = "the file does not fit MuJoCo's virtual file system";
    }
    mj_deleteVFS(vfs.get());
  }
  ~MujocoModel() {
    if (m_data) mj_deleteData(m_data);
    if (m_model) mj_deleteModel(m_model);
    mju_user_warning = m_previous;
  }
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  bool ok() const { return m_model != nullptr; }
  /// What the loader said: an error, or on success a warning; empty when all is well.
  const std::string& error() const { return m_error; }
  const mjModel* model() const { return m_model; }
  mjModel* model() { return m_model; }  ///< to change an option or a parameter after compiling
  mjData* data() const { return m_data; }

  /// Warnings raised so far: the loader's and the engine's, with mjData's counters.
  std::vector<std::string> warnings() const {
    std::vector<std::string> out = mujoco_warnings();
    if (!m_error.empty() && m_model) out.push_back(m_error);
    for (int i = 0; m_data && i < mjNWARNING; ++i)
      if (m_data->warning[i].number > 0) out.push_back("mjData warning " + std::to_string(i));
    return out;
  }

  int id(int type, const std::string& name) const { return mj_name2id(m_model, type, name.c_str()); }

 private:
  mjModel* m_model = nullptr;
  mjData* m_data = nullptr;
  std::string m_error;
  void (*m_previous)(const char*) = nullptr;
};

}  // namespace adam::testing
