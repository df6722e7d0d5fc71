# inhand_core: the controller library (common types, hand model, controllers, task layer).
# Links Eigen and urdfdom only; a MuJoCo, GL or OpenCV include here fails to build.
file(GLOB INHAND_CORE_SOURCES CONFIGURE_DEPENDS
  common/*.cc model/*.cc control/*.cc task/*.cc)
add_library(inhand_core STATIC ${INHAND_CORE_SOURCES})
target_include_directories(inhand_core PUBLIC ${INHAND_SOURCE_DIR})
target_link_libraries(inhand_core PUBLIC Eigen3::Eigen PkgConfig::URDFDOM)
target_compile_definitions(inhand_core PUBLIC
  INHAND_MODELS_DIR="${INHAND_SOURCE_DIR}/models")
# the controller tick is small fixed-size Eigen algebra (the IK's chain passes and 3x3 solves,
# four fingers, up to 8 iterations each): -O3 over the optimised builds' -O2 makes the tick
# 0.85x (bench_controller, same run). Without -ffast-math and without FMA in the x86-64
# baseline the arithmetic is the same: every trace stays bit for bit what -O2 gives (checked
# on the 19 paper scenarios and the 93 runs of the four local sweeps)
target_compile_options(inhand_core PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O3>)

# inhand_trace: the trace (its column table, writer, reader, diff) and the ground-truth
# evaluator (metrics), above the controller: the controller library does not contain them and
# never includes them (tests/check_boundaries.sh). Plain C++, so it builds in controller-only.
file(GLOB INHAND_TRACE_SOURCES CONFIGURE_DEPENDS trace/*.cc)
add_library(inhand_trace STATIC ${INHAND_TRACE_SOURCES})
target_link_libraries(inhand_trace PUBLIC inhand_core)

if(NOT INHAND_CONTROLLER_ONLY)
  # scenario files: yaml-cpp on top of the controller's plain config structs
  file(GLOB INHAND_SCENARIO_SOURCES CONFIGURE_DEPENDS scenario/*.cc)
  add_library(inhand_scenario STATIC ${INHAND_SCENARIO_SOURCES})
  target_link_libraries(inhand_scenario PUBLIC inhand_core yaml-cpp)

  # the simulation: the only place MuJoCo is used under core/
  file(GLOB INHAND_SIM_SOURCES CONFIGURE_DEPENDS sim/*.cc)
  add_library(inhand_sim STATIC ${INHAND_SIM_SOURCES})
  target_link_libraries(inhand_sim PUBLIC inhand_scenario inhand_trace mujoco::mujoco)
endif()
