#include "view/window.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// GLFW's last complaint, for the message of a window that cannot open
std::string& glfw_error() {
  static std::string text;
  return text;
}

void keep_glfw_error(int /*code*/, const char* description) { glfw_error() = description; }

[[noreturn]] void no_window(const std::string& what) {
  const char* display = std::getenv("DISPLAY");
  const std::string why = display && *display ? "DISPLAY is " + std::string(display)
                                              : std::string("DISPLAY is not set");
  throw Error("view: cannot open a window (" + what + ": " + glfw_error() + "; " + why +
              "). On a machine without a display, run it under a virtual one "
              "(xvfb-run -a ppfc-sim ...), or draw off-screen: ppfc-sim render RUN_DIR");
}

Window& owner(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

bool shift_down(GLFWwindow* w) {
  return glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
         glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
}

}  // namespace

void GlfwWindowDeleter::operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }

Window::Window(int width, int height, const std::string& title, int samples) {
  glfwSetErrorCallback(keep_glfw_error);
  if (!glfwInit()) no_window("glfwInit failed");
  // multisampling as simulate asks for it (4); a display without it gets none
  glfwWindowHint(GLFW_SAMPLES, samples);
  window_.reset(glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr));
  if (!window_) {
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_.reset(glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr));
  }
  if (!window_) {
    glfwTerminate();
    no_window("glfwCreateWindow failed");
  }
  glfwMakeContextCurrent(window_.get());
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_.get(), this);
  glfwSetKeyCallback(window_.get(), on_key);
  glfwSetMouseButtonCallback(window_.get(), on_button);
  glfwSetCursorPosCallback(window_.get(), on_move);
  glfwSetScrollCallback(window_.get(), on_scroll);
}

Window::~Window() {
  window_.reset();
  glfwTerminate();
}

void Window::attach(const mjModel* model, mjvScene* scene, mjvCamera* camera) {
  model_ = model;
  scene_ = scene;
  camera_ = camera;
}

mjrRect Window::viewport() const {
  mjrRect r = {0, 0, 0, 0};
  glfwGetFramebufferSize(window_.get(), &r.width, &r.height);
  return r;
}

int Window::font_scale() const {
  int width = 0, height = 0, pixels = 0;
  glfwGetWindowSize(window_.get(), &width, &height);
  glfwGetFramebufferSize(window_.get(), &pixels, &height);
  const double ratio = width > 0 ? static_cast<double>(pixels) / width : 1.0;
  return std::clamp(50 * static_cast<int>(std::lround(2.0 * ratio)), 100, 300);
}

void Window::swap() { glfwSwapBuffers(window_.get()); }
void Window::wait(double seconds) { glfwWaitEventsTimeout(seconds > 0 ? seconds : 0.0); }
bool Window::closing() const { return glfwWindowShouldClose(window_.get()) || now() > close_at_; }
void Window::close() { glfwSetWindowShouldClose(window_.get(), GLFW_TRUE); }
double Window::now() { return glfwGetTime(); }

std::vector<int> Window::take_keys() {
  std::vector<int> keys;
  keys.swap(keys_);
  return keys;
}

void Window::on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action != GLFW_RELEASE) owner(w).keys_.push_back(key);
}

void Window::on_button(GLFWwindow* w, int /*button*/, int /*action*/, int /*mods*/) {
  // the buttons held and where the drag starts
  Window& self = owner(w);
  self.left_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  self.middle_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  self.right_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(w, &self.last_x_, &self.last_y_);
}

void Window::on_move(GLFWwindow* w, double x, double y) {
  Window& self = owner(w);
  const double dx = x - self.last_x_, dy = y - self.last_y_;
  self.last_x_ = x;
  self.last_y_ = y;
  if (!self.left_ && !self.middle_ && !self.right_) return;
  // the button's action as simulate maps it, shift for the horizontal plane
  const bool shift = shift_down(w);
  int action = mjMOUSE_ZOOM;
  if (self.right_) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (self.left_) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  }
  // the drag relative to the window's height
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (height > 0) self.move_camera(action, dx / height, dy / height);
}

void Window::on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
  owner(w).move_camera(mjMOUSE_ZOOM, 0.0, -0.05 * dy);
}

void Window::move_camera(int action, double reldx, double reldy) {
  if (model_ && scene_ && camera_) mjv_moveCamera(model_, action, reldx, reldy, scene_, camera_);
}

}  // namespace ppfc::app
