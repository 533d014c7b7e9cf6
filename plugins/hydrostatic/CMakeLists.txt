# The hydrostatic front-drive plugin (README.md). Two targets:
#   gs_hydrostatic_core  the circuit components, the AWD controller (ecu/) and the log parsers of
#                        the replays: pure physics and embedded code, no MuJoCo (the unit tests
#                        link it without MuJoCo, which keeps it so);
#   gs_hydrostatic       the MuJoCo adapter (binding/), the timeseries replay and register.cpp,
#                        which registers the drive with the host (src/sim/drive_registry.h).
# The host (src/) never includes the plugin; a program gets it by linking gs_machine (../../CMakeLists.txt).
file(GLOB HYDRO_CORE_SOURCES CONFIGURE_DEPENDS *.cpp ecu/*.cpp replay/replay_log.cpp)
list(REMOVE_ITEM HYDRO_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/register.cpp)
add_library(gs_hydrostatic_core STATIC ${HYDRO_CORE_SOURCES})
target_include_directories(gs_hydrostatic_core PUBLIC ${CMAKE_SOURCE_DIR}/plugins)
target_link_libraries(gs_hydrostatic_core PUBLIC gs_physics)
target_compile_options(gs_hydrostatic_core PRIVATE -Wall -Wextra -fno-semantic-interposition)

file(GLOB HYDRO_SOURCES CONFIGURE_DEPENDS binding/*.cpp replay/timeseries_replay.cpp register.cpp)
add_library(gs_hydrostatic STATIC ${HYDRO_SOURCES})
target_link_libraries(gs_hydrostatic PUBLIC gs_hydrostatic_core gs_sim)
target_compile_options(gs_hydrostatic PRIVATE -Wall -Wextra -fno-semantic-interposition)
set_target_properties(gs_hydrostatic_core gs_hydrostatic PROPERTIES POSITION_INDEPENDENT_CODE ON)
