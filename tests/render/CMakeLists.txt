# render layer tests (ctest label "render"): figures, offscreen rendering on EGL, video.
# The golden frame tests/render/golden/scene.png is rewritten by running
#   INHAND_UPDATE_GOLDEN=1 render_gl_test --gtest_filter=*Golden*
# (check the new image by eye before committing it).
include(GoogleTest)
add_executable(render_figures_test figures_test.cc)
target_link_libraries(render_figures_test PRIVATE inhand_figures PkgConfig::CAIRO GTest::gtest_main)
gtest_discover_tests(render_figures_test PROPERTIES LABELS render)

add_executable(render_gl_test scene_renderer_test.cc video_writer_test.cc)
target_link_libraries(render_gl_test PRIVATE inhand_render opencv_core opencv_imgcodecs
                      opencv_videoio GTest::gtest_main)
target_compile_definitions(render_gl_test PRIVATE
  INHAND_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(render_gl_test PROPERTIES LABELS render ${INHAND_GL_TEST_PROPERTIES})

# bench_render: SceneRenderer fps against MuJoCo's record sample (not a ctest test)
if(INHAND_BUILD_BENCHMARKS OR NOT DEFINED INHAND_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_render bench_render.cc)
    target_link_libraries(bench_render PRIVATE inhand_render benchmark::benchmark)
    target_compile_definitions(bench_render PRIVATE
      INHAND_BENCH_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/bench_scene.xml"
      INHAND_BIN="$<TARGET_FILE:inhand>" INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}")
    add_dependencies(bench_render inhand)
    # the installed record.cc sample, built unchanged with its EGL path, as the baseline
    set(_record_dir /usr/share/doc/libmujoco-samples/examples)
    if(EXISTS ${_record_dir}/record.cc AND EXISTS ${_record_dir}/array_safety.h)
      add_executable(mujoco_record_egl ${_record_dir}/record.cc)
      target_compile_definitions(mujoco_record_egl PRIVATE MJ_EGL)
      target_compile_options(mujoco_record_egl PRIVATE -w)
      target_include_directories(mujoco_record_egl PRIVATE ${_record_dir})
      target_link_libraries(mujoco_record_egl PRIVATE mujoco::mujoco PkgConfig::EGL
                            OpenGL::OpenGL)
      add_dependencies(bench_render mujoco_record_egl)
      target_compile_definitions(bench_render PRIVATE
        INHAND_RECORD_SAMPLE="$<TARGET_FILE:mujoco_record_egl>")
    endif()
  endif()
endif()

# tests that run the `inhand` binary: INHAND_BIN and INHAND_SOURCE_DIR are defined for them
function(inhand_cli_gtest name source library timeout)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  add_dependencies(${name} inhand)
  target_compile_definitions(${name} PRIVATE
    INHAND_BIN="$<TARGET_FILE:inhand>" INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS render TIMEOUT ${timeout}
                       ${INHAND_GL_TEST_PROPERTIES})
endfunction()

# the viewer in an Xvfb window (skipped with the reason where no X server starts)
inhand_cli_gtest(render_view_test view_test.cc inhand_render 300)
# a Fig. 8 video frame from a recorded state: arrow lengths, texture contrast, golden image
inhand_cli_gtest(render_fig8_frame_test fig8_frame_test.cc inhand_workbench 300)
# Fig. 8a of the large-scale run (runs the scenario through the CLI)
inhand_cli_gtest(render_fig8a_large_scale_test fig8a_large_scale_test.cc inhand_figures 600)
