#pragma once

// Owners for MuJoCo's C handles, MuJoCo's error handler, and model loading
// that reports failures as ppfc::Error naming the file.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace ppfc::app {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct SceneDeleter {  // mjvScene made with mjv_makeScene
  void operator()(mjvScene* s) const;
};
struct ContextDeleter {  // mjrContext made with mjr_makeContext
  void operator()(mjrContext* c) const;
};
struct VfsDeleter {
  void operator()(mjVFS* v) const;
};

using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;
using ScenePtr = std::unique_ptr<mjvScene, SceneDeleter>;
using ContextPtr = std::unique_ptr<mjrContext, ContextDeleter>;
using VfsPtr = std::unique_ptr<mjVFS, VfsDeleter>;

// mjData for model; throws ppfc::Error if MuJoCo cannot allocate it
DataPtr make_data(const mjModel* model);

// a copy of a compiled model (mj_copyModel), the same to the last bit: one
// compile shared by the plants and the renderer of a run; throws
// ppfc::Error if MuJoCo cannot allocate it
ModelPtr copy_model(const mjModel& model);

// an empty scene / context, zeroed with mjv_defaultScene / mjr_defaultContext,
// for mjv_makeScene / mjr_makeContext to fill
ScenePtr make_default_scene();
ContextPtr make_default_context();

// an empty virtual file system (mjVFS is a few MB, so it lives on the heap)
VfsPtr make_vfs();

// adds a file to vfs; MuJoCo keeps only the name's last path component.
// Throws ppfc::Error when the VFS is full or already holds the name.
void add_vfs_file(mjVFS& vfs, const std::string& name, const std::string& bytes);

// Routes MuJoCo's errors (mju_error) into ppfc::Error exceptions and its
// warnings into a log line on stderr. Call once before using MuJoCo, outside
// the control loop; an mjData that threw must be reset or discarded.
void install_mujoco_error_handler();

// number of MuJoCo warnings seen since install_mujoco_error_handler()
long mujoco_warning_count();

// Loads an MJCF (or MJB) file. Throws ppfc::Error with the file name and
// MuJoCo's message when the file is missing or does not compile.
ModelPtr load_model(const std::string& file);

// Loads MJCF text. name is the file name MuJoCo sees (its directory is where
// relative asset paths point; files in vfs are found by their last path
// component). Errors name it like load_model.
ModelPtr load_model_from_string(const std::string& xml, const std::string& name,
                                mjVFS* vfs = nullptr);

}  // namespace ppfc::app
