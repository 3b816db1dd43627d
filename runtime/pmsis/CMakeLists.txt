# runtime/pmsis: the PMSIS subset of generated --api pmsis code, on the project's runtime.
# One source over rt/rt.h: pmsis_gap8 (guest build, with rt_gap8, for gap8-emu) and
# pmsis_host (host build, with rt_host). include/ is what such a program includes (pmsis.h,
# bsp/); sdk/ holds the kernels' rt.h on PMSIS for GAP SDK projects.
if(GAP8_TARGET)
  set(_lib pmsis_gap8)
  set(_rt rt_gap8)
else()
  set(_lib pmsis_host)
  set(_rt rt_host)
endif()
add_library(${_lib} STATIC src/pmsis.c)
target_include_directories(${_lib} PUBLIC include)
if(GAP8_TARGET)
  # The address map, for the counters read inline (pmsis_rt/implem.h).
  target_include_directories(${_lib} PRIVATE ${GAP8_REGS_DIR})
endif()
target_link_libraries(${_lib} PUBLIC ${_rt})
set_target_properties(${_lib} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
at_warnings(${_lib})
