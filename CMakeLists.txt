cmake_minimum_required(VERSION 3.18)
project(grader_sim CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# -DGS_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer on all our code (CI runs the
# suite this way too). MuJoCo, OSMesa and the system libraries are not instrumented.
option(GS_SANITIZE "build with ASan + UBSan" OFF)
if(GS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# -DGS_FUZZ=ON (clang only): the libFuzzer targets of fuzz/ and the libraries they need, all
# with ASan + UBSan; nothing else is built. scripts/fuzz.sh drives it (fuzz/README.md).
option(GS_FUZZ "build the libFuzzer targets (clang)" OFF)
if(GS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GS_FUZZ needs clang (CXX=clang++); got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where the CLI and tests find models/ (overridable at run time by GRADER_SIM_MODELS).
add_compile_definitions(GRADER_SIM_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")

# The program's version in shard.json and its fingerprint (src/sweep/sweep_common.h): the commit
# the build was configured at. On that one file only, so a new commit rebuilds nothing else.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GS_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GS_GIT_VERSION)
  set(GS_GIT_VERSION unknown)
endif()
set_source_files_properties(src/sweep/sweep_common.cpp PROPERTIES COMPILE_DEFINITIONS GRADER_SIM_VERSION="${GS_GIT_VERSION}")

# Pure physics (no MuJoCo): powertrain, tyre, core utilities, scenario and sizing.
file(GLOB PHYSICS_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/powertrain/*.cpp src/implement/*.cpp src/operator/*.cpp src/tyre/*.cpp src/scenario/*.cpp src/sizing/*.cpp)
add_library(gs_physics STATIC ${PHYSICS_SOURCES})
target_include_directories(gs_physics PUBLIC src)
target_link_libraries(gs_physics PUBLIC tinyxml2::tinyxml2 Eigen3::Eigen)
target_compile_options(gs_physics PRIVATE -Wall -Wextra)

# MuJoCo glue: scene builder, vehicle binding, simulation loop, logging, the front-drive registry.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS src/sim/*.cpp src/sweep/*.cpp)
add_library(gs_sim STATIC ${SIM_SOURCES})
target_link_libraries(gs_sim PUBLIC gs_physics mujoco::mujoco nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(gs_sim PRIVATE -Wall -Wextra)
# Position-independent, for the Python module (a shared object); without semantic interposition
# the compiler still inlines across functions as it does in the executables.
set_target_properties(gs_physics gs_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(gs_physics PRIVATE -fno-semantic-interposition)
target_compile_options(gs_sim PRIVATE -fno-semantic-interposition)

# The hydrostatic front-drive plugin (plugins/hydrostatic/CMakeLists.txt: gs_hydrostatic_core,
# gs_hydrostatic). gs_machine is the whole machine, host and plugin: the plugin is linked whole,
# so its register file runs (nothing in the host refers to it). Link gs_machine, never
# gs_hydrostatic itself, in a program that simulates.
add_subdirectory(plugins/hydrostatic)
add_library(gs_machine INTERFACE)
target_link_libraries(gs_machine INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,gs_hydrostatic>" gs_sim)

if(GS_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# The command line (cli/): on top of everything, so nothing in src/ includes render/ or plugins/.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(grader-sim ${CLI_SOURCES})
target_include_directories(grader-sim PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(grader-sim PRIVATE gs_machine CLI11::CLI11)

enable_testing()
include(GoogleTest)
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS tests/unit/*.cpp)
add_executable(unit_tests ${UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE gs_hydrostatic_core GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# Whole-machine physics checks (tests/machine/) and the command-line contract (tests/cli/: exit
# codes, one-line errors, outputs), both against the machine as MuJoCo steps it.
foreach(kind machine cli)
  file(GLOB ${kind}_TESTS CONFIGURE_DEPENDS tests/${kind}/*.cpp)
  add_executable(${kind}_tests ${${kind}_TESTS})
  target_link_libraries(${kind}_tests PRIVATE gs_machine GTest::gtest_main)
  target_compile_definitions(${kind}_tests PRIVATE GRADER_SIM_BIN="$<TARGET_FILE:grader-sim>"
    GRADER_SIM_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios" GRADER_SIM_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  add_dependencies(${kind}_tests grader-sim)
  gtest_discover_tests(${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# src/ includes neither plugins/, render/ nor cli/; plugins/ neither render/ nor cli/ (one-way seams).
add_test(NAME SeamIncludes COMMAND bash ${CMAKE_SOURCE_DIR}/tests/check_seams.sh ${CMAKE_SOURCE_DIR})
# scripts/run_experiments.sh writes its report where it is told; docs/ only with -d (gnuplot).
add_test(NAME ExperimentsLeaveDocsAlone COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_experiments_out.sh
         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(ExperimentsLeaveDocsAlone PROPERTIES TIMEOUT 300)
# The envelope corpus subset (docs/events.md): 66 generated scenarios, zero defect events.
add_test(NAME Envelope COMMAND bash ${CMAKE_SOURCE_DIR}/tests/envelope/check_envelope.sh $<TARGET_FILE:grader-sim>
         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/envelope)
set_tests_properties(Envelope PROPERTIES LABELS envelope TIMEOUT 600)

# A sweep through a real single-node Slurm cluster the test starts and stops (tests/slurm/, as
# root; skipped, exit 77, without slurm-wlm and munge). One cluster at a time: RESOURCE_LOCK
# within one ctest run, a lock file in /tmp across runs (another build or checkout waits).
add_test(NAME SlurmSweep COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/test_slurm_sweep.sh
         $<TARGET_FILE:grader-sim> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/slurm-test)
set_tests_properties(SlurmSweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm_cluster TIMEOUT 900)

# Outputs under kill -9, SIGTERM, a full disk (a tmpfs: root; skipped with a message otherwise),
# two writers, planted symlinks, corrupted and foreign shards (tests/cli/chaos.sh, ~10 s).
add_test(NAME Chaos COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/chaos.sh $<TARGET_FILE:grader-sim>)
set_tests_properties(Chaos PROPERTIES LABELS chaos TIMEOUT 300)
# Checkpoints and resume: runs killed at several steps, by kill -9 and SIGTERM, resumed to the
# same bytes in both drive configurations; refused checkpoints; a resumed sweep (~20 s).
add_test(NAME Checkpoint COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_checkpoint.sh $<TARGET_FILE:grader-sim> ${CMAKE_SOURCE_DIR})
set_tests_properties(Checkpoint PROPERTIES LABELS "cli;chaos" TIMEOUT 300)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(benchmarks ${BENCH_SOURCES})
  target_link_libraries(benchmarks PRIVATE gs_machine benchmark::benchmark)
endif()

# Stand-alone MJCF checker (mass, static loads, deflection): build/check_model models/scene_flat.xml
add_executable(check_model tools/check_model.cpp)
target_link_libraries(check_model PRIVATE mujoco::mujoco)

# Long seeded soak of the whole machine (tools/soak.cpp; not a ctest: an hour of simulated time).
add_executable(soak tools/soak.cpp)
target_link_libraries(soak PRIVATE gs_machine)

# Every scene file loads and steps in MuJoCo's own tools, without our code.
find_program(MUJOCO_TESTSPEED mujoco-testspeed)
if(MUJOCO_TESTSPEED)
  foreach(scene flat slope platform)
    add_test(NAME mujoco_testspeed_scene_${scene}
             COMMAND ${MUJOCO_TESTSPEED} ${CMAKE_SOURCE_DIR}/models/scene_${scene}.xml 500 1 0)
    set_tests_properties(mujoco_testspeed_scene_${scene} PROPERTIES
      PASS_REGULAR_EXPRESSION "Steps per second" FAIL_REGULAR_EXPRESSION "Error|WARNING")
  endforeach()
  # A `grader-sim scene` output (self-contained) steps in mujoco-testspeed from another folder.
  add_test(NAME mujoco_testspeed_scene_output
           COMMAND bash -c "d=$(mktemp -d) && $<TARGET_FILE:grader-sim> scene ${CMAKE_SOURCE_DIR}/scenarios/ramp_climb.xml > $d/ramp.xml && cd / && ${MUJOCO_TESTSPEED} $d/ramp.xml 200 1 0; rc=$?; rm -rf $d; exit $rc")
  set_tests_properties(mujoco_testspeed_scene_output PROPERTIES
    PASS_REGULAR_EXPRESSION "Steps per second" FAIL_REGULAR_EXPRESSION "Error|WARNING")
endif()

# --- rendering (render/) ---
# Off-screen video (OSMesa, no display or GPU needed), HUD, camera modes, ffmpeg encoding, plots.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(gs_render STATIC ${RENDER_SOURCES})
target_include_directories(gs_render PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(gs_render PRIVATE -Wall -Wextra)
if(OSMESA_FOUND)
  target_link_libraries(gs_render PUBLIC gs_sim PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
  target_link_libraries(gs_render PUBLIC gs_sim ${OSMESA_LIBRARY})
endif()
target_link_libraries(grader-sim PRIVATE gs_render)
# `grader-sim drive` (cli/drive/): the machine in a GLFW window, driven from the keyboard.
find_package(glfw3 REQUIRED)
file(GLOB DRIVE_SOURCES CONFIGURE_DEPENDS cli/drive/*.cpp)
add_library(gs_drive STATIC ${DRIVE_SOURCES})
target_compile_options(gs_drive PRIVATE -Wall -Wextra)
target_link_libraries(gs_drive PUBLIC gs_render glfw)
target_link_libraries(grader-sim PRIVATE gs_drive)
if(TARGET benchmarks)
  target_link_libraries(benchmarks PRIVATE gs_render)
endif()

file(GLOB RENDER_TESTS CONFIGURE_DEPENDS tests/render/*.cpp)
if(RENDER_TESTS)
  add_executable(render_tests ${RENDER_TESTS})
  target_link_libraries(render_tests PRIVATE gs_render gs_machine GTest::gtest_main)
  target_compile_definitions(render_tests PRIVATE GRADER_SIM_BIN="$<TARGET_FILE:grader-sim>")
  add_dependencies(render_tests grader-sim)
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
# Every shipped scenario runs with --plots, and every sizing spec with --plot, as a new user would
# (tests/cli/check_outputs.sh; named Plots* so the sanitizer pass, which leaves out gnuplot and
# rendering, skips them).
file(GLOB SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.xml)
foreach(sc ${SHIPPED_SCENARIOS})
  get_filename_component(n ${sc} NAME_WE)
  add_test(NAME PlotsScenario.${n} COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_outputs.sh run $<TARGET_FILE:grader-sim> ${sc})
endforeach()
file(GLOB SHIPPED_SPECS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/sizing/*.xml)
foreach(spec ${SHIPPED_SPECS})
  get_filename_component(n ${spec} NAME_WE)
  add_test(NAME PlotsSizing.${n} COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_outputs.sh size $<TARGET_FILE:grader-sim> ${spec})
endforeach()
# --- end rendering ---

# --- Python module (python/, docs/python.md) ---
# grader_sim, built into the build tree: PYTHONPATH=build python3 -c "import grader_sim". Not in
# the sanitizer build: an extension loaded into an uninstrumented python3 cannot run under ASan's
# runtime, so neither the module nor its tests exist there (GS_FUZZ returned above).
if(NOT GS_SANITIZE)
  # Debian's interpreter (setup.sh installs numpy and pytest for it) ahead of any other on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(grader_sim python/grader_sim.cpp)
  target_link_libraries(grader_sim PRIVATE gs_machine)
  set_target_properties(grader_sim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set(PYTEST_ENV "PYTHONPATH=${CMAKE_BINARY_DIR};GRADER_SIM_BIN=$<TARGET_FILE:grader-sim>;GRADER_SIM_SCENARIOS=${CMAKE_SOURCE_DIR}/scenarios")
  # Each pytest run in its own --basetemp: ctest -j runs them side by side.
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           --basetemp=${CMAKE_BINARY_DIR}/pytest_module ${CMAKE_SOURCE_DIR}/tests/python/test_module.py
           ${CMAKE_SOURCE_DIR}/tests/python/test_robustness.py)
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 ENVIRONMENT "${PYTEST_ENV}")
  # `grader-sim drive` in a window on a virtual display (Xvfb, Mesa's software GL), checked with
  # pytest like the module; "Render" in the name groups it with the other GL tests.
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME RenderDriveWindow COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
           ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_BINARY_DIR}/pytest_drive
           ${CMAKE_SOURCE_DIR}/tests/python/test_drive.py)
  set_tests_properties(RenderDriveWindow PROPERTIES TIMEOUT 300 ENVIRONMENT "${PYTEST_ENV}")
endif()
# `cmake --install build [--prefix P]`: P/bin/grader-sim, P/share/grader-sim/{models,scenarios},
# P/share/doc/grader_sim. The installed binary finds its models at ../share/grader-sim/models
# relative to itself (cli/main.cpp), unless GRADER_SIM_MODELS says otherwise.
include(GNUInstallDirs)
install(TARGETS grader-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/grader-sim)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
target_compile_definitions(grader-sim PRIVATE
  GRADER_SIM_INSTALLED_MODELS_REL="${CMAKE_INSTALL_DATADIR}/grader-sim/models")
