#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace inhand {
namespace {

constexpr const char* kInstallHint =
    "install Mesa's EGL and GL drivers (apt-get install libegl-mesa0 libgl1-mesa-dri) or a GPU "
    "driver with EGL";

std::string Hex(EGLint e) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%04x", e);
  return buf;
}

bool HasExtension(const char* list, const std::string& name) {
  if (!list) return false;
  const std::string s = std::string(" ") + list + " ";
  return s.find(" " + name + " ") != std::string::npos;
}

// the device index asked for in INHAND_EGL_DEVICE, or -1
int RequestedDevice() {
  const char* env = std::getenv("INHAND_EGL_DEVICE");
  if (!env || !*env) return -1;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0)
    throw std::runtime_error(std::string("INHAND_EGL_DEVICE='") + env +
                             "' is not a device index (0, 1, ...)");
  return static_cast<int>(v);
}

}  // namespace

struct GlContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

GlContext::GlContext() : egl_(std::make_unique<Egl>()) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext)
    throw std::runtime_error(std::string("EGL: no client extensions (is libEGL a GLVND stub "
                                         "without a vendor library?); ") +
                             kInstallHint);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display || !HasExtension(client_ext, "EGL_EXT_platform_base"))
    throw std::runtime_error(std::string("EGL: EGL_EXT_platform_base is missing; ") + kInstallHint);

  std::string platform;
  std::string tried;
  auto try_display = [&](EGLDisplay dpy, const std::string& what) {
    EGLint major = 0, minor = 0;
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor) == EGL_TRUE) {
      egl_->display = dpy;
      platform = what + ", EGL " + std::to_string(major) + "." + std::to_string(minor);
      return true;
    }
    tried += (tried.empty() ? "" : "; ") + what + ": " + Hex(eglGetError());
    return false;
  };

  // the EGL devices, or the one INHAND_EGL_DEVICE names
  const int requested = RequestedDevice();
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (query_devices && HasExtension(client_ext, "EGL_EXT_platform_device")) {
    EGLint count = 0;
    query_devices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(count);
    if (count > 0) query_devices(count, devices.data(), &count);
    if (requested >= count)
      throw std::runtime_error("INHAND_EGL_DEVICE=" + std::to_string(requested) +
                               " but there are " + std::to_string(count) +
                               " EGL devices (valid: 0.." + std::to_string(count - 1) + ")");
    for (int i = 0; i < count && egl_->display == EGL_NO_DISPLAY; ++i) {
      if (requested >= 0 && i != requested) continue;
      std::string what = "EGL device " + std::to_string(i) + " of " + std::to_string(count);
      const char* dev_ext =
          query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
      if (HasExtension(dev_ext, "EGL_EXT_device_drm") && query_device_string) {
        const char* file = query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
        if (file) what += std::string(" (") + file + ")";
      } else if (HasExtension(dev_ext, "EGL_MESA_device_software")) {
        what += " (Mesa software)";
      }
      try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), what);
    }
    if (requested >= 0 && egl_->display == EGL_NO_DISPLAY)
      throw std::runtime_error("EGL: cannot initialise the device INHAND_EGL_DEVICE asks for (" +
                               tried + ")");
  } else if (requested >= 0) {
    throw std::runtime_error(
        "INHAND_EGL_DEVICE is set but this EGL cannot list devices (no EGL_EXT_platform_device)");
  } else {
    tried = "no EGL_EXT_platform_device";
  }

  // fall back to Mesa's surfaceless platform
  if (egl_->display == EGL_NO_DISPLAY && HasExtension(client_ext, "EGL_MESA_platform_surfaceless"))
    try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                "Mesa surfaceless platform");
  if (egl_->display == EGL_NO_DISPLAY)
    throw std::runtime_error("EGL: no usable display (" + tried + "); " + kInstallHint);

  // desktop OpenGL (MuJoCo needs the compatibility profile), no surface
  auto fail = [&](const std::string& what) {
    const std::string msg = "EGL: " + what + " failed (" + Hex(eglGetError()) + ") on " + platform +
                            "; " + kInstallHint;
    if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
    eglTerminate(egl_->display);
    throw std::runtime_error(msg);
  };
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) fail("eglBindAPI(EGL_OPENGL_API)");
  const EGLint config_attribs[] = {EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  if (eglChooseConfig(egl_->display, config_attribs, &config, 1, &num_configs) != EGL_TRUE ||
      num_configs < 1) {
    const char* ext = eglQueryString(egl_->display, EGL_EXTENSIONS);
    if (!HasExtension(ext, "EGL_KHR_no_config_context")) fail("eglChooseConfig (OpenGL, RGB8)");
    config = EGL_NO_CONFIG_KHR;
  }
  egl_->context = eglCreateContext(egl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (egl_->context == EGL_NO_CONTEXT) fail("eglCreateContext (desktop OpenGL)");
  if (eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE)
    fail("eglMakeCurrent without a surface");

  auto gl_string = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  const char* egl_vendor = eglQueryString(egl_->display, EGL_VENDOR);
  description_ = platform + ", EGL vendor " + (egl_vendor ? egl_vendor : "?") + "; GL vendor " +
                 gl_string(GL_VENDOR) + ", renderer " + gl_string(GL_RENDERER) + ", version " +
                 gl_string(GL_VERSION);
}

GlContext::~GlContext() {
  if (egl_->display == EGL_NO_DISPLAY) return;
  if (eglGetCurrentContext() == egl_->context)
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl_->display, egl_->context);
  eglTerminate(egl_->display);
}

void GlContext::MakeCurrent() const {
  if (eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE)
    throw std::runtime_error("EGL: eglMakeCurrent failed (" + Hex(eglGetError()) + ")");
}

}  // namespace inhand
