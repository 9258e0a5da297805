#include "sim/mujoco_handles.hpp"

#include <atomic>
#include <cstring>
#include <iostream>
#include <mutex>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

std::atomic<long> warning_count{0};

[[noreturn]] void throw_mujoco_error(const char* msg) {
  throw Error(std::string("MuJoCo error: ") + msg);
}

void log_mujoco_warning(const char* msg) {
  ++warning_count;
  std::cerr << "MuJoCo warning: " << msg << '\n';
}

// compile errors come back in a buffer, trimmed of the trailing newline
ModelPtr load_checked(const std::string& name, const mjVFS* vfs) {
  char error[1024] = "";
  // MuJoCo 2.2's XML loader keeps the last model in a global (mj_saveLastXML):
  // one load at a time, for the sweep's threads
  static std::mutex loading;
  std::unique_lock<std::mutex> guard(loading);
  ModelPtr model(mj_loadXML(name.c_str(), vfs, error, sizeof error));
  guard.unlock();
  if (!model) {
    std::string msg = error;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw Error("cannot load MJCF '" + name + "': " + (msg.empty() ? "unknown error" : msg));
  }
  if (error[0] != '\0') std::cerr << "MuJoCo warning loading '" << name << "': " << error << '\n';
  return model;
}

}  // namespace

void SceneDeleter::operator()(mjvScene* s) const {
  mjv_freeScene(s);
  delete s;
}

void ContextDeleter::operator()(mjrContext* c) const {
  mjr_freeContext(c);
  delete c;
}

void VfsDeleter::operator()(mjVFS* v) const {
  mj_deleteVFS(v);
  delete v;
}

ModelPtr copy_model(const mjModel& model) {
  ModelPtr copy(mj_copyModel(nullptr, &model));
  if (!copy) throw Error("MuJoCo could not copy the model");
  return copy;
}

DataPtr make_data(const mjModel* model) {
  DataPtr data(mj_makeData(model));
  if (!data) throw Error("MuJoCo could not allocate mjData");
  return data;
}

ScenePtr make_default_scene() {
  ScenePtr scene(new mjvScene);
  mjv_defaultScene(scene.get());
  return scene;
}

ContextPtr make_default_context() {
  ContextPtr context(new mjrContext);
  mjr_defaultContext(context.get());
  return context;
}

VfsPtr make_vfs() {
  VfsPtr vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  return vfs;
}

void add_vfs_file(mjVFS& vfs, const std::string& name, const std::string& bytes) {
  const int status = mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(bytes.size()));
  if (status == 1) throw Error("MuJoCo VFS is full, cannot add '" + name + "'");
  if (status == 2) throw Error("MuJoCo VFS already holds a file named like '" + name + "'");
  const int index = mj_findFileVFS(&vfs, name.c_str());
  if (index < 0) throw Error("MuJoCo VFS lost '" + name + "'");
  if (!bytes.empty()) std::memcpy(vfs.filedata[index], bytes.data(), bytes.size());
}

void install_mujoco_error_handler() {
  mju_user_error = throw_mujoco_error;
  mju_user_warning = log_mujoco_warning;
}

long mujoco_warning_count() { return warning_count.load(); }

ModelPtr load_model(const std::string& file) { return load_checked(file, nullptr); }

ModelPtr load_model_from_string(const std::string& xml, const std::string& name, mjVFS* vfs) {
  // the text goes into a VFS under name, next to whatever vfs already holds
  VfsPtr own;
  if (!vfs) {
    own = make_vfs();
    vfs = own.get();
  }
  add_vfs_file(*vfs, name, xml);
  try {
    ModelPtr model = load_checked(name, vfs);
    mj_deleteFileVFS(vfs, name.c_str());
    return model;
  } catch (...) {
    mj_deleteFileVFS(vfs, name.c_str());
    throw;
  }
}

}  // namespace ppfc::app
