# runtime/: the target runtime (gap8/, cross build only), its host backend (host/) and the
# GAP8 ISA emulator (emu/). The API both backends implement: include/rt/rt.h.
add_library(rt_api INTERFACE)
target_include_directories(rt_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(GAP8_TARGET)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gap8/CMakeLists.txt)
    add_subdirectory(gap8)
    add_subdirectory(pmsis)
  endif()
  return()
endif()

foreach(d host pmsis emu)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# The guest build includes the register header generated here (runtime/emu).
if(TARGET gap8_guest AND TARGET gap8_regs_header)
  add_dependencies(gap8_guest gap8_regs_header)
endif()
