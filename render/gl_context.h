// A windowless OpenGL context on EGL, current on the constructing thread. Tries the EGL devices
// (eglQueryDevicesEXT; INHAND_EGL_DEVICE=<index> picks one), then Mesa's surfaceless platform.
// A run that asks for no video never constructs one.
#pragma once

#include <memory>
#include <string>

namespace inhand {

class GlContext {
 public:
  // throws std::runtime_error saying what is missing and what to install
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // makes the context current on the calling thread (it is current on the constructing one)
  void MakeCurrent() const;

  // which platform, device, GL vendor, renderer and version are in use
  const std::string& Describe() const { return description_; }

 private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
  std::string description_;
};

}  // namespace inhand
