// Shared by the render tests: a GL context for the whole test binary, RAII MuJoCo pointers, and
// a guard that fails a test on any MuJoCo warning.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "render/gl_context.h"

namespace inhand::testutil {

using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

// one context per process, current on the main thread; if it cannot be made, every test that
// needs it fails with the reason (the exception's message)
inline GlContext& SharedGl() {
  static GlContext gl;
  return gl;
}

inline ModelPtr LoadXml(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // megabytes: not on the stack
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  EXPECT_TRUE(m) << error;
  return ModelPtr(m, mj_deleteModel);
}

// MuJoCo warnings fail the current test; errors abort with the message (never "Press Enter")
class MujocoGuard {
 public:
  MujocoGuard() {
    mju_user_warning = [](const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; };
    mju_user_error = [](const char* msg) {
      std::fprintf(stderr, "MuJoCo error: %s\n", msg);
      std::abort();
    };
  }
  ~MujocoGuard() {
    mju_user_warning = nullptr;
    mju_user_error = nullptr;
  }
};

}  // namespace inhand::testutil
