# inhand_workbench: the run loop, the video sink and the subcommands (tests link it);
# inhand: the command line
add_library(inhand_workbench STATIC workbench.cc run_folder.cc log.cc commands.cc video_sink.cc)
target_link_libraries(inhand_workbench
  PUBLIC inhand_sim inhand_render inhand_figures nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_definitions(inhand_workbench PRIVATE
  INHAND_SOURCE_DIR="${INHAND_SOURCE_DIR}" INHAND_VERSION="${PROJECT_VERSION}")

# inhand_view: the GLFW window of `inhand view`
find_package(glfw3 REQUIRED)
add_library(inhand_view STATIC view.cc)
target_link_libraries(inhand_view PUBLIC inhand_workbench CLI11::CLI11 PRIVATE glfw)

add_executable(inhand main.cc)
target_link_libraries(inhand PRIVATE inhand_workbench inhand_view CLI11::CLI11)

# inhand_sweep: `inhand sweep` (a local pool of `inhand run` processes, Slurm / GNU parallel
# job files) and its summary and HTML report
add_library(inhand_sweep STATIC sweep.cc report.cc)
target_link_libraries(inhand_sweep PUBLIC inhand_workbench CLI11::CLI11 yaml-cpp)
target_link_libraries(inhand PRIVATE inhand_sweep)
