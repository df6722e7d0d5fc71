# inhand_figures: paper figures on cairo; no simulator, GL or OpenCV
add_library(inhand_figures STATIC figures.cc plot.cc storyboard.cc)
target_link_libraries(inhand_figures PUBLIC inhand_trace PRIVATE PkgConfig::CAIRO)

# inhand_render: EGL context, MuJoCo offscreen rendering, H.264 video
add_library(inhand_render STATIC gl_context.cc scene_renderer.cc video_writer.cc)
find_package(Threads REQUIRED)
target_link_libraries(inhand_render
  PUBLIC inhand_core mujoco::mujoco
  PRIVATE PkgConfig::EGL OpenGL::OpenGL opencv_core opencv_imgproc opencv_imgcodecs
          opencv_videoio Threads::Threads)
