#pragma once

// A window for MuJoCo's renderer: GLFW's window with its OpenGL context
// current on the calling thread (the main one, as GLFW asks), and the mouse
// moving a camera as in MuJoCo's `simulate`: a left-button drag rotates it
// (mjMOUSE_ROTATE_V, with shift mjMOUSE_ROTATE_H), a right-button drag moves
// it in the vertical plane (mjMOUSE_MOVE_V; with shift the horizontal one,
// mjMOUSE_MOVE_H), a middle-button drag and the scroll wheel zoom. Keys are
// queued for the caller.

#include <mujoco/mujoco.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace ppfc::app {

struct GlfwWindowDeleter {
  void operator()(GLFWwindow* window) const;
};
using GlfwWindowPtr = std::unique_ptr<GLFWwindow, GlfwWindowDeleter>;

class Window {
 public:
  // width x height screen pixels titled title. Throws ppfc::Error saying what
  // to do instead on a machine without a display (no DISPLAY, GLFW failing).
  // samples: multisampling asked of the display (none where it has none)
  Window(int width, int height, const std::string& title, int samples = 4);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // the mouse moves camera, seen in scene of model (all outlive the window's use)
  void attach(const mjModel* model, mjvScene* scene, mjvCamera* camera);

  // the framebuffer (pixels, which may differ from screen pixels)
  mjrRect viewport() const;
  // MuJoCo's font scale for the screen: 100 % at one framebuffer pixel per
  // screen pixel, more on a HiDPI screen (in steps of 50, up to 300)
  int font_scale() const;
  // shows the frame drawn
  void swap();
  // handles events for at most seconds
  void wait(double seconds);
  // closed, or past the wall time close_at() set
  bool closing() const;
  void close();
  void close_at(double wall_time) { close_at_ = wall_time; }
  // the keys pressed (or repeated) since the last call, GLFW key codes
  std::vector<int> take_keys();
  // the wall clock, s
  static double now();

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_move(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  // mjv_moveCamera by (reldx, reldy), fractions of the window's height
  void move_camera(int action, double reldx, double reldy);

  GlfwWindowPtr window_;
  const mjModel* model_ = nullptr;
  mjvScene* scene_ = nullptr;
  mjvCamera* camera_ = nullptr;
  std::vector<int> keys_;
  bool left_ = false, middle_ = false, right_ = false;
  double last_x_ = 0, last_y_ = 0;
  double close_at_ = std::numeric_limits<double>::infinity();
};

}  // namespace ppfc::app
